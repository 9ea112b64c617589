#pragma once
// The figures a designer reads off a polar table (`hydrobem polar info`).
#include <cmath>

#include "hydrobem/polar/polar.hpp"

namespace hydrobem {

struct PolarSummary {
  double alpha_min = 0.0, alpha_max = 0.0;  // rad, range of the table
  double alpha_zero_lift = std::nan("");    // rad, first upward zero crossing of cl
  double lift_slope = std::nan("");         // 1/rad, least squares near zero lift
  double cl_max = 0.0, alpha_cl_max = 0.0;  // within ±90°
  double ld_max = 0.0, alpha_ld_max = 0.0;  // best cl/cd within ±90°
  double cp_min_at_ld_max = std::nan("");   // cp_min at the best cl/cd angle (NaN: unavailable)
};

PolarSummary summarize(const PolarTable& table);

}  // namespace hydrobem
