// Vertical current profiles (model.md §8) and their effect on the rotor's power (§6).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "hydrobem/bem/solve.hpp"
#include "hydrobem/inflow/current.hpp"
#include "../support/rotors.hpp"

using namespace hydrobem;
using test::shipped;

namespace {

// RM1's site: hub 20 m below the surface in 50 m of water, so the hub is H = 30 m above the seabed and the
// free surface is 20 m above the hub.
Site rm1_site() { return Site{20.0, 50.0}; }
constexpr double H = 30.0, to_surface = 20.0;

CurrentProfile power_law(double exponent) {
  CurrentProfile p;
  p.kind = ProfileKind::power_law;
  p.exponent = exponent;
  return p;
}

CurrentProfile logarithmic(double z0) {
  CurrentProfile p;
  p.kind = ProfileKind::logarithmic;
  p.roughness_length = z0;
  return p;
}

CurrentProfile table(std::vector<double> z, std::vector<double> u) {
  CurrentProfile p;
  p.kind = ProfileKind::table;
  p.height = std::move(z);
  p.speed = std::move(u);
  return p;
}

}  // namespace

TEST_CASE("power-law profile follows U proportional to the height above the seabed to the power 1 over alpha",
          "[current]") {
  const Site site = rm1_site();
  for (double alpha : {7.0, 4.0, 10.0}) {
    INFO("alpha " << alpha);
    const CurrentProfile p = power_law(alpha);
    REQUIRE(profile_problems(p, site).empty());
    for (double z : {-29.9, -25.0, -10.0, -3.0, 0.5, 4.0, 10.0, 19.9}) {
      INFO("z " << z);
      CHECK(speed_ratio(p, site, z) == Approx(std::pow((H + z) / H, 1.0 / alpha)).epsilon(1e-14));
    }
    CHECK(speed_ratio(p, site, 0.0) == 1.0);
    // At and below the seabed (z ≤ −H) the water does not move.
    for (double z : {-H, -30.5, -100.0}) CHECK(speed_ratio(p, site, z) == 0.0);
    // Above the free surface the surface value holds.
    const double surface = std::pow((H + to_surface) / H, 1.0 / alpha);
    for (double z : {to_surface, 25.0, 1000.0}) CHECK(speed_ratio(p, site, z) == Approx(surface).epsilon(1e-14));
  }
  // Exponent → ∞ is uniform flow: (h/H)^(1e-9) = 1 + 1e-9 ln(h/H) + …, and |ln(h/H)| ≤ ln 300 ≈ 5.7 for
  // heights 0.1 m … 50 m above the bed, so the ratio is within 6e-9 of 1.
  const CurrentProfile flat = power_law(1e9), uniform{};
  for (double z : {-29.9, -15.0, 0.0, 7.0, 19.9, 30.0}) {
    INFO("z " << z);
    CHECK(std::fabs(speed_ratio(flat, site, z) - speed_ratio(uniform, site, z)) < 1e-8);
    CHECK(speed_ratio(uniform, site, z) == 1.0);
  }
}

TEST_CASE("logarithmic profile follows the law of the wall", "[current]") {
  const Site site = rm1_site();
  for (double z0 : {0.05, 0.002, 1.0}) {
    INFO("z0 " << z0);
    const CurrentProfile p = logarithmic(z0);
    REQUIRE(profile_problems(p, site).empty());
    for (double z : {-29.0, -20.0, -10.0, -1.0, 0.0, 3.0, 10.0, 19.5}) {
      INFO("z " << z);
      CHECK(speed_ratio(p, site, z) == Approx(std::log((H + z) / z0) / std::log(H / z0)).epsilon(1e-14));
    }
    CHECK(speed_ratio(p, site, 0.0) == Approx(1.0).epsilon(1e-15));
    // No flow within the roughness height (the log would be ≤ 0) and below the bed.
    CHECK(speed_ratio(p, site, -H + 0.5 * z0) == 0.0);
    CHECK(speed_ratio(p, site, -H - 1.0) == 0.0);
    const double surface = std::log((H + to_surface) / z0) / std::log(H / z0);
    CHECK(speed_ratio(p, site, 30.0) == Approx(surface).epsilon(1e-14));
  }
}

