// The coupled moored turbine against its own equilibrium (model.md §10 "Consistency"; issue 19 acceptance 5):
// released away from the equilibrium pose in a constant current, the body, its line and its rotor settle on
// the pose, tensions and power the equilibrium solver finds, and the shaft torque rolls it to its roll.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/io/simulation_case.hpp"
#include "hydrobem/moored/equilibrium.hpp"
#include "hydrobem/moored/run.hpp"

using namespace hydrobem;
using Eigen::Vector3d;

namespace {

MooredCase oct_case(LineModel model) {
  MooredCase mc = io::read_case(std::string(HYDROBEM_SOURCE_DIR) + "/tests/moored/cases/oct_catenary.json");
  mc.mooring->lines[0].props.model = model;
  mc.mooring->lines[0].props.segments = 20;
  mc.mooring->lines[0].props.ba = 2e5;
  return mc;
}

struct Settled {
  double x, z, roll, pitch, tension, power;
};

// Means over the last 25 % of a run released from `position`, level (roll 0).
Settled settle(MooredCase mc, const Vector3d& position, double duration) {
  mc.sim.time.duration = duration;
  mc.sim.initial_wake = InitialWake::zero;
  const MooredSummary s = simulate_moored(mc, position, Eigen::Quaterniond::Identity());
  const std::vector<std::string> names = moored_channel_names(mc);
  const auto mean = [&](const std::string& n) {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == n) return s.extra[k].mean;
    FAIL("no channel " << n);
    return 0.0;
  };
  return {mean("body_x_m"), mean("body_z_m"), mean("body_roll_deg"), mean("body_pitch_deg"), mean("line_cable_fairlead_tension_N"),
          s.rotor.channels[static_cast<std::size_t>(Channel::power)].mean};
}

}  // namespace

TEST_CASE("coupled: the moored OCT settles on its equilibrium pose, tension and power", "[moored][coupled]") {
  for (LineModel model : {LineModel::catenary, LineModel::lumped_mass}) {
    const MooredCase mc = oct_case(model);
    const Equilibrium e = moored_equilibrium(mc, 1.6, case_speed_rule(mc), mc.body->start.position, mc.body->start.attitude);
    REQUIRE(e.converged);
    const Vector3d rpy = roll_pitch_yaw(e.attitude) / deg;
    // Released 3 m downstream, 2 m high and level, from a zero wake.
    const Settled s = settle(mc, e.position + Vector3d(3.0, 0.0, 2.0), 160.0);
    INFO((model == LineModel::catenary ? "catenary" : "lumped-mass") << ": equilibrium x " << e.position.x() << " z " << e.position.z()
                                                                        << " roll " << rpy.x() << " pitch " << rpy.y() << " tension "
                                                                        << e.fairlead_tension[0] << " power " << e.rotor.power);
    INFO("settled: x " << s.x << " z " << s.z << " roll " << s.roll << " pitch " << s.pitch << " tension " << s.tension << " power " << s.power);
    // Means within 1 % (positions: of the line's length, the scale they move over).
    CHECK(std::fabs(s.x - e.position.x()) < 0.01 * mc.mooring->lines[0].props.length);
    CHECK(std::fabs(s.z - e.position.z()) < 0.01 * mc.mooring->lines[0].props.length);
    CHECK(s.tension == Approx(e.fairlead_tension[0]).epsilon(0.01));
    CHECK(s.power == Approx(e.rotor.power).epsilon(0.01));
    // The shaft torque rolls the level body to the equilibrium's roll (hydrostatic moment against torque).
    CHECK(rpy.x() > 1.0);
    CHECK(s.roll == Approx(rpy.x()).epsilon(0.01));
    CHECK(s.pitch == Approx(rpy.y()).margin(0.05));
  }
}

