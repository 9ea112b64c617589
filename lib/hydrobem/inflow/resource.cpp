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

EnergySummary annual_energy(const std::vector<double>& speed, const std::vector<double>& power, const Resource& res,
                            double rated_power, double zero_below, double zero_above) {
  EnergySummary s;
  const auto at_rated = [&](double p) { return p >= rated_power * (1.0 - 1e-3); };
  double mean = 0.0, p_rated = 0.0, covered = 0.0;
  if (res.kind == Resource::Kind::histogram) {
    for (std::size_t i = 0; i < res.speed.size(); ++i) {
      const double u = res.speed[i], w = res.probability[i];
      if (speed.empty() || u < speed.front() || u > speed.back()) {
        if (u < zero_below || u > zero_above) covered += w;  // parked there: known to be zero
        continue;
      }
      const double p = interp_linear(speed, power, u);
      mean += w * p;
      p_rated += at_rated(p) ? w : 0.0;
      covered += w;
    }
  } else {
    constexpr int n = 64;  // Simpson panels per interval (even)
    for (std::size_t i = 0; i + 1 < speed.size(); ++i) {
      const double a = speed[i], b = speed[i + 1], h = (b - a) / n;
      for (int k = 0; k <= n; ++k) {
        const double u = a + k * h, t = static_cast<double>(k) / n;
        const double p = power[i] + t * (power[i + 1] - power[i]);
        const double w = (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * h / 3.0 * weibull_pdf(res, u);
        mean += w * p;
        p_rated += at_rated(p) ? w : 0.0;
      }
    }
    // Probability where the power is known: the curve's span, plus the tails beyond cut-in / cut-out.
    const double lo = speed.empty() ? 0.0 : speed.front(), hi = speed.empty() ? 0.0 : speed.back();
    covered = weibull_cdf(res, hi) - weibull_cdf(res, lo);
    covered += weibull_cdf(res, std::min(lo, zero_below));
    covered += 1.0 - weibull_cdf(res, std::max(hi, zero_above));
  }
  s.mean_power_W = mean;
  s.annual_energy_Wh = mean * hours_per_year;
  s.capacity_factor = rated_power > 0.0 ? mean / rated_power : 0.0;
  s.hours_at_rated = p_rated * hours_per_year;
  s.probability_outside = std::max(0.0, 1.0 - covered);
  return s;
}

}  // namespace hydrobem