TEST_CASE("table profile interpolates linearly in height and is normalised at the hub", "[current]") {
  const Site site = rm1_site();
  // Heights above the seabed; the hub is at 30 m.
  const CurrentProfile p = table({0.0, 10.0, 30.0, 45.0}, {0.0, 1.0, 2.0, 2.3});
  REQUIRE(profile_problems(p, site).empty());
  CHECK(speed_ratio(p, site, 0.0) == Approx(1.0).epsilon(1e-15));
  CHECK(speed_ratio(p, site, -10.0) == Approx(1.5 / 2.0).epsilon(1e-14));              // 20 m: halfway 1 → 2
  CHECK(speed_ratio(p, site, -25.0) == Approx(0.5 / 2.0).epsilon(1e-14));              // 5 m: halfway 0 → 1
  CHECK(speed_ratio(p, site, 10.0) == Approx((2.0 + 0.3 * 10.0 / 15.0) / 2.0).epsilon(1e-14));  // 40 m
  CHECK(speed_ratio(p, site, 15.0) == Approx(2.3 / 2.0).epsilon(1e-14));               // last row
  CHECK(speed_ratio(p, site, 18.0) == Approx(2.3 / 2.0).epsilon(1e-14));               // beyond: clamped
  CHECK(speed_ratio(p, site, -30.0) == 0.0);                                            // seabed
  // Only the shape counts: scaling the speeds changes nothing.
  const CurrentProfile scaled = table({0.0, 10.0, 30.0, 45.0}, {0.0, 3.0, 6.0, 6.9});
  for (double z : {-25.0, -10.0, 0.0, 10.0, 17.0}) CHECK(speed_ratio(scaled, site, z) == Approx(speed_ratio(p, site, z)).epsilon(1e-14));
  // A table that does not start at the bed is clamped at its first row above the bed.
  const CurrentProfile high = table({10.0, 50.0}, {1.0, 3.0});
  REQUIRE(profile_problems(high, site).empty());
  CHECK(speed_ratio(high, site, -25.0) == Approx(1.0 / 2.0).epsilon(1e-14));  // 5 m: clamped at 1.0, hub 2.0
}

TEST_CASE("profile problems are reported for missing depths and bad parameters", "[current]") {
  const Site site = rm1_site();
  // Valid profiles have no problems; uniform flow needs no site at all.
  CHECK(profile_problems(CurrentProfile{}, Site{}).empty());
  CHECK(profile_problems(power_law(7.0), site).empty());
  CHECK(profile_problems(logarithmic(0.05), site).empty());
  CHECK(profile_problems(logarithmic(29.9), site).empty());
  CHECK(profile_problems(table({0.0, 50.0}, {0.0, 1.0}), site).empty());

  // Missing depths.
  CHECK(profile_problems(power_law(7.0), Site{}).size() == 1);
  CHECK(profile_problems(power_law(7.0), Site{20.0, std::nullopt}).size() == 1);
  CHECK(profile_problems(logarithmic(0.05), Site{std::nullopt, 50.0}).size() == 1);
  CHECK(profile_problems(table({0.0, 50.0}, {0.0, 1.0}), Site{}).size() == 1);
  // Hub at or below the seabed.
  CHECK(profile_problems(power_law(7.0), Site{25.0, 20.0}).size() == 1);
  CHECK(profile_problems(power_law(7.0), Site{20.0, 20.0}).size() == 1);
  // Bad power-law exponent.
  for (double e : {0.0, -7.0, std::nan("")}) {
    INFO("exponent " << e);
    CHECK(profile_problems(power_law(e), site).size() == 1);
  }
  // Bad roughness: must lie in (0, hub height above the bed = 30 m).
  for (double z0 : {0.0, -0.1, 30.0, 45.0, std::nan("")}) {
    INFO("z0 " << z0);
    CHECK(profile_problems(logarithmic(z0), site).size() == 1);
  }
  // Tables: heights not strictly increasing, too few or mismatched rows, bad speeds, no flow at the hub.
  CHECK_FALSE(profile_problems(table({0.0, 10.0, 10.0, 40.0}, {0.0, 1.0, 1.0, 2.0}), site).empty());
  CHECK_FALSE(profile_problems(table({0.0, 20.0, 10.0, 40.0}, {0.0, 1.0, 1.0, 2.0}), site).empty());
  CHECK_FALSE(profile_problems(table({40.0, 10.0}, {1.0, 1.0}), site).empty());
  CHECK_FALSE(profile_problems(table({10.0}, {1.0}), site).empty());
  CHECK_FALSE(profile_problems(table({0.0, 10.0, 40.0}, {1.0, 2.0}), site).empty());
  CHECK_FALSE(profile_problems(table({0.0, 40.0}, {-1.0, 2.0}), site).empty());
  CHECK_FALSE(profile_problems(table({0.0, 40.0}, {0.0, std::nan("")}), site).empty());
  CHECK_FALSE(profile_problems(table({0.0, 40.0}, {0.0, 0.0}), site).empty());
}

