#include <catch2/catch.hpp>
#include <cmath>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/interp.hpp"
#include "hydrobem/polar/viterna.hpp"

using namespace hydrobem;

namespace {

// A pre-/post-stall table like XFoil's: −10°…20°, cl_max at 14°.
PolarTable xfoil_like() {
  PolarTable t;
  t.re = 1e6;
  for (double a = -10.0; a <= 20.0 + 1e-9; a += 1.0) {
    const double r = a * deg;
    t.alpha.push_back(r);
    t.cl.push_back(a <= 14.0 ? 0.4 + 2.0 * pi * r : 0.4 + 2.0 * pi * 14.0 * deg - 0.05 * (a - 14.0));
    t.cd.push_back(0.008 + 0.5 * r * r);
    t.cm.push_back(-0.1);
    t.cp_min.push_back(-1.0 - 10.0 * r * r);
  }
  return t;
}

double at(const PolarTable& t, const std::vector<double>& col, double a) { return interp_linear(t.alpha, col, a); }

}  // namespace

TEST_CASE("Viterna extension spans 360 degrees and keeps the data up to the cl_max point", "[viterna]") {
  const PolarTable in = xfoil_like();
  ViternaOptions o;
  o.aspect_ratio = 8.0;
  const PolarTable out = extend_360(in, o);
  REQUIRE(covers_360(out));
  for (std::size_t i = 1; i < out.size(); ++i) REQUIRE(out.alpha[i] > out.alpha[i - 1]);
  for (std::size_t i = 0; i < in.size() && in.alpha[i] <= 14.0 * deg + 1e-12; ++i) {
    CHECK(at(out, out.cl, in.alpha[i]) == Approx(in.cl[i]).margin(1e-12));
    CHECK(at(out, out.cd, in.alpha[i]) == Approx(in.cd[i]).margin(1e-12));
  }
}

TEST_CASE("Viterna form: matching at alpha_s - flat plate to 90 deg - mirrored x0.7 - periodic", "[viterna]") {
  const PolarTable in = xfoil_like();
  ViternaOptions o;
  o.aspect_ratio = 8.0;
  const PolarTable out = extend_360(in, o);
  // Independent restatement of model.md §2 with α_s = 14°.
  const double as = 14.0 * deg, cls = 0.4 + 2.0 * pi * as, cds = 0.008 + 0.5 * as * as;
  const double cdmax = 1.11 + 0.018 * 8.0;
  const double A = (cls - cdmax * std::sin(as) * std::cos(as)) * std::sin(as) / std::pow(std::cos(as), 2);
  const double B = (cds - cdmax * std::pow(std::sin(as), 2)) / std::cos(as);
  const auto cl_v = [&](double a) { return cdmax / 2 * std::sin(2 * a) + A * std::pow(std::cos(a), 2) / std::sin(a); };
  const auto cd_v = [&](double a) { return cdmax * std::pow(std::sin(a), 2) + B * std::cos(a); };
  CHECK(cl_v(as) == Approx(cls).epsilon(1e-12));  // the form is continuous at the junction
  CHECK(cd_v(as) == Approx(cds).epsilon(1e-12));
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double a = out.alpha[i];
    if (a > as + 1e-9 && a <= 0.5 * pi) {
      CHECK(out.cl[i] == Approx(cl_v(a)).margin(1e-12));
      CHECK(out.cd[i] == Approx(std::max(cd_v(a), 0.001)).margin(1e-12));
    }
    if (a > 0.5 * pi + 1e-9 && a < pi - as - 1e-9) CHECK(out.cl[i] == Approx(-0.7 * cl_v(pi - a)).margin(1e-12));
    CHECK(out.cd[i] >= 0.001);
  }
  CHECK(at(out, out.cl, 0.5 * pi) == Approx(0.0).margin(1e-12));   // near 0 at +90°
  CHECK(at(out, out.cl, -0.5 * pi) == Approx(0.0).margin(1e-12));  // and at −90°
  CHECK(at(out, out.cd, 0.5 * pi) == Approx(cdmax).epsilon(1e-12));
  CHECK(out.cl.front() == 0.0);
  CHECK(out.cl.back() == Approx(0.0).margin(1e-15));
  CHECK(out.cd.front() == Approx(out.cd.back()).epsilon(1e-12));
  // Continuity across the whole table: no jump larger than the steepest slope × step allows.
  for (std::size_t i = 1; i < out.size(); ++i) CHECK(std::fabs(out.cl[i] - out.cl[i - 1]) < 0.2);
}

TEST_CASE("Viterna leaves cm and cp_min unavailable beyond the data", "[viterna]") {
  const PolarTable out = extend_360(xfoil_like(), ViternaOptions{});
  REQUIRE(out.has_cp_min());
  CHECK(std::isnan(at(out, out.cp_min, 60.0 * deg)));
  CHECK(std::isnan(at(out, out.cm, -120.0 * deg)));
  CHECK(at(out, out.cp_min, 5.0 * deg) == Approx(-1.0 - 10.0 * std::pow(5.0 * deg, 2)).epsilon(1e-12));
}

TEST_CASE("CDmax follows the aspect ratio and is raised to the data's largest cd", "[viterna]") {
  PolarTable t = xfoil_like();
  ViternaOptions o;
  o.aspect_ratio = 20.0;
  CHECK(at(extend_360(t, o), extend_360(t, o).cd, 0.5 * pi) == Approx(1.11 + 0.018 * 20.0).epsilon(1e-12));
  o.cd_max = 0.05;  // below the data's max cd (≈ 0.069 at 20°)
  const PolarTable out = extend_360(t, o);
  double data_max = 0.0;
  for (double c : t.cd) data_max = std::max(data_max, c);
  CHECK(at(out, out.cd, 0.5 * pi) == Approx(data_max).epsilon(1e-12));
}

TEST_CASE("a user-chosen stall angle moves the matching point", "[viterna]") {
  ViternaOptions o;
  o.alpha_stall = 10.0 * deg;
  const PolarTable out = extend_360(xfoil_like(), o);
  const double cl10 = 0.4 + 2.0 * pi * 10.0 * deg;
  CHECK(at(out, out.cl, 10.0 * deg) == Approx(cl10).epsilon(1e-12));
  CHECK(at(out, out.cl, 12.0 * deg) != Approx(0.4 + 2.0 * pi * 12.0 * deg).epsilon(1e-3));  // beyond α_s: Viterna
}

TEST_CASE("a table reaching below -alpha_s is matched on its own lowest point (continuous)", "[viterna]") {
  PolarTable t;
  for (double a = -20.0; a <= 16.0 + 1e-9; a += 2.0) {
    t.alpha.push_back(a * deg);
    t.cl.push_back(a <= 12 ? 0.1 * a : 1.2 - 0.05 * (a - 12));
    t.cd.push_back(0.01 + 0.001 * a * a);
  }
  const PolarTable out = extend_360(t, ViternaOptions{});
  // Just below the data's first point the extension continues from (−20°, −2.0).
  const double below = at(out, out.cl, -20.0 * deg - 0.2 * deg);
  CHECK(below == Approx(-2.0).margin(0.05));
}
