// Analytic anchors of the element kernel (model.md §3).
#include <catch2/catch.hpp>
#include <cmath>

#include "hydrobem/bem/solve.hpp"
#include "../support/rotors.hpp"

using namespace hydrobem;
using test::shipped;

namespace {

// Local thrust coefficient of the momentum side of each high-induction option (model.md §3, Buhl 2005,
// Spera), written out here independently of the solver.
double momentum_ct(double a, double F, HighInduction h, double ac = 0.2) {
  switch (h) {
    case HighInduction::none: return 4.0 * F * a * (1.0 - a);
    case HighInduction::buhl:
      return a <= 0.4 ? 4.0 * F * a * (1.0 - a) : 8.0 / 9.0 + (4.0 * F - 40.0 / 9.0) * a + (50.0 / 9.0 - 4.0 * F) * a * a;
    case HighInduction::spera: return a <= ac ? 4.0 * F * a * (1.0 - a) : 4.0 * F * (ac * ac + (1.0 - 2.0 * ac) * a);
  }
  return 0.0;
}

struct Case {
  const char* rotor;
  double speed;
};

}  // namespace

TEST_CASE("blade-element thrust and torque equal momentum thrust and torque at every converged element", "[element][momentum]") {
  for (const Case c : {Case{"nrel5mw", 10.0}, Case{"rm1", 2.0}, Case{"bahaj2007", 1.73}}) {
    const auto bf = shipped(c.rotor);
    const Rotor rotor = make_rotor(bf.blade);
    const double rho = bf.fluid.density, R = rotor.disc_radius();
    for (HighInduction h : {HighInduction::buhl, HighInduction::spera, HighInduction::none}) {
      BemOptions o;
      o.high_induction = h;
      int checked = 0, high = 0;
      for (double tsr = 1.0; tsr <= 14.0; tsr += 0.5)
        for (double pitch : {-4.0, 0.0, 6.0}) {
          const OperatingPoint op{c.speed, tsr * c.speed / R, pitch * deg};
          const auto el = solve_elements(rotor, bf.fluid, op, o);
          for (std::size_t i = 0; i < el.size(); ++i) {
            const ElementState& s = el[i];
            if (s.status != ElementStatus::converged || !(s.phi > 0.0)) continue;
            const double r = rotor.elements[i].r, U = c.speed, W = op.omega;
            const double be_thrust = rotor.blades * s.normal_force;
            const double mom_thrust = 0.5 * rho * U * U * 2.0 * pi * r * momentum_ct(s.a, s.F, h);
            INFO(c.rotor << " tsr " << tsr << " pitch " << pitch << " r " << r << " a " << s.a);
            REQUIRE(be_thrust == Approx(mom_thrust).epsilon(1e-8).margin(1e-9 * rho * U * U * r));
            const double be_torque = rotor.blades * s.tangential_force * r;
            const double mom_torque = 4.0 * pi * r * r * r * rho * U * W * s.F * s.ap * (1.0 - s.a);
            REQUIRE(be_torque == Approx(mom_torque).epsilon(1e-8).margin(1e-9 * rho * U * W * r * r * r));
            ++checked;
            high += s.a > 0.4 ? 1 : 0;
          }
        }
      CHECK(checked > 300);  // not vacuous: most elements of the sweep take part
      if (h != HighInduction::none) CHECK(high > 0);  // the high-induction branch was exercised
    }
  }
}

TEST_CASE("the residual vanishes at the returned inflow angle", "[element]") {
  const auto bf = shipped("rm1");
  const Rotor rotor = make_rotor(bf.blade);
  const BemOptions o;
  for (double tsr : {2.0, 5.0, 9.0}) {
    const OperatingPoint op{2.0, tsr * 2.0 / rotor.disc_radius(), 0.0};
    const auto el = solve_elements(rotor, bf.fluid, op, o);
    for (std::size_t i = 0; i < el.size(); ++i) {
      if (el[i].status != ElementStatus::converged) continue;
      const auto in = evaluate(section(rotor, i, 0.0), axial_inflow(rotor, i, op), el[i].phi, el[i].re, o);
      REQUIRE(std::fabs(in.residual) < 1e-9);
      REQUIRE(in.a == Approx(el[i].a).margin(1e-12));
    }
  }
}

TEST_CASE("a parked rotor (Omega = 0) sees phi = 90 deg at every element and makes no power", "[element]") {
  for (const char* name : {"nrel5mw", "rm1", "bahaj2007"}) {
    const auto bf = shipped(name);
    const Rotor rotor = make_rotor(bf.blade);
    for (double pitch : {0.0, 20.0, 90.0}) {
      const OperatingPoint op{2.0, 0.0, pitch * deg};
      const auto el = solve_elements(rotor, bf.fluid, op, BemOptions{});
      for (const auto& s : el) {
        REQUIRE(s.converged());
        CHECK(s.phi == Approx(0.5 * pi).margin(1e-15));
        CHECK(s.ap == 0.0);
        CHECK(std::isfinite(s.normal_force));
      }
      const RotorPerformance p = integrate(rotor, bf.fluid, op, el);
      CHECK(p.power == 0.0);
      CHECK(p.cp == 0.0);
      CHECK(p.thrust > 0.0);  // drag still pushes the rotor downstream
    }
  }
}