namespace {

// ⟨s^k⟩ over the annulus R_hub ≤ r ≤ R in polar coordinates (area weighting r dr dψ), s = U(z)/U_hub of a
// power law with z = r cos ψ: midpoint rule, 1500 radial × 256 azimuthal points. The ψ rule is spectrally
// accurate for the periodic integrand; the radial midpoint error is O(Δr²) ≈ 1e-8 relative, far below the
// 1e-3 deficits compared.
double disc_mean(double alpha, double r_hub, double r_tip, double hub_above_bed, int power, bool minus_one = false) {
  const int nr = 1500, np = 256;
  double sum = 0.0, area = 0.0;
  for (int i = 0; i < nr; ++i) {
    const double r = r_hub + (r_tip - r_hub) * (i + 0.5) / nr;
    for (int j = 0; j < np; ++j) {
      const double psi = 2.0 * pi * (j + 0.5) / np;
      const double s = std::pow((hub_above_bed + r * std::cos(psi)) / hub_above_bed, 1.0 / alpha);
      sum += std::pow(minus_one ? s - 1.0 : s, power) * r;
      area += r;
    }
  }
  return sum / area;
}

}  // namespace

TEST_CASE("sheared current power deficit at the Cp maximum matches the disc average of U cubed", "[current]") {
  const auto bf = shipped("rm1");
  const Rotor rotor = make_rotor(bf.blade);
  const Environment uniform{bf.fluid, bf.site, {}};
  const BemOptions o;
  const double U = 2.0, R = rotor.tip_radius;
  const auto cp_at = [&](double tsr) { return solve(rotor, uniform, {U, tsr * U / R, 0.0}, o).cp; };

  // The maximum-Cp TSR: scan 4…10 in steps of 0.05, then a parabola through the best point and its neighbours.
  double best = 4.0;
  for (double t = 4.0; t <= 10.0 + 1e-9; t += 0.05)
    if (cp_at(t) > cp_at(best)) best = t;
  const double h = 0.05, c0 = cp_at(best - h), c1 = cp_at(best), c2 = cp_at(best + h);
  REQUIRE(c1 >= c0);
  REQUIRE(c1 >= c2);
  const double tsr = best + 0.5 * h * (c0 - c2) / (c0 - 2.0 * c1 + c2);
  // Relative curvature κ = λ² Cp''/(2 Cp) at the maximum (central difference, h = 0.05).
  const double cpp = (cp_at(tsr + h) - 2.0 * cp_at(tsr) + cp_at(tsr - h)) / (h * h);
  const double kappa = tsr * tsr * cpp / (2.0 * cp_at(tsr));
  REQUIRE(cpp < 0.0);
  const OperatingPoint op{U, tsr * U / R, 0.0};
  const double p_uniform = solve(rotor, uniform, op, o).power;
  const double hub_above_bed = *bf.site.water_depth - *bf.site.hub_depth;

  for (double alpha : {7.0, 4.0}) {
    INFO("tsr* " << tsr << " alpha " << alpha);
    Environment sheared = uniform;
    sheared.profile.kind = ProfileKind::power_law;
    sheared.profile.exponent = alpha;
    const RotorPerformance ps = solve(rotor, sheared, op, o);
    REQUIRE(ps.converged());
    const double d_bem = 1.0 - ps.power / p_uniform;
    const double d_u3 = 1.0 - disc_mean(alpha, rotor.hub_radius, R, hub_above_bed, 3);
    // The second-order term the U³ average leaves out: each element runs at the local λ/s instead of λ, and at
    // the Cp maximum Cp(λ/s) ≈ Cp (1 + κ (s − 1)²), i.e. an extra deficit −κ ⟨(s − 1)²⟩ (the first-order term
    // ∝ Cp'(λ) vanishes there). It is of the same order, (z/H)², as the deficit itself, and larger for the
    // stronger 1/4 law (⟨(s − 1)²⟩ ∝ 1/α²), while the U³ deficit ∝ (3/α)(1 − 3/α)/2 shrinks for α → 3.
    const double e_curv = -kappa * disc_mean(alpha, rotor.hub_radius, R, hub_above_bed, 2, true);
    // A further difference: the U³ mean weights the disc by area, BEM weights the annuli by their power (tip
    // loss moves weight inboard, to smaller ⟨z²⟩). Allowance: 10 % of the deficit.
    INFO("BEM deficit " << d_bem << " U3 deficit " << d_u3 << " curvature term " << e_curv);
    CHECK(d_u3 > 0.0);
    CHECK(d_bem > 0.0);
    CHECK(std::fabs(d_bem - d_u3) < std::fabs(e_curv) + 0.1 * d_u3);
    // With the curvature term included the estimate is complete to second order but for the weighting.
    CHECK(std::fabs(d_bem - (d_u3 + e_curv)) < 0.1 * (d_u3 + e_curv));
    // The quadrature against the second-order expansion s³ ≈ 1 + (3/α) z/H + (3/α)(3/α − 1)/2 (z/H)² with
    // ⟨z⟩ = 0, ⟨z²⟩ = (R² + R_hub²)/4 over the annulus; the next even term is (z/H)² ≈ 3 % smaller: 5 %.
    const double z2 = 0.25 * (R * R + rotor.hub_radius * rotor.hub_radius) / (hub_above_bed * hub_above_bed);
    CHECK(d_u3 == Approx(-(3.0 / alpha) * (3.0 / alpha - 1.0) / 2.0 * z2).epsilon(0.05));
  }
}

