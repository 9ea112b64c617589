// Discretisation of the span integral (model.md §3): the observed order of convergence as elements
// are refined, against the theory of the trapezoidal rule, and the estimate behind the CLI's warning.
#include <catch2/catch.hpp>
#include <cmath>

#include "hydrobem/bem/discretisation.hpp"
#include "hydrobem/bem/solve.hpp"
#include "../support/rotors.hpp"

using namespace hydrobem;
using test::shipped;

TEST_CASE("the refined set of the estimate is 4x the stations - within [40, 1000]", "[discretisation]") {
  CHECK(refined_elements(2).count == 40);
  CHECK(refined_elements(9).count == 40);
  CHECK(refined_elements(17).count == 68);
  CHECK(refined_elements(250).count == 1000);
  CHECK(refined_elements(400).count == 1000);
  CHECK(refined_elements(9).spacing == Spacing::cosine);
}

TEST_CASE("the estimate compares the stations with 40 cosine-spaced elements at the stations' best TSR", "[discretisation]") {
  auto bf = shipped("bahaj2007");
  bf.blade.elements = Elements();  // as if the file said nothing
  const DiscretisationEstimate e = estimate_discretisation(bf.blade, bf.fluid, BemOptions{}, 1.73);
  CHECK(e.stations == 9);
  CHECK(e.refined.count == 40);
  // Independently: the stations' Cp over the same sweep, its maximum, and 40 elements there.
  Blade stations = bf.blade, forty = bf.blade;
  stations.elements = Elements::stations();
  forty.elements = ElementSpec{40, Spacing::cosine};
  const Rotor rs = make_rotor(stations), rf = make_rotor(forty);
  const auto at = [&](const Rotor& r, double tsr) { return solve(r, bf.fluid, {1.73, tsr * 1.73 / 0.4, 0.0}, BemOptions{}); };
  double best = -1.0, tsr = 0.0;
  for (double x = 0.5; x <= 15.0; x += 0.5)
    if (at(rs, x).cp > best) best = at(rs, x).cp, tsr = x;
  CHECK(e.tsr == tsr);
  CHECK(e.cp == best);
  CHECK(e.cp_refined == at(rf, tsr).cp);
  CHECK(e.ct_refined == at(rf, tsr).ct);
  // 9 stations, the outer one at the tip with no load, lose several per cent of Cp (0.437 against 0.463).
  CHECK(e.cp_change() == Approx((at(rf, tsr).cp - best) / at(rf, tsr).cp).epsilon(1e-12));
  CHECK(e.cp_change() > 0.03);
  CHECK(e.change() > discretisation_tolerance);
}

TEST_CASE("the estimate falls like 1/N as stations are added (Buhl's finite tip load)", "[discretisation]") {
  // The Bahaj blade resampled at 161 stations, chord and twist linear between the published ones. With
  // stations at hub and tip (F = 0, no load) and Buhl's correction keeping the load finite up to the tip,
  // the stations' trapezoid errs at order 1 (see the order tests below): 161/9 times finer, about
  // 161/9 times smaller.
  const auto bf = shipped("bahaj2007");
  const Blade& b = bf.blade;
  Blade fine = b, coarse = b;
  fine.stations.clear();
  fine.elements = coarse.elements = Elements();
  for (int i = 0; i <= 160; ++i) {
    const double r = b.hub_radius + (b.tip_radius - b.hub_radius) * i / 160.0;
    std::size_t k = 0;
    while (k + 2 < b.stations.size() && b.stations[k + 1].r < r) ++k;
    const Station& s0 = b.stations[k];
    const Station& s1 = b.stations[k + 1];
    const double t = (r - s0.r) / (s1.r - s0.r);
    fine.stations.push_back({r, s0.chord + t * (s1.chord - s0.chord), s0.twist + t * (s1.twist - s0.twist), 0});
  }
  const DiscretisationEstimate e9 = estimate_discretisation(coarse, bf.fluid, BemOptions{}, 1.73);
  const DiscretisationEstimate e161 = estimate_discretisation(fine, bf.fluid, BemOptions{}, 1.73);
  CHECK(e161.stations == 161);
  CHECK(e161.refined.count == 644);
  INFO("9 stations: " << e9.change() << ", 161 stations: " << e161.change());
  CHECK(e161.change() > 0.0);
  CHECK(e161.change() < 1.2 * e9.change() * 9.0 / 161.0);
  CHECK(e161.change() > 0.5 * e9.change() * 9.0 / 161.0);
}

