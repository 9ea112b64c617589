// The quasi-static catenary against its closed forms (model.md §10; issue 19 acceptance 1). The reference
// evaluates the textbook forms directly in long double (no rearrangement): given H and V it gives the
// fairlead's (x_F, z_F), and the solver must recover H and V from them.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "hydrobem/mooring/catenary.hpp"

using namespace hydrobem;

namespace {

using ld = long double;

// Jonkman (2007) / MAP++: suspended, and resting on the seabed over L_B = L − V/w (no friction).
std::pair<double, double> closed_form(const CatenaryLine& l, ld H, ld V) {
  const ld L = l.length, w = l.weight, EA = l.ea;
  if (l.seabed && V < w * L) {
    const ld LB = L - V / w;
    const ld x = LB + (H / w) * std::asinh(V / H) + H * L / EA;
    const ld z = (H / w) * (std::sqrt(1 + (V / H) * (V / H)) - 1) + V * V / (2 * EA * w);
    return {static_cast<double>(x), static_cast<double>(z)};
  }
  const ld Va = V - w * L;
  const ld x = (H / w) * (std::asinh(V / H) - std::asinh(Va / H)) + H * L / EA;
  const ld z = (H / w) * (std::sqrt(1 + (V / H) * (V / H)) - std::sqrt(1 + (Va / H) * (Va / H))) + (V * L - w * L * L / 2) / EA;
  return {static_cast<double>(x), static_cast<double>(z)};
}

struct Draw {
  CatenaryLine line;
  double h, v;
};

// Lines of 20–500 m, 5–2000 N/m, EA 1e6–1e10 N, fairlead tensions of 0.05–20 times the line's weight.
Draw draw(std::mt19937_64& rng, bool seabed) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, u(rng)); };
  Draw d;
  d.line.length = log_uniform(20.0, 500.0);
  d.line.weight = log_uniform(5.0, 2000.0);
  d.line.ea = log_uniform(1e6, 1e10);
  d.line.seabed = seabed;
  const double wl = d.line.weight * d.line.length;
  d.h = wl * log_uniform(0.05, 20.0);
  // Seabed: half resting (V < wL), half lifted off it; suspended: V anywhere from −wL to 3wL.
  d.v = seabed ? wl * (u(rng) < 0.5 ? 0.05 + 0.9 * u(rng) : 1.0 + 2.0 * u(rng)) : wl * (-1.0 + 4.0 * u(rng));
  return d;
}

}  // namespace

TEST_CASE("catenary: H and V from the closed forms' fairlead position, suspended and on the seabed", "[mooring][catenary]") {
  std::mt19937_64 rng(20261220);
  for (bool seabed : {false, true}) {
    int solved = 0, skipped = 0;
    double worst = 0.0;
    for (int k = 0; k < 4000; ++k) {
      const Draw d = draw(rng, seabed);
      const auto [x, z] = closed_form(d.line, d.h, d.v);
      if (std::hypot(x, z) > d.line.length * (1.0 + catenary_max_strain)) {
        ++skipped;  // beyond the stretch a catenary may take: refused, checked below
        continue;
      }
      const CatenarySolution s = solve_catenary(d.line, x, z);
      INFO("seabed " << seabed << " L " << d.line.length << " w " << d.line.weight << " EA " << d.line.ea << " H " << d.h << " V " << d.v
                     << " -> x " << x << " z " << z << ": H " << s.h << " V " << s.v << " after " << s.iterations);
      REQUIRE(s.converged());
      const double scale = std::hypot(d.h, d.v);
      const double err = std::max(std::fabs(s.h - d.h), std::fabs(s.v - d.v)) / scale;
      worst = std::max(worst, err);
      REQUIRE(err < 1e-8);
      // The anchor's share: V_a = V − wL hanging, 0 where the line rests on the seabed (H alone).
      const double wl = d.line.weight * d.line.length;
      if (seabed && d.v < wl) {
        CHECK(s.laid == Approx(d.line.length - d.v / d.line.weight).epsilon(1e-7));
        CHECK(s.anchor_v == 0.0);
      } else {
        CHECK(s.anchor_v == Approx(d.v - wl).margin(1e-8 * scale));
      }
      CHECK(s.anchor_h == Approx(s.h).epsilon(1e-15));
      ++solved;
    }
    INFO("seabed " << seabed << ": " << solved << " solved, worst relative error " << worst);
    CHECK(solved > 3000);
    CHECK(skipped < 1000);
  }
}

