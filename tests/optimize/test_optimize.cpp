// The optimiser against problems with known optima (style.md: NLopt's own way), issue 8 acceptance 1–4.
#include <catch2/catch.hpp>
#include <omp.h>

#include <cmath>
#include <string>
#include <vector>

#include "hydrobem/bem/off_axis.hpp"
#include "hydrobem/bem/solve.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/io/polar_file.hpp"
#include "hydrobem/optimize/optimize.hpp"
#include "../support/glauert.hpp"
#include "../support/rotors.hpp"

using namespace hydrobem;

namespace {

// A 3-blade rotor of radius 1 m, hub at 1 %, linear lift without drag, `n` cosine-spaced stations with a
// plain starting chord and twist (far from the optimum).
Blade linear_lift_blade(int n) {
  Blade b;
  b.blades = 3;
  b.tip_radius = 1.0;
  b.hub_radius = 0.01;
  b.airfoils = {test::linear_lift_polar(0.0)};
  for (int k = 0; k < n; ++k) {
    const double t = 0.5 * (1.0 - std::cos(pi * (k + 0.5) / n));
    const double r = b.hub_radius + t * (b.tip_radius - b.hub_radius);
    b.stations.push_back({r, 0.08, (12.0 - 10.0 * r) * deg, 0});
  }
  b.elements = Elements::stations();
  return b;
}

std::vector<double> spaced(double lo, double hi, int n) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(lo + (hi - lo) * k / (n - 1));
  return v;
}

Study glauert_study() {
  Study s;
  s.name = "glauert";
  s.blade = linear_lift_blade(60);
  s.model.tip_loss = s.model.hub_loss = false;
  s.model.high_induction = HighInduction::none;
  s.operating = {1.0, 6.0, std::nullopt, 0.0};
  const auto cps = spaced(0.02, 1.0, 10);
  s.variables.chord = ControlPoints{cps, 0.001, 0.5};
  s.variables.twist = ControlPoints{cps, -20.0 * deg, 60.0 * deg};
  s.algorithm.name = "LD_SLSQP";
  s.algorithm.xtol_rel = 1e-8;
  s.algorithm.max_evaluations = 400;
  return s;
}

}  // namespace

TEST_CASE("max-cp reaches Glauert's ideal rotor at TSR 6", "[optimize][glauert]") {
  const Study s = glauert_study();
  const OptimizeResult r = optimize(s);
  const double ideal = test::glauert_cp(6.0, 0.01);
  INFO("start Cp " << r.start.cp << ", best Cp " << r.best.cp << ", Glauert " << ideal << ", " << r.evaluations
                   << " evaluations, " << r.stop_reason);
  CHECK(r.best.cp > r.start.cp);
  CHECK(std::fabs(r.best.cp - ideal) / ideal < 0.01);
  CHECK(r.best.cp < ideal * 1.001);  // momentum theory's bound, up to discretisation
}

TEST_CASE("a local-solidity limit holds at every chord control point and costs Cp where it binds", "[optimize][glauert]") {
  // Glauert's optimum has B c/(2π r) = 4 (1 − cos φ)/cl: 1.35 at r/R 0.1 and 0.14 at 0.5 with this polar
  // (cl = 2π·6°), so a limit of 0.1 binds over the inner half and Cp must fall below the free optimum.
  Study s = glauert_study();
  const OptimizeResult free = optimize(s);
  s.constraints.max_local_solidity = 0.1;
  const OptimizeResult r = optimize(s);
  INFO("Cp free " << free.best.cp << ", with the limit " << r.best.cp << "; " << r.active_constraints.size() << " active");
  CHECK(r.feasible);
  CHECK(r.best.cp < free.best.cp - 1e-4);
  const auto& cps = s.variables.chord->r_over_R;
  const Rotor best = make_rotor(r.best_blade);
  bool binds = false;
  for (const auto& name : r.active_constraints) binds = binds || name.rfind("max_local_solidity@", 0) == 0;
  CHECK(binds);
  // Between control points r_k < r_{k+1} PCHIP stays within the two control values, each within its limit,
  // so an element there has B c/(2π r) ≤ σ r_{k+1}/r_k: a bound on the written blade that does not use the
  // optimiser's own constraint values.
  int checked = 0;
  for (const auto& el : best.elements)
    for (std::size_t k = 0; k + 1 < cps.size(); ++k) {
      const double r0 = std::max(cps[k] * s.blade.tip_radius, s.blade.hub_radius), r1 = cps[k + 1] * s.blade.tip_radius;
      if (el.r < r0 || el.r > r1) continue;
      ++checked;
      INFO("element at r " << el.r << ": local solidity " << s.blade.blades * el.chord / (2 * pi * el.r));
      CHECK(s.blade.blades * el.chord / (2 * pi * el.r) <= 0.1 * r1 / r0 + 1e-9);
    }
  CHECK(checked > 50);
}

