#pragma once
// The current-speed resource of a site and the annual energy of a power curve over it (model.md §4).
#include <limits>
#include <string>
#include <vector>

namespace hydrobem {

constexpr double hours_per_year = 8766.0;

struct Resource {
  enum class Kind { weibull, histogram } kind = Kind::weibull;
  double shape = 2.0, scale = 1.0;           // Weibull k and c (m/s); Rayleigh is k = 2, c = 2 mean / √π
  std::vector<double> speed, probability;    // histogram: bin speeds (m/s) and probabilities (sum 1)

  static Resource weibull(double k, double c) { return {Kind::weibull, k, c, {}, {}}; }
  static Resource rayleigh(double mean);
};

// Probability density (1/(m/s)) of a Weibull resource at U ≥ 0.
double weibull_pdf(const Resource& r, double u);
double weibull_cdf(const Resource& r, double u);

struct EnergySummary {
  double annual_energy_Wh = 0.0;
  double mean_power_W = 0.0;
  double capacity_factor = 0.0;
  double hours_at_rated = 0.0;         // per year, power within 0.1 % of rated
  double probability_outside = 0.0;    // probability beyond the curve's speeds and outside [zero_below, zero_above]
};

// Power between the curve's speeds is linear; outside them it is zero. Continuous resources are
// integrated with composite Simpson on each interval; a histogram sums P(U_i)·p_i. Speeds below
// zero_below or above zero_above (cut-in, cut-out) are known to give no power and are not "outside".
EnergySummary annual_energy(const std::vector<double>& speed, const std::vector<double>& power, const Resource& resource,
                            double rated_power, double zero_below = 0.0,
                            double zero_above = std::numeric_limits<double>::infinity());

}  // namespace hydrobem