TEST_CASE("catenary: the line's shape ends at the fairlead, each piece stretched by T/EA", "[mooring][catenary]") {
  for (bool seabed : {false, true}) {
    CatenaryLine line{110.0, 300.0, 5e7, seabed};
    const double x = 90.0, z = 45.0;
    const CatenarySolution s = solve_catenary(line, x, z);
    REQUIRE(s.converged());
    const Eigen::Vector2d end = catenary_point(line, s, x, line.length);
    CHECK(end.x() == Approx(x).margin(1e-8));
    CHECK(end.y() == Approx(z).margin(1e-8));
    CHECK(catenary_point(line, s, x, 0.0).norm() < 1e-12);
    // Between two nearby points the stretched length is ds (1 + T/EA), T the tension there.
    const double ds = 1e-3;
    for (double sv : {5.0, 55.0, 105.0}) {
      const double stretched = (catenary_point(line, s, x, sv + ds) - catenary_point(line, s, x, sv)).norm();
      const double mid = sv + 0.5 * ds;  // the vertical tension grows by w per metre from the anchor or the touchdown
      const double va = s.laid > 0.0 ? line.weight * std::max(mid - s.laid, 0.0) : s.anchor_v + line.weight * mid;
      const double t = std::hypot(s.h, va);
      CHECK(stretched / ds == Approx(1.0 + t / line.ea).epsilon(1e-9));
    }
  }
}

TEST_CASE("catenary: the slack limit, a fairlead right above the anchor, and the line flat on the seabed", "[mooring][catenary]") {
  const CatenaryLine line{100.0, 200.0, 1e8, true};
  // Slack: the hanging part from the fairlead (60 m and its stretch) reaches the seabed, the rest lies there.
  const double z = 60.0;
  const CatenarySolution slack = solve_catenary(line, 20.0, z);
  REQUIRE(slack.converged());
  CHECK(slack.h == 0.0);
  const double hang = slack.v / line.weight;
  CHECK(hang + line.weight * hang * hang / (2.0 * line.ea) == Approx(z).epsilon(1e-14));
  CHECK(slack.laid == Approx(line.length - hang).epsilon(1e-14));
  // Pulled taut from there, H grows from zero continuously: the first solution beyond the slack span.
  const double edge = line.length - hang;
  const CatenarySolution just = solve_catenary(line, edge * (1.0 + 1e-7), z);
  REQUIRE(just.converged());
  CHECK(just.h >= 0.0);
  CHECK(just.h < 1e-3 * line.weight * line.length);
  CHECK(just.v == Approx(slack.v).epsilon(1e-3));
  // Right above the anchor on a line lifted off the seabed: vertical, V = wL + EA(z − L − wL²/2EA)/L.
  const double high = 100.5;
  const CatenarySolution vertical = solve_catenary(line, 0.0, high);
  REQUIRE(vertical.converged());
  CHECK(vertical.h == 0.0);
  CHECK(vertical.v == Approx((high - line.length) * line.ea / line.length + 0.5 * line.weight * line.length).epsilon(1e-14));
  // And at a tiny span, the same within the span's effect.
  const CatenarySolution near = solve_catenary(line, 1e-6, high);
  REQUIRE(near.converged());
  CHECK(near.v == Approx(vertical.v).epsilon(1e-6));
  CHECK(near.h < 1.0);
  // Without a seabed the line folds below its lower end: each end carries its share, V − V_a = wL.
  const CatenaryLine free{100.0, 200.0, 1e8, false};
  const CatenarySolution folded = solve_catenary(free, 0.0, 30.0);
  REQUIRE(folded.converged());
  CHECK(folded.v - folded.anchor_v == Approx(free.weight * free.length).epsilon(1e-14));
  CHECK((folded.v / free.weight) - (-folded.anchor_v / free.weight) ==
        Approx(30.0 / (1.0 + free.weight * free.length / (2.0 * free.ea))).epsilon(1e-12));
  // The fairlead on the seabed beyond the line's length: stretched flat, H = EA (x/L − 1), nothing vertical.
  const CatenarySolution flat = solve_catenary(line, 100.2, 0.0);
  REQUIRE(flat.converged());
  CHECK(flat.h == Approx(line.ea * 0.002).epsilon(1e-12));
  CHECK(flat.v == 0.0);
}