TEST_CASE("fit recovers a perturbed blade's Cp and Ct curves", "[optimize][fit]") {
  const io::BladeFile rm1 = test::shipped("rm1");
  const Rotor truth = make_rotor(rm1.blade);
  Study s;
  s.name = "fit";
  s.env.fluid = rm1.fluid;
  s.model.high_induction = HighInduction::buhl;
  s.operating = {2.0, 7.0, std::nullopt, 0.0};
  FitTarget& f = s.objective.fit;
  for (double tsr = 2.0; tsr <= 10.0; tsr += 0.5) {
    const RotorPerformance p = solve(truth, rm1.fluid, {2.0, tsr * 2.0 / truth.disc_radius(), 0.0}, s.model);
    f.tsr.push_back(tsr), f.cp.push_back(p.cp), f.ct.push_back(p.ct);
  }
  f.weight_cp = 1.0, f.weight_ct = 0.5;
  s.objective.kind = Objective::Kind::fit;
  // The start: RM1 with chord scaled by 1.3 and twist shifted by 3°.
  s.blade = rm1.blade;
  for (auto& st : s.blade.stations) st.chord *= 1.3, st.twist += 3.0 * deg;
  const auto cps = std::vector<double>{0.1, 0.3, 0.5, 0.7, 0.9, 1.0};
  s.variables.chord = ControlPoints{cps, 0.1, 2.0};
  s.variables.twist = ControlPoints{cps, -10.0 * deg, 40.0 * deg};
  s.algorithm.name = "LD_SLSQP";
  s.algorithm.max_evaluations = 300;
  const OptimizeResult r = optimize(s);
  const Rotor fitted = make_rotor(r.best_blade);
  double se_cp = 0.0, se_ct = 0.0;
  for (std::size_t k = 0; k < f.tsr.size(); ++k) {
    const RotorPerformance p = solve(fitted, rm1.fluid, {2.0, f.tsr[k] * 2.0 / fitted.disc_radius(), 0.0}, s.model);
    se_cp += (p.cp - f.cp[k]) * (p.cp - f.cp[k]);
    se_ct += (p.ct - f.ct[k]) * (p.ct - f.ct[k]);
  }
  const double rms_cp = std::sqrt(se_cp / f.tsr.size()), rms_ct = std::sqrt(se_ct / f.tsr.size());
  INFO("RMS Cp " << rms_cp << ", Ct " << rms_ct << " after " << r.evaluations << " evaluations (" << r.stop_reason << ")");
  CHECK(rms_cp < 0.002);
  CHECK(rms_ct < 0.005);
}

namespace {

// The issue's RM1 study (acceptance 2): chord and twist at 6 points, pitch and TSR free, Ct <= 0.85, shape
// limits, cavitation-free at 3 m/s unless `cavitation` is false.
Study rm1_study(const io::BladeFile& rm1, bool cavitation) {
  Study s;
  s.name = "rm1";
  s.blade = rm1.blade;
  s.env.fluid = rm1.fluid;
  s.env.site = rm1.site;
  s.model.high_induction = HighInduction::buhl;
  s.operating = {2.0, 7.0, std::nullopt, 0.0};
  const auto cps = std::vector<double>{0.1, 0.3, 0.5, 0.7, 0.9, 1.0};
  s.variables.chord = ControlPoints{cps, 0.1, 2.0};
  s.variables.twist = ControlPoints{cps, -10.0 * deg, 40.0 * deg};
  s.variables.pitch = Interval{-10.0 * deg, 20.0 * deg};
  s.variables.tsr = Interval{3.0, 12.0};
  s.constraints.ct_max = 0.85;
  if (cavitation) s.constraints.cavitation = CavitationLimit{1.0, {3.0}};
  s.constraints.chord_nonincreasing_outboard_of_max = true;
  s.constraints.twist_nonincreasing = true;
  s.constraints.min_tip_chord = 0.1;
  s.constraints.max_root_chord = 1.5;
  s.algorithm.name = "LD_SLSQP";
  return s;
}

struct Reference {
  double cp = 0.0, tsr = 0.0, pitch = 0.0;
};

// RM1's own best under the study's limits, found without the optimiser: a grid over TSR 3–12 (step 0.05)
// and pitch −3–3° (step 0.25°).
Reference rm1_reference(const io::BladeFile& rm1, const Study& s) {
  const Rotor rotor = make_rotor(rm1.blade);
  const double R = rotor.disc_radius();
  Reference best;
  for (int ip = -12; ip <= 12; ++ip)
    for (int it = 0; it <= 180; ++it) {
      const double tsr = 3.0 + 0.05 * it, pitch = 0.25 * ip * deg;
      const RotorPerformance q = solve(rotor, rm1.fluid, {2.0, tsr * 2.0 / R, pitch}, s.model);
      if (!(q.ct <= 0.85) || q.cp <= best.cp) continue;
      if (s.constraints.cavitation) {
        const OperatingPoint at3{3.0, tsr * 3.0 / R, pitch};
        if (min_cavitation_margin(rotor, s.env, at3, solve_elements(rotor, s.env.fluid, at3, s.model), 0.0, 1.0) < 0.0) continue;
      }
      best = {q.cp, tsr, pitch};
    }
  return best;
}

}  // namespace

