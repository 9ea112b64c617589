#include "hydrobem/body/rigid_body.hpp"

#include <algorithm>
#include <cmath>

namespace hydrobem {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {
Matrix3d skew(const Vector3d& x) {
  Matrix3d s;
  s << 0.0, -x.z(), x.y(), x.z(), 0.0, -x.x(), -x.y(), x.x(), 0.0;
  return s;
}
}  // namespace

Matrix6d rigid_body_mass(const RigidBody& b) {
  Matrix6d m = Matrix6d::Zero();
  const Matrix3d s = skew(b.center_of_mass);
  m.topLeftCorner<3, 3>() = b.mass * Matrix3d::Identity();
  m.topRightCorner<3, 3>() = -b.mass * s;
  m.bottomLeftCorner<3, 3>() = b.mass * s;
  m.bottomRightCorner<3, 3>() = b.inertia;
  return m;
}

Vector6d coriolis_centripetal(const RigidBody& b, const Vector6d& nu) {
  const Vector3d v = nu.head<3>(), w = nu.tail<3>(), rg = b.center_of_mass;
  Vector6d c;
  c << b.mass * (w.cross(v) + w.cross(w.cross(rg))), w.cross(b.inertia * w) + b.mass * rg.cross(w.cross(v));
  return c;
}

Vector6d weight_and_buoyancy(const RigidBody& b, const Eigen::Quaterniond& q, const Fluid& fluid) {
  const Vector3d down = q.conjugate() * Vector3d(0.0, 0.0, -fluid.gravity);  // g in body axes
  const Vector3d weight = b.mass * down, buoyancy = -fluid.density * b.displaced_volume * down;
  return point_load(b.center_of_mass, weight) + point_load(b.center_of_buoyancy, buoyancy);
}

double hydrostatic_energy(const RigidBody& b, const Vector3d& r_o, const Eigen::Quaterniond& q, const Fluid& fluid) {
  const double zg = (r_o + q * b.center_of_mass).z(), zb = (r_o + q * b.center_of_buoyancy).z();
  return fluid.gravity * (b.mass * zg - fluid.density * b.displaced_volume * zb);
}

double hydrostatic_roll_pitch_stiffness(const RigidBody& b, const Fluid& fluid) {
  return fluid.gravity * (fluid.density * b.displaced_volume * b.center_of_buoyancy.z() - b.mass * b.center_of_mass.z());
}

Matrix6d point_mass(const Vector3d& x, const Matrix3d& m) {
  Eigen::Matrix<double, 3, 6> j;
  j << Matrix3d::Identity(), -skew(x);
  return j.transpose() * m * j;
}

Eigen::Quaterniond rotate_by(const Eigen::Quaterniond& q, const Vector3d& omega, double h) {
  const double angle = omega.norm() * h;
  if (!(angle > 0.0)) return q;
  return (q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega.normalized()))).normalized();
}

Vector3d roll_pitch_yaw(const Eigen::Quaterniond& q) {
  const Matrix3d r = q.toRotationMatrix();
  // R = Rz(ψ) Ry(θ) Rx(φ): R20 = −sin θ, R21 = cos θ sin φ, R22 = cos θ cos φ, R10 = sin ψ cos θ, R00 = cos ψ cos θ.
  return {std::atan2(r(2, 1), r(2, 2)), std::asin(std::clamp(-r(2, 0), -1.0, 1.0)), std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Quaterniond from_roll_pitch_yaw(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Vector3d::UnitX()));
}

}  // namespace hydrobem