namespace {

// A blade built element by element from closed forms (no station interpolation, so the integrand is
// smooth): R = 1, hub 0.2, 3 blades, twist for α ≈ 5° at TSR 6, cl = 2πα, cd = 0.01. `vanishing`: chord
// 0.15 sin(π s) with s = (r − h)/(R − h), so the loads vanish linearly at hub and tip; else a linear
// taper 0.12 → 0.06 whose loads do not vanish there.
Rotor analytic_rotor(int n, Spacing spacing, bool vanishing) {
  const double h = 0.2, R = 1.0;
  Rotor rotor;
  rotor.blades = 3;
  rotor.hub_radius = h;
  rotor.tip_radius = R;
  const ElementPolar polar = ElementPolar::from(test::linear_lift_polar(0.01));
  for (double r : element_radii(h, R, ElementSpec{n, spacing})) {
    const double s = (r - h) / (R - h);
    const double chord = vanishing ? 0.15 * std::sin(pi * s) : 0.12 - 0.06 * s;
    rotor.elements.push_back({r, chord, std::atan(2.0 / (3.0 * 6.0 * r)) - 5.0 * deg, polar});
  }
  return rotor;
}

struct Orders {
  double cp, ct;
};

// Richardson's observed order p = log2(|e_N − e_2N| / |e_2N − e_4N|) of Cp and Ct at TSR 6.
Orders observed_order(int n, Spacing spacing, bool vanishing, const BemOptions& options) {
  double cp[3], ct[3];
  for (int k = 0; k < 3; ++k) {
    const auto p = solve(analytic_rotor(n << k, spacing, vanishing), Fluid{}, {2.0, 12.0, 0.0}, options);
    REQUIRE(p.converged());
    cp[k] = p.cp, ct[k] = p.ct;
  }
  return {std::log2(std::fabs(cp[0] - cp[1]) / std::fabs(cp[1] - cp[2])),
          std::log2(std::fabs(ct[0] - ct[1]) / std::fabs(ct[1] - ct[2]))};
}

}  // namespace

// Theory. Elements sit at annulus centres r_i = h + (i + ½)Δ (uniform) and the rule is the trapezoid
// over [h, r_0 … r_N−1, R] with zero load at h and R (model.md §3). Between centres the composite
// trapezoid errs by O(Δ²) for a smooth load f. In each end piece of length Δ/2 the rule gives
// ½f(r_0)Δ/2: if f vanishes linearly there this matches ∫f to O(Δ³), but if f(h) ≠ 0 it misses
// f(h)Δ/4, an O(1/N) error. Cosine spacing r = h + (R − h)(1 − cos πu)/2 leaves end gaps of O(1/N²)
// and is a trapezoid rule in the smooth variable u: order 2 in both cases. Prandtl's F behaves like
// √(R − r) at the tip (√(r − h) at the hub): a uniform trapezoid loses O(Δ^1.5) on a √ end, while
// under the cosine map √(R − r) ∝ cos(πu/2) is smooth again: order 2.
TEST_CASE("span integral: order 2 for loads that vanish at hub and tip - uniform and cosine", "[discretisation][order]") {
  BemOptions o;
  o.tip_loss = o.hub_loss = false;
  for (Spacing s : {Spacing::uniform, Spacing::cosine}) {
    const Orders p = observed_order(80, s, true, o);
    INFO((s == Spacing::uniform ? "uniform" : "cosine") << ": p(Cp) = " << p.cp << ", p(Ct) = " << p.ct);
    CHECK(p.cp > 1.9);
    CHECK(p.cp < 2.1);
    CHECK(p.ct > 1.9);
    CHECK(p.ct < 2.1);
  }
}

TEST_CASE("span integral: order 1 uniform and 2 cosine when the loads do not vanish at the ends", "[discretisation][order]") {
  BemOptions o;
  o.tip_loss = o.hub_loss = false;
  const Orders u = observed_order(80, Spacing::uniform, false, o);
  const Orders c = observed_order(80, Spacing::cosine, false, o);
  INFO("uniform p(Cp) = " << u.cp << ", p(Ct) = " << u.ct << "; cosine " << c.cp << ", " << c.ct);
  CHECK(u.cp == Approx(1.0).margin(0.1));
  CHECK(u.ct == Approx(1.0).margin(0.1));
  CHECK(c.cp == Approx(2.0).margin(0.1));
  CHECK(c.ct == Approx(2.0).margin(0.1));
}

// With tip and hub loss and no high-induction correction, a = k/(1 + k) → 1 as F → 0 and the normal load
// falls like F ∝ √(R − r): Ct converges at order 1.5 uniform (the torque's end terms change sign between
// N = 160 and 640, so its observed order is not meaningful there). Buhl's correction keeps a and the
// loads finite as F → 0 (its Ct(a, F = 0) = 8/9 − 40a/9 + 50a²/9 > 0), so the zero-load end again costs
// O(1/N): between 1 and 1.5 uniform, nearer 1 for the thrust. Cosine spacing is order 2 throughout.
TEST_CASE("span integral with Prandtl's losses: order about 1.5 or lower uniform - 2 cosine", "[discretisation][order]") {
  BemOptions none;
  none.high_induction = HighInduction::none;
  const Orders sqrt_end = observed_order(320, Spacing::uniform, false, none);
  INFO("no high-induction correction, uniform: p(Ct) = " << sqrt_end.ct);
  CHECK(sqrt_end.ct == Approx(1.5).margin(0.1));

  const BemOptions buhl;
  const Orders u = observed_order(80, Spacing::uniform, false, buhl);
  const Orders c = observed_order(80, Spacing::cosine, false, buhl);
  INFO("Buhl, uniform p(Cp) = " << u.cp << ", p(Ct) = " << u.ct << "; cosine " << c.cp << ", " << c.ct);
  CHECK(u.cp > 1.0);
  CHECK(u.cp < 1.6);
  CHECK(u.ct > 0.9);
  CHECK(u.ct < 1.3);
  CHECK(c.cp == Approx(2.0).margin(0.1));
  CHECK(c.ct == Approx(2.0).margin(0.1));
  const Orders c_none = observed_order(80, Spacing::cosine, false, none);
  CHECK(c_none.cp == Approx(2.0).margin(0.1));
  CHECK(c_none.ct == Approx(2.0).margin(0.1));
}
