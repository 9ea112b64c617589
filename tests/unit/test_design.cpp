// The classical optimum rotor (optimize/design.hpp, model.md §9) against momentum theory: Glauert's ideal
// rotor with wake rotation and Betz's without, solved back with the steady BEM (§3).
#include <catch2/catch.hpp>
#include <cmath>
#include <iomanip>

#include "hydrobem/bem/solve.hpp"
#include "hydrobem/optimize/design.hpp"
#include "../support/glauert.hpp"
#include "../support/input_files.hpp"
#include "../support/rotors.hpp"

using namespace hydrobem;
using Catch::Contains;
using test::glauert_a;
using test::glauert_cp;
using test::simpson;

namespace {

// Glauert's ideal rotor (tests/support/glauert.hpp, over x) in Manwell's form over a:
// Cp = (24/λ²) ∫ [(1 − a)(1 − 2a)(1 − 4a)/(1 − 3a)]² da from 1/4 to a(λ).
double glauert_cp_over_a(double lambda) {
  const auto g = [](double a) {
    const double v = (1 - a) * (1 - 2 * a) * (1 - 4 * a) / (1 - 3 * a);
    return v * v;
  };
  return 24.0 / (lambda * lambda) * simpson(g, 0.25, glauert_a(lambda), 200000);  // fine: g grows toward a = 1/3
}

DesignSettings ideal_settings(DesignMethod method) {
  DesignSettings s;
  s.tsr = 6.0;
  s.blades = 3;
  s.tip_radius = 1.0;
  s.hub_radius = 0.01;  // 1 % of R
  s.airfoil_r_over_R = {1.0};
  s.airfoils = {test::linear_lift_polar()};  // cl = 2πα, cd = 0 on the whole circle
  s.method = method;
  s.alpha_design = 6.0 * deg;
  s.stations = 60;
  return s;
}

BemOptions lossless() {
  BemOptions o;
  o.tip_loss = o.hub_loss = false;
  o.high_induction = HighInduction::none;
  return o;
}

using hydrobem::test::wheres;

}  // namespace

TEST_CASE("design: Glauert's ideal-rotor integral reproduces the tabulated Cp_max(lambda)", "[design][glauert]") {
  // Manwell et al., Wind Energy Explained, table 3.2 (3 decimals); Cp(6) = 0.5757 (the issue's value).
  // At λ = 1 the table's 0.416 is 0.12 % above the integral (0.41550, both forms below agreeing to 1e-9):
  // the table's rounding and integration, so λ = 1 is held to 0.2 %, the others to 0.1 %.
  struct Row {
    double lambda, cp, tol;
  };
  for (const Row r : {Row{1.0, 0.416, 2e-3}, Row{2.0, 0.511, 1e-3}, Row{6.0, 0.5757, 1e-3}, Row{10.0, 0.585, 1e-3}}) {
    const double cp = glauert_cp(r.lambda);
    INFO("lambda " << r.lambda << ": Cp " << cp);
    CHECK(std::fabs(cp / r.cp - 1.0) < r.tol);
    CHECK(cp == Approx(glauert_cp_over_a(r.lambda)).epsilon(1e-9));
  }
  CHECK(glauert_cp(1000.0) == Approx(16.0 / 27.0).epsilon(1e-5));  // no wake-rotation loss in the limit
}

