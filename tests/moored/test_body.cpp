// The rigid body and its members against closed forms (model.md §10; issue 19 acceptance 3 and the
// algebra under acceptance 4).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

#include "hydrobem/body/member.hpp"
#include "hydrobem/body/rigid_body.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/inflow/waves.hpp"

using namespace hydrobem;
using Eigen::Vector3d;

namespace {

Member nacelle() {
  Member m;
  m.end_a = Vector3d(0.2, 0.0, -0.1);
  m.end_b = Vector3d(-2.6, 0.0, -0.1);
  m.diameter = 0.509;
  m.cd_normal = 1.2;
  m.cd_axial = 0.62;
  m.ca_normal = 1.0;
  m.ca_axial = 0.1;
  m.strips = 20;
  return m;
}

std::vector<StripWater> uniform(const Member& m, const Vector3d& u) {
  std::vector<StripWater> w(m.strips);
  for (auto& s : w) s.u = u;
  return w;
}

}  // namespace

TEST_CASE("members: a fixed member in uniform current has drag 1/2 rho Cd D L U^2 across and 1/2 rho Cd_a (pi D^2/4) U^2 along", "[body][member]") {
  const double rho = 1025.0, U = 1.6;
  const Member m = nacelle();
  const double L = (m.end_b - m.end_a).norm(), area = 0.25 * pi * m.diameter * m.diameter;
  // Across (the current along y, the member along x): the whole normal drag, no axial.
  const Vector6d across = member_loads(m, Vector6d::Zero(), uniform(m, Vector3d(0, U, 0)).data(), rho);
  CHECK(across[1] == Approx(0.5 * rho * m.cd_normal * m.diameter * L * U * U).epsilon(1e-14));
  CHECK(std::fabs(across[0]) < 1e-9);
  CHECK(std::fabs(across[2]) < 1e-9);
  // Its moment about O: the force at the member's middle, exactly (uniform load).
  const Vector3d mid = 0.5 * (m.end_a + m.end_b);
  const Vector3d moment = mid.cross(Vector3d(across[0], across[1], across[2]));
  for (int k = 0; k < 3; ++k) CHECK(across[3 + k] == Approx(moment[k]).margin(1e-9));
  // Along: the axial drag alone.
  const Vector6d along = member_loads(m, Vector6d::Zero(), uniform(m, Vector3d(-U, 0, 0)).data(), rho);
  CHECK(along[0] == Approx(-0.5 * rho * m.cd_axial * area * U * U).epsilon(1e-14));
  CHECK(std::fabs(along[1]) + std::fabs(along[2]) < 1e-9);
  // At 30° to the axis: each part on its own component, U sin 30° across and U cos 30° along.
  const double th = 30.0 * pi / 180.0;
  const Vector6d oblique = member_loads(m, Vector6d::Zero(), uniform(m, Vector3d(-U * std::cos(th), U * std::sin(th), 0)).data(), rho);
  CHECK(oblique[1] == Approx(0.5 * rho * m.cd_normal * m.diameter * L * std::pow(U * std::sin(th), 2)).epsilon(1e-13));
  CHECK(oblique[0] == Approx(-0.5 * rho * m.cd_axial * area * std::pow(U * std::cos(th), 2)).epsilon(1e-13));
  // The body moving through still water at −U is the same relative flow.
  Vector6d nu = Vector6d::Zero();
  nu[1] = -U;
  const Vector6d moving = member_loads(m, nu, uniform(m, Vector3d::Zero()).data(), rho);
  for (int k = 0; k < 6; ++k) CHECK(moving[k] == Approx(across[k]).margin(1e-9));
}

