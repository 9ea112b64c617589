// Regression: studies/thesis-reproduction (the seed thesis' 3 m ocean-current turbine, blades/snmrec-3m.json),
// recomputed with the library. Issue 10's acceptance 1 is checked against the thesis' own Table 5
// (studies/thesis-reproduction/data/table5.csv, transcribed from the thesis: an independent reference) with the
// issue's tolerances. The README's other claims are pinned to what the study computed, as in
// test_studies.cpp and test_transients.cpp: values to 1e-3 relative, settling times to ±0.05 s. When a model
// change moves one, rerun the study's run.sh, revisit its README, then update the values below.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hydrobem/bem/solve.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/io/blade_file.hpp"
#include "hydrobem/io/simulation_case.hpp"
#include "hydrobem/unsteady/run.hpp"
#include "../support/rotors.hpp"
#include "../support/study_runs.hpp"

#ifndef HYDROBEM_SOURCE_DIR  // set by tests/CMakeLists.txt; this only lets the file compile on its own
#define HYDROBEM_SOURCE_DIR "."
#endif

using namespace hydrobem;
using test::check_settling;
using test::OneThread;

namespace {

constexpr double rel = 1e-3;             // pinned values
constexpr double rpm = 2.0 * pi / 60.0;  // rad/s per rpm
constexpr double U = 1.6;                // m/s, every comparison of the thesis' chapter 4
const std::string study_dir = std::string(HYDROBEM_SOURCE_DIR) + "/studies/thesis-reproduction";

const test::ShippedRotor& snmrec() {
  static const test::ShippedRotor s = test::shipped_rotor("snmrec-3m");
  return s;
}

// The thesis' switches, as run.sh passes them to curve: no hub loss (its §4.1), Spera's correction.
BemOptions thesis_model() {
  BemOptions o;
  o.hub_loss = false;
  o.high_induction = HighInduction::spera;
  return o;
}

RotorPerformance at_tsr(double tsr) {
  const auto& s = snmrec();
  return solve(s.rotor, s.env, OperatingPoint{U, tsr * U / s.rotor.disc_radius(), 0.0, 0.0, 0.0}, thesis_model());
}

struct Table5Row {
  double tsr, cp, ct, cq;
};

// data/table5.csv: tsr,cp,ct,cq in model.md's convention (data/PROVENANCE.md).
std::vector<Table5Row> table5() {
  std::ifstream in(study_dir + "/data/table5.csv");
  REQUIRE(in);
  std::string line;
  std::getline(in, line);
  REQUIRE(line == "tsr,cp,ct,cq");
  std::vector<Table5Row> rows;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream f(line);
    Table5Row r{};
    f >> r.tsr >> r.cp >> r.ct >> r.cq;
    REQUIRE(f);
    rows.push_back(r);
  }
  REQUIRE(rows.size() == 38);
  return rows;
}

// Off-axis flow at 41.76 rpm with 36 blade positions (run.sh's curve --yaw --azimuths 36).
RotorPerformance yawed(double yaw_deg, SkewModel skew) {
  const auto& s = snmrec();
  BemOptions o = thesis_model();
  o.azimuths = 36;
  o.skew = skew;
  return solve(s.rotor, s.env, OperatingPoint{U, 41.76 * rpm, 0.0, yaw_deg * deg, 0.0}, o);
}

SimulationCase study_case(const std::string& name) {
  return io::read_simulation_case(study_dir + "/cases/" + name + ".json");
}

double channel(const SimulationSummary& s, Channel c, bool std_dev = false) {
  const auto& st = s.channels[static_cast<std::size_t>(c)];
  return std_dev ? st.std : st.mean;
}

}  // namespace

