#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/interp.hpp"
#include "hydrobem/polar/blend.hpp"
#include "hydrobem/polar/element_polar.hpp"

using namespace hydrobem;

namespace {

PolarTable table(double re, int n, double cl_slope, double cd0, double shift) {
  PolarTable t;
  t.re = re;
  for (int i = 0; i < n; ++i) {
    const double a = -pi + 2.0 * pi * i / (n - 1) + (i > 0 && i < n - 1 ? shift : 0.0);
    t.alpha.push_back(a);
    t.cl.push_back(cl_slope * std::sin(a) * std::cos(a) + 0.1 * (i % 3));
    t.cd.push_back(cd0 + std::fabs(std::sin(a)));
    t.cp_min.push_back(-1.0 - std::fabs(a));
  }
  return t;
}

double value(const PolarTable& t, const std::vector<double>& c, double a) { return interp_linear(t.alpha, c, a); }

}  // namespace

TEST_CASE("a single-table polar is looked up linearly in alpha - whatever the Reynolds number", "[element_polar]") {
  const Polar p{"one", {table(1e6, 37, 2.0, 0.01, 0.0)}};
  const ElementPolar e = ElementPolar::from(p);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> d(-pi, pi);
  for (int k = 0; k < 1000; ++k) {
    const double a = d(gen);
    const auto c = e.lookup(a, k * 1e4);
    REQUIRE(c.cl == Approx(value(p.tables[0], p.tables[0].cl, a)).margin(1e-14));
    REQUIRE(c.cd == Approx(value(p.tables[0], p.tables[0].cd, a)).margin(1e-14));
  }
  CHECK_FALSE(e.re_dependent());
}

TEST_CASE("blending two airfoils on different alpha grids is exact at every alpha", "[element_polar]") {
  const Polar a{"a", {table(1e6, 37, 2.0, 0.01, 0.0)}}, b{"b", {table(1e6, 51, 1.5, 0.02, 0.013)}};
  const double w = 0.3;
  const ElementPolar e = ElementPolar::blend(a, b, w);
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> d(-pi, pi);
  for (int k = 0; k < 2000; ++k) {
    const double x = d(gen);
    const double cl = (1 - w) * value(a.tables[0], a.tables[0].cl, x) + w * value(b.tables[0], b.tables[0].cl, x);
    const double cp = (1 - w) * value(a.tables[0], a.tables[0].cp_min, x) + w * value(b.tables[0], b.tables[0].cp_min, x);
    const auto c = e.lookup(x, 1e6);
    REQUIRE(c.cl == Approx(cl).margin(1e-13));
    REQUIRE(c.cp_min == Approx(cp).margin(1e-13));
  }
}

TEST_CASE("Reynolds interpolation is linear between tables and clamped outside", "[element_polar]") {
  const Polar p{"re", {table(1e6, 37, 2.0, 0.01, 0.0), table(3e6, 41, 2.4, 0.005, 0.01)}};
  const ElementPolar e = ElementPolar::from(p);
  CHECK(e.re_dependent());
  const double x = 0.1234;
  const double lo = value(p.tables[0], p.tables[0].cl, x), hi = value(p.tables[1], p.tables[1].cl, x);
  CHECK(e.lookup(x, 2e6).cl == Approx(0.5 * (lo + hi)).margin(1e-13));
  CHECK(e.lookup(x, 1.5e6).cl == Approx(0.75 * lo + 0.25 * hi).margin(1e-13));
  CHECK(e.lookup(x, 1e5).cl == Approx(lo).margin(1e-13));
  CHECK(e.lookup(x, 1e8).cl == Approx(hi).margin(1e-13));
}

TEST_CASE("alpha is wrapped to (-pi - pi)", "[element_polar]") {
  const ElementPolar e = ElementPolar::from(Polar{"w", {table(1e6, 37, 2.0, 0.01, 0.0)}});
  for (double a : {-3.0, -0.5, 0.2, 2.9}) {
    CHECK(e.lookup(a + 2 * pi, 1e6).cl == Approx(e.lookup(a, 1e6).cl).margin(1e-12));
    CHECK(e.lookup(a - 4 * pi, 1e6).cd == Approx(e.lookup(a, 1e6).cd).margin(1e-12));
  }
}

TEST_CASE("cp_min is available only when both blended airfoils carry it", "[element_polar]") {
  PolarTable no_cp = table(1e6, 37, 2.0, 0.01, 0.0);
  no_cp.cp_min.clear();
  const Polar a{"a", {table(1e6, 37, 2.0, 0.01, 0.0)}}, b{"b", {no_cp}};
  CHECK(ElementPolar::from(a).has_cp_min());
  CHECK_FALSE(ElementPolar::blend(a, b, 0.5).has_cp_min());
  CHECK(std::isnan(ElementPolar::blend(a, b, 0.5).lookup(0.1, 1e6).cp_min));
}

TEST_CASE("a polar blend keeps only the alpha range both cover, on the union of their grids", "[element_polar][blend]") {
  // Uncorrected data: a over [-10, 20] deg every 2 deg, b over [-6, 24] deg every 3 deg; both linear in α.
  const auto linear = [](double lo, double hi, double step, double slope, double cd) {
    PolarTable t;
    t.re = 1e6;
    for (double d = lo; d <= hi + 1e-12; d += step) {
      t.alpha.push_back(d * pi / 180.0);
      t.cl.push_back(slope * d * pi / 180.0);
      t.cd.push_back(cd);
    }
    return Polar{"p", {t}};
  };
  const Polar a = linear(-10, 20, 2, 6.0, 0.01), b = linear(-6, 24, 3, 5.0, 0.03);
  const Polar m = blend(a, b, 0.25);
  REQUIRE(m.tables.size() == 1u);
  const PolarTable& t = m.tables[0];
  CHECK(t.alpha.front() == Approx(-6 * pi / 180.0).epsilon(1e-14));
  CHECK(t.alpha.back() == Approx(20 * pi / 180.0).epsilon(1e-14));
  CHECK(t.size() == 18u);  // a's 14 points in [-6, 20] and b's 9, of which -6, 0, 6, 12 and 18 are common
  for (std::size_t i = 0; i < t.size(); ++i) {
    CHECK(t.cl[i] == Approx((0.75 * 6.0 + 0.25 * 5.0) * t.alpha[i]).margin(1e-13));
    CHECK(t.cd[i] == Approx(0.015).epsilon(1e-14));
  }
  CHECK(t.cm.empty());
  CHECK(t.cp_min.empty());
  CHECK_THROWS_AS(blend(linear(-10, 0, 2, 6.0, 0.01), linear(2, 10, 2, 6.0, 0.01), 0.5), std::invalid_argument);
}