TEST_CASE("an RM1 max-cp study under thrust and cavitation limits improves Cp and keeps every limit", "[optimize][rm1]") {
  const io::BladeFile rm1 = test::shipped("rm1");
  const Study s = rm1_study(rm1, true);
  const OptimizeResult r = optimize(s);
  const Rotor best = make_rotor(r.best_blade);
  // RM1 itself cavitates at 3 m/s at its TSR 7 (margin −0.33): the comparison is its best operating point
  // under the same limits.
  CHECK(r.start.min_cavitation_margin < 0.0);
  const Reference ref = rm1_reference(rm1, s);
  const double omega = r.best.tsr * 2.0 / best.disc_radius();
  const RotorPerformance p = solve(best, s.env, {2.0, omega, r.best.pitch}, s.model);
  const OperatingPoint fast{3.0, r.best.tsr * 3.0 / best.disc_radius(), r.best.pitch};
  const double margin = min_cavitation_margin(best, s.env, fast, solve_elements(best, s.env.fluid, fast, s.model), 0.0, 1.0);
  INFO("RM1 Cp " << ref.cp << " (under the limits at TSR " << ref.tsr << ", pitch " << ref.pitch / deg << " deg) -> " << p.cp
                 << " at TSR " << r.best.tsr << ", pitch " << r.best.pitch / deg << " deg; Ct " << p.ct
                 << ", cavitation margin at 3 m/s " << margin << "; " << r.evaluations << " evaluations, " << r.stop_reason);
  CHECK(r.feasible);
  CHECK(p.cp > ref.cp * 1.02);  // 0.4458 against 0.4346 (the study's README)
  CHECK(p.cp == Approx(r.best.cp).epsilon(1e-9));  // the written blade is the one evaluated
  CHECK(p.ct <= 0.85 + 1e-6);
  CHECK(margin >= -1e-6);
  for (std::size_t k = 1; k < r.best_blade.stations.size(); ++k)
    CHECK(r.best_blade.stations[k].twist <= r.best_blade.stations[k - 1].twist + 1e-9);
}

TEST_CASE("without the cavitation limit the RM1 study beats RM1's unconstrained peak", "[optimize][rm1]") {
  const io::BladeFile rm1 = test::shipped("rm1");
  const Study s = rm1_study(rm1, false);
  const OptimizeResult r = optimize(s);
  const Reference ref = rm1_reference(rm1, s);
  INFO("RM1 peak Cp " << ref.cp << " at TSR " << ref.tsr << ", pitch " << ref.pitch / deg << " deg -> " << r.best.cp
                      << " at TSR " << r.best.tsr << "; " << r.evaluations << " evaluations, " << r.stop_reason);
  CHECK(ref.cp == Approx(0.4502).margin(5e-4));  // rm1-yaw/ and curve: 0.4502 at TSR 7.06
  CHECK(r.feasible);
  CHECK(r.best.cp > ref.cp * 1.01);  // 0.4576 (the study's README)
  CHECK(r.best.ct <= 0.85 + 1e-6);
}