TEST_CASE("thesis-reproduction - the fitted rotor reproduces Table 5 within 0.01 in Cp and 0.05 in Ct at TSR 1 to 8.5",
          "[regression][studies][thesis-reproduction]") {
  double worst_cp = 0.0, worst_ct = 0.0, worst_cq = 0.0;
  int rows = 0;
  for (const auto& t : table5()) {
    if (t.tsr < 1.0 || t.tsr > 8.5) continue;
    ++rows;
    const RotorPerformance p = at_tsr(t.tsr);
    INFO("TSR " << t.tsr << ": Cp " << p.cp << " (thesis " << t.cp << "), Ct " << p.ct << " (thesis " << t.ct << ")");
    REQUIRE(p.converged());
    CHECK(std::abs(p.cp - t.cp) <= 0.01);  // issue 10, acceptance 1
    CHECK(std::abs(p.ct - t.ct) <= 0.05);
    // data/table5.csv's cq is Cp/TSR (its provenance): the thesis' 4-decimal rounding, scaled by 1.54/1.5.
    CHECK(std::abs(t.cq * t.tsr - t.cp) <= 3.5e-4);
    if (std::abs(p.cp - t.cp) > std::abs(worst_cp)) worst_cp = p.cp - t.cp;
    if (std::abs(p.ct - t.ct) > std::abs(worst_ct)) worst_ct = p.ct - t.ct;
    if (std::abs(p.cq - t.cq) > std::abs(worst_cq)) worst_cq = p.cq - t.cq;
  }
  CHECK(rows == 32);  // 1 … 8.5 in steps of 0.25, and 4.10
  // The README's worst differences: Cp +0.0087 at TSR 1.5, Ct −0.0178 at TSR 2, Cq +0.0058 at TSR 1.5.
  CHECK(worst_cp == Approx(0.0086715).margin(1e-5));
  CHECK(worst_ct == Approx(-0.0178345).margin(1e-5));
  CHECK(worst_cq == Approx(0.0058173).margin(1e-5));
}

TEST_CASE("thesis-reproduction - the fitted blade is plausible: chord falls outboard of its peak, twist falls, rotor solidity 0.165",
          "[regression][studies][thesis-reproduction]") {
  const Blade& b = snmrec().file.blade;
  const auto& st = b.stations;
  const auto peak = std::max_element(st.begin(), st.end(), [](const Station& x, const Station& y) { return x.chord < y.chord; });
  CHECK(peak->r / b.tip_radius == Approx(0.195).margin(0.005));
  CHECK(peak->chord == Approx(0.4110).epsilon(rel));
  for (auto s = peak; s + 1 != st.end(); ++s) CHECK(s[1].chord <= s[0].chord);
  // Where the fit's twist_nonincreasing limit binds the twist is flat; the pitch folded into it by run.sh
  // rounds such equal twists by an ulp.
  for (std::size_t i = 0; i + 1 < st.size(); ++i) CHECK(st[i + 1].twist <= st[i].twist + 1e-12);
  double area = 0.0, max_local = 0.0;
  for (std::size_t i = 0; i + 1 < st.size(); ++i) area += 0.5 * (st[i].chord + st[i + 1].chord) * (st[i + 1].r - st[i].r);
  for (const auto& s : st) max_local = std::max(max_local, b.blades * s.chord / (2.0 * pi * s.r));
  CHECK(b.blades * area / (pi * b.tip_radius * b.tip_radius) == Approx(0.16487).epsilon(rel));
  CHECK(max_local == Approx(1.050).epsilon(rel));  // the fit's limit, at the hub (r/R 0.1)
  CHECK(st.back().chord == Approx(0.1290).epsilon(rel));
}

TEST_CASE("thesis-reproduction - Table 5 maxima: Cp 0.4412 at TSR 4.01, Ct 0.6763 at 3.80, Cq 0.1671 at 1.95",
          "[regression][studies][thesis-reproduction]") {
  struct Best {
    double value = -1e300, tsr = 0.0;
  } cp, ct, cq;
  for (int i = 0; i <= 900; ++i) {  // curve --tsr 0:9:0.01
    const double tsr = i / 100.0;
    const RotorPerformance p = at_tsr(tsr);
    if (p.cp > cp.value) cp = {p.cp, tsr};
    if (p.ct > ct.value) ct = {p.ct, tsr};
    if (p.cq > cq.value) cq = {p.cq, tsr};
  }
  CHECK(cp.value == Approx(0.441242).epsilon(rel));
  CHECK(cp.tsr == Approx(4.01));
  CHECK(ct.value == Approx(0.676278).epsilon(rel));
  CHECK(ct.tsr == Approx(3.80));
  CHECK(cq.value == Approx(0.167114).epsilon(rel));
  CHECK(cq.tsr == Approx(1.95));
}

