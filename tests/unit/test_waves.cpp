// Linear (Airy) waves (model.md §8): spectra against their closed forms and quadratures written here,
// dispersion against its deep- and shallow-water limits and the deep-water Doppler closed form, the
// kinematics against the linear-theory formulas, and a long simulated record against its sea state.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "hydrobem/inflow/waves.hpp"
#include "../support/input_files.hpp"
#include "../support/numerics.hpp"

using namespace hydrobem;
using Catch::Contains;

namespace {

constexpr double g = 9.81, rho = 1025.0, two_pi = 6.283185307179586;
constexpr double eps = std::numeric_limits<double>::epsilon();
const double deep = std::numeric_limits<double>::infinity();

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

WaveSettings sea(SpectrumKind kind, double height, double period) {
  WaveSettings s;
  s.spectrum = kind;
  s.height = height;
  s.period = period;
  return s;
}

// Pierson–Moskowitz in closed form with Hs and Tp, and its cumulative ∫₀^ω S = Hs²/16 exp(−1.25 (ω_p/ω)⁴).
double pm(double w, double hs, double tp) {
  const double wp = two_pi / tp;
  return 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(w, -5) * std::exp(-1.25 * std::pow(wp / w, 4));
}
double pm_cumulative(double w, double hs, double tp) { return hs * hs / 16.0 * std::exp(-1.25 * std::pow(two_pi / tp / w, 4)); }

using hydrobem::test::simpson;

// ω² = g k tanh(kh) by bisection: slow, but independent of the Newton solve under test.
double k_bisection(double w, double h) {
  double lo = 0.0, hi = w * w / g + w / std::sqrt(g * h);  // above both limits, so above the root
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g * mid * std::tanh(mid * h) < w * w ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

using hydrobem::test::wheres;

}  // namespace

// ---- spectra ----

TEST_CASE("JONSWAP with gamma 1 is Pierson-Moskowitz's closed form", "[waves]") {
  // The only difference is the normalising integral, 1/5 in closed form: agreement to round-off.
  for (double w : {0.3, 0.6, 0.897, 1.2, 2.0, 3.5, 8.0}) {
    CHECK(rel(jonswap_density(w, 2.0, 7.0, 1.0), pm(w, 2.0, 7.0)) < 1e-10);
    CHECK(rel(spectral_density(sea(SpectrumKind::pierson_moskowitz, 2.0, 7.0), w), pm(w, 2.0, 7.0)) < 1e-10);
  }
  CHECK(jonswap_density(0.0, 2.0, 7.0, 3.3) == 0.0);
  CHECK(jonswap_density(-1.0, 2.0, 7.0, 3.3) == 0.0);
  CHECK(jonswap_density(1e-3, 2.0, 7.0, 3.3) == 0.0);  // e^{−1.25 (ω_p/ω)⁴} underflows, no 0·∞
}

TEST_CASE("JONSWAP holds Hs^2/16 over (0, inf) for every gamma", "[waves]") {
  // In s = ω_p/ω the integrand S(ω_p/s) ω_p/s² vanishes like s³ at s = 0 (ω → ∞) and like e^{−1.25 s⁴} above
  // s = 4 (below e^{−300}), so [0, 4] holds all of m0. Simpson split at the peak (s = 1, where σ changes)
  // with h = 1e-4 errs below 1e-12 of m0 here.
  for (double gamma : {1.0, 2.0, 3.3, 7.0, 20.0}) {
    const double hs = 2.0, tp = 7.0, wp = two_pi / tp;
    const auto f = [&](double s) { return s == 0.0 ? 0.0 : jonswap_density(wp / s, hs, tp, gamma) * wp / (s * s); };
    const double m0 = simpson(f, 0.0, 1.0, 10000) + simpson(f, 1.0, 4.0, 30000);
    INFO("gamma " << gamma);
    CHECK(rel(m0, hs * hs / 16.0) < 1e-11);
  }
  // The peak enhancement raises the peak by γ against PM at the same m0 scaled by its normalisation: the
  // ratio of JONSWAP to PM at ω_p is γ·(1/5)/I(γ) < γ.
  const double wp = two_pi / 7.0, ratio = jonswap_density(wp, 2.0, 7.0, 3.3) / pm(wp, 2.0, 7.0);
  CHECK(ratio > 1.5);
  CHECK(ratio < 3.3);
}

TEST_CASE("spectral_density follows the settings: PM ignores gamma, a table interpolates, a regular wave has none", "[waves]") {
  WaveSettings p = sea(SpectrumKind::pierson_moskowitz, 1.5, 9.0);
  p.gamma = 5.0;
  CHECK(rel(spectral_density(p, 0.8), pm(0.8, 1.5, 9.0)) < 1e-10);
  WaveSettings j = sea(SpectrumKind::jonswap, 1.5, 9.0);
  j.gamma = 5.0;
  CHECK(spectral_density(j, 0.8) == jonswap_density(0.8, 1.5, 9.0, 5.0));
  CHECK(spectral_density(sea(SpectrumKind::regular, 1.0, 8.0), 0.785) == 0.0);
  WaveSettings t;
  t.spectrum = SpectrumKind::table;
  t.table_omega = {0.5, 1.0, 2.0};
  t.table_density = {0.0, 1.0, 0.5};
  CHECK(spectral_density(t, 0.75) == Approx(0.5).epsilon(1e-14));
  CHECK(spectral_density(t, 1.5) == Approx(0.75).epsilon(1e-14));
  CHECK(spectral_density(t, 2.0) == Approx(0.5).epsilon(1e-14));
  CHECK(spectral_density(t, 0.4) == 0.0);
  CHECK(spectral_density(t, 2.1) == 0.0);
}

TEST_CASE("frequency_range: the settings' own, else [0.5, 4] w_p, the table's ends, or the regular wave's one", "[waves]") {
  const double wp = two_pi / 7.0;
  const auto r = frequency_range(sea(SpectrumKind::jonswap, 2.0, 7.0));
  CHECK(r[0] == Approx(0.5 * wp).epsilon(1e-15));
  CHECK(r[1] == Approx(4.0 * wp).epsilon(1e-15));
  WaveSettings s = sea(SpectrumKind::pierson_moskowitz, 2.0, 7.0);
  s.frequency_range = std::array<double, 2>{0.3, 2.5};
  CHECK(frequency_range(s) == std::array<double, 2>{0.3, 2.5});
  WaveSettings t;
  t.spectrum = SpectrumKind::table;
  t.table_omega = {0.4, 0.9, 3.0};
  t.table_density = {0.1, 1.0, 0.1};
  CHECK(frequency_range(t) == std::array<double, 2>{0.4, 3.0});
  const auto reg = frequency_range(sea(SpectrumKind::regular, 1.0, 8.0));
  CHECK(reg[0] == Approx(two_pi / 8.0).epsilon(1e-15));
  CHECK(reg[1] == reg[0]);
}

TEST_CASE("spreading: cos^n weights summing to 1, symmetric about the mean direction", "[waves]") {
  WaveSettings s;
  s.direction = 0.3;
  s.directions = 10;
  s.spreading_exponent = 24.0;
  const Spreading d = spreading(s);
  REQUIRE(d.direction.size() == 10);
  REQUIRE(d.weight.size() == 10);
  double sum = 0.0;
  for (int j = 0; j < 10; ++j) {
    const double offset = -two_pi / 4.0 + (j + 0.5) * two_pi / 20.0;  // −π/2 + (j + ½) π/N
    CHECK(d.direction[j] == Approx(0.3 + offset).margin(1e-14));
    // Symmetric pairs j, N−1−j; and the weights in the ratio of cos^24 of the offsets (to round-off).
    CHECK(d.direction[j] - 0.3 == Approx(-(d.direction[9 - j] - 0.3)).margin(1e-14));
    CHECK(d.weight[j] == Approx(d.weight[9 - j]).epsilon(1e-13));
    CHECK(d.weight[j] / d.weight[4] == Approx(std::pow(std::cos(offset) / std::cos(two_pi / 40.0), 24)).epsilon(1e-12));
    sum += d.weight[j];
  }
  CHECK(sum == Approx(1.0).epsilon(1e-14));
  s.spreading_exponent = 0.0;  // uniform
  const Spreading uniform = spreading(s);
  REQUIRE(uniform.weight.size() == 10);
  for (double w : uniform.weight) CHECK(w == Approx(0.1).epsilon(1e-14));
  s.directions = 1;
  const Spreading one = spreading(s);
  CHECK(one.direction == std::vector<double>{0.3});
  CHECK(one.weight == std::vector<double>{1.0});
}

// ---- dispersion ----

TEST_CASE("wavenumber: omega^2/g in deep water, omega/sqrt(gh) in shallow water, round-off residual between", "[waves]") {
  for (double w : {0.1, 0.7, 2.0, 10.0}) CHECK(wavenumber(w, deep, g) == w * w / g);
  // kh above ~19 has tanh(kh) = 1 in double: the deep-water value to round-off.
  CHECK(rel(wavenumber(2.0, 1000.0, g), 4.0 / g) < 4.0 * eps);
  CHECK(rel(wavenumber(3.0, 50.0, g), 9.0 / g) < 4.0 * eps);
  CHECK(wavenumber(0.0, 30.0, g) == 0.0);
  // Shallow: ω² = g h k² (1 − (kh)²/3 + …), so k = k_s (1 + (k_s h)²/6 + O((kh)⁴)) with k_s = ω/√(gh). At
  // kh ≈ 1e-3 k exceeds the limit by (kh)²/6 ≈ 1.7e-7 (hence 1e-6), and the two-term series is exact to
  // (kh)⁴/40 ≈ 3e-14 (hence 1e-12).
  for (double h : {1.0, 10.0}) {
    const double ks = 1e-3 / h, w = ks * std::sqrt(g * h), k = wavenumber(w, h, g);
    CHECK(rel(k, ks) < 1e-6);
    CHECK(rel(k, ks * (1.0 + ks * h * ks * h / 6.0)) < 1e-12);
  }
  // The residual of ω² = g k tanh(kh), relative to ω², is a few ulps: Newton ends at round-off.
  double worst = 0.0;
  for (double h : {0.5, 5.0, 30.0, 100.0, 1000.0, 1e5})
    for (double w : {0.01, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0}) {
      const double k = wavenumber(w, h, g);
      worst = std::max(worst, std::fabs(g * k * std::tanh(k * h) - w * w) / (w * w));
      CHECK(rel(k, k_bisection(w, h)) < 1e-14);
    }
  INFO("worst relative residual " << worst);
  CHECK(worst < 8.0 * eps);
}

TEST_CASE("wavenumber_doppler: the root for following, opposing and crossing currents; none when blocked", "[waves]") {
  // Residual of σ = √(g k tanh kh), σ = ω − k u, relative to ω + |k u| (the size of either side): round-off.
  for (double h : {8.0, 30.0, 200.0, deep})
    for (double u : {1.6, 0.4, 1.6 * std::cos(two_pi / 4.0), 0.8, -0.4, -1.0})
      for (double w : {0.3, 0.9, 1.5, 2.2}) {
        const auto k = wavenumber_doppler(w, h, g, u);
        INFO("h " << h << " u " << u << " omega " << w);
        REQUIRE(k);
        const double sigma = w - *k * u, t = std::isfinite(h) ? std::tanh(*k * h) : 1.0;
        CHECK(sigma > 0.0);
        CHECK(std::fabs(sigma - std::sqrt(g * *k * t)) <= 16.0 * eps * (w + std::fabs(*k * u)));
        if (std::fabs(u) > 1e-12) CHECK((u > 0.0 ? *k < wavenumber(w, h, g) : *k > wavenumber(w, h, g)));  // following: longer waves
      }
  // Deep water: ω − u k = √(g k) is a quadratic in √k, √k = 2ω/(√g + √(g + 4uω)), blocked for ω > g/(4|u|)
  // with u < 0. Away from the double root at blocking both sides agree to round-off (1e-13).
  for (double u : {1.6, -1.0})
    for (double w : {0.5, 1.0, 2.0, 2.4}) {
      const double root = 2.0 * w / (std::sqrt(g) + std::sqrt(g + 4.0 * u * w));
      CHECK(rel(*wavenumber_doppler(w, deep, g, u), root * root) < 1e-13);
    }
  CHECK_FALSE(wavenumber_doppler(g / 4.0 * 1.001, deep, g, -1.0));
  CHECK_FALSE(wavenumber_doppler(3.0, deep, g, -1.0));
  CHECK_FALSE(wavenumber_doppler(10.0, 30.0, g, -1.0));
  CHECK(wavenumber_doppler(g / 4.0 * 0.999, deep, g, -1.0));
  // Against a current faster than the longest waves' group velocity √(gh) nothing travels upstream.
  CHECK_FALSE(wavenumber_doppler(0.05, 5.0, g, -1.01 * std::sqrt(g * 5.0)));
  // U → 0: k → wavenumber(), the first-order change being −k u/c_g (c_g = g/(2ω) in deep water).
  CHECK(*wavenumber_doppler(0.9, 30.0, g, 0.0) == wavenumber(0.9, 30.0, g));
  for (double u : {1e-3, -1e-3, 1e-6, -1e-6, 1e-9}) {
    const double k0 = wavenumber(0.9, deep, g), k = *wavenumber_doppler(0.9, deep, g, u);
    CHECK(std::fabs((k - k0) / k0 + 2.0 * 0.9 * u / g) < 10.0 * (0.9 * u / g) * (0.9 * u / g) + 1e-14);
  }
}

// ---- depth factors and kinematics ----

TEST_CASE("depth_factors: the hyperbolic ratios, e^{kz} in deep water without overflow", "[waves]") {
  // Where cosh and sinh do not overflow the plain ratios (std::cosh/sinh are accurate to an ulp or two)
  // are the reference; the reflected-wave form agrees to a few ulps.
  for (double h : {2.0, 30.0, 100.0})
    for (double k : {1e-6, 1e-3, 0.05, 0.3, 2.0})
      for (double z_frac : {0.0, -0.1, -0.5, -0.9, -1.0}) {
        const double z = z_frac * h, kh = k * h;
        if (kh > 300.0) continue;
        const DepthFactors d = depth_factors(k, z, h);
        INFO("h " << h << " k " << k << " z " << z);
        CHECK(rel(d.horizontal, std::cosh(k * (z + h)) / std::sinh(kh)) < 1e-13);
        if (z_frac > -1.0) CHECK(rel(d.vertical, std::sinh(k * (z + h)) / std::sinh(kh)) < 1e-13);
        else CHECK(d.vertical == 0.0);
        CHECK(rel(d.pressure, std::cosh(k * (z + h)) / std::cosh(kh)) < 1e-13);
      }
  // kh = 1000: cosh would overflow; the factors are e^{kz} exactly (the bed's reflection is e^{−2000}).
  for (double z : {0.0, -1.0, -10.0, -300.0}) {
    const DepthFactors d = depth_factors(10.0, z / 10.0, 100.0), inf = depth_factors(10.0, z / 10.0, deep);
    CHECK(std::isfinite(d.horizontal));
    CHECK(d.horizontal == std::exp(z));
    CHECK(d.vertical == std::exp(z));
    CHECK(d.pressure == std::exp(z));
    CHECK(inf.horizontal == std::exp(z));
  }
  // Above the surface: the surface's values. k = 0 (ω = 0): finite.
  CHECK(depth_factors(0.2, 1.5, 30.0).horizontal == depth_factors(0.2, 0.0, 30.0).horizontal);
  const DepthFactors zero = depth_factors(0.0, -10.0, 30.0);
  CHECK(std::isfinite(zero.horizontal));
  CHECK(zero.vertical == Approx(2.0 / 3.0).epsilon(1e-15));
  CHECK(zero.pressure == 1.0);
}

TEST_CASE("a regular wave's orbital velocity is (H/2) omega cosh(k(z+h))/sinh(kh) at depth", "[waves]") {
  const double H = 2.0, T = 8.0, w = two_pi / T;
  for (double h : {30.0, 100.0, deep}) {
    WaveSettings s = sea(SpectrumKind::regular, H, T);
    s.direction = two_pi / 6.0;  // 60°: the speed splits into u and v
    const WaveField f = make_wave_field(s, h, 0.0, g, rho);
    REQUIRE(f.components.size() == 1);
    const WaveComponent& c = f.components[0];
    CHECK(c.amplitude == H / 2.0);
    CHECK(c.omega == Approx(w).epsilon(1e-15));
    CHECK(c.phase == 0.0);
    const double k = std::isfinite(h) ? k_bisection(w, h) : w * w / g;
    CHECK(rel(c.k, k) < 1e-14);
    for (double z_frac : {0.0, -0.2, -0.5, -0.99}) {
      const double z = z_frac * (std::isfinite(h) ? h : 100.0);
      const double along = std::isfinite(h) ? H / 2.0 * w * std::cosh(k * (z + h)) / std::sinh(k * h) : H / 2.0 * w * std::exp(k * z);
      const double up = std::isfinite(h) ? H / 2.0 * w * std::sinh(k * (z + h)) / std::sinh(k * h) : H / 2.0 * w * std::exp(k * z);
      // θ = 0 under the crest at t = 0: the horizontal speed at its amplitude, w = 0; a quarter period on, w
      // at its amplitude (θ = π/2: downward as the surface falls behind the crest), u = 0.
      const WaveKinematics crest = wave_kinematics(f, 0.0, 0.0, z, 0.0);
      INFO("h " << h << " z " << z);
      CHECK(rel(std::hypot(crest.u, crest.v), along) < 1e-9);
      CHECK(rel(crest.u, along * 0.5) < 1e-9);
      CHECK(std::fabs(crest.w) < 1e-12 * along);
      const WaveKinematics quarter = wave_kinematics(f, 0.0, 0.0, z, T / 4.0);
      CHECK(rel(-quarter.w, up) < 1e-9);
      CHECK(std::fabs(quarter.u) < 1e-12 * along);
    }
  }
}

TEST_CASE("dynamic pressure at the surface is rho g eta, and w there is the kinematic d eta/dt", "[waves]") {
  const double H = 1.5, T = 6.0;
  for (double h : {20.0, deep}) {
    const WaveField f = make_wave_field(sea(SpectrumKind::regular, H, T), h, 0.0, g, rho);
    for (double t : {0.0, 0.7, 1.9, 3.3, 5.1}) {
      const WaveKinematics k = wave_kinematics(f, 3.0, -2.0, 0.0, t);
      CHECK(std::fabs(k.dynamic_pressure - rho * g * k.elevation) < 1e-12 * rho * g * H);
      // Central difference, step 1e-4 s: truncation ω³ A dt²/6 ≈ 1e-9 A ω, round-off 1e-12: within 1e-8 A ω.
      const double dt = 1e-4;
      const double deta = (wave_kinematics(f, 3.0, -2.0, 0.0, t + dt).elevation - wave_kinematics(f, 3.0, -2.0, 0.0, t - dt).elevation) / (2.0 * dt);
      CHECK(std::fabs(k.w - deta) < 1e-8 * H / 2.0 * two_pi / T);
    }
  }
  // With Doppler the surface moves as w = ∂η/∂t + U ∂η/∂x (the current carries the surface along x), so the
  // orbital speeds scale with σ = ω − k U, not ω.
  WaveSettings s = sea(SpectrumKind::regular, H, T);
  s.doppler = true;
  const double U = -1.2;
  const WaveField f = make_wave_field(s, 25.0, U, g, rho);
  const WaveComponent& c = f.components[0];
  CHECK(c.sigma == Approx(c.omega - c.k * U).epsilon(1e-15));
  for (double t : {0.4, 2.2}) {
    const double d = 1e-4;
    const auto eta = [&](double x, double tt) { return wave_kinematics(f, x, 0.0, 0.0, tt).elevation; };
    const double kinematic = (eta(1.0, t + d) - eta(1.0, t - d)) / (2.0 * d) + U * (eta(1.0 + d, t) - eta(1.0 - d, t)) / (2.0 * d);
    CHECK(std::fabs(wave_kinematics(f, 1.0, 0.0, 0.0, t).w - kinematic) < 1e-7 * H / 2.0 * c.omega);
  }
}

// ---- the discretised sea ----

TEST_CASE("zero height gives no components", "[waves]") {
  CHECK(make_wave_field(sea(SpectrumKind::jonswap, 0.0, 7.0), 30.0, 1.0, g, rho).components.empty());
  CHECK(make_wave_field(sea(SpectrumKind::regular, 0.0, 7.0), 30.0, 1.0, g, rho).components.empty());
  const WaveKinematics k = wave_kinematics(make_wave_field(sea(SpectrumKind::jonswap, 0.0, 7.0), deep, 0.0, g, rho), 0, 0, -5, 3);
  CHECK(k.elevation == 0.0);
  CHECK(k.u == 0.0);
}

TEST_CASE("uniform bins: a sub-bin per component, each at its own frequency, A = sqrt(2 S dw_sub), directions stratified on D", "[waves]") {
  WaveSettings s = sea(SpectrumKind::pierson_moskowitz, 2.0, 8.0);
  s.frequencies = 10;
  s.frequency_range = std::array<double, 2>{0.5, 2.5};
  s.directions = 3;
  s.spreading_exponent = 2.0;
  const WaveField f = make_wave_field(s, 40.0, 0.0, g, rho);
  REQUIRE(f.components.size() == 30);
  // Ten bins of 0.2 rad/s, three sub-bins each; directions −60°, 0, 60° with weights ∝ cos²: 1/6, 2/3, 1/6.
  const double width = 0.2 / 3.0, weights[3] = {1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0};
  for (int q = 0; q < 30; ++q) {
    const WaveComponent& c = f.components[q];
    INFO("component " << q);
    CHECK(c.omega >= 0.5 + width * q);
    CHECK(c.omega <= 0.5 + width * (q + 1));
    if (q > 0) CHECK(c.omega - f.components[q - 1].omega >= 0.5 * width * (1.0 - 1e-12));  // half a sub-bin
    CHECK(c.amplitude == Approx(std::sqrt(2.0 * pm(c.omega, 2.0, 8.0) * width)).epsilon(1e-12));
    CHECK(c.k == Approx(k_bisection(c.omega, 40.0)).epsilon(1e-13));
    CHECK(c.sigma == c.omega);
    CHECK(c.phase >= 0.0);
    CHECK(c.phase < two_pi);
  }
  // Each bin's three directions come from the strata [0, 1/3), [1/3, 2/3), [2/3, 1) of the cumulative weight
  // (1/6, 5/6, 1), one each: the middle stratum is always 0°, the outer ones −60° or 0° and 0° or 60°. So a
  // bin holds 0° once to three times and each outer direction at most once — |count − 3 w_j| < 2 in general.
  int outer = 0;
  for (int i = 0; i < 10; ++i) {
    int count[3] = {0, 0, 0};
    for (int q = 0; q < 3; ++q) {
      const double beta = std::atan2(f.components[3 * i + q].sin_dir, f.components[3 * i + q].cos_dir);
      const int j = static_cast<int>(std::lround(beta / (two_pi / 6.0))) + 1;
      REQUIRE(j >= 0);
      REQUIRE(j <= 2);
      CHECK(beta == Approx((j - 1) * two_pi / 6.0).margin(1e-14));
      ++count[j];
    }
    INFO("bin " << i);
    CHECK(count[1] >= 1);
    CHECK(count[0] <= 1);
    CHECK(count[2] <= 1);
    for (int j = 0; j < 3; ++j) CHECK(std::fabs(count[j] - 3.0 * weights[j]) < 2.0);
    outer += count[0] + count[2];
  }
  CHECK(outer > 0);  // the outer directions are drawn (each of 20 outer strata picks one with probability ½)
  // Without jitter: the sub-bin centres.
  s.frequency_jitter = false;
  const WaveField centred = make_wave_field(s, 40.0, 0.0, g, rho);
  REQUIRE(centred.components.size() == 30);
  for (int q = 0; q < 30; ++q) CHECK(centred.components[q].omega == Approx(0.5 + width * (q + 0.5)).epsilon(1e-14));
}

TEST_CASE("draws: the seed's mt19937_64 stream - offsets, then each bin's strata, then the phases", "[waves]") {
  WaveSettings s = sea(SpectrumKind::jonswap, 2.0, 7.0);
  s.frequencies = 6;
  s.directions = 2;  // ±45° with equal weights: a stratum is its direction
  s.seed = 42;
  const WaveField a = make_wave_field(s, 30.0, 0.0, g, rho), b = make_wave_field(s, 30.0, 0.0, g, rho);
  REQUIRE(a.components.size() == 12);
  std::mt19937_64 rng(42);  // the standard fixes this generator's sequence, so the draws are portable
  const auto draw = [&] { return static_cast<double>(rng() >> 11) * 0x1p-53; };
  const auto [lo, hi] = frequency_range(s);
  const double width = (hi - lo) / 12.0;
  double u = draw();
  for (int q = 0; q < 12; ++q) {
    if (q > 0) u = std::fmod(u + 0.5 + 0.5 * draw(), 1.0);
    CHECK(a.components[q].omega == Approx(lo + (q + u) * width).epsilon(1e-14));
  }
  for (int i = 0; i < 6; ++i) {
    int stratum[2] = {0, 1};
    std::swap(stratum[1], stratum[static_cast<int>(draw() * 2.0)]);
    for (int q = 0; q < 2; ++q) {
      const double v = (stratum[q] + draw()) / 2.0;
      CHECK(std::atan2(a.components[2 * i + q].sin_dir, a.components[2 * i + q].cos_dir) == Approx(v < 0.5 ? -two_pi / 8.0 : two_pi / 8.0).margin(1e-14));
    }
  }
  for (std::size_t n = 0; n < 12; ++n) {
    CHECK(a.components[n].phase == Approx(two_pi * draw()).epsilon(1e-15));
    CHECK(a.components[n].phase == b.components[n].phase);
    CHECK(a.components[n].omega == b.components[n].omega);
    CHECK(a.components[n].amplitude == b.components[n].amplitude);
    CHECK(a.components[n].cos_dir == b.components[n].cos_dir);
  }
  s.seed = 43;
  const WaveField c = make_wave_field(s, 30.0, 0.0, g, rho);
  int same = 0;
  for (std::size_t n = 0; n < 12; ++n) same += c.components[n].phase == a.components[n].phase;
  CHECK(same == 0);
}

TEST_CASE("equal-energy bins hold equal shares of m0, each frequency at its bin's energy median", "[waves]") {
  // Pierson–Moskowitz has the cumulative in closed form: the references below need no quadrature.
  WaveSettings s = sea(SpectrumKind::pierson_moskowitz, 2.0, 7.0);
  s.spacing = FrequencySpacing::equal_energy;
  s.frequencies = 20;
  s.frequency_jitter = false;
  const auto [lo, hi] = frequency_range(s);
  const double F0 = pm_cumulative(lo, 2.0, 7.0), total = pm_cumulative(hi, 2.0, 7.0) - F0;
  const WaveField f = make_wave_field(s, deep, 0.0, g, rho);
  REQUIRE(f.components.size() == 20);
  double m0 = 0.0;
  for (int i = 0; i < 20; ++i) {
    const WaveComponent& c = f.components[i];
    // The code's cumulative is Simpson on 4096 cells (error ~1e-13 of m0) and Brent to round-off: 1e-9.
    CHECK((pm_cumulative(c.omega, 2.0, 7.0) - F0) / total == Approx((i + 0.5) / 20.0).margin(1e-9));
    CHECK(c.amplitude * c.amplitude / 2.0 == Approx(total / 20.0).epsilon(1e-9));
    m0 += c.amplitude * c.amplitude / 2.0;
  }
  CHECK(m0 == Approx(total).epsilon(1e-9));
  // A table (piecewise linear S, so a quadratic cumulative) and two directions: 16 sub-bins of equal energy,
  // each component at its own frequency.
  WaveSettings t;
  t.spectrum = SpectrumKind::table;
  t.table_omega = {0.5, 1.0, 1.5, 3.0};
  t.table_density = {0.0, 0.6, 0.3, 0.0};
  t.spacing = FrequencySpacing::equal_energy;
  t.frequencies = 8;
  t.directions = 2;
  const WaveField ft = make_wave_field(t, 50.0, 0.0, g, rho);
  const double table_m0 = 0.25 * 0.6 + 0.25 * 0.9 + 0.75 * 0.3;  // trapezoids
  REQUIRE(ft.components.size() == 16);  // 8 frequencies × 2 directions
  for (std::size_t q = 0; q < 16; ++q) {
    CHECK(ft.components[q].amplitude * ft.components[q].amplitude / 2.0 == Approx(table_m0 / 16.0).epsilon(1e-9));
    if (q > 0) CHECK(ft.components[q].omega > ft.components[q - 1].omega);
  }
}

// ---- ergodic records (model.md §8) ----

namespace {

// The thesis' sea (Hs 2 m, Tp 7 s, γ 3.3; 40 frequencies × 10 directions, spreading 24) on its site, 300 m deep.
WaveSettings thesis_sea(unsigned seed) {
  WaveSettings s = sea(SpectrumKind::jonswap, 2.0, 7.0);
  s.frequencies = 40;
  s.directions = 10;
  s.spreading_exponent = 24.0;
  s.seed = seed;
  return s;
}

// The smallest spacing of the components' frequencies (rad/s).
double least_spacing(const WaveField& f) {
  std::vector<double> w;
  for (const auto& c : f.components) w.push_back(c.omega);
  std::sort(w.begin(), w.end());
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < w.size(); ++i) least = std::min(least, w[i] - w[i - 1]);
  return least;
}

}  // namespace

