#pragma once
// How far a blade's stations, used as its analysis elements, are from a converged span integral
// (model.md §3): one refinement at the rotor's best TSR.
#include <cstddef>

#include "hydrobem/bem/options.hpp"
#include "hydrobem/geometry/blade.hpp"
#include "hydrobem/inflow/fluid.hpp"

namespace hydrobem {

// Relative change in Cp or Ct beyond which a discretisation is worth a warning (and which a shipped
// blade's elements must meet against 4x as many).
inline constexpr double discretisation_tolerance = 1e-3;

struct DiscretisationEstimate {
  std::size_t stations = 0;  // elements of the coarse set: the stations
  ElementSpec refined;       // the cosine-spaced set compared with
  double tsr = 0.0;          // the stations' best TSR on a 0.5-step sweep over [0.5, 15]
  double cp = 0.0, ct = 0.0;                  // with the stations
  double cp_refined = 0.0, ct_refined = 0.0;  // with the refined elements

  double cp_change() const;  // (refined − stations) / |refined|
  double ct_change() const;
  // The larger of |cp_change| and |ct_change|.
  double change() const;
};

// The refined set: 4x the stations, at least 40 and at most 1000 elements, cosine-spaced. Cosine
// spacing converges at order 2 even with Prandtl's tip and hub loss (uniform: about 1 to 1.5), so the
// refined set is itself close to converged and the difference is nearly the stations' whole error.
ElementSpec refined_elements(std::size_t stations);

// Cp and Ct of the blade's stations as elements against refined_elements(), at the TSR of the
// stations' best Cp, axial uniform flow at `speed` (m/s, > 0; sets the Reynolds number), zero pitch.
// A blade of one station has no interpolated set: all figures stay 0. Costs a few milliseconds
// (30 solves of the stations and one of the refined rotor).
DiscretisationEstimate estimate_discretisation(const Blade& blade, const Fluid& fluid, const BemOptions& options,
                                               double speed);

}  // namespace hydrobem
