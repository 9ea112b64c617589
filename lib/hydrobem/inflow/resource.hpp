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

// A power curve as the energy integral sees it: power linear between the speeds, zero outside them,
// and a step at cut-in / cut-out where a parked speed neighbours an operating one (the operating
// side's power holds up to the cut speed).
struct PowerCurveSamples {
  std::vector<double> speed, power;  // increasing speeds (m/s), electrical power (W)
  std::vector<char> parked;          // 1 where the rotor is parked (below cut-in, above cut-out)
  double cut_in = 0.0, cut_out = std::numeric_limits<double>::infinity();
};

// Power at U on the curve described above.
double curve_power(const PowerCurveSamples& curve, double u);

// Continuous resources: composite Simpson on each piece between speeds and cut speeds; a histogram
// sums P(U_i)·p_i. Probability below cut-in or above cut-out counts as covered (no power there).
EnergySummary annual_energy(const PowerCurveSamples& curve, const Resource& resource, double rated_power);

}  // namespace hydrobem