TEST_CASE("a 40 x 10 JONSWAP sea holds its Hs and linear theory's sigma(u) at a fixed point for every seed", "[waves]") {
  // The issue-17 defect: directions sharing their bin's frequency gave realised Hs 1.53–2.52 m and σ(u) −38 %
  // to +31 % over these seeds. The references are written here: JONSWAP's shape scaled to Hs²/16 by Simpson,
  // and the horizontal velocity variance ∫ S(ω) (ω cosh k(z+h) / sinh kh)² dω with its own dispersion solve.
  const double hs = 2.0, wp = two_pi / 7.0, h = 300.0, z = -20.0, duration = 3600.0, dt = 0.5;
  const auto shape = [&](double w) {
    const double s = w <= wp ? 0.07 : 0.09, d = (w - wp) / (s * wp);
    return std::pow(w, -5.0) * std::exp(-1.25 * std::pow(wp / w, 4.0)) * std::pow(3.3, std::exp(-0.5 * d * d));
  };
  // Below 0.2 rad/s the shape is e^{−1.25·4.5⁴} ≈ 0; above 20 its ω⁻⁵ tail holds 1e-6 of m0.
  const double scale = hs * hs / 16.0 / (simpson(shape, 0.2, wp, 20000) + simpson(shape, wp, 20.0, 40000));
  // At 20 m the velocity's e^{2kz} is below 1e-15 beyond 4 rad/s (and cosh kh does not overflow there).
  const auto velocity = [&](double w) {
    const double k = hydrobem::test::wavenumber_newton(w, h, g), f = w * std::cosh(k * (z + h)) / std::sinh(k * h);
    return scale * shape(w) * f * f;
  };
  const double sigma_h = std::sqrt(simpson(velocity, 0.2, wp, 20000) + simpson(velocity, wp, 4.0, 20000));
  // Along the mean direction: ∫ cos² D / ∫ D = (n + 1)/(n + 2) for D ∝ cos^n.
  const double sigma_u = sigma_h * std::sqrt(25.0 / 26.0);
  CHECK(sigma_u == Approx(0.0748).epsilon(0.002));  // studies/thesis-reproduction's deep-water quadrature

  double hs_lo = 1e9, hs_hi = 0.0, u_lo = 1e9, u_hi = 0.0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const WaveField f = make_wave_field(thesis_sea(seed), h, 0.0, g, rho);
    REQUIRE(f.components.size() == 400);
    // No two frequencies equal, and every pair beats within the hour.
    CHECK(least_spacing(f) >= two_pi / duration);
    CHECK(record_note(f, duration).empty());
    double se = 0.0, se2 = 0.0, su = 0.0, su2 = 0.0, sv = 0.0, sv2 = 0.0;
    const int n = static_cast<int>(duration / dt);
    for (int i = 0; i < n; ++i) {
      const WaveKinematics k = wave_kinematics(f, 0.0, 0.0, z, i * dt);  // η at (0, 0), velocities at the hub
      se += k.elevation, se2 += k.elevation * k.elevation, su += k.u, su2 += k.u * k.u, sv += k.v, sv2 += k.v * k.v;
    }
    const auto var = [n](double s1, double s2) { return s2 / n - (s1 / n) * (s1 / n); };
    const double realised = 4.0 * std::sqrt(var(se, se2)), speed = std::sqrt(var(su, su2) + var(sv, sv2)), along = std::sqrt(var(su, su2));
    INFO("seed " << seed << ": Hs " << realised << " m, sigma horizontal " << speed << " (" << sigma_h << "), along "
                 << along << " (" << sigma_u << ") m/s");
    CHECK(realised == Approx(hs).epsilon(0.03));
    CHECK(speed == Approx(sigma_h).epsilon(0.05));
    CHECK(along == Approx(sigma_u).epsilon(0.05));
    hs_lo = std::min(hs_lo, realised), hs_hi = std::max(hs_hi, realised);
    u_lo = std::min(u_lo, along / sigma_u), u_hi = std::max(u_hi, along / sigma_u);
  }
  WARN("seeds 1-20: realised Hs " << hs_lo << " to " << hs_hi << " m; sigma(u) " << u_lo << " to " << u_hi << " of linear theory's "
                                  << sigma_u << " m/s");
}