TEST_CASE("coupled: the OCT's equilibrium roll is the hydrostatic balance of its shaft torque, asin(Q / K)", "[moored][coupled]") {
  // model.md §10: the torque the shaft passes rolls the body until the hydrostatic moment K sin(roll) balances it,
  // K = g (rho V z_B - m z_G); the line pulls at a fairlead 5 cm below the axis, so its moment is small.
  const MooredCase mc = oct_case(LineModel::catenary);
  const Equilibrium e = moored_equilibrium(mc, 1.6, case_speed_rule(mc), mc.body->start.position, mc.body->start.attitude);
  REQUIRE(e.converged);
  const RigidBody& b = mc.body->rigid;
  const Fluid& f = mc.sim.env.fluid;
  const double K = f.gravity * (f.density * b.displaced_volume * b.center_of_buoyancy.z() - b.mass * b.center_of_mass.z());
  const double expected = std::asin(e.rotor.torque / K) / deg;
  const double roll = roll_pitch_yaw(e.attitude).x() / deg;
  INFO("roll " << roll << " deg against asin(Q/K) = " << expected << " deg (Q " << e.rotor.torque << " N m, K " << K << " N m/rad)");
  CHECK(roll == Approx(expected).epsilon(0.01));
}

// The rotor steps with the body's pose predicted by one RK4 step of the body alone, each line's pull frozen
// (model.md §10; the body and lines advance beside the rotor). Against the pose the integration then reaches,
// over the first 2 s of a release from the equilibrium moved 0.1 m and rolled 5°: the error is the frozen pull's,
// so it falls as dt³ in position and dt² in velocity (Taylor: δr = ⅙ (Ḟ/M) dt³), and at the run's 0.01 s it is
// far below what the rotor resolves (a velocity error of 1e-3 of the current's 1.6 m/s).
TEST_CASE("coupled: the predicted pose the rotor steps with is the integrated one to O(dt^3) in position, O(dt^2) in velocity",
          "[moored][coupled]") {
  for (LineModel model : {LineModel::catenary, LineModel::lumped_mass}) {
    const MooredCase mc = oct_case(model);
    const Equilibrium e = moored_equilibrium(mc, 1.6, case_speed_rule(mc), mc.body->start.position, mc.body->start.attitude);
    REQUIRE(e.converged);
    const MooredSystem s = make_moored_system(mc);
    HeldLoads held;
    held.rotor << e.rotor.thrust, 0.0, 0.0, e.rotor.torque, 0.0, 0.0;
    held.omega = e.omega;
    struct Errors {
      double position = 0.0, angle = 0.0, velocity = 0.0;
    };
    const auto run = [&](double dt) {
      const Eigen::Quaterniond rolled = e.attitude * Eigen::Quaterniond(Eigen::AngleAxisd(5.0 * deg, Vector3d::UnitX()));
      MooredState x = initial_moored_state(s, e.position + Vector3d(0.1, 0.0, 0.1), rolled);
      Rk4Workspace w;
      Errors worst;
      for (int n = 0; n < static_cast<int>(std::lround(2.0 / dt)); ++n) {
        const BodyPose predicted = predict_pose(s, x, held, dt);
        advance_moored(s, x, held, dt, w);
        const BodyPose reached = body_pose(s, x);
        worst.position = std::max(worst.position, (predicted.position - reached.position).norm());
        worst.angle = std::max(worst.angle, predicted.attitude.angularDistance(reached.attitude));
        worst.velocity = std::max(worst.velocity, (predicted.velocity - reached.velocity).norm());
      }
      return worst;
    };
    const Errors coarse = run(0.01), fine = run(0.005);
    INFO((model == LineModel::catenary ? "catenary" : "lumped-mass") << ": at dt 0.01 s position " << coarse.position << " m, angle "
                                                                        << coarse.angle << " rad, velocity " << coarse.velocity
                                                                        << " m/s; at 0.005 s " << fine.position << ", " << fine.angle
                                                                        << ", " << fine.velocity);
    CHECK(coarse.velocity < 1e-3 * 1.6);
    CHECK(coarse.position < 1e-3 * 1.6 * 0.01);
    CHECK(coarse.position / fine.position > 6.0);  // 8 for dt³
    CHECK(coarse.velocity / fine.velocity > 3.0);  // 4 for dt²
  }
}
