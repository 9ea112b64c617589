// Regression: the headline claims of studies/transients-rm1 (DOE RM1 at 2 m/s, TSR 7, Øye's dynamic wake),
// recomputed with the library from the study's own case files (io::read_simulation_case, simulate(): what
// `hydrobem simulate` runs), and the convergence of issue 7's acceptance item 3 on shortened cases.
//
// The study's README states these numbers rounded. Settling times are pinned to ±0.05 s (five steps of
// Δt = 0.01 s: one step more or less at a band's edge is a legitimate change of rounding, a shifted response is
// not); values to 1e-3 relative; end values against the steady `curve --high-induction spera` solution to the
// 0.2 % the unsteady model keeps in its steady limit. When a model change moves a claim, rerun the study's
// run.sh and revisit its README, then update the values below.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include "hydrobem/bem/solve.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/io/simulation_case.hpp"
#include "hydrobem/unsteady/run.hpp"
#include "../support/study_runs.hpp"

#ifndef HYDROBEM_SOURCE_DIR  // set by tests/CMakeLists.txt; this only lets the file compile on its own
#define HYDROBEM_SOURCE_DIR "."
#endif

using namespace hydrobem;
using test::check_settling;
using test::OneThread;
using test::settle_margin;

namespace {

constexpr double rel = 1e-3;           // values
constexpr double steady_limit = 2e-3;  // end value against the steady solution
constexpr double rpm = 2.0 * pi / 60.0;

SimulationCase study_case(const std::string& name) {
  return io::read_simulation_case(std::string(HYDROBEM_SOURCE_DIR) + "/studies/transients-rm1/cases/" + name + ".json");
}

double mean(const SimulationSummary& s, Channel c) { return s.channels[static_cast<std::size_t>(c)].mean; }

const EventSummary& response(const SimulationSummary& s) {
  REQUIRE((s.has_start_up || s.events.size() == 1));
  return s.has_start_up ? s.start_up : s.events.front();
}


double rel_diff(double a, double b) { return std::fabs(a / b - 1.0); }

// Case (e): the free rotor from 1 rpm, inertia 4.84e5 kg m² (OpenFAST's RM1 rotor and generator), with
// k_opt = P/Ω³ at the best Cp of `curve blades/rm1.json --speed 2 --tsr 2:12:0.05 --high-induction spera`,
// as run.sh computes it; the rest as case (a).
struct FreeRotor {
  double tsr_opt = 0.0, omega_opt = 0.0, k_opt = 0.0;
  SimulationCase c;
};

FreeRotor free_rotor_case() {
  FreeRotor f;
  f.c = study_case("a_start_up");
  BemOptions o = f.c.options;  // spera, Pitt–Peters (axial: no effect)
  const double U = 2.0, R = f.c.rotor.disc_radius();
  double best_cp = -1e300, best_power = 0.0;
  for (int i = 0; i <= 200; ++i) {
    const double tsr = std::round((2.0 + 0.05 * i) * 100.0) / 100.0;  // the CLI's list, rounded as written
    const RotorPerformance p = solve(f.c.rotor, f.c.env, OperatingPoint{U, tsr * U / R, 0.0, 0.0, 0.0}, o);
    if (p.cp > best_cp) best_cp = p.cp, best_power = p.power, f.tsr_opt = tsr;
  }
  f.omega_opt = f.tsr_opt * U / R;
  f.k_opt = best_power / (f.omega_opt * f.omega_opt * f.omega_opt);
  RotorDof dof;
  dof.initial_omega = 1.0 * rpm;
  dof.inertia = 4.84e5;
  dof.generator.k_opt = f.k_opt;
  f.c.rotor_dof = dof;
  f.c.rotor_inertia = dof.inertia;
  return f;
}

// A study case shortened for the convergence test: the step moved from 30 s to 5 s (the wake before it is
// steady, so nothing happens in between), the run ending `after` s after it, the mean over its last `window` s.
SimulationCase shortened(const std::string& name, double after, double window) {
  SimulationCase c = study_case(name);
  for (Schedule* s : {&c.rotor_speed, &c.current_speed, &c.yaw})
    if (!s->is_constant()) {
      REQUIRE(s->time.size() == 2);
      REQUIRE(s->time[1] == 30.0);
      s->time[1] = 5.0;
    }
  c.time.duration = 5.0 + after;
  c.summary_window = std::array<double, 2>{c.time.duration - window, c.time.duration};
  return c;
}

SimulationCase with(SimulationCase c, double step, int azimuths) {
  c.time.step = step;
  c.azimuths = azimuths;
  return c;
}

}  // namespace

