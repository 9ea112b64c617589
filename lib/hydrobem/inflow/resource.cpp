#include "hydrobem/inflow/resource.hpp"

#include <algorithm>
#include <cmath>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/interp.hpp"

namespace hydrobem {

Resource Resource::rayleigh(double mean) { return weibull(2.0, 2.0 * mean / std::sqrt(pi)); }

double weibull_pdf(const Resource& r, double u) {
  if (u <= 0.0) return 0.0;
  const double x = u / r.scale;
  return r.shape / r.scale * std::pow(x, r.shape - 1.0) * std::exp(-std::pow(x, r.shape));
}

double weibull_cdf(const Resource& r, double u) { return u <= 0.0 ? 0.0 : 1.0 - std::exp(-std::pow(u / r.scale, r.shape)); }

namespace {

// Interval i of the curve cut where a parked end meets an operating one: [a, c] and [c, b].
double cut_point(const PowerCurveSamples& c, std::size_t i) {
  const double a = c.speed[i], b = c.speed[i + 1];
  if (c.parked[i] == c.parked[i + 1]) return b;
  const double cut = c.parked[i] ? c.cut_in : c.cut_out;
  return cut >= a && cut <= b ? cut : 0.5 * (a + b);  // a cut speed on a listed speed is the step itself
}

}  // namespace

double curve_power(const PowerCurveSamples& c, double u) {
  const auto& s = c.speed;
  if (s.empty() || u < s.front() || u > s.back()) return 0.0;
  if (s.size() == 1) return c.power.front();
  const Segment seg = locate(s, u);
  const std::size_t i = seg.i;
  if (c.parked[i] != c.parked[i + 1]) {  // a step at the cut speed
    const double cut = cut_point(c, i);
    const std::size_t side = u < cut ? i : i + 1;
    return c.parked[side] ? 0.0 : c.power[side];
  }
  return c.power[i] + seg.t * (c.power[i + 1] - c.power[i]);
}

EnergySummary annual_energy(const PowerCurveSamples& c, const Resource& res, double rated_power) {
  EnergySummary s;
  const auto at_rated = [&](double p) { return p >= rated_power * (1.0 - 1e-3); };
  double mean = 0.0, p_rated = 0.0, covered = 0.0;
  const auto& speed = c.speed;
  if (res.kind == Resource::Kind::histogram) {
    for (std::size_t i = 0; i < res.speed.size(); ++i) {
      const double u = res.speed[i], w = res.probability[i];
      if (speed.empty() || u < speed.front() || u > speed.back()) {
        if (u < c.cut_in || u > c.cut_out) covered += w;  // parked there: known to be zero
        continue;
      }
      const double p = curve_power(c, u);
      mean += w * p;
      p_rated += at_rated(p) ? w : 0.0;
      covered += w;
    }
  } else {
    constexpr int n = 64;  // Simpson panels per piece (even)
    const auto piece = [&](double a, double b, double pa, double pb) {
      const double h = (b - a) / n;
      for (int k = 0; k <= n; ++k) {
        const double u = a + k * h, p = pa + (pb - pa) * k / n;
        const double w = (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * h / 3.0 * weibull_pdf(res, u);
        mean += w * p;
        p_rated += at_rated(p) ? w : 0.0;
      }
    };
    for (std::size_t i = 0; i + 1 < speed.size(); ++i) {
      const double a = speed[i], b = speed[i + 1];
      if (c.parked[i] == c.parked[i + 1]) {
        piece(a, b, c.power[i], c.power[i + 1]);
      } else {
        const double cut = cut_point(c, i);
        const double pa = c.parked[i] ? 0.0 : c.power[i], pb = c.parked[i + 1] ? 0.0 : c.power[i + 1];
        piece(a, cut, pa, pa);
        piece(cut, b, pb, pb);
      }
    }
    // Probability where the power is known: the curve's span, plus the tails beyond cut-in / cut-out.
    const double lo = speed.empty() ? 0.0 : speed.front(), hi = speed.empty() ? 0.0 : speed.back();
    covered = weibull_cdf(res, hi) - weibull_cdf(res, lo);
    covered += weibull_cdf(res, std::min(lo, c.cut_in));
    covered += 1.0 - weibull_cdf(res, std::max(hi, c.cut_out));
  }
  s.mean_power_W = mean;
  s.annual_energy_Wh = mean * hours_per_year;
  s.capacity_factor = rated_power > 0.0 ? mean / rated_power : 0.0;
  s.hours_at_rated = p_rated * hours_per_year;
  s.probability_outside = std::max(0.0, 1.0 - covered);
  return s;
}

}  // namespace hydrobem