TEST_CASE("record_note: silent where every pair of components beats within the record, a note where not", "[waves]") {
  // 40 × 10 components over [0.5, 4] ω_p: uniform sub-bins of Δω = 3.5 ω_p/400, neighbours at least Δω/2
  // apart, so every record of 4π/Δω (1600 s) or longer resolves them all, whatever the seed. Equal-energy
  // sub-bins are far narrower at the peak (m0/400 each): distinct frequencies, but not an hour's resolution.
  const double sub_bin = 3.5 * two_pi / 7.0 / 400.0, long_enough = 1.001 * 2.0 * two_pi / sub_bin;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    INFO("seed " << seed);
    const WaveField f = make_wave_field(thesis_sea(seed), 300.0, 0.0, g, rho);
    CHECK(least_spacing(f) >= 0.5 * sub_bin * (1.0 - 1e-12));
    CHECK(record_note(f, long_enough).empty());
    WaveSettings s = thesis_sea(seed);
    s.spacing = FrequencySpacing::equal_energy;
    const WaveField e = make_wave_field(s, 300.0, 0.0, g, rho);
    CHECK(least_spacing(e) > 0.0);
    CHECK_THAT(record_note(e, 3600.0), Contains("longer than this 3.6e+03 s record"));
  }
  // 600 s would need 2π/600 = 0.0105 rad/s between neighbours: 400 components cannot have it in 3.14 rad/s.
  const WaveField f = make_wave_field(thesis_sea(1), 300.0, 0.0, g, rho);
  const std::string note = record_note(f, 600.0);
  CHECK_THAT(note, Contains("two components are 0.00") && Contains("longer than this 600 s record") && Contains("depend on the phases") &&
                       Contains("(400 components)") && Contains("model.md"));
  // Without jitter the sub-bin centres are evenly spaced: 40 long-crested ones 3.5 ω_p/40 apart repeat after
  // 2π/Δω = 80 s.
  WaveSettings centred = sea(SpectrumKind::jonswap, 2.0, 7.0);
  centred.frequency_jitter = false;
  const WaveField even = make_wave_field(centred, 300.0, 0.0, g, rho);
  CHECK_THAT(record_note(even, 3600.0), Contains("evenly spaced 0.0785 rad/s") && Contains("repeats every 80 s") && Contains("frequency_jitter"));
  CHECK_THAT(record_note(even, 60.0), Contains("take 80 s to beat once"));
  CHECK(record_note(even, 80.0 * 0.999).find("repeats") == std::string::npos);
  // One component (a regular wave) or none: nothing to beat.
  CHECK(record_note(make_wave_field(sea(SpectrumKind::regular, 1.0, 8.0), 30.0, 0.0, g, rho), 1e6).empty());
  CHECK(record_note(make_wave_field(sea(SpectrumKind::regular, 1.0, 8.0), 30.0, 0.0, g, rho), 1.0).empty());
  CHECK(record_note(make_wave_field(sea(SpectrumKind::jonswap, 0.0, 7.0), 30.0, 0.0, g, rho), 600.0).empty());
}