TEST_CASE("transients-rm1 study - (a) start-up from a zero wake - within 1 percent of the steady 621.0 kW after 28.5 s",
          "[regression][studies][transients-rm1]") {
  const OneThread one_thread;
  const SimulationCase c = study_case("a_start_up");
  const SimulationSummary s = simulate(c);
  const EventSummary& e = response(s);
  REQUIRE(s.has_start_up);
  REQUIRE(e.steady_converged);
  CHECK(e.power.target == Approx(620973.4).epsilon(rel));  // curve --tsr 7 --high-induction spera
  CHECK(e.thrust.target == Approx(513903.1).epsilon(rel));
  CHECK(e.power.value_after == Approx(1376111).epsilon(rel));  // no induction yet: 2.2 times the steady power
  check_settling(e.power, 15.79, 28.50);
  check_settling(e.thrust, 10.64, 22.47);
  CHECK(e.power.overshoot == 0.0);  // the power falls monotonically onto its steady value
  CHECK(rel_diff(mean(s, Channel::power), e.power.target) < steady_limit);
  CHECK(rel_diff(mean(s, Channel::thrust), e.thrust.target) < steady_limit);
  CHECK(mean(s, Channel::tau1) == Approx(9.4218).epsilon(rel));  // 1.1 R / ((1 - 1.3 a) U), a = 0.320
  CHECK(mean(s, Channel::mean_axial_induction) == Approx(0.32019).epsilon(rel));
  CHECK(s.unconverged_solves == 0);
}

TEST_CASE("transients-rm1 study - (b) rpm step TSR 7 to 3.5 - undershoot, then within 1 percent of 344.4 kW after 20.1 s",
          "[regression][studies][transients-rm1]") {
  const OneThread one_thread;
  const SimulationSummary s = simulate(study_case("b_rpm_step"));
  const EventSummary& e = response(s);
  REQUIRE(e.time == 30.0);
  CHECK(e.power.target == Approx(344405.3).epsilon(rel));  // curve --tsr 3.5
  CHECK(e.thrust.target == Approx(245653.3).epsilon(rel));
  CHECK(e.power.before == Approx(621381.3).epsilon(rel));
  CHECK(e.power.value_after == Approx(258774.6).epsilon(rel));  // the old wake: 25 % below the new steady power
  CHECK(e.power.overshoot_fraction == Approx(0.30916).epsilon(rel));
  check_settling(e.power, 8.61, 20.08);
  check_settling(e.thrust, 3.53, 14.33);
  CHECK(rel_diff(mean(s, Channel::power), e.power.target) < steady_limit);
  CHECK(rel_diff(mean(s, Channel::thrust), e.thrust.target) < steady_limit);
  CHECK(mean(s, Channel::tau1) == Approx(6.9985).epsilon(rel));
}

TEST_CASE("transients-rm1 study - (c) current step 2.0 to 1.75 m/s - within 1 percent of 423.3 kW after 12.5 s",
          "[regression][studies][transients-rm1]") {
  const OneThread one_thread;
  const SimulationSummary s = simulate(study_case("c_current_step"));
  const EventSummary& e = response(s);
  CHECK(e.power.target == Approx(423288.9).epsilon(rel));  // curve --speed 1.75 --rpm 13.3690152 (TSR 8)
  CHECK(e.thrust.target == Approx(420986.3).epsilon(rel));
  CHECK(e.power.value_after == Approx(377611.7).epsilon(rel));
  check_settling(e.power, 2.76, 12.51);
  check_settling(e.thrust, 0.36, 7.94);
  CHECK(rel_diff(mean(s, Channel::power), e.power.target) < steady_limit);
  CHECK(rel_diff(mean(s, Channel::thrust), e.thrust.target) < steady_limit);
  CHECK(mean(s, Channel::tau1) == Approx(11.2214).epsilon(rel));  // the slower current: the longest τ1
}

TEST_CASE("transients-rm1 study - (d) yaw step 0 to 20 deg - mean power within 0.2 percent of curve --yaw 20, ripple 1 percent",
          "[regression][studies][transients-rm1]") {
  const OneThread one_thread;
  SimulationCase c = study_case("d_yaw_step");
  REQUIRE(c.momentum == MomentumSpeed::normal);
  const SimulationSummary s = simulate(c);
  const EventSummary& e = response(s);
  CHECK(e.power.target == Approx(524577.7).epsilon(rel));  // curve --tsr 7 --yaw 20 --azimuths 36
  CHECK(e.thrust.target == Approx(467192.8).epsilon(rel));
  CHECK(rel_diff(mean(s, Channel::power), e.power.target) < steady_limit);
  CHECK(rel_diff(mean(s, Channel::thrust), e.thrust.target) < steady_limit);
  CHECK(mean(s, Channel::yaw_moment) == Approx(213945.0).epsilon(rel));  // curve --yaw 20: 218.1 kN m
  // The power ripples once per blade passage by ±0.9 %: inside 5 % from the first sample on, inside 1 % only
  // once the ripple's peaks are, a time set by the ripple's phase as much as by the wake.
  const ChannelStats& p = s.channels[static_cast<std::size_t>(Channel::power)];
  CHECK(p.max / p.min - 1.0 == Approx(0.017793).epsilon(0.01));
  CHECK(e.power.settle_5 == 0.0);
  CHECK(e.power.settle_1 == Approx(19.32).margin(settle_margin));
  CHECK(e.thrust.settle_1 == Approx(34.62).margin(settle_margin));

  // Model.md §7 item 4's total-speed balance |V0' + f_g n (n·W)| induces less in yaw: 7.9 % more power.
  c.momentum = MomentumSpeed::total;
  const SimulationSummary t = simulate(c);
  CHECK(mean(t, Channel::power) / e.power.target - 1.0 == Approx(0.0791).epsilon(0.01));
  CHECK(std::isnan(response(t).power.settle_5));  // never within 5 % of the steady value
}