TEST_CASE("thesis-reproduction - off-axis flow at 41.76 rpm - 30 deg costs 34.5 percent (Pitt-Peters), moment linear in K",
          "[regression][studies][thesis-reproduction]") {
  const auto p0 = yawed(0.0, SkewModel::pitt_peters);
  const auto pp = yawed(30.0, SkewModel::pitt_peters), gl = yawed(30.0, SkewModel::glauert);
  REQUIRE((pp.converged() && gl.converged()));
  CHECK(p0.power == Approx(6545.24).epsilon(rel));
  CHECK(1.0 - pp.power / p0.power == Approx(0.344531).epsilon(rel));
  CHECK(1.0 - gl.power / p0.power == Approx(0.349500).epsilon(rel));
  CHECK(pp.yaw_moment == Approx(571.801).epsilon(rel));
  CHECK(gl.yaw_moment == Approx(388.386).epsilon(rel));
  // The restoring moment comes from the skewed-wake term alone, so it scales with K (15π/32 against 1).
  CHECK(pp.yaw_moment / gl.yaw_moment == Approx(15.0 * pi / 32.0).epsilon(0.01));
}

TEST_CASE("thesis-reproduction - off-axis flow with simulate - the thesis' total-speed momentum loses 23.6 percent at 30 deg",
          "[regression][studies][thesis-reproduction]") {
  const OneThread one_thread;
  const auto run = [](double yaw_deg, SkewModel skew, MomentumSpeed momentum) {
    SimulationCase c = study_case("yaw");
    c.yaw = Schedule::constant(yaw_deg * deg);
    c.options.skew = skew;
    c.momentum = momentum;
    return simulate(c);
  };
  const auto s0 = run(0.0, SkewModel::glauert, MomentumSpeed::total);
  const auto total = run(30.0, SkewModel::glauert, MomentumSpeed::total);
  const auto normal = run(30.0, SkewModel::pitt_peters, MomentumSpeed::normal);
  const double p0 = channel(s0, Channel::power);
  CHECK(p0 == Approx(6565.65).epsilon(rel));
  CHECK(1.0 - channel(total, Channel::power) / p0 == Approx(0.236366).epsilon(rel));
  CHECK(channel(total, Channel::yaw_moment) == Approx(336.960).epsilon(rel));
  // With the normal-flow balance simulate keeps the steady off-axis result (0.56 % above it at 30°).
  const auto steady = yawed(30.0, SkewModel::pitt_peters);
  CHECK(channel(normal, Channel::power) / steady.power - 1.0 == Approx(0.005610).margin(1e-4));
}

TEST_CASE("thesis-reproduction - transients - start-up 4.85 s, rpm step 0.62 s, current step 2.69 s to within 1 percent",
          "[regression][studies][thesis-reproduction]") {
  const OneThread one_thread;
  const SimulationSummary a = simulate(study_case("startup_rpm_step"));
  REQUIRE(a.has_start_up);
  REQUIRE(a.events.size() == 1);
  CHECK(a.start_up.power.target == Approx(6545.24).epsilon(rel));  // curve --rpm 41.76: TSR 4.1
  CHECK(a.start_up.power.value_after == Approx(23125.9).epsilon(rel));  // no induction yet: 3.5 times
  check_settling(a.start_up.power, 2.50, 4.85);
  const EventSummary& rpm_step = a.events.front();
  CHECK(rpm_step.time == 9.0);
  CHECK(rpm_step.power.target == Approx(4954.42).epsilon(rel));  // curve --rpm 20.37: TSR 2.0
  CHECK(rpm_step.power.value_after == Approx(5406.62).epsilon(rel));
  check_settling(rpm_step.power, 0.04, 0.62);
  CHECK(channel(a, Channel::tau1) == Approx(1.52901).epsilon(rel));

  const SimulationSummary c = simulate(study_case("current_step"));
  REQUIRE(c.events.size() == 1);
  const EventSummary& current_step = c.events.front();
  CHECK(current_step.power.target == Approx(4308.72).epsilon(rel));  // curve --speed 1.4 --rpm 41.76
  CHECK(current_step.power.value_after == Approx(3162.57).epsilon(rel));
  check_settling(current_step.power, 1.02, 2.69);
  CHECK(channel(c, Channel::tau1) == Approx(1.76166).epsilon(rel));
}