TEST_CASE("design: stations are cosine-spaced from hub to tip, airfoils blended linearly in r/R", "[design]") {
  DesignSettings s = ideal_settings(DesignMethod::schmitz);
  s.tip_radius = 5.0;
  s.hub_radius = 0.5;
  s.stations = 11;
  Polar inner = test::linear_lift_polar(0.01), outer = test::linear_lift_polar(0.02);
  for (double& cl : outer.tables[0].cl) cl *= 0.8;
  inner.name = "inner", outer.name = "outer";
  s.airfoil_r_over_R = {0.2, 0.6};
  s.airfoils = {inner, outer};
  REQUIRE(validate(s).empty());
  const Blade b = design_blade(s);
  REQUIRE(b.stations.size() == 11);
  CHECK(b.stations.front().r == 0.5);
  CHECK(b.stations.back().r == 5.0);
  CHECK(b.stations[5].r == Approx(2.75).epsilon(1e-15));  // the middle of a cosine spacing
  CHECK(b.stations[1].r - b.stations[0].r < b.stations[6].r - b.stations[5].r);
  int blended = 0;
  for (const auto& st : b.stations) {
    const double x = st.r / 5.0;
    INFO("r/R " << x);
    if (x <= 0.2) CHECK(st.airfoil == 0u);  // flat beyond the first and last positions
    else if (x >= 0.6) CHECK(st.airfoil == 1u);
    else {
      ++blended;
      REQUIRE(st.airfoil >= 2u);
      const double w = (x - 0.2) / 0.4;
      const PolarTable& t = b.airfoils[st.airfoil].tables.at(0);
      for (std::size_t i = 0; i < t.size(); i += 37) {
        CHECK(t.cl[i] == Approx((1 - w) * 2 * pi * t.alpha[i] + w * 0.8 * 2 * pi * t.alpha[i]).margin(1e-12));
        CHECK(t.cd[i] == Approx((1 - w) * 0.01 + w * 0.02).epsilon(1e-12));
      }
      // Designed with the polar it has: the chord is Schmitz's with the blend's cl at 6 deg.
      const double lr = 6.0 * x, phi = (2.0 / 3.0) * std::atan(1.0 / lr);
      const double cl = ((1 - w) + 0.8 * w) * 2 * pi * 6.0 * deg;
      CHECK(st.chord == Approx(8 * pi * st.r * (1 - std::cos(phi)) / (3 * cl)).epsilon(1e-12));
    }
  }
  CHECK(blended == 3);  // r/R 0.285, 0.411 and 0.55 lie strictly between 0.2 and 0.6
  CHECK(b.airfoils.size() == 2u + blended);
  CHECK(b.elements.source == Elements::Source::stations);
  CHECK(validate(b).empty());
}

TEST_CASE("design: Schmitz's blade solved by the steady BEM is Glauert's ideal rotor at lambda 6", "[design][glauert]") {
  const DesignSettings s = ideal_settings(DesignMethod::schmitz);
  REQUIRE(validate(s).empty());
  const Rotor rotor = make_rotor(design_blade(s));
  const double U = 2.0;
  const OperatingPoint op{U, s.tsr * U / s.tip_radius, 0.0};
  const auto el = solve_elements(rotor, Fluid{}, op, lossless());
  const auto perf = integrate(rotor, Fluid{}, op, el);
  REQUIRE(perf.converged());
  const double ideal = glauert_cp(s.tsr, s.hub_radius / s.tip_radius);
  INFO(std::setprecision(10) << "design Cp " << perf.cp << ", Glauert " << ideal);
  CHECK(std::fabs(perf.cp / ideal - 1.0) < 0.02);   // the acceptance figure
  CHECK(std::fabs(perf.cp / ideal - 1.0) < 1e-4);   // what it does: only the trapezoid rule differs
  for (std::size_t i = 0; i < el.size(); ++i) {
    const double x = s.tsr * rotor.elements[i].r / s.tip_radius;
    INFO("element " << i << " at x = " << x);
    CHECK(el[i].alpha == Approx(*s.alpha_design).margin(1e-9));  // each section at its design angle
    CHECK(el[i].a == Approx(glauert_a(x)).margin(1e-9));          // Glauert's optimum induction
    if (x >= 3.0) CHECK(el[i].a == Approx(1.0 / 3.0).margin(5e-3));
  }
}

TEST_CASE("design: Betz's blade without wake rotation extracts 16/27 of every annulus", "[design][betz]") {
  // a = 1/3 and a' = 0 everywhere: dP = 4πρU³a(1 − a)² r dr, linear in r, which the trapezoid rule
  // integrates exactly: Cp = (16/27)(1 − (r_hub/R)²), at any λ. (Betz's chord tends to 8πR/(3B cl λ) at the
  // axis, so a low λ needs a higher design cl for the chord to fit the rotor.)
  for (double tsr : {3.0, 6.0, 10.0}) {
    DesignSettings s = ideal_settings(DesignMethod::betz);
    s.tsr = tsr;
    s.alpha_design = 10.0 * deg;
    REQUIRE(validate(s).empty());
    const Rotor rotor = make_rotor(design_blade(s));
    BemOptions o = lossless();
    o.wake_rotation = false;
    const OperatingPoint op{2.0, tsr * 2.0 / s.tip_radius, 0.0};
    const auto el = solve_elements(rotor, Fluid{}, op, o);
    const auto perf = integrate(rotor, Fluid{}, op, el);
    INFO("tsr " << tsr << ": Cp " << perf.cp);
    CHECK(perf.cp == Approx(16.0 / 27.0 * (1.0 - 0.01 * 0.01)).epsilon(1e-9));
    for (const auto& e : el) {
      CHECK(e.a == Approx(1.0 / 3.0).margin(1e-9));
      CHECK(e.alpha == Approx(*s.alpha_design).margin(1e-9));
    }
  }
}

