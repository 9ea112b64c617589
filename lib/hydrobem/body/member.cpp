#include "hydrobem/body/member.hpp"

#include <cmath>

#include "hydrobem/core/constants.hpp"

namespace hydrobem {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {
struct Axis {
  Vector3d t;
  double length, ds;
};
Axis axis_of(const Member& m) {
  const Vector3d d = m.end_b - m.end_a;
  const double length = d.norm();
  return {d / length, length, length / m.strips};
}
}  // namespace

std::vector<Vector3d> strip_centres(const Member& m) {
  const Axis ax = axis_of(m);
  std::vector<Vector3d> c;
  for (int k = 0; k < m.strips; ++k) c.push_back(m.end_a + (k + 0.5) * ax.ds * ax.t);
  return c;
}

Matrix6d member_added_mass(const Member& m, double density) {
  const Axis ax = axis_of(m);
  const double vs = 0.25 * pi * m.diameter * m.diameter * ax.ds;
  const Matrix3d tt = ax.t * ax.t.transpose();
  const Matrix3d a = density * vs * (m.ca_normal * (Matrix3d::Identity() - tt) + m.ca_axial * tt);
  Matrix6d out = Matrix6d::Zero();
  for (const Vector3d& c : strip_centres(m)) out += point_mass(c, a);
  return out;
}

Vector6d member_loads(const Member& m, const Vector6d& nu, const StripWater* water, double density) {
  const Axis ax = axis_of(m);
  const Vector3d v = nu.head<3>(), w = nu.tail<3>();
  const double area = 0.25 * pi * m.diameter * m.diameter, vs = area * ax.ds;
  Vector6d out = Vector6d::Zero();
  double axial = 0.0;  // Σ u_r·t over the strips
  const std::vector<Vector3d> centres = strip_centres(m);
  for (int k = 0; k < m.strips; ++k) {
    const Vector3d& c = centres[k];
    const Vector3d ur = water[k].u - (v + w.cross(c));
    const double ua = ur.dot(ax.t);
    axial += ua;
    const Vector3d un = ur - ua * ax.t;
    const double aa = water[k].a.dot(ax.t);
    const Vector3d an = water[k].a - aa * ax.t;
    const Vector3d f = 0.5 * density * m.cd_normal * m.diameter * ax.ds * un.norm() * un +
                       density * vs * ((1.0 + m.ca_normal) * an + (1.0 + m.ca_axial) * aa * ax.t);
    out += point_load(c, f);
  }
  const double ua = axial / m.strips;
  out += point_load(0.5 * (m.end_a + m.end_b), 0.5 * density * m.cd_axial * area * std::abs(ua) * ua * ax.t);
  return out;
}

}  // namespace hydrobem
