// The unsteady model's kinematics and limits (model.md §7; issue 7 acceptance 1, 4, 5).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/unsteady/run.hpp"
#include "hydrobem/unsteady/simulation.hpp"
#include "unsteady_cases.hpp"

using namespace hydrobem;

namespace {

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

std::vector<Outputs> rows(const SimulationCase& c) {
  std::vector<Outputs> out;
  RunHooks h;
  h.row = [&](const Outputs& o) { out.push_back(o); };
  simulate(c, h);
  return out;
}

double mean_over(const std::vector<Outputs>& r, Channel ch, double t0) {
  double s = 0.0;
  int n = 0;
  for (const auto& o : r)
    if (o[Channel::time] >= t0) s += o[ch], ++n;
  return s / n;
}

}  // namespace

TEST_CASE("without the dynamic wake the first step already equals the steady solution", "[unsteady]") {
  for (const double tsr : {4.0, 7.0, 10.0}) {
    SimulationCase c = test::constant_case("rm1", 2.0, tsr, 0.05, 0.1);
    c.dynamic_wake = false;
    c.initial_wake = InitialWake::zero;  // irrelevant without the dynamic wake
    const RotorPerformance ref = steady_at(c, 0.0, c.rotor_speed.at(0.0));
    const auto r = rows(c);
    INFO("TSR " << tsr);
    for (const auto& o : r) {
      CHECK(rel(o[Channel::cp], ref.cp) < 1e-9);
      CHECK(rel(o[Channel::ct], ref.ct) < 1e-9);
      CHECK(rel(o[Channel::torque], ref.torque) < 1e-9);
    }
  }
}

// Each §3 correction with both skew factors (model.md §7 items 6 and 10).
TEST_CASE("in 20 degrees of yaw the mean power is within 0.5 % of the steady off-axis solution", "[unsteady][yaw]") {
  for (const HighInduction h : {HighInduction::buhl, HighInduction::spera, HighInduction::none}) {
    for (const SkewModel skew : {SkewModel::pitt_peters, SkewModel::glauert}) {
      SimulationCase c = test::constant_case("rm1", 2.0, 7.0, 0.02, 60.0, 36, h);
      c.yaw = Schedule::constant(20.0 * deg);
      c.options.skew = skew;
      const RotorPerformance ref = steady_at(c, 0.0, c.rotor_speed.at(0.0));
      const auto r = rows(c);
      const double p = mean_over(r, Channel::power, 30.0);
      const double p0 = steady_at(test::constant_case("rm1", 2.0, 7.0, 0.02, 1.0, 8, h), 0.0, c.rotor_speed.at(0.0)).power;
      INFO("correction " << int(h) << ", " << (skew == SkewModel::glauert ? "glauert" : "pitt-peters") << ": unsteady " << p
                         << " W, steady " << ref.power << " W, axial " << p0 << " W");
      CHECK(rel(p, ref.power) < 0.005);
      CHECK(p < p0);  // yaw costs power
    }
  }
}

TEST_CASE("surge changes every node's axial relative velocity by the surge velocity", "[unsteady][motion]") {
  SimulationCase fixed = test::constant_case("rm1", 2.0, 7.0, 0.05, 1.0, 12);
  SimulationCase surging = fixed;
  const double A = 1.5, T = 8.0, phase = 0.4;
  surging.body_motion.kind = BodyMotion::Kind::harmonic;
  surging.body_motion.harmonics = {{Dof::surge, A, T, phase}};
  const Parameters pf = make_parameters(fixed), pm = make_parameters(surging);
  const double omega = fixed.rotor_speed.at(0.0);
  for (const double t : {0.0, 1.3, 2.0, 5.7}) {
    const double v_surge = A * (2.0 * pi / T) * std::cos(2.0 * pi * t / T + phase);
    const Inputs a = inputs_at(fixed, t), b = inputs_at(surging, t);
    for (std::size_t j = 0; j < pf.azimuths; ++j)
      for (std::size_t i = 0; i < pf.radii; ++i) {
        const NodeInflow nf = node_inflow(pf, a, omega, i, j), nm = node_inflow(pm, b, omega, i, j);
        CHECK(nm.v.vx - nf.v.vx == Approx(-v_surge).margin(1e-12));
        CHECK(nm.v.vy == Approx(nf.v.vy).margin(1e-12));
        CHECK(nm.speed == Approx(std::fabs(2.0 - v_surge)).margin(1e-12));
      }
  }
}