TEST_CASE("design: the best cl/cd angle of each airfoil's first table sets twist", "[design]") {
  DesignSettings s = ideal_settings(DesignMethod::schmitz);
  s.alpha_design.reset();
  Polar p = test::linear_lift_polar(0.01);
  for (std::size_t i = 0; i < p.tables[0].size(); ++i) {  // cd rises with α²: cl/cd peaks at α = 0.1 rad
    const double a = p.tables[0].alpha[i];
    p.tables[0].cd[i] = 0.01 + a * a;
  }
  s.airfoils = {p};
  REQUIRE(validate(s).empty());
  const Blade b = design_blade(s);
  // The grid's best point is 6° (0.1047 rad, the step is 1°); θ = φ − α_d with φ = (2/3) atan(R/(λ r)).
  for (const auto& st : b.stations) {
    const double phi = (2.0 / 3.0) * std::atan(1.0 / (s.tsr * st.r / s.tip_radius));
    CHECK(st.twist == Approx(phi - 6.0 * deg).margin(1e-12));
  }
}

TEST_CASE("design: validate names every bad field with its rule", "[design][errors]") {
  DesignSettings s = ideal_settings(DesignMethod::schmitz);
  s.tsr = -1.0;
  s.blades = 0;
  s.hub_radius = 2.0;
  s.stations = 2;
  s.alpha_design = 95.0 * deg;
  s.airfoil_r_over_R = {0.5, 0.4};
  s.airfoils = {test::linear_lift_polar(), test::linear_lift_polar()};
  const auto ps = validate(s);
  CHECK(wheres(ps) == std::vector<std::string>{"tsr", "blades", "hub_radius", "stations", "alpha_design", "airfoils/1"});
  CHECK_THAT(ps[0].message, Contains("(0, 100]") && Contains("got -1"));
  CHECK_THAT(ps[2].message, Contains("< the tip radius 1 m"));
  CHECK_THAT(ps[5].message, Contains("strictly increasing"));

  SECTION("no airfoil, hub at the axis") {
    DesignSettings t = ideal_settings(DesignMethod::betz);
    t.hub_radius = 0.0;
    t.airfoils.clear();
    t.airfoil_r_over_R.clear();
    CHECK(wheres(validate(t)) == std::vector<std::string>{"hub_radius", "airfoils"});
  }
  SECTION("no lift at the design angle") {
    DesignSettings t = ideal_settings(DesignMethod::schmitz);
    t.alpha_design = -2.0 * deg;
    const auto q = validate(t);
    REQUIRE(q.size() == 1);
    CHECK(q[0].where == "airfoils/0");
    CHECK_THAT(q[0].message, Contains("must be > 0"));
  }
  SECTION("a design angle beyond the polar's data") {
    DesignSettings t = ideal_settings(DesignMethod::schmitz);
    PolarTable& tab = t.airfoils[0].tables[0];
    tab.alpha = {-0.1, 0.0, 0.05};
    tab.cl = {-0.6, 0.0, 0.3};
    tab.cd = {0.01, 0.01, 0.01};
    const auto q = validate(t);
    REQUIRE(q.size() == 1);
    CHECK_THAT(q[0].message, Contains("outside its first table's range"));
  }
  SECTION("a chord wider than the rotor") {
    DesignSettings t = ideal_settings(DesignMethod::schmitz);
    t.tsr = 0.5;
    t.alpha_design = 1.0 * deg;
    const auto q = validate(t);
    REQUIRE(q.size() == 1);
    CHECK(q[0].where == "tsr");
    CHECK_THAT(q[0].message, Contains("exceeds the tip radius"));
  }
}