TEST_CASE("Prandtl's factor falls to 0 at the tip and the hub - and is 1 when switched off", "[element]") {
  BladeSection s;
  s.blades = 3;
  s.tip_radius = 10.0;
  s.hub_radius = 1.0;
  BemOptions o;
  for (double sp : {0.05, 0.3, 1.0}) {
    double last = 1.0;
    for (double r = 9.0; r <= 10.0 + 1e-12; r += 0.05) {
      s.r = std::min(r, 10.0);
      const double F = loss_factor(s, sp, o);
      CHECK(F <= last + 1e-15);
      last = F;
    }
    CHECK(last == Approx(0.0).margin(1e-12));
    s.r = 1.0;
    CHECK(loss_factor(s, sp, o) == Approx(0.0).margin(1e-12));
    s.r = 5.0;
    o.tip_loss = o.hub_loss = false;
    CHECK(loss_factor(s, sp, o) == 1.0);
    o = BemOptions{};
  }
  // The closed form at one point: F_tip = (2/π) acos(exp(−B(R − r)/(2 r sinφ))).
  s.r = 9.5;
  o.hub_loss = false;
  CHECK(loss_factor(s, 0.2, o) == Approx(2.0 / pi * std::acos(std::exp(-3.0 * 0.5 / (2.0 * 9.5 * 0.2)))).epsilon(1e-14));
}

TEST_CASE("the high-induction branches solve their momentum equations and join continuously", "[element]") {
  for (double F : {1.0, 0.8, 0.4}) {
    for (HighInduction h : {HighInduction::buhl, HighInduction::spera}) {
      BemOptions o;
      o.high_induction = h;
      for (double k = 0.01; k < 20.0; k *= 1.1) {
        const double a = axial_induction(k, F, o);
        // Blade-element side 4Fk(1 − a)² equals the branch's momentum Ct.
        REQUIRE(4.0 * F * k * (1.0 - a) * (1.0 - a) == Approx(momentum_ct(a, F, h)).epsilon(1e-10));
      }
      const double k_switch = h == HighInduction::buhl ? 2.0 / 3.0 : 0.2 / 0.8;
      CHECK(axial_induction(k_switch * (1 - 1e-9), F, o) == Approx(axial_induction(k_switch * (1 + 1e-9), F, o)).margin(1e-6));
    }
  }
}

TEST_CASE("classical limits: no losses - no drag - linear lift", "[element][classical]") {
  // A Betz–Glauert blade without wake rotation: a = 1/3 everywhere, local power coefficient 16/27.
  const double lambda = 7.0, R = 5.0, hub = 0.5, cl_design = 1.0, U = 2.0;
  const int B = 3, n = 60;
  Blade blade;
  blade.blades = B;
  blade.tip_radius = R;
  blade.hub_radius = hub;
  blade.airfoils = {test::linear_lift_polar(0.0)};
  for (int i = 0; i < n; ++i) {
    const double r = hub + (R - hub) * (i + 0.5) / n;
    const double phi = std::atan(2.0 / (3.0 * lambda * r / R));
    const double chord = 4.0 * pi * r * std::sin(phi) * std::sin(phi) / (B * cl_design * std::cos(phi));
    blade.stations.push_back({r, chord, phi - cl_design / (2.0 * pi), 0});
  }
  REQUIRE(validate(blade).empty());
  const Rotor rotor = make_rotor(blade);
  BemOptions o;
  o.tip_loss = o.hub_loss = o.wake_rotation = false;
  o.high_induction = HighInduction::none;
  const Fluid water;
  const OperatingPoint op{U, lambda * U / R, 0.0};
  const auto el = solve_elements(rotor, water, op, o);
  for (const auto& s : el) {
    REQUIRE(s.converged());
    CHECK(s.a == Approx(1.0 / 3.0).margin(1e-10));
    CHECK(s.ap == 0.0);
    CHECK(s.cl == Approx(cl_design).margin(1e-9));
  }
  // Cp: 16/27 per annulus, integrated with the same trapezoid rule (zero at hub and tip), by hand here.
  std::vector<double> r{hub}, f{0.0};
  for (const auto& e : rotor.elements) r.push_back(e.r), f.push_back(16.0 / 27.0 * 2.0 * r.back() / (R * R));
  r.push_back(R), f.push_back(0.0);
  double cp = 0.0;
  for (std::size_t i = 0; i + 1 < r.size(); ++i) cp += 0.5 * (f[i] + f[i + 1]) * (r[i + 1] - r[i]);
  const RotorPerformance p = integrate(rotor, water, op, el);
  CHECK(p.cp == Approx(cp).epsilon(1e-9));
  CHECK(p.cp < 16.0 / 27.0 * (1.0 - hub * hub / (R * R)));
  CHECK(p.cp > 0.97 * 16.0 / 27.0 * (1.0 - hub * hub / (R * R)));  // the end intervals miss about 2 %

  // With wake rotation on, momentum requires a(1 − a) = a'(1 + a') λr² at every element (no drag).
  o.wake_rotation = true;
  const auto el2 = solve_elements(rotor, water, op, o);
  for (std::size_t i = 0; i < el2.size(); ++i) {
    const double lr = op.omega * rotor.elements[i].r / U;
    REQUIRE(el2[i].converged());
    CHECK(el2[i].a * (1.0 - el2[i].a) == Approx(el2[i].ap * (1.0 + el2[i].ap) * lr * lr).epsilon(1e-9));
    CHECK(el2[i].ap > 0.0);
  }
}

