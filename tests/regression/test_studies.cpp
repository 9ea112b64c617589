// Regression: the headline claims of studies/rm1-yaw and studies/rm1-power-curve, recomputed with the
// library. The power curves come from power_curve() and annual_energy(pc.samples(), ...), the functions
// `hydrobem power-curve` runs; the yaw sweep is solve() at the operating points of `hydrobem curve`. The
// READMEs state these numbers rounded; the tests pin the computed values to 1e-3 relative, so a model change
// that moves a study's claim fails here and the study's README must be revisited (then rerun the study's
// run.sh and update the values below).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "hydrobem/bem/solve.hpp"
#include "hydrobem/control/power_curve.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/inflow/resource.hpp"
#include "hydrobem/io/blade_file.hpp"
#include "../support/rotors.hpp"

#ifndef HYDROBEM_SOURCE_DIR  // set by tests/CMakeLists.txt; this only lets the file compile on its own
#define HYDROBEM_SOURCE_DIR "."
#endif

using namespace hydrobem;

namespace {

constexpr double rel = 1e-3;  // tolerance on every headline number
constexpr double rpm = 2.0 * pi / 60.0;  // rad/s per rpm

// blades/rm1.json as the CLI loads it: the file's fluid and site (hub depth 20 m), uniform current.
const test::ShippedRotor& rm1() {
  static const test::ShippedRotor r = test::shipped_rotor("rm1");
  return r;
}

// A LIST start:stop:step as the CLI expands it: values rounded to the decimals written.
std::vector<double> list(double a, double b, double h, int decimals) {
  const double n = std::floor((b - a) / h + 1e-9) + 1.0;
  const double scale = std::pow(10.0, decimals);
  std::vector<double> v(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = std::round((a + static_cast<double>(i) * h) * scale) / scale;
  return v;
}

// ---- studies/rm1-yaw ----------------------------------------------------------------------------

// Step 1 of run.sh: the TSR of maximum Cp on `curve --speed 2 --tsr 4:9:0.01 --pitch 0`.
double design_tsr() {
  const auto& m = rm1();
  const double R = m.rotor.disc_radius();
  double best_tsr = 0.0, best_cp = -1e300;
  for (double tsr : list(4.0, 9.0, 0.01, 2)) {
    const auto p = solve(m.rotor, m.env, OperatingPoint{2.0, tsr * 2.0 / R, 0.0, 0.0, 0.0}, BemOptions{});
    if (p.cp > best_cp) best_cp = p.cp, best_tsr = tsr;
  }
  return best_tsr;
}

RotorPerformance yawed(double yaw_deg, SkewModel skew) {
  const auto& m = rm1();
  BemOptions o;
  o.skew = skew;
  const double tsr = 7.06;  // the design TSR (tested below)
  return solve(m.rotor, m.env, OperatingPoint{2.0, tsr * 2.0 / m.rotor.disc_radius(), 0.0, yaw_deg * deg, 0.0}, o);
}

// ---- studies/rm1-power-curve --------------------------------------------------------------------

struct CurveRun {
  std::vector<double> speed;
  PowerCurve pc;
  EnergySummary energy;
};

// `hydrobem power-curve blades/rm1.json --speeds LIST --rated-power 500000 --rpm-range 0:11.5 --cut-in 0.5
//  --cut-out 3.0 --resource rayleigh:1.5 --control LAW` (pitch range 0:45 for pitch control, 0:0 for stall,
// --tsr-design auto); the study's grid is 0:3.5:0.05.
CurveRun run_curve(ControlLaw law, std::vector<double> speeds, double cut_out = 3.0) {
  const auto& m = rm1();
  ControlSettings s;
  s.law = law;
  s.rated_power = 500e3;
  s.efficiency = 1.0;
  s.cut_in = 0.5;
  s.cut_out = cut_out;
  s.omega_min = 0.0;
  s.omega_max = 11.5 * rpm;
  s.pitch_fine = 0.0;
  s.pitch_max = (law == ControlLaw::variable_speed_pitch ? 45.0 : 0.0) * deg;
  s.tsr_design = 0.0;  // auto
  CurveRun c;
  c.speed = std::move(speeds);
  c.pc = power_curve(m.rotor, m.env, c.speed, s, BemOptions{});
  c.energy = annual_energy(c.pc.samples(), Resource::rayleigh(1.5), s.rated_power);
  return c;
}

const CurveRun& pitch_curve() {
  static const CurveRun c = run_curve(ControlLaw::variable_speed_pitch, list(0.0, 3.5, 0.05, 2));
  return c;
}
const CurveRun& stall_curve() {
  static const CurveRun c = run_curve(ControlLaw::variable_speed_stall, list(0.0, 3.5, 0.05, 2));
  return c;
}

const PowerPoint& at_speed(const CurveRun& c, double u) {
  const auto& p = c.pc.points;
  const auto it = std::find_if(p.begin(), p.end(), [&](const PowerPoint& x) { return std::fabs(x.speed - u) < 1e-9; });
  REQUIRE(it != p.end());
  return *it;
}

const PowerPoint& max_thrust(const CurveRun& c) {
  return *std::max_element(c.pc.points.begin(), c.pc.points.end(),
                           [](const PowerPoint& a, const PowerPoint& b) { return a.rotor.thrust < b.rotor.thrust; });
}

// Smallest cavitation margin where the rotor turns (regions 2 and 3).
const PowerPoint& min_margin(const CurveRun& c) {
  const PowerPoint* k = nullptr;
  for (const auto& p : c.pc.points) {
    if (p.region != Region::below_rated && p.region != Region::rated) continue;
    if (!k || p.rotor.min_cavitation_margin < k->rotor.min_cavitation_margin) k = &p;
  }
  REQUIRE(k);
  return *k;
}

// Largest cavitation margin at rated power (region 3).
const PowerPoint& max_margin_above_rated(const CurveRun& c) {
  const PowerPoint* k = nullptr;
  for (const auto& p : c.pc.points)
    if (p.region == Region::rated && (!k || p.rotor.min_cavitation_margin > k->rotor.min_cavitation_margin)) k = &p;
  REQUIRE(k);
  return *k;
}

}  // namespace

TEST_CASE("rm1-yaw study - design TSR at 2 m/s is 7.06 with Cp 0.4502", "[regression][studies][rm1-yaw]") {
  CHECK(design_tsr() == Approx(7.06).margin(1e-9));
  const auto p0 = yawed(0.0, SkewModel::pitt_peters);
  REQUIRE(p0.converged());
  CHECK(p0.cp == Approx(0.4502238).epsilon(rel));
  CHECK(p0.thrust == Approx(498060.6).epsilon(rel));
}

TEST_CASE("rm1-yaw study - 30 deg yaw with Pitt-Peters - 34.0 percent power loss and 21.3 percent less thrust",
          "[regression][studies][rm1-yaw]") {
  const auto p0 = yawed(0.0, SkewModel::pitt_peters), p = yawed(30.0, SkewModel::pitt_peters);
  REQUIRE(p.converged());
  CHECK(p.cp == Approx(0.2972023).epsilon(rel));
  CHECK(100.0 * (1.0 - p.cp / p0.cp) == Approx(33.98788).epsilon(rel));
  CHECK(100.0 * (1.0 - p.thrust / p0.thrust) == Approx(21.31537).epsilon(rel));
}

TEST_CASE("rm1-yaw study - 30 deg yaw with Pitt-Peters - restoring yaw moment 367.6 kN m",
          "[regression][studies][rm1-yaw]") {
  const auto p = yawed(30.0, SkewModel::pitt_peters), m = yawed(-30.0, SkewModel::pitt_peters);
  CHECK(p.yaw_moment > 0.0);  // positive yaw: M_z > 0 turns +x toward the current (model.md §1)
  CHECK(p.yaw_moment == Approx(367643.9).epsilon(rel));
  CHECK(m.yaw_moment == Approx(-p.yaw_moment).epsilon(1e-9));  // restoring on both sides
  const double rho = rm1().file.fluid.density, U = 2.0, R = rm1().rotor.disc_radius();
  CHECK(p.yaw_moment / (rho * U * U * R * R * R) == Approx(0.0896692).epsilon(rel));
  CHECK(p.tilt_moment == Approx(48633.83).epsilon(rel));
}

TEST_CASE("rm1-yaw study - yaw moment grows with yaw and power loss lies between the cos2 and cos3 references",
          "[regression][studies][rm1-yaw]") {
  const auto p0 = yawed(0.0, SkewModel::pitt_peters);
  double previous = 0.0;
  for (double g : list(2.5, 30.0, 2.5, 1)) {
    INFO("yaw " << g << " deg");
    const auto p = yawed(g, SkewModel::pitt_peters);
    CHECK(p.yaw_moment > previous);
    previous = p.yaw_moment;
    const double loss = 1.0 - p.cp / p0.cp, c = std::cos(g * deg);
    CHECK(loss > 1.0 - c * c);
    CHECK(loss < 1.0 - c * c * c);
  }
}

TEST_CASE("rm1-yaw study - without skew correction - 35.8 percent power loss and no yaw moment",
          "[regression][studies][rm1-yaw]") {
  const auto p0 = yawed(0.0, SkewModel::none), p = yawed(30.0, SkewModel::none);
  const auto pp = yawed(30.0, SkewModel::pitt_peters);
  REQUIRE(p.converged());
  CHECK(100.0 * (1.0 - p.cp / p0.cp) == Approx(35.82268).epsilon(rel));
  CHECK(100.0 * (1.0 - p.thrust / p0.thrust) == Approx(21.07985).epsilon(rel));
  CHECK(std::fabs(p.yaw_moment) < 1e-9 * pp.yaw_moment);  // the yaw moment comes from the skew model alone
  CHECK(p.tilt_moment == Approx(48563.29).epsilon(rel));
}

TEST_CASE("rm1-yaw study - cavitation margin falls from 0.758 in axial flow to 0.596 at 30 deg yaw",
          "[regression][studies][rm1-yaw]") {
  // Set by the outermost loaded element (r = 9.85 m) with the blade up; the unloaded tip node is left out.
  double previous = yawed(0.0, SkewModel::pitt_peters).min_cavitation_margin;
  CHECK(previous == Approx(0.7582886).epsilon(rel));
  for (double g : list(2.5, 30.0, 2.5, 1)) {
    INFO("yaw " << g << " deg");
    const double m = yawed(g, SkewModel::pitt_peters).min_cavitation_margin;
    CHECK(m < previous);
    previous = m;
  }
  CHECK(previous == Approx(0.5956304).epsilon(rel));
  CHECK(yawed(30.0, SkewModel::none).min_cavitation_margin == Approx(0.5956304).epsilon(rel));
}

TEST_CASE("rm1-power-curve study - pitch control - 1980.0 MWh and capacity factor 0.452 over Rayleigh 1.5 m/s",
          "[regression][studies][rm1-power-curve]") {
  const auto& c = pitch_curve();
  CHECK(c.pc.settings.tsr_design == Approx(7.077571).epsilon(rel));  // auto: optimum at 3.0 m/s, the fastest operating speed
  CHECK(c.pc.omega_rated / rpm == Approx(11.5).epsilon(1e-12));
  // The power steps to zero exactly at the cut-out (3.0 m/s, a listed speed) and starts at the cut-in.
  CHECK(c.energy.annual_energy_Wh / 1e6 == Approx(1979.964).epsilon(rel));
  CHECK(c.energy.capacity_factor == Approx(0.4517371).epsilon(rel));
  CHECK(c.energy.hours_at_rated == Approx(1956.538).epsilon(rel));
  CHECK(c.energy.probability_outside == 0.0);
  for (const auto& p : c.pc.points) {
    INFO("speed " << p.speed);
    CHECK(p.limits_held);
    CHECK(p.rotor.converged());
  }
  // The rpm limit binds from 1.70 m/s; first speed of the grid at rated power; the pitch at cut-out.
  CHECK(at_speed(c, 1.7).omega / rpm < 11.5);
  CHECK(at_speed(c, 1.75).omega / rpm == Approx(11.5).epsilon(1e-12));
  CHECK(at_speed(c, 1.9).region == Region::below_rated);
  CHECK(at_speed(c, 1.95).region == Region::rated);
  CHECK(at_speed(c, 3.0).pitch / deg == Approx(14.84192).epsilon(rel));
  CHECK(at_speed(c, 3.0).rotor.torque == Approx(415186.8).epsilon(rel));
}

TEST_CASE("rm1-power-curve study - stall control gives the same energy as pitch control",
          "[regression][studies][rm1-power-curve]") {
  const auto& s = stall_curve();
  CHECK(s.energy.annual_energy_Wh == Approx(pitch_curve().energy.annual_energy_Wh).epsilon(1e-6));
  CHECK(s.energy.capacity_factor == Approx(0.4517371).epsilon(rel));
  CHECK(s.pc.omega_rated == 0.0);  // not computed for stall control: the summary has no rated_rpm
  for (const auto& p : s.pc.points) {
    INFO("speed " << p.speed);
    CHECK(p.limits_held);
    CHECK(p.pitch == 0.0);
  }
  const auto& p3 = at_speed(s, 3.0);
  CHECK(p3.omega / rpm == Approx(6.113111).epsilon(rel));
  CHECK(p3.rotor.tsr == Approx(2.133878).epsilon(rel));
  CHECK(p3.rotor.torque == Approx(781050.5).epsilon(rel));
  CHECK(p3.rotor.torque / at_speed(pitch_curve(), 3.0).rotor.torque == Approx(1.881203).epsilon(rel));
}

TEST_CASE("rm1-power-curve study - maximum thrust 425.4 kN at 1.90 m/s for both control laws",
          "[regression][studies][rm1-power-curve]") {
  for (const CurveRun* c : {&pitch_curve(), &stall_curve()}) {
    const auto& k = max_thrust(*c);
    CHECK(k.speed == Approx(1.9).margin(1e-9));
    CHECK(k.rotor.thrust == Approx(425365.0).epsilon(rel));
  }
}

TEST_CASE("rm1-power-curve study - above rated stall control carries 4 to 37 percent more thrust than pitch control",
          "[regression][studies][rm1-power-curve]") {
  const auto &p = pitch_curve(), &s = stall_curve();
  CHECK(at_speed(p, 3.0).rotor.thrust == Approx(205975.9).epsilon(rel));
  CHECK(at_speed(s, 3.0).rotor.thrust == Approx(281521.7).epsilon(rel));
  CHECK(at_speed(s, 1.95).rotor.thrust / at_speed(p, 1.95).rotor.thrust == Approx(1.036971).epsilon(rel));
  CHECK(at_speed(s, 3.0).rotor.thrust / at_speed(p, 3.0).rotor.thrust == Approx(1.366770).epsilon(rel));
  const double peak = max_thrust(p).rotor.thrust;
  for (std::size_t i = 0; i < p.pc.points.size(); ++i) {
    const auto &a = p.pc.points[i], &b = s.pc.points[i];
    if (a.region != Region::rated) continue;
    INFO("speed " << a.speed);
    CHECK(b.rotor.thrust > a.rotor.thrust);
    CHECK(b.rotor.thrust < peak);  // but below the peak at rated
  }
}

TEST_CASE("rm1-power-curve study - minimum cavitation margin 1.444 at 1.90 m/s and positive everywhere",
          "[regression][studies][rm1-power-curve]") {
  for (const CurveRun* c : {&pitch_curve(), &stall_curve()}) {
    const auto& k = min_margin(*c);
    CHECK(k.speed == Approx(1.9).margin(1e-9));
    CHECK(k.rotor.min_cavitation_margin == Approx(1.443651).epsilon(rel));
    for (const auto& p : c->pc.points) {
      if (p.speed == 0.0) continue;  // still water: nothing can cavitate, no margin (empty in the CSV)
      INFO("speed " << p.speed);
      REQUIRE(!std::isnan(p.rotor.min_cavitation_margin));
      CHECK(p.rotor.min_cavitation_margin > 0.0);
    }
  }
}

TEST_CASE("rm1-power-curve study - cavitation margin above rated - pitch 1.55 to 1.74 and stall 2.29 to 4.51",
          "[regression][studies][rm1-power-curve]") {
  const auto &p = pitch_curve(), &s = stall_curve();
  CHECK(at_speed(p, 1.95).rotor.min_cavitation_margin == Approx(1.545950).epsilon(rel));
  CHECK(max_margin_above_rated(p).speed == Approx(2.7).margin(1e-9));
  CHECK(max_margin_above_rated(p).rotor.min_cavitation_margin == Approx(1.740197).epsilon(rel));
  CHECK(at_speed(p, 3.0).rotor.min_cavitation_margin == Approx(1.726184).epsilon(rel));
  CHECK(at_speed(s, 1.95).rotor.min_cavitation_margin == Approx(2.294043).epsilon(rel));
  CHECK(max_margin_above_rated(s).speed == Approx(2.45).margin(1e-9));
  CHECK(max_margin_above_rated(s).rotor.min_cavitation_margin == Approx(4.505922).epsilon(rel));
  CHECK(at_speed(s, 3.0).rotor.min_cavitation_margin == Approx(3.519164).epsilon(rel));
  for (std::size_t i = 0; i < p.pc.points.size(); ++i) {
    if (p.pc.points[i].region != Region::rated) continue;
    INFO("speed " << p.pc.points[i].speed);
    CHECK(s.pc.points[i].rotor.min_cavitation_margin > p.pc.points[i].rotor.min_cavitation_margin);
  }
}

TEST_CASE("rm1-power-curve study - rated current speed 1.909 m/s where thrust peaks at 428.2 kN",
          "[regression][studies][rm1-power-curve]") {
  const auto& m = rm1();
  const auto at = [&](double u) { return solve(m.rotor, m.env, OperatingPoint{u, 11.5 * rpm, 0.0, 0.0, 0.0}, BemOptions{}); };
  double lo = 1.9, hi = 1.95;  // bisection on P(U) = 500 kW at 11.5 rpm and pitch 0
  REQUIRE(at(lo).power < 500e3);
  REQUIRE(at(hi).power > 500e3);
  for (int i = 0; i < 60; ++i) (at(0.5 * (lo + hi)).power < 500e3 ? lo : hi) = 0.5 * (lo + hi);
  const auto p = at(lo);
  CHECK(lo == Approx(1.909141).epsilon(rel));
  CHECK(p.thrust == Approx(428241.1).epsilon(rel));
  CHECK(p.min_cavitation_margin == Approx(1.440547).epsilon(rel));  // at r = 9.85 m
}

TEST_CASE("rm1-power-curve study - a speed grid ending at cut-out gives the same 1980.0 MWh",
          "[regression][studies][rm1-power-curve]") {
  // The parked speeds beyond the cut-out add nothing: the step sits at the cut-out itself.
  const auto c = run_curve(ControlLaw::variable_speed_pitch, list(0.0, 3.0, 0.05, 2));
  CHECK(c.energy.annual_energy_Wh / 1e6 == Approx(1979.964).epsilon(rel));
  CHECK(c.energy.hours_at_rated == Approx(1956.538).epsilon(rel));
  CHECK(pitch_curve().energy.annual_energy_Wh == Approx(c.energy.annual_energy_Wh).epsilon(1e-12));
}

TEST_CASE("rm1-power-curve study - cut-out 1 mm/s off the grid node gives 1980.4 MWh on the study grid",
          "[regression][studies][rm1-power-curve]") {
  // With the cut-out between two listed speeds the energy steps at the cut-out itself.
  const auto c = run_curve(ControlLaw::variable_speed_pitch, list(0.0, 3.5, 0.05, 2), 3.001);
  CHECK(c.energy.annual_energy_Wh / 1e6 == Approx(1980.360).epsilon(rel));
}

TEST_CASE("rm1-power-curve study - a fine grid from cut-in to cut-out gives 1979.8 MWh and 2077 h at rated",
          "[regression][studies][rm1-power-curve]") {
  const auto c = run_curve(ControlLaw::variable_speed_pitch, list(0.5, 3.0, 0.005, 3));
  CHECK(c.speed.size() == 501);
  CHECK(c.energy.annual_energy_Wh / 1e6 == Approx(1979.842).epsilon(rel));
  CHECK(c.energy.capacity_factor == Approx(0.4517093).epsilon(rel));
  CHECK(c.energy.hours_at_rated == Approx(2077.176).epsilon(rel));
  // The analytic Rayleigh probability of 1.909-3.0 m/s.
  const Resource r = Resource::rayleigh(1.5);
  CHECK(c.energy.hours_at_rated ==
        Approx((weibull_cdf(r, 3.0) - weibull_cdf(r, 1.909141)) * hours_per_year).epsilon(rel));
}

// Without matplotlib, plot.py says in one line what to install and exits non-zero (run.sh then fails
// after writing the results). `python3 -I -S` has no site-packages, so matplotlib cannot be found
// whether or not python3-matplotlib is installed.
TEST_CASE("studies: plot.py without matplotlib says what to install in one line", "[regression][studies]") {
  const std::string py = ::access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "";
  if (py.empty()) {
    WARN("/usr/bin/python3 is not installed: skipping");
    return;
  }
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("hydrobem-studies-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const std::string study : {"rm1-yaw", "rm1-power-curve", "transients-rm1", "waves", "thesis-reproduction"}) {
    const fs::path err = dir / (study + ".err");
    const std::string cmd = py + " -I -S '" + HYDROBEM_SOURCE_DIR + "/studies/" + study + "/plot.py' >/dev/null 2>'" +
                            err.string() + "' </dev/null";
    const int status = std::system(cmd.c_str());
    std::ifstream in(err);
    std::stringstream text;
    text << in.rdbuf();
    const std::string msg = text.str();
    INFO(study << ": " << msg);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) != 0);
    CHECK(std::count(msg.begin(), msg.end(), '\n') == 1);
    CHECK(msg.find(study + ": plot skipped") == 0);
    CHECK(msg.find("apt-get install python3-matplotlib") != std::string::npos);
    CHECK(msg.find("Traceback") == std::string::npos);
  }
  fs::remove_all(dir);
}