TEST_CASE("members: added mass is rho Ca V on the strip's acceleration, with its moment arm", "[body][member]") {
  const double rho = 1025.0;
  const Member m = nacelle();
  const double L = (m.end_b - m.end_a).norm(), vol = 0.25 * pi * m.diameter * m.diameter * L;
  const Matrix6d ma = member_added_mass(m, rho);
  // A member oscillating across its axis, y = A sin ωt: the fluid's force amplitude ρ Ca_n V ω² A.
  const double A = 0.3, omega = 2.0 * pi / 4.0;
  Vector6d accel = Vector6d::Zero();
  accel[1] = omega * omega * A;  // the acceleration's amplitude
  const Vector6d force = ma * accel;
  CHECK(force[1] == Approx(rho * m.ca_normal * vol * omega * omega * A).epsilon(1e-13));
  CHECK(std::fabs(force[0]) + std::fabs(force[2]) < 1e-9);
  // Along its axis: Ca_a.
  accel.setZero();
  accel[0] = omega * omega * A;
  CHECK((ma * accel)[0] == Approx(rho * m.ca_axial * vol * omega * omega * A).epsilon(1e-13));
  // Pitching about O by θ0 sin ωt: strips at x move in z by −x θ, so the moment is ρ Ca_n (πD²/4) ω² θ0 Σ x² ds,
  // the strips' midpoint sum of ∫ x² dx (that integral less L ds²/12), plus the part from the member's z offset
  // along its axis (Ca_a).
  accel.setZero();
  accel[4] = omega * omega;  // θ0 = 1
  const double area = 0.25 * pi * m.diameter * m.diameter, ds = L / m.strips;
  const double x1 = m.end_b.x(), x2 = m.end_a.x(), z = m.end_a.z();
  const double sum_x2 = (std::pow(x2, 3) - std::pow(x1, 3)) / 3.0 - L * ds * ds / 12.0;
  const double expected = rho * area * omega * omega * (m.ca_normal * sum_x2 + m.ca_axial * z * z * L);
  CHECK((ma * accel)[4] == Approx(expected).epsilon(1e-12));
  // Symmetric, positive semi-definite.
  CHECK((ma - ma.transpose()).norm() < 1e-9 * ma.norm());
  Eigen::SelfAdjointEigenSolver<Matrix6d> eig(ma);
  CHECK(eig.eigenvalues().minCoeff() > -1e-9 * ma.norm());
}

TEST_CASE("rigid body: its mass matrix, Coriolis terms that do no work, weight and buoyancy", "[body]") {
  RigidBody b;
  b.mass = 1543.1;
  b.center_of_mass = Vector3d(-1.44, 0.0, 0.15);
  // The thesis' OCT in this frame (x downstream): products of inertia I_xz = ∫ x z dm = −408.47 kg m², so the
  // tensor's element is +408.47 (Fossen's sign), which keeps the inertia about G positive definite.
  b.inertia << 337.51, 0.0, 408.47, 0.0, 4435.6, 0.0, 408.47, 0.0, 4187.0;
  b.displaced_volume = 1.6;
  b.center_of_buoyancy = Vector3d(-1.17, 0.0, 0.7);
  const Matrix6d m = rigid_body_mass(b);
  CHECK((m - m.transpose()).norm() < 1e-12);
  Eigen::SelfAdjointEigenSolver<Matrix6d> eig(m);
  CHECK(eig.eigenvalues().minCoeff() > 0.0);
  // A point of the body moving at v + ω × r_G carries the momentum m (v + ω × r_G): M_RB's top rows.
  Vector6d nu;
  nu << 0.3, -0.2, 0.1, 0.05, -0.4, 0.2;
  const Vector3d vg = nu.head<3>() + Vector3d(nu.tail<3>()).cross(b.center_of_mass);
  CHECK(((m * nu).head<3>() - b.mass * vg).norm() < 1e-12);
  // νᵀ C(ν) ν = 0 for any ν.
  CHECK(std::fabs(nu.dot(coriolis_centripetal(b, nu))) < 1e-10);
  // Upright: the weight down at G, the buoyancy up at B; their moment about y from the x offsets.
  const Fluid sea;
  const Vector6d w = weight_and_buoyancy(b, Eigen::Quaterniond::Identity(), sea);
  const double net = (sea.density * b.displaced_volume - b.mass) * sea.gravity;
  CHECK(w[2] == Approx(net).epsilon(1e-14));
  CHECK(w[4] == Approx(b.center_of_mass.x() * b.mass * sea.gravity - b.center_of_buoyancy.x() * sea.density * b.displaced_volume * sea.gravity).epsilon(1e-13));
  // Heeled by φ about x (B and G centred on x = 0): the restoring moment −(ρgV z_B − m g z_G) sin φ.
  RigidBody c = b;
  c.center_of_mass.x() = c.center_of_buoyancy.x() = 0.0;
  const double phi = 0.2;
  const Vector6d heeled = weight_and_buoyancy(c, from_roll_pitch_yaw(phi, 0.0, 0.0), sea);
  CHECK(heeled[3] == Approx(-hydrostatic_roll_pitch_stiffness(c, sea) * std::sin(phi)).epsilon(1e-13));
  // Euler angles round trip.
  const Vector3d rpy = roll_pitch_yaw(from_roll_pitch_yaw(0.1, -0.2, 0.3));
  CHECK(rpy.x() == Approx(0.1));
  CHECK(rpy.y() == Approx(-0.2));
  CHECK(rpy.z() == Approx(0.3));
}