// ---- settings ----

TEST_CASE("wave_problems names each bad field and passes good settings", "[waves]") {
  CHECK(wave_problems(sea(SpectrumKind::jonswap, 2.0, 7.0), deep, 1.6).empty());
  CHECK(wave_problems(sea(SpectrumKind::pierson_moskowitz, 2.0, 7.0), 30.0, 0.0).empty());
  CHECK(wave_problems(sea(SpectrumKind::regular, 1.0, 8.0), 30.0, 0.0).empty());
  WaveSettings tbl;
  tbl.spectrum = SpectrumKind::table;
  tbl.table_omega = {0.5, 1.0, 2.0};
  tbl.table_density = {0.0, 1.0, 0.5};
  CHECK(wave_problems(tbl, 30.0, 0.0).empty());

  WaveSettings s = sea(SpectrumKind::jonswap, 31.0, 0.0);
  s.gamma = 0.5;
  s.directions = 0;
  s.spreading_exponent = -1.0;
  s.frequencies = 6000;
  s.frequency_range = std::array<double, 2>{2.0, 1.0};
  const auto p = wave_problems(s, deep, 0.0);
  CHECK(wheres(p) == std::vector<std::string>{"hs_m", "tp_s", "gamma", "directions", "spreading_exponent", "frequencies", "frequency_range_rad_s"});
  CHECK(p[0].message == "must lie within [0, 30] (got 31)");
  CHECK(p[1].message == "must lie within [0.1, 100] (got 0)");
  CHECK(p[2].message == "must lie within [1, 20] (got 0.5)");

  const auto regular = wave_problems(sea(SpectrumKind::regular, -1.0, 120.0), deep, 0.0);
  CHECK(wheres(regular) == std::vector<std::string>{"height_m", "period_s"});
  // Breaking: H = 3 m on a 3 s wave (L = g T²/2π = 14 m) is H/L = 0.21 > 1/7.
  const auto steep = wave_problems(sea(SpectrumKind::regular, 3.0, 3.0), deep, 0.0);
  REQUIRE(wheres(steep) == std::vector<std::string>{"height_m"});
  CHECK_THAT(steep[0].message, Contains("breaking limit"));
  CHECK(wave_problems(sea(SpectrumKind::regular, 1.9, 3.0), deep, 0.0).empty());  // H/L = 0.135

  for (auto [w, d] : {std::pair<std::vector<double>, std::vector<double>>{{1.0}, {1.0}},
                      {{0.5, 0.5, 1.0}, {1.0, 1.0, 1.0}},
                      {{0.0, 0.5, 1.0}, {1.0, 1.0, 1.0}},
                      {{0.5, 1.0}, {1.0, -1.0}},
                      {{0.5, 1.0}, {0.0, 0.0}},
                      {{0.5, 1.0}, {1.0}}}) {
    WaveSettings t = tbl;
    t.table_omega = w;
    t.table_density = d;
    CHECK(wheres(wave_problems(t, deep, 0.0)) == std::vector<std::string>{"table"});
  }
  WaveSettings outside = tbl;  // S = 0 over the whole range
  outside.frequency_range = std::array<double, 2>{2.5, 4.0};
  CHECK(wheres(wave_problems(outside, deep, 0.0)) == std::vector<std::string>{"frequency_range_rad_s"});
  outside.frequency_range = std::array<double, 2>{1.9, 4.0};
  CHECK(wave_problems(outside, deep, 0.0).empty());
}