TEST_CASE("thesis-reproduction - waves (Table 6) - hub and distributed sampling agree for axial waves: power std 1041 W",
          "[regression][studies][thesis-reproduction]") {
  const OneThread one_thread;
  const auto run = [](double direction_deg, WaveSampling sampling) {
    SimulationCase c = study_case("waves");
    REQUIRE(c.waves);
    c.waves->direction = direction_deg * deg;
    c.waves->sampling = sampling;
    return simulate(c);
  };
  const auto hub = run(0.0, WaveSampling::hub), disc = run(0.0, WaveSampling::distributed);
  const auto across = run(90.0, WaveSampling::hub);
  CHECK(channel(hub, Channel::power, true) == Approx(1041.251).epsilon(rel));
  CHECK(channel(disc, Channel::power, true) == Approx(1042.955).epsilon(rel));
  CHECK(channel(hub, Channel::thrust, true) == Approx(676.201).epsilon(rel));
  CHECK(channel(hub, Channel::wave_u_hub, true) == Approx(0.0734643).epsilon(rel));
  // The 1800 s record holds its sea state (README, issue 17's ergodic records): Hs and σ(u) at the hub within
  // 3 % of the sea state's 2 m and of linear theory's 0.0748 m/s (summarize.py's quadrature, which
  // tests/unit/test_waves.cpp checks); over the old 600 s window this seed's σ(u) was 18.5 % low.
  CHECK(4.0 * channel(hub, Channel::surface_elevation_hub, true) == Approx(2.0).epsilon(0.03));
  CHECK(channel(hub, Channel::wave_u_hub, true) == Approx(0.0748).epsilon(0.03));
  // kD = 0.25 at Tp 7 s: the disc sees nearly one wave velocity, so sampling changes power by 0.16 % (the
  // pins above; the thesis' tools differ by 2.9 times), but hub sampling loses the tilt moment of the
  // velocity's depth decay.
  CHECK(channel(hub, Channel::tilt_moment, true) == Approx(1.61072).epsilon(rel));
  CHECK(channel(disc, Channel::tilt_moment, true) == Approx(25.2476).epsilon(rel));
  CHECK(channel(across, Channel::power, true) == Approx(193.527).epsilon(rel));
  CHECK(channel(across, Channel::fy, true) == Approx(28.0616).epsilon(rel));

  // An independent bound (README): σ(P) lies between σ(u) times the steady slope dP/dU at 41.76 rpm (the
  // wake keeps up) and σ(u) times the frozen-wake slope (the first step after a ±0.05 m/s current step).
  const auto& m = snmrec();
  const auto steady_power = [&](double speed) {
    return solve(m.rotor, m.env, OperatingPoint{speed, 41.76 * rpm, 0.0, 0.0, 0.0}, thesis_model()).power;
  };
  const double steady_slope = (steady_power(U + 0.05) - steady_power(U - 0.05)) / 0.1;
  const auto frozen_power = [](double du) {
    SimulationCase c = study_case("current_step");
    c.initial_wake = InitialWake::steady;
    c.time.duration = 0.2;
    c.current_speed = Schedule{{0.0, 0.1}, {U, U + du}, Interpolation::step};
    c.summary_window = std::array<double, 2>{0.0, 0.2};
    const SimulationSummary s = simulate(c);
    REQUIRE(s.events.size() == 1);
    return s.events.front().power.value_after;
  };
  const double frozen_slope = (frozen_power(0.05) - frozen_power(-0.05)) / 0.1;
  CHECK(steady_slope == Approx(12389.3).epsilon(rel));
  CHECK(frozen_slope == Approx(19675.7).epsilon(rel));
  const double su = channel(hub, Channel::wave_u_hub, true), sp = channel(hub, Channel::power, true);
  INFO("sigma(P) " << sp << " W between " << steady_slope * su << " and " << frozen_slope * su << " W");
  CHECK(sp > steady_slope * su);
  CHECK(sp < frozen_slope * su);
}