TEST_CASE("catenary: the taut limit is the straight elastic bar, and beyond the stretch it may take it is refused", "[mooring][catenary]") {
  // A line of negligible weight beyond its length: straight, T = EA (D/L − 1) along the chord.
  const CatenaryLine line{100.0, 1e-6, 1e7, false};
  const double x = 80.0, z = 60.5;  // D = 100.300...
  const CatenarySolution s = solve_catenary(line, x, z);
  REQUIRE(s.converged());
  const double d = std::hypot(x, z), t = line.ea * (d / line.length - 1.0);
  CHECK(s.h == Approx(t * x / d).epsilon(1e-6));
  CHECK(s.v == Approx(t * z / d).epsilon(1e-6));
  // Approached with weight: the fairlead carries half the weight's component along the chord on top of the
  // bar's tension, T_F − T_bar → (wL/2)(z/D), the rest falling faster than w.
  double last = 1.0;
  for (double w : {5.0, 0.5, 0.05, 0.005}) {
    const CatenarySolution sw = solve_catenary(CatenaryLine{100.0, w, 1e7, false}, x, z);
    REQUIRE(sw.converged());
    const double ratio = (std::hypot(sw.h, sw.v) - t) / (0.5 * w * 100.0 * z / d);
    INFO("w " << w << ": (T - T_bar) / (wL z / 2D) = " << ratio);
    CHECK(std::fabs(ratio - 1.0) < 0.5 * last);
    last = std::fabs(ratio - 1.0);
  }
  CHECK(last < 1e-3);
  // Beyond the stretch: refused, not solved.
  const double far = line.length * (1.0 + catenary_max_strain) * 1.0001;
  CHECK(solve_catenary(line, far, 0.0).status == CatenaryStatus::overstretched);
  CHECK(solve_catenary(line, far * 0.6, far * 0.8).status == CatenaryStatus::overstretched);
}

TEST_CASE("catenary: loads in the earth frame point from the fairlead toward the anchor", "[mooring][catenary]") {
  const CatenaryLine line{110.0, 300.0, 5e7, true};
  const Eigen::Vector3d anchor(-100.0, -20.0, -50.0), fairlead(-3.0, 10.0, -5.0);
  const CatenaryLoads l = catenary_loads(line, anchor, fairlead);
  REQUIRE(l.solution.converged());
  const Eigen::Vector3d horizontal(97.0, 30.0, 0.0);
  CHECK(l.span == Approx(horizontal.norm()));
  CHECK((l.on_fairlead.head<2>().normalized() + horizontal.head<2>().normalized()).norm() < 1e-14);
  CHECK(l.on_fairlead.z() == Approx(-l.solution.v));
  // The line's weight closes the balance: fairlead + anchor + the line's weight = 0 (the seabed carries
  // the laid part's weight).
  const double carried = line.weight * (line.length - l.solution.laid);
  const Eigen::Vector3d sum = l.on_fairlead + l.on_anchor;
  CHECK(sum.head<2>().norm() < 1e-9 * l.solution.h);
  CHECK(-sum.z() == Approx(carried).epsilon(1e-12));
}