TEST_CASE("members: in a regular wave a fixed member feels Morison's force on the §8 kinematics", "[body][member]") {
  // A regular wave H 2 m, T 7 s on 50 m of water; a 2 m cylinder along y (parallel to the crests) centred 10 m
  // down. The expected force is written from §8 directly: u = (H/2) ω cosh(k(z+h))/sinh(kh) cos θ along x,
  // ∂u/∂t = −(H/2) ω² cosh(k(z+h))/sinh(kh) sin θ, θ = ωt − kx, and Morison per strip:
  // F_x = ρ V (1 + Ca) ∂u/∂t + ½ ρ Cd D L |u_n| u, u_n = (u, 0, w) with w = −(H/2) ω sinh(k(z+h))/sinh(kh) sin θ
  // (every strip sees the same flow: the member lies along a crest).
  WaveSettings s;
  s.spectrum = SpectrumKind::regular;
  s.height = 2.0, s.period = 7.0;
  const double h = 50.0, rho = 1025.0, g = 9.81;
  const WaveField field = make_wave_field(s, h, 0.0, g, rho);
  REQUIRE(field.components.size() == 1);
  const double omega = 2.0 * pi / s.period, k = field.components[0].k;
  CHECK(omega * omega == Approx(g * k * std::tanh(k * h)).epsilon(1e-12));
  Member m;
  m.end_a = Vector3d(0.0, 1.0, 0.0);
  m.end_b = Vector3d(0.0, -1.0, 0.0);
  m.diameter = 0.5, m.cd_normal = 1.2, m.ca_normal = 1.0, m.strips = 8;
  const Vector3d centre(3.0, 0.0, -10.0);
  const double z = centre.z(), fh = std::cosh(k * (z + h)) / std::sinh(k * h), fv = std::sinh(k * (z + h)) / std::sinh(k * h);
  const double vol = pi / 4 * 0.25 * 2.0;
  for (double t : {0.0, 0.9, 2.3, 4.1}) {
    std::vector<StripWater> strips;
    for (const Vector3d& c : strip_centres(m)) {
      const WaveFlow f = wave_flow(field, centre.x() + c.x(), centre.y() + c.y(), centre.z() + c.z(), t);
      strips.push_back({Vector3d(f.u[0], f.u[1], f.u[2]), Vector3d(f.a[0], f.a[1], f.a[2])});
      // The flow's velocity is wave_kinematics', its acceleration the velocity's time derivative.
      const WaveKinematics w = wave_kinematics(field, centre.x() + c.x(), centre.y() + c.y(), centre.z() + c.z(), t);
      CHECK(f.u[0] == Approx(w.u).margin(1e-14));
      CHECK(f.u[2] == Approx(w.w).margin(1e-14));
      const double dt = 1e-5;
      const WaveKinematics w1 = wave_kinematics(field, centre.x() + c.x(), 0.0, centre.z() + c.z(), t + dt);
      const WaveKinematics w0 = wave_kinematics(field, centre.x() + c.x(), 0.0, centre.z() + c.z(), t - dt);
      CHECK(f.a[0] == Approx((w1.u - w0.u) / (2.0 * dt)).margin(1e-8));
      CHECK(f.a[2] == Approx((w1.w - w0.w) / (2.0 * dt)).margin(1e-8));
    }
    const double theta = omega * t - k * centre.x() + field.components[0].phase;
    const double u = 1.0 * omega * fh * std::cos(theta), a = -1.0 * omega * omega * fh * std::sin(theta);
    const double w = -1.0 * omega * fv * std::sin(theta);
    const double expected = rho * vol * (1.0 + m.ca_normal) * a + 0.5 * rho * m.cd_normal * m.diameter * 2.0 * std::hypot(u, w) * u;
    const Vector6d f = member_loads(m, Vector6d::Zero(), strips.data(), rho);
    INFO("t " << t << ": u " << u << " m/s, du/dt " << a << " m/s^2");
    CHECK(f[0] == Approx(expected).epsilon(1e-10));
  }
}