// The power-weighted speed (IEC TS 62600-200; model.md §11) against the disc integral written out here in
// the disc's angle, z = R sin φ: (1/A) ∫ r(z)³ 2√(R² − z²) dz = (2R²/A) ∫ r(R sin φ)³ cos²φ dφ over ±π/2, by
// composite Simpson on 20 000 panels (a smooth integrand: 1e-15). The standard's bins converge to it as bins⁻².
TEST_CASE("power-weighted speed: uniform is the hub speed, a power law its disc integral to 1e-10", "[current][pwa]") {
  const Site site = rm1_site();
  const double R = 10.0;
  CHECK(power_weighted_ratio(CurrentProfile{}, site, R) == 1.0);
  const auto disc_mean_cube = [&](const CurrentProfile& p) {
    const int n = 20000;
    const double h = pi / n;
    double s = 0.0;
    for (int k = 0; k <= n; ++k) {
      const double phi = -0.5 * pi + k * h, r = std::pow((H + R * std::sin(phi)) / H, 3.0 / p.exponent);
      s += (k == 0 || k == n ? 1.0 : k % 2 ? 4.0 : 2.0) * r * std::cos(phi) * std::cos(phi);
    }
    return 2.0 * R * R * s * h / 3.0 / (pi * R * R);
  };
  for (const double alpha : {7.0, 4.0, 10.0}) {
    INFO("1/" << alpha);
    const CurrentProfile p = power_law(alpha);
    const double exact = std::cbrt(disc_mean_cube(p));
    CHECK(exact < 1.0);  // the disc's lower half loses more than the upper gains
    CHECK(power_weighted_ratio(p, site, R, 100000) == Approx(exact).epsilon(1e-10));
    const double e1 = std::fabs(power_weighted_ratio(p, site, R, 500) - exact), e2 = std::fabs(power_weighted_ratio(p, site, R, 1000) - exact);
    CHECK(e1 / e2 == Approx(4.0).epsilon(0.05));  // second order
  }
}
