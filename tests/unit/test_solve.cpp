// Rotor-level assembly: span integration, coefficients, coning, element interpolation (model.md §1–§3).
#include <catch2/catch.hpp>
#include <cmath>

#include "hydrobem/bem/integrate.hpp"
#include "hydrobem/bem/solve.hpp"
#include "../support/rotors.hpp"

using namespace hydrobem;
using test::shipped;

TEST_CASE("span integration is the trapezoid rule over (hub - elements - tip) with zero ends", "[solve]") {
  Rotor rotor;
  rotor.hub_radius = 1.0;
  rotor.tip_radius = 5.0;
  for (double r : {1.5, 2.0, 4.0}) rotor.elements.push_back({r, 1.0, 0.0, {}});
  // f = 2 at every element: trapezoids 0.5·2·0.5 + 2·0.5 + 2·2 + 0.5·2·1 = 6.5
  CHECK(span_integral(rotor, [](std::size_t) { return 2.0; }) == Approx(6.5).epsilon(1e-15));
  // f = r: 0.5·1.5·0.5 + 0.5·3.5·0.5 + 0.5·6·2 + 0.5·4·1 = 9.25
  CHECK(span_integral(rotor, [&](std::size_t i) { return rotor.elements[i].r; }) == Approx(9.25).epsilon(1e-15));
}

TEST_CASE("coefficients follow model.md §1: Cp = λ Cq - P = QΩ", "[solve]") {
  const auto bf = shipped("rm1");
  const Rotor rotor = make_rotor(bf.blade);
  for (double tsr : {3.0, 6.0, 9.0}) {
    const OperatingPoint op{1.7, tsr * 1.7 / 10.0, 2.0 * deg};
    const auto p = solve(rotor, bf.fluid, op, BemOptions{});
    const double q = 0.5 * 1025.0 * pi * 100.0 * 1.7 * 1.7;
    CHECK(p.tsr == Approx(tsr).epsilon(1e-14));
    CHECK(p.power == Approx(p.torque * op.omega).epsilon(1e-14));
    CHECK(p.ct == Approx(p.thrust / q).epsilon(1e-14));
    CHECK(p.cq == Approx(p.torque / (q * 10.0)).epsilon(1e-14));
    CHECK(p.cp == Approx(p.tsr * p.cq).epsilon(1e-12));
  }
}

TEST_CASE("a coned rotor equals the unconed one at U cos(precone) and Omega cos(precone)", "[solve]") {
  auto bf = shipped("nrel5mw");
  const Rotor flat = make_rotor(bf.blade);
  const double cone = 5.0 * deg, c = std::cos(cone);
  bf.blade.precone = cone;
  const Rotor coned = make_rotor(bf.blade);
  for (double tsr : {4.0, 7.5, 10.0}) {
    const double U = 10.0, omega = tsr * U / flat.tip_radius;
    const auto pc = solve(coned, bf.fluid, {U, omega, 0.0}, BemOptions{});
    const auto el = solve_elements(flat, bf.fluid, {U * c, omega * c, 0.0}, BemOptions{});
    const auto pf = integrate(flat, bf.fluid, {U * c, omega * c, 0.0}, el);
    // Loads act normal to the coned blade: thrust gains cos Λ, torque's lever arm is r cos Λ.
    CHECK(pc.thrust == Approx(pf.thrust * c).epsilon(1e-10));
    CHECK(pc.torque == Approx(pf.torque * c).epsilon(1e-10));
    CHECK(pc.power == Approx(pc.torque * omega).epsilon(1e-14));
  }
}

TEST_CASE("elements interpolate chord and twist linearly between stations and refine toward a limit", "[solve]") {
  auto bf = shipped("rm1");
  bf.blade.elements = ElementSpec{40, Spacing::uniform};
  const Rotor rotor = make_rotor(bf.blade);
  REQUIRE(rotor.elements.size() == 40);
  const auto& st = bf.blade.stations;
  for (const auto& e : rotor.elements) {
    std::size_t j = 0;
    while (st[j + 1].r < e.r) ++j;
    const double t = (e.r - st[j].r) / (st[j + 1].r - st[j].r);
    CHECK(e.chord == Approx(st[j].chord + t * (st[j + 1].chord - st[j].chord)).epsilon(1e-12));
    CHECK(e.twist == Approx(st[j].twist + t * (st[j + 1].twist - st[j].twist)).margin(1e-12));
  }
  CHECK(rotor.elements.front().r == Approx(1.0 + 9.0 / 80.0).epsilon(1e-14));  // annulus centres

  // Cp converges as elements are added (cosine spacing); the successive changes shrink.
  double prev = 0.0, prev_change = 1.0;
  for (int n : {25, 50, 100, 200}) {
    bf.blade.elements = ElementSpec{n, Spacing::cosine};
    const Rotor r = make_rotor(bf.blade);
    const double cp = solve(r, bf.fluid, {2.0, 6.0 * 2.0 / 10.0, 0.0}, BemOptions{}).cp;
    if (prev > 0.0) {
      const double change = std::fabs(cp - prev);
      CHECK(change < prev_change);
      prev_change = change;
    }
    prev = cp;
  }
  CHECK(prev_change < 2e-3);
}

TEST_CASE("stations used as elements give each element its own airfoil", "[solve]") {
  const auto bf = shipped("nrel5mw");
  const Rotor rotor = make_rotor(bf.blade);
  REQUIRE(rotor.elements.size() == bf.blade.stations.size());
  for (std::size_t i = 0; i < rotor.elements.size(); ++i) {
    const auto& polar = bf.blade.airfoils[bf.blade.stations[i].airfoil];
    const ElementPolar own = ElementPolar::from(polar);
    for (double a : {-0.3, 0.0, 0.1, 0.25}) CHECK(rotor.elements[i].polar.lookup(a, 1e6).cl == own.lookup(a, 1e6).cl);
  }
}

TEST_CASE("no flow and no rotation give zero loads without NaN", "[solve]") {
  const auto bf = shipped("bahaj2007");
  const Rotor rotor = make_rotor(bf.blade);
  const auto el = solve_elements(rotor, bf.fluid, {0.0, 0.0, 0.0}, BemOptions{});
  for (const auto& s : el) {
    CHECK(s.status == ElementStatus::no_flow);
    CHECK(s.normal_force == 0.0);
    CHECK(s.tangential_force == 0.0);
  }
  // Spinning in still water: φ = 0, finite drag torque (negative), no induction.
  const auto el2 = solve_elements(rotor, bf.fluid, {0.0, 10.0, 0.0}, BemOptions{});
  for (std::size_t i = 1; i + 1 < el2.size(); ++i) {
    CHECK(el2[i].phi == 0.0);
    CHECK(std::isfinite(el2[i].tangential_force));
  }
}