TEST_CASE("wave_problems with Doppler: blocked components are named, with the way out", "[waves]") {
  // Deep water against 1 m/s blocks ω > g/4 = 2.45 rad/s; the default range reaches 4 ω_p = 3.6 rad/s.
  WaveSettings s = sea(SpectrumKind::jonswap, 2.0, 7.0);
  s.doppler = true;
  const auto p = wave_problems(s, deep, -1.0);
  REQUIRE(wheres(p) == std::vector<std::string>{"doppler"});
  CHECK_THAT(p[0].message, Contains("frequency_range_rad_s") && Contains("doppler off") && Contains("3.59"));
  CHECK(wave_problems(s, deep, 1.0).empty());  // following
  s.frequency_range = std::array<double, 2>{0.4, 2.4};
  CHECK(wave_problems(s, deep, -1.0).empty());
  CHECK(make_wave_field(s, deep, -1.0, g, rho).components.size() == 40);
  // Waves across a 1.6 m/s current, spread over ±81°: the outer directions meet −1.58 m/s, which blocks
  // everything above 1.55 rad/s.
  WaveSettings across = sea(SpectrumKind::jonswap, 2.0, 7.0);
  across.doppler = true;
  across.direction = two_pi / 4.0;
  across.directions = 10;
  CHECK(wheres(wave_problems(across, deep, 1.6)) == std::vector<std::string>{"doppler"});
  across.doppler = false;
  CHECK(wave_problems(across, deep, 1.6).empty());
  // A regular 2 s wave (π rad/s) against 1 m/s.
  WaveSettings r = sea(SpectrumKind::regular, 0.5, 2.0);
  r.doppler = true;
  CHECK(wheres(wave_problems(r, deep, -1.0)) == std::vector<std::string>{"doppler"});
  CHECK_THAT(wave_problems(r, deep, -1.0)[0].message, Contains("period_s"));
  r.directions = 10;  // a regular wave has its one direction, so no spread direction meets the current
  CHECK(wave_problems(r, deep, 1.0).empty());
}

