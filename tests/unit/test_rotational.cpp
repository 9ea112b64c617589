// 3-D rotational corrections (model.md §2) against values worked by hand.
#include <catch2/catch.hpp>
#include <cmath>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/polar/rotational.hpp"

using namespace hydrobem;

namespace {
// Thin-airfoil-like table: cl = 0.1/deg (α + 4°) up to 12°, then flat 1.4 to 25°; cd = 0.008 + 0.0002 α².
PolarTable table() {
  PolarTable t;
  for (double a = -10.0; a <= 25.0 + 1e-9; a += 1.0) {
    t.alpha.push_back(a * deg);
    t.cl.push_back(a <= 10.0 ? 0.1 * (a + 4.0) : 1.4);
    t.cd.push_back(0.008 + 0.0002 * a * a);
  }
  return t;
}
}  // namespace

TEST_CASE("Du-Selig factors equal the hand computation", "[rotational]") {
  // λ = 7: Λ = 7/√50 = 0.989949; r/R = 0.3 → n = 1/(Λ r/R) = 3.367175; c/r = 0.25:
  // f_cl = [1.6·0.25/0.1267 · (1 − 0.25ⁿ)/(1 + 0.25ⁿ) − 1]/(2π) = 0.3339569, f_cd with n/2 = 0.2545221.
  const auto f = rotational_factors(RotationalCorrection::du_selig, 0.3, 0.25, 7.0);
  CHECK(f.f_cl == Approx(0.3339569).epsilon(1e-6));
  CHECK(f.f_cd == Approx(0.2545221).epsilon(1e-6));
}

TEST_CASE("Snel factor is 3 (c/r)^2 and leaves drag alone", "[rotational]") {
  const auto f = rotational_factors(RotationalCorrection::snel, 0.5, 0.2, 6.0);
  CHECK(f.f_cl == Approx(0.12).epsilon(1e-14));
  CHECK(f.f_cd == 0.0);
}

TEST_CASE("both corrections vanish as c/r goes to 0", "[rotational]") {
  for (auto m : {RotationalCorrection::du_selig, RotationalCorrection::snel}) {
    // At r/R = 0.9, c/r = 0.02 the raw Du-Selig factors are -0.1199 and -0.1270: clamped to 0.
    const auto f = rotational_factors(m, 0.9, 0.02, 7.0);
    CHECK(f.f_cl == Approx(0.0).margin(1.3e-3));
    CHECK(f.f_cd == 0.0);
    const auto tiny = rotational_factors(m, 0.5, 1e-6, 7.0);
    CHECK(tiny.f_cl == Approx(0.0).margin(1e-11));
    const PolarTable t = table();
    const PolarTable out = correct_3d(t, m, 0.5, 1e-6, 7.0);
    for (std::size_t i = 0; i < t.size(); ++i) {
      CHECK(out.cl[i] == Approx(t.cl[i]).margin(1e-10));
      CHECK(out.cd[i] == Approx(t.cd[i]).margin(1e-12));
    }
  }
}

TEST_CASE("the linear lift fit finds the slope and zero-lift angle of the attached range", "[rotational]") {
  const auto lin = linear_lift(table());
  REQUIRE(lin);
  CHECK(lin->slope == Approx(0.1 / deg).epsilon(1e-12));
  CHECK(lin->alpha0 == Approx(-4.0 * deg).margin(1e-12));
}

TEST_CASE("Snel raises stalled lift toward the linear line by 3 (c/r)^2 - nothing below zero lift", "[rotational]") {
  const PolarTable t = table();
  const PolarTable out = correct_3d(t, RotationalCorrection::snel, 0.3, 0.2, 6.0);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double a = t.alpha[i] / deg;
    const double cl_lin = 0.1 * (a + 4.0);
    // Hand formula: cl3D = cl + 0.12 (cl_lin − cl) for α ≥ α₀ (= −4°), weight 1 below 30°.
    const double expected = a < -4.0 ? t.cl[i] : t.cl[i] + 0.12 * (cl_lin - t.cl[i]);
    CHECK(out.cl[i] == Approx(expected).margin(1e-12));
    CHECK(out.cd[i] == t.cd[i]);
  }
  // At 20°: cl = 1.4, cl_lin = 2.4 → 1.4 + 0.12 = 1.52.
  CHECK(out.cl[30] == Approx(1.52).epsilon(1e-12));
}

TEST_CASE("Du-Selig lowers drag by f_cd (cd - cd0) and fades out from 30 to 90 deg", "[rotational]") {
  PolarTable t;
  for (double a : {-4.0, 0.0, 10.0, 30.0, 60.0, 90.0}) {
    t.alpha.push_back(a * deg);
    t.cl.push_back(a <= 10 ? 0.1 * (a + 4.0) : 1.0);
    t.cd.push_back(0.01 + 0.01 * a);
  }
  t.alpha.insert(t.alpha.begin() + 1, -2.0 * deg), t.cl.insert(t.cl.begin() + 1, 0.2), t.cd.insert(t.cd.begin() + 1, -0.01 + 0.03);
  const auto f = rotational_factors(RotationalCorrection::du_selig, 0.3, 0.25, 7.0);
  const PolarTable out = correct_3d(t, RotationalCorrection::du_selig, 0.3, 0.25, 7.0);
  const double cd0 = 0.01 - 0.04;  // the table's smallest cd, at −4°
  // 60° lies half way through the fade: weight 0.5; 90°: weight 0.
  const std::size_t i60 = 5, i90 = 6;
  CHECK(out.cd[i60] == Approx(t.cd[i60] - 0.5 * f.f_cd * (t.cd[i60] - cd0)).epsilon(1e-12));
  CHECK(out.cl[i60] == Approx(1.0 + 0.5 * f.f_cl * (0.1 / deg * (60.0 * deg + 4.0 * deg) - 1.0)).epsilon(1e-9));
  CHECK(out.cl[i90] == t.cl[i90]);
  CHECK(out.cd[i90] == t.cd[i90]);
}