TEST_CASE("the same study gives the same result on 1 and 2 threads", "[optimize][threads]") {
  Study s = glauert_study();
  s.algorithm.max_evaluations = 40;
  std::vector<std::vector<double>> history[2];
  OptimizeResult result[2];
  for (int t = 0; t < 2; ++t) {
    omp_set_num_threads(t + 1);
    OptimizeHooks h;
    h.history = [&](const HistoryRow& row) {
      std::vector<double> v{row.objective, row.max_violation};
      v.insert(v.end(), row.variables.begin(), row.variables.end());
      history[t].push_back(v);
    };
    result[t] = optimize(s, h);
  }
  omp_set_num_threads(2);
  CHECK(history[0] == history[1]);
  REQUIRE(result[0].best_blade.stations.size() == result[1].best_blade.stations.size());
  for (std::size_t k = 0; k < result[0].best_blade.stations.size(); ++k) {
    CHECK(result[0].best_blade.stations[k].chord == result[1].best_blade.stations[k].chord);
    CHECK(result[0].best_blade.stations[k].twist == result[1].best_blade.stations[k].twist);
  }
}

TEST_CASE("when the polars follow the chord the optimiser's Cp is that of the blade it writes", "[optimize][rebuild]") {
  // An XFoil table (α −10…25°: extended to 360° with AR = R/c(0.75R) when a rotor is built) under Du–Selig's
  // correction (each element's c/r): both change with the chord, so each design is rebuilt from its blade.
  // Its Cp must then be that of make_rotor(best blade), which is what `curve` computes from best.json; the
  // start's polars with the best chord and twist set in place give another Cp.
  const Polar xfoil = io::read_polar(std::string(HYDROBEM_SOURCE_DIR) + "/blades/polars/naca44xx/naca4415_re1.0e6.csv");
  for (const bool between_stations : {false, true}) {
    Study s;
    s.name = "rebuild";
    s.blade = linear_lift_blade(12);
    s.blade.airfoils = {xfoil};
    s.blade.rotational_correction = RotationalCorrection::du_selig;
    s.blade.rotational_tsr = 3.0;
    if (between_stations) s.blade.elements = ElementSpec{30, Spacing::cosine};
    s.operating = {1.0, 3.0, std::nullopt, 0.0};
    const std::vector<double> cps{0.1, 0.4, 0.7, 1.0};
    s.variables.chord = ControlPoints{cps, 0.02, 0.4};
    s.variables.twist = ControlPoints{cps, -10.0 * deg, 45.0 * deg};
    s.algorithm.name = "LD_SLSQP";
    s.algorithm.max_evaluations = 40;
    const OptimizeResult r = optimize(s);
    const Rotor written = make_rotor(r.best_blade);
    const OperatingPoint op{1.0, r.best.tsr * 1.0 / written.disc_radius(), r.best.pitch};
    const double cp = solve(written, s.env, op, s.model).cp;
    Rotor stale = make_rotor(s.blade);
    REQUIRE(stale.elements.size() == written.elements.size());
    for (std::size_t i = 0; i < stale.elements.size(); ++i)
      stale.elements[i].chord = written.elements[i].chord, stale.elements[i].twist = written.elements[i].twist;
    const double cp_stale = solve(stale, s.env, op, s.model).cp;
    INFO((between_stations ? "30 elements between 12 stations" : "12 stations as elements")
         << ": start Cp " << r.start.cp << ", best " << r.best.cp << ", written " << cp << ", start's polars " << cp_stale);
    CHECK(r.best.cp > r.start.cp + 0.01);
    CHECK(cp == r.best.cp);
    CHECK(std::abs(cp_stale - cp) > 1e-4);
  }
}

TEST_CASE("a non-finite objective is refused naming the study's key, never optimised (issue 18: fit weights of 1e308)",
          "[optimize][fit][limits]") {
  // The reader bounds the weights to [0, 1e6]; this study is built past it, as a backstop's test must be.
  Study s = glauert_study();
  s.algorithm.max_evaluations = 5;
  FitTarget& f = s.objective.fit;
  f.tsr = {4.0, 6.0, 8.0};
  f.cp = {10.0, 10.0, 10.0};  // (cp - 10)^2 ~ 90 a row: 1e308 times that overflows
  f.weight_cp = 1e308, f.weight_ct = f.weight_cq = 0.0;
  s.objective.kind = Objective::Kind::fit;
  bool refused = false;
  try {
    optimize(s);
  } catch (const ModelLimit& e) {
    refused = true;
    CHECK(e.where() == "/objective/fit");
    CHECK_THAT(e.what(), Catch::Contains("the objective is not finite (got inf) at the start design: the study's numbers overflow the model"));
  }
  CHECK(refused);
  f.weight_cp = 1e6;  // the reader's largest weight: finite
  const OptimizeResult r = optimize(s);
  CHECK(std::isfinite(r.best.objective));
  CHECK(std::isfinite(r.best.tsr));
}
