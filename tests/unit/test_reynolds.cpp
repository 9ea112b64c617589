// The Reynolds number of the polar lookup (model.md §3): undisturbed relative speed (CCBlade's default) or
// the induced W (AeroDyn's), the latter a fixed point W(Re)·c/ν = Re.
#include <catch2/catch.hpp>
#include <cmath>

#include "hydrobem/bem/solve.hpp"
#include "../support/rotors.hpp"

using namespace hydrobem;
using test::shipped;

namespace {
BemOptions induced() {
  BemOptions o;
  o.reynolds = ReynoldsBasis::induced;
  return o;
}
}  // namespace

TEST_CASE("induced Reynolds numbers are the fixed point Re = W c / nu at every converged element", "[element][reynolds]") {
  const auto bf = shipped("rm1");  // 7 Re tables per airfoil: Re matters
  const Rotor rotor = make_rotor(bf.blade);
  const double U = 2.0, R = rotor.disc_radius(), nu = bf.fluid.kinematic_viscosity;
  int checked = 0, moved = 0;
  for (double tsr = 2.0; tsr <= 12.0; tsr += 1.0) {
    const OperatingPoint op{U, tsr * U / R, 0.0};
    const auto el = solve_elements(rotor, bf.fluid, op, induced());
    const auto und = solve_elements(rotor, bf.fluid, op, BemOptions{});
    for (std::size_t i = 0; i < el.size(); ++i) {
      if (el[i].status != ElementStatus::converged) continue;
      const double w = std::hypot(U * (1.0 - el[i].a), op.omega * rotor.elements[i].r * (1.0 + el[i].ap));
      REQUIRE(el[i].re == Approx(w * rotor.elements[i].chord / nu).epsilon(1e-9));
      const double w0 = std::hypot(U, op.omega * rotor.elements[i].r);
      REQUIRE(und[i].re == Approx(w0 * rotor.elements[i].chord / nu).epsilon(1e-14));
      ++checked;
      moved += std::fabs(el[i].re / und[i].re - 1.0) > 1e-3 ? 1 : 0;
    }
  }
  CHECK(checked > 250);
  CHECK(moved > 100);  // not vacuous: the induced speed differs from the undisturbed one
}

TEST_CASE("with induced Re, blade-element thrust still equals momentum thrust", "[element][reynolds][momentum]") {
  const auto bf = shipped("rm1");
  const Rotor rotor = make_rotor(bf.blade);
  const double U = 2.0, R = rotor.disc_radius(), rho = bf.fluid.density;
  for (double tsr : {4.0, 8.0, 11.0}) {
    const OperatingPoint op{U, tsr * U / R, 0.0};
    const auto el = solve_elements(rotor, bf.fluid, op, induced());
    for (std::size_t i = 0; i < el.size(); ++i) {
      const ElementState& s = el[i];
      if (s.status != ElementStatus::converged || s.a > 0.4) continue;  // momentum Ct = 4Fa(1-a) below Buhl's switch
      const double r = rotor.elements[i].r;
      const double be = rotor.blades * s.normal_force, mom = 0.5 * rho * U * U * 2.0 * pi * r * 4.0 * s.F * s.a * (1.0 - s.a);
      REQUIRE(be == Approx(mom).epsilon(1e-8).margin(1e-9 * rho * U * U * r));
    }
  }
}

TEST_CASE("a polar without Re dependence gives identical results on either basis", "[element][reynolds]") {
  const auto bf = shipped("nrel5mw");  // one table per airfoil
  const Rotor rotor = make_rotor(bf.blade);
  const double U = 10.0, R = rotor.disc_radius();
  for (double tsr : {3.0, 7.0, 11.0}) {
    const OperatingPoint op{U, tsr * U / R, 0.0};
    const auto a = solve(rotor, bf.fluid, op, BemOptions{});
    const auto b = solve(rotor, bf.fluid, op, induced());
    CHECK(a.cp == b.cp);
    CHECK(a.ct == b.ct);
  }
}

TEST_CASE("induced Re moves RM1's inboard drag toward OpenFAST AeroDyn's", "[element][reynolds][aerodyn]") {
  // Issue 11's side-by-side run of AeroDyn (induced-speed Re) on RM1 at 2 m/s, TSR 10: cd = 0.335 at
  // r = 1.15 m where hydrobem's undisturbed-speed Re gave 0.356. The rest of the gap is the Re interpolation
  // (hydrobem: linear in Re between RM1's 2-14 million tables).
  const auto bf = shipped("rm1");
  const Rotor rotor = make_rotor(bf.blade);
  const double U = 2.0, R = rotor.disc_radius(), aerodyn_cd = 0.335;
  std::size_t i = 0;
  while (std::fabs(rotor.elements[i].r - 1.15) > 1e-9) ++i;
  const OperatingPoint op{U, 10.0 * U / R, 0.0};
  const double cd_und = solve_elements(rotor, bf.fluid, op, BemOptions{})[i].cd;
  const double cd_ind = solve_elements(rotor, bf.fluid, op, induced())[i].cd;
  CHECK(cd_und == Approx(0.356).margin(1e-3));
  CHECK(std::fabs(cd_ind - aerodyn_cd) < 0.5 * std::fabs(cd_und - aerodyn_cd));
}