// ---- statistics of a record ----

TEST_CASE("realised_sea_state of a sinusoid: Hs = 2 sqrt(2) A and its period", "[waves]") {
  // 120 whole periods of 9 s at dt 0.3 s: the variance is A²/2 to round-off; the period falls between
  // frequency-grid points and the parabola through the band-averaged peak recovers it within 1 %.
  std::vector<double> eta;
  for (int i = 0; i < 3600; ++i) eta.push_back(0.2 + 0.8 * std::cos(two_pi * i * 0.3 / 9.0 + 0.4));
  const RealisedSeaState r = realised_sea_state(eta, 0.3);
  CHECK(r.hs == Approx(4.0 * 0.8 / std::sqrt(2.0)).epsilon(1e-10));
  CHECK(r.tp == Approx(9.0).epsilon(0.01));
}

TEST_CASE("a 3 h JONSWAP record realises its Hs and Tp", "[waves]") {
  // Hs 2 m, Tp 7 s, 200 jittered frequencies, long-crested, η at one point every 0.25 s for 3 h.
  WaveSettings s = sea(SpectrumKind::jonswap, 2.0, 7.0);
  s.frequencies = 200;
  const WaveField f = make_wave_field(s, deep, 0.0, g, rho);
  // The default range [0.5, 4] ω_p leaves out the PM tail above 4 ω_p, 1 − e^{−1.25/4⁴} = 0.49 % of m0 (0.32 %
  // with the peak enhancement). At the bin centres the midpoint rule over 200 bins adds far less: within
  // 1 %. Jittered, S at a random point of each bin makes Σ A²/2 a Monte Carlo estimate of ∫S dω, which
  // scatters by 0.5 % about it over seeds (worst 2.0 % of Hs²/16 in 200; −0.25 % for seed 1): within 2 %.
  const auto m0_of = [](const WaveField& w) {
    double m0 = 0.0;
    for (const auto& c : w.components) m0 += c.amplitude * c.amplitude / 2.0;
    return m0;
  };
  WaveSettings centred = s;
  centred.frequency_jitter = false;
  CHECK(m0_of(make_wave_field(centred, deep, 0.0, g, rho)) == Approx(4.0 / 16.0).epsilon(0.01));
  CHECK(m0_of(make_wave_field(centred, deep, 0.0, g, rho)) < 4.0 / 16.0);
  CHECK(m0_of(f) == Approx(4.0 / 16.0).epsilon(0.02));
  std::vector<double> eta;
  const double dt = 0.25;
  for (int i = 0; i < 43200; ++i) eta.push_back(wave_kinematics(f, 0.0, 0.0, 0.0, i * dt).elevation);
  const RealisedSeaState r = realised_sea_state(eta, dt);
  // The record's variance departs from Σ A²/2 only through cross terms ~1/(Δω T) with Δω = 0.016 rad/s and
  // T = 3 h (below 1 %), so 4√m0 is Hs within 2 % (−0.17 % ± 0.26 % over seeds 1–40).
  CHECK(r.hs == Approx(2.0).epsilon(0.02));
  // The band-averaged peak's period scatters by 1.6 % about Tp over seeds (worst 4.0 % in 40): within 5 %.
  CHECK(r.tp == Approx(7.0).epsilon(0.05));
}
