#include "hydrobem/bem/discretisation.hpp"

#include <algorithm>
#include <cmath>

#include "hydrobem/bem/solve.hpp"
#include "hydrobem/geometry/rotor.hpp"

namespace hydrobem {

namespace {
double relative(double refined, double coarse) {
  return refined == 0.0 ? (coarse == 0.0 ? 0.0 : 1.0) : (refined - coarse) / std::fabs(refined);
}
}  // namespace

double DiscretisationEstimate::cp_change() const { return relative(cp_refined, cp); }
double DiscretisationEstimate::ct_change() const { return relative(ct_refined, ct); }
double DiscretisationEstimate::change() const { return std::max(std::fabs(cp_change()), std::fabs(ct_change())); }

ElementSpec refined_elements(std::size_t stations) {
  const std::size_t n = std::clamp<std::size_t>(4 * stations, 40, 1000);
  return ElementSpec{static_cast<int>(n), Spacing::cosine};
}

DiscretisationEstimate estimate_discretisation(const Blade& blade, const Fluid& fluid, const BemOptions& options,
                                               double speed) {
  DiscretisationEstimate e;
  e.stations = blade.stations.size();
  e.refined = refined_elements(e.stations);
  if (e.stations < 2) return e;  // no interpolated set exists: nothing to compare
  Blade coarse = blade, fine = blade;
  coarse.elements = Elements::stations();
  fine.elements = e.refined;
  const Rotor rc = make_rotor(coarse);
  const double R = rc.disc_radius();
  const auto at = [&](const Rotor& rotor, double tsr) {
    return solve(rotor, fluid, OperatingPoint{speed, tsr * speed / R, 0.0, 0.0, 0.0}, options);
  };
  // Best TSR of the stations on a coarse sweep (model.md §1: λ = ΩR/U).
  double best_cp = -INFINITY;
  for (int i = 1; i <= 30; ++i) {
    const RotorPerformance p = at(rc, 0.5 * i);
    if (p.cp > best_cp) best_cp = p.cp, e.tsr = 0.5 * i, e.cp = p.cp, e.ct = p.ct;
  }
  const RotorPerformance f = at(make_rotor(fine), e.tsr);
  e.cp_refined = f.cp;
  e.ct_refined = f.ct;
  return e;
}

}  // namespace hydrobem
