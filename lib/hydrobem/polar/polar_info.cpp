#include "hydrobem/polar/polar_info.hpp"

#include "hydrobem/core/constants.hpp"
#include "hydrobem/polar/rotational.hpp"

namespace hydrobem {

PolarSummary summarize(const PolarTable& t) {
  PolarSummary s;
  if (t.size() == 0) return s;
  s.alpha_min = t.alpha.front();
  s.alpha_max = t.alpha.back();
  if (const auto lin = linear_lift(t)) {
    s.alpha_zero_lift = lin->alpha0;
    s.lift_slope = lin->slope;
  }
  bool first = true;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::fabs(t.alpha[i]) > 0.5 * pi) continue;  // attached-flow side only
    if (first || t.cl[i] > s.cl_max) s.cl_max = t.cl[i], s.alpha_cl_max = t.alpha[i];
    const double ld = t.cd[i] > 0.0 ? t.cl[i] / t.cd[i] : 0.0;
    if (first || ld > s.ld_max) {
      s.ld_max = ld, s.alpha_ld_max = t.alpha[i];
      s.cp_min_at_ld_max = t.has_cp_min() ? t.cp_min[i] : std::nan("");
    }
    first = false;
  }
  return s;
}

}  // namespace hydrobem