TEST_CASE("a constant yaw rate gives the gyroscopic moment -omega x (I Omega e_x)", "[unsteady][motion]") {
  SimulationCase c = test::constant_case("rm1", 2.0, 7.0, 0.05, 5.0, 12);
  const double rate = 2.0 * deg, inertia = 3.0e5;  // rad/s, kg m²
  c.rotor_inertia = inertia;
  c.body_motion.kind = BodyMotion::Kind::table;
  MotionTable& m = c.body_motion.table;
  for (int k = 0; k <= 10; ++k) {
    m.time.push_back(k);
    for (int d = 0; d < 6; ++d) m.dof[d].push_back(d == 5 ? rate * k : 0.0);
  }
  const double Omega = c.rotor_speed.at(0.0);
  // ω = (0, 0, rate) in the rotor frame (no roll or pitch); ω × e_x = (0, rate, 0).
  const double expected[3] = {0.0, -inertia * Omega * rate, 0.0};
  for (const auto& o : rows(c)) {
    if (o[Channel::time] <= 0.0) continue;  // the table's ends hold the motion
    CHECK(o[Channel::gyro_tilt] == Approx(expected[1]).epsilon(1e-12));
    CHECK(o[Channel::gyro_yaw] == Approx(expected[2]).margin(1e-9));
  }
}

TEST_CASE("motion of zero amplitude gives the same bits as a fixed body", "[unsteady][motion]") {
  SimulationCase fixed = test::constant_case("rm1", 2.0, 7.0, 0.05, 4.0, 12);
  fixed.yaw = Schedule::constant(10.0 * deg);
  fixed.env.profile.kind = ProfileKind::power_law;
  SimulationCase still = fixed;
  still.body_motion.kind = BodyMotion::Kind::harmonic;
  for (const Dof d : {Dof::surge, Dof::sway, Dof::heave, Dof::roll, Dof::pitch, Dof::yaw})
    still.body_motion.harmonics.push_back({d, 0.0, 5.0, 0.3});
  const auto a = rows(fixed), b = rows(still);
  REQUIRE(a.size() == b.size());
  for (std::size_t k = 0; k < a.size(); ++k)
    for (std::size_t ch = 0; ch < channel_count; ++ch) {
      INFO("row " << k << " channel " << channel_info(ch).name);
      CHECK((a[k].value[ch] == b[k].value[ch] || (std::isnan(a[k].value[ch]) && std::isnan(b[k].value[ch]))));
    }
}

TEST_CASE("a free rotor with the optimal k_opt settles at the steady optimum TSR", "[unsteady][rotor]") {
  SimulationCase c = test::constant_case("rm1", 2.0, 7.0, 0.05, 240.0, 8);
  const double U = 2.0, R = c.rotor.disc_radius();
  // The optimum of the steady Cp curve with the same switches, by a scan and a parabola through the best three.
  double best_tsr = 0.0, best_cp = -1.0;
  const double h = 0.05;
  for (double tsr = 3.0; tsr <= 12.0; tsr += h) {
    const double cp = steady_at(c, 0.0, tsr * U / R).cp;
    if (cp > best_cp) best_cp = cp, best_tsr = tsr;
  }
  const double cm = steady_at(c, 0.0, (best_tsr - h) * U / R).cp, cpp = steady_at(c, 0.0, (best_tsr + h) * U / R).cp;
  const double tsr_opt = best_tsr + 0.5 * h * (cm - cpp) / (cm - 2.0 * best_cp + cpp);
  const double cp_opt = steady_at(c, 0.0, tsr_opt * U / R).cp;
  const double rho = c.env.fluid.density;
  RotorDof dof;
  dof.initial_omega = 3.0 * U / R;
  dof.inertia = 2.0e5;
  dof.generator.kind = Generator::Kind::k_opt;
  dof.generator.k_opt = 0.5 * rho * pi * std::pow(R, 5) * cp_opt / std::pow(tsr_opt, 3);
  c.rotor_dof = dof;
  c.initial_wake = InitialWake::steady;
  const auto r = rows(c);
  const double tsr_end = r.back()[Channel::rpm] * R / U;
  INFO("optimum TSR " << tsr_opt << " (Cp " << cp_opt << "), free rotor ends at " << tsr_end);
  CHECK(rel(tsr_end, tsr_opt) < 0.02);
  CHECK(rel(free_rotor_equilibrium(c, 0.0) * R / U, tsr_opt) < 0.005);
}

TEST_CASE("the momentum speed: identical in axial flow, the total speed loses less power in yaw", "[unsteady][yaw]") {
  SimulationCase normal = test::constant_case("rm1", 2.0, 7.0, 0.05, 3.0, 12);
  SimulationCase total = normal;
  total.momentum = MomentumSpeed::total;
  const auto a = rows(normal), b = rows(total);
  for (std::size_t k = 0; k < a.size(); ++k) CHECK(a[k][Channel::power] == b[k][Channel::power]);
  // 20° of yaw from the steady wake: Glauert's balance with the total speed relaxes to less induction.
  for (auto* c : {&normal, &total}) {
    c->yaw = Schedule::constant(20.0 * deg);
    c->time = {0.05, 60.0, 1};
  }
  const double pn = mean_over(rows(normal), Channel::power, 40.0), pt = mean_over(rows(total), Channel::power, 40.0);
  INFO("normal " << pn << " W, total " << pt << " W");
  CHECK(pt > 1.03 * pn);
}