TEST_CASE("transients-rm1 study - (e) free rotor from 1 rpm on the k_opt law - settles at the optimum TSR 8.25",
          "[regression][studies][transients-rm1]") {
  const OneThread one_thread;
  const FreeRotor f = free_rotor_case();
  CHECK(f.tsr_opt == Approx(8.25).margin(1e-9));
  CHECK(f.k_opt == Approx(140786.26).epsilon(rel));
  const SimulationSummary s = simulate(f.c);
  const EventSummary& e = response(s);
  REQUIRE(s.has_start_up);
  // The free rotor's steady state (torque = k_opt Ω²) is the curve's best row itself.
  CHECK(e.steady_omega == Approx(f.omega_opt).epsilon(1e-6));
  CHECK(e.power.target == Approx(632429.5).epsilon(rel));
  const double end_rpm = mean(s, Channel::rpm);  // rpm, the column's unit
  CHECK(rel_diff(end_rpm * rpm, f.omega_opt) < steady_limit);
  CHECK(end_rpm == Approx(15.7606).epsilon(rel));
  CHECK(rel_diff(mean(s, Channel::power), e.power.target) < steady_limit);
  check_settling(e.power, 17.19, 29.57);
  check_settling(e.rpm, 10.34, 21.63);
  CHECK(e.rpm.overshoot / rpm == Approx(3.550).epsilon(0.01));  // the zero wake spins it up to 19.3 rpm first
}

// Issue 7, acceptance 3, on shortened cases: halving Δt (0.02 → 0.01 s) and doubling the azimuthal mesh
// (18 → 36) each change the mean power by < 0.5 % and the settling times by < 5 %. Case (b) carries the
// settling times (all ≥ 3.5 s, so a step of Δt is < 0.6 % of them); case (d) the azimuthal mesh, which in
// axial flow cannot matter (every node of a radius is the same).
TEST_CASE("transients-rm1 study - convergence - half the step and twice the azimuths change mean power < 0.5 percent, settling < 5 percent",
          "[regression][studies][transients-rm1][convergence]") {
  const OneThread one_thread;
  const auto settle_changes = [](const EventSummary& a, const EventSummary& b) {
    std::vector<double> d;
    for (const auto& [x, y] : {std::pair{a.power.settle_5, b.power.settle_5}, std::pair{a.power.settle_1, b.power.settle_1},
                               std::pair{a.thrust.settle_5, b.thrust.settle_5}, std::pair{a.thrust.settle_1, b.thrust.settle_1}}) {
      REQUIRE(std::isfinite(x));
      REQUIRE(std::isfinite(y));
      d.push_back(std::fabs(x / y - 1.0));
    }
    return *std::max_element(d.begin(), d.end());
  };
  const SimulationCase b = shortened("b_rpm_step", 35.0, 10.0);
  const SimulationSummary base = simulate(with(b, 0.01, 36));
  for (const auto& [name, variant] : {std::pair{"dt 0.02 s", with(b, 0.02, 36)}, std::pair{"18 azimuths", with(b, 0.01, 18)}}) {
    INFO("case (b) shortened, " << name);
    const SimulationSummary v = simulate(variant);
    CHECK(rel_diff(mean(v, Channel::power), mean(base, Channel::power)) < 5e-3);
    CHECK(settle_changes(response(v), response(base)) < 0.05);
    CHECK(response(base).power.settle_1 == Approx(20.08).margin(0.3));  // the study's, for a wake 5 s instead of 30 s old
  }
  const double revolution = 60.0 / 13.3690152;
  const SimulationCase d = shortened("d_yaw_step", 30.0, 4.0 * revolution);  // the mean over whole revolutions
  const SimulationSummary dbase = simulate(with(d, 0.01, 36));
  for (const auto& [name, variant] : {std::pair{"dt 0.02 s", with(d, 0.02, 36)}, std::pair{"18 azimuths", with(d, 0.01, 18)}}) {
    INFO("case (d) shortened, " << name);
    const SimulationSummary v = simulate(variant);
    CHECK(rel_diff(mean(v, Channel::power), mean(dbase, Channel::power)) < 5e-3);
    CHECK(rel_diff(mean(v, Channel::thrust), mean(dbase, Channel::thrust)) < 5e-3);
    CHECK(rel_diff(mean(v, Channel::yaw_moment), mean(dbase, Channel::yaw_moment)) < 5e-3);
  }
}
