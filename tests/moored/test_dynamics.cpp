// The body's equations of motion against closed forms (model.md §10; issue 19 acceptance 4): free decay in
// roll and pitch at 2π√(M_kk/K_kk), energy conserved to RK4's order, the spinning rotor's gyroscopic moment.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include <Eigen/LU>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/moored/dynamics.hpp"
#include "hydrobem/mooring/catenary.hpp"

using namespace hydrobem;
using Eigen::Vector3d;

namespace {

// A neutrally buoyant body in still water, B 0.2 m above O and G 0.3 m below, with one undamped member.
MooredCase decay_case() {
  MooredCase mc;
  mc.sim.current_speed = Schedule::constant(0.0);
  mc.sim.time.step = 0.01;
  BodySettings b;
  const double rho = mc.sim.env.fluid.density;
  b.rigid.displaced_volume = 1.6;
  b.rigid.mass = rho * b.rigid.displaced_volume;
  b.rigid.center_of_mass = Vector3d(0.0, 0.0, -0.3);
  b.rigid.center_of_buoyancy = Vector3d(0.0, 0.0, 0.2);
  b.rigid.inertia = Eigen::Vector3d(400.0, 3000.0, 2800.0).asDiagonal();
  Member m;
  m.end_a = Vector3d(0.5, 0.0, 0.0);
  m.end_b = Vector3d(-2.5, 0.0, 0.0);
  m.diameter = 0.5;
  m.cd_normal = m.cd_axial = 0.0;
  m.ca_normal = 1.0;
  m.ca_axial = 0.2;
  b.members.push_back(m);
  b.start.position = Vector3d(0.0, 0.0, -20.0);
  mc.body = b;
  return mc;
}

// Period of the angle about `axis` from its upward zero crossings after a release from `angle`.
double decay_period(const MooredCase& mc, int axis, double angle, double duration) {
  const MooredSystem s = make_moored_system(mc);
  const Vector3d e = axis == 3 ? Vector3d::UnitX() : Vector3d::UnitY();
  MooredState x = initial_moored_state(s, mc.body->start.position, Eigen::Quaterniond(Eigen::AngleAxisd(angle, e)));
  Rk4Workspace w;
  const HeldLoads held;
  std::vector<double> crossings;
  double prev = x.y[7 + axis];
  while (x.time < duration) {
    advance_moored(s, x, held, mc.sim.time.step, w);
    const double now = x.y[7 + axis];  // the body rate about that axis
    if (prev < 0.0 && now >= 0.0) crossings.push_back(x.time - mc.sim.time.step * now / (now - prev));
    prev = now;
  }
  REQUIRE(crossings.size() >= 3);
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

}  // namespace

TEST_CASE("body: free decay in roll and in pitch at 2 pi sqrt(M_kk / K_kk)", "[moored][body]") {
  MooredCase mc = decay_case();
  const MooredSystem s = make_moored_system(mc);
  const double K = hydrostatic_roll_pitch_stiffness(mc.body->rigid, mc.sim.env.fluid);
  REQUIRE(K > 0.0);
  for (int axis : {3, 4}) {
    MooredCase one = mc;
    one.body->free = {false, false, false, axis == 3, axis == 4, false};
    const double expected = 2.0 * pi * std::sqrt(s.mass(axis, axis) / K);
    const double period = decay_period(one, axis, 2.0 * pi / 180.0, 8.0 * expected);
    INFO((axis == 3 ? "roll" : "pitch") << ": period " << period << " s against " << expected << " s");
    CHECK(period == Approx(expected).epsilon(0.01));
  }
  // Every DOF free: pitch pulls the body along x through the offset of G (and the member's added mass), so
  // its inertia is the Schur complement 1/(M⁻¹)_kk.
  const Matrix6d inverse = s.mass.inverse();
  const double coupled = 2.0 * pi * std::sqrt(1.0 / inverse(4, 4) / K);
  const double period = decay_period(mc, 4, 2.0 * pi / 180.0, 8.0 * coupled);
  INFO("pitch, all free: " << period << " s against " << coupled << " s (uncoupled " << 2.0 * pi * std::sqrt(s.mass(4, 4) / K) << " s)");
  CHECK(period == Approx(coupled).epsilon(0.01));
}

TEST_CASE("body: without damping its energy is conserved to RK4's order over 100 periods", "[moored][body]") {
  MooredCase mc = decay_case();
  const MooredSystem s0 = make_moored_system(mc);
  const double K = hydrostatic_roll_pitch_stiffness(mc.body->rigid, mc.sim.env.fluid);
  const double period = 2.0 * pi * std::sqrt(s0.mass(4, 4) / K);
  const auto drift = [&](double dt) {
    MooredCase c = mc;
    c.sim.time.step = dt;
    const MooredSystem s = make_moored_system(c);
    // Released heeled and pitched with a yaw rate: every rotation couples.
    MooredState x = initial_moored_state(s, c.body->start.position, from_roll_pitch_yaw(0.3, -0.2, 0.0));
    x.y[12] = 0.2;
    Rk4Workspace w;
    const HeldLoads held;
    const double e0 = body_energy(s, x);
    double worst = 0.0, swing = 0.0;
    while (x.time < 100.0 * period) {
      advance_moored(s, x, held, dt, w);
      worst = std::max(worst, std::fabs(body_energy(s, x) - e0));
      swing = std::max(swing, std::fabs(body_energy(s, x) - hydrostatic_energy(c.body->rigid, Vector3d(x.y.data()), Eigen::Quaterniond::Identity(), c.sim.env.fluid)));
    }
    return worst / swing;
  };
  const double d1 = drift(0.02), d2 = drift(0.01);
  INFO("largest energy change over 100 periods relative to the motion's energy: " << d1 << " at 0.02 s, " << d2 << " at 0.01 s");
  CHECK(d1 < 1e-5);
  CHECK(d1 / d2 > 12.0);
}

TEST_CASE("body: a spinning rotor under a steady pitch rate yields the yaw moment I_rotor Omega q", "[moored][body]") {
  MooredCase mc = decay_case();
  mc.body->rigid.center_of_mass = mc.body->rigid.center_of_buoyancy = Vector3d::Zero();
  mc.body->members.clear();
  mc.sim.rotor_inertia = 250.0;
  const MooredSystem s = make_moored_system(mc);
  MooredState x = initial_moored_state(s, mc.body->start.position, Eigen::Quaterniond::Identity());
  const double q = 0.1, omega = 4.4;  // rad/s
  x.y[11] = q;
  HeldLoads held;
  held.omega = omega;
  std::vector<double> d(s.size);
  moored_rates(s, 0.0, x.y.data(), held, d.data());
  Vector6d nu_dot;
  for (int k = 0; k < 6; ++k) nu_dot[k] = d[7 + k];
  const Vector6d load = s.mass * nu_dot;  // the generalised force that produced it
  // model.md §7 item 7: −ω × (I Ω e_x) = (0, 0, I Ω q) for ω = (0, q, 0).
  CHECK(load[5] == Approx(250.0 * omega * q).epsilon(1e-12));
  for (int k = 0; k < 5; ++k) CHECK(std::fabs(load[k]) < 1e-9);
}

TEST_CASE("lines on a prescribed body: a slow surge of the fairlead gives the catenary's tension at each position", "[moored][lines]") {
  // The mooring beside body_motion (no body): the lines follow the prescribed fairlead, their tensions outputs.
  // A 2 m surge over 400 s is quasi-static for a 110 m line, so the lumped line's fairlead tension follows the
  // catenary's at the fairlead's instantaneous position (within 0.1 %: the 40 segments' discretisation, the seabed's
  // springs and what is left of the motion's dynamics).
  MooredCase mc;
  mc.sim.current_speed = Schedule::constant(0.0);
  mc.sim.time.step = 0.01;
  mc.sim.env.site.hub_depth = 20.0;
  mc.sim.env.site.water_depth = 50.0;
  mc.sim.body_motion.kind = BodyMotion::Kind::harmonic;
  mc.sim.body_motion.harmonics.push_back({Dof::surge, 2.0, 400.0, 0.0});
  MooringSettings m;
  MooringLine l;
  l.props.name = "chain";
  l.props.length = 110.0, l.props.segments = 40, l.props.diameter = 0.08, l.props.mass_per_length = 40.0;
  l.props.ea = 5e8, l.props.ba = 4e5;
  l.anchor = Vector3d(-100.0, 0.0, -50.0);
  l.fairlead = Vector3d(-3.03, 0.0, -0.05);
  m.lines.push_back(l);
  mc.mooring = m;
  const MooredSystem s = make_moored_system(mc);
  REQUIRE_FALSE(s.body_free);
  MooredState x = initial_moored_state(s, Vector3d::Zero(), Eigen::Quaterniond::Identity());
  Rk4Workspace w;
  const HeldLoads held;
  const CatenaryLine cat{l.props.length, submerged_weight(l.props, mc.sim.env.fluid), l.props.ea, true};
  double worst = 0.0;
  for (int k = 1; k <= 10000; ++k) {  // 100 s: a quarter of the surge's period
    advance_moored(s, x, held, 0.01, w);
    if (k % 1000) continue;
    Vector3d rf, vf;
    prescribed_point(s, x.time, l.fairlead, rf, vf);
    const LoadBreakdown b = load_breakdown(s, x, held);
    const CatenaryLoads c = catenary_loads(cat, l.anchor, rf);
    REQUIRE(c.solution.converged());
    const double t_cat = std::hypot(c.solution.h, c.solution.v);
    worst = std::max(worst, std::fabs(b.fairlead_tension[0] / t_cat - 1.0));
    INFO("t " << x.time << " s: fairlead x " << rf.x() << " m, tension " << b.fairlead_tension[0] << " N against the catenary's " << t_cat);
    CHECK(b.fairlead_tension[0] == Approx(t_cat).epsilon(1e-3));
  }
  CHECK(worst > 0.0);
}