TEST_CASE("the solver agrees with a classical fixed-point BEM iteration on a lightly loaded element", "[element]") {
  // Independent method: iterate a, a' with the textbook update until it settles (Hansen ch. 6).
  const auto bf = shipped("nrel5mw");
  const Rotor rotor = make_rotor(bf.blade);
  BemOptions o;
  const double U = 10.0, tsr = 7.0;
  const OperatingPoint op{U, tsr * U / rotor.disc_radius(), 0.0};
  const auto el = solve_elements(rotor, bf.fluid, op, o);
  for (std::size_t i = 5; i < 15; ++i) {
    const BladeSection s = section(rotor, i, 0.0);
    const double vy = op.omega * s.r;
    double a = 0.3, ap = 0.0;
    for (int it = 0; it < 2000; ++it) {
      const double phi = std::atan2(U * (1 - a), vy * (1 + ap));
      double cl, cd;
      s.polar->lift_drag(phi - s.theta, 0.0, cl, cd);
      const double cn = cl * std::cos(phi) + cd * std::sin(phi), ct = cl * std::sin(phi) - cd * std::cos(phi);
      const double F = loss_factor(s, std::sin(phi), o);
      const double sig = s.blades * s.chord / (2 * pi * s.r);
      const double k = sig * cn / (4 * F * std::sin(phi) * std::sin(phi)), kp = sig * ct / (4 * F * std::sin(phi) * std::cos(phi));
      a = 0.7 * a + 0.3 * (k / (1 + k));
      ap = 0.7 * ap + 0.3 * (kp / (1 - kp));
    }
    INFO("element " << i << " a " << el[i].a);
    REQUIRE(el[i].a < 0.4);  // momentum region: both methods use a = k/(1 + k)
    CHECK(el[i].a == Approx(a).margin(1e-8));
    CHECK(el[i].ap == Approx(ap).margin(1e-8));
  }
}

TEST_CASE("Cp stays below the Betz limit on every shipped rotor", "[element][betz]") {
  for (const Case c : {Case{"nrel5mw", 10.0}, Case{"rm1", 2.0}, Case{"bahaj2007", 1.73}}) {
    const auto bf = shipped(c.rotor);
    const Rotor rotor = make_rotor(bf.blade);
    double best = 0.0;
    for (double tsr = 0.5; tsr <= 16.0; tsr += 0.25)
      for (double pitch = -6.0; pitch <= 12.0; pitch += 2.0) {
        const auto p = solve(rotor, bf.fluid, {c.speed, tsr * c.speed / rotor.disc_radius(), pitch * deg}, BemOptions{});
        REQUIRE(p.cp < 16.0 / 27.0);
        best = std::max(best, p.cp);
      }
    CHECK(best > 0.3);  // the sweep reached the rotor's working range
  }
}

TEST_CASE("element_loads reproduces the solved loads from the solved inductions", "[element]") {
  const auto bf = shipped("rm1");
  const Rotor rotor = make_rotor(bf.blade);
  const OperatingPoint op{2.0, 6.0 * 2.0 / 10.0, 0.0};
  const auto el = solve_elements(rotor, bf.fluid, op, BemOptions{});
  for (std::size_t i = 1; i + 1 < el.size(); ++i) {
    const auto s = element_loads(section(rotor, i, 0.0), axial_inflow(rotor, i, op), el[i].a, el[i].ap, bf.fluid);
    CHECK(s.phi == Approx(el[i].phi).margin(1e-9));
    CHECK(s.normal_force == Approx(el[i].normal_force).epsilon(1e-8));
    CHECK(s.tangential_force == Approx(el[i].tangential_force).epsilon(1e-7).margin(1e-6));
  }
}
