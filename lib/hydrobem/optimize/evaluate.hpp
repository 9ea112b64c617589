#pragma once
// One evaluation of a design (model.md §9): the objective NLopt minimises and the inequality constraints
// g ≤ 0 it must keep, from the same steady solver as `curve` and the power curve as `power-curve`.
#include <cmath>
#include <vector>

#include "hydrobem/optimize/parametrization.hpp"

namespace hydrobem {

struct Evaluation {
  double objective = 0.0;           // minimised: −Cp, −E/E_reference, or the fit's weighted mean square
  std::vector<double> constraints;  // each ≤ 0 when met, in its own units (ΔCt, −margin, m, rad)
  double cp = std::nan(""), ct = std::nan(""), tsr = 0.0, pitch = 0.0;  // at the operating point
  double energy_MWh = std::nan("");
  double min_cavitation_margin = std::nan("");
  int unconverged_elements = 0;
  double max_violation() const;
};

// What the constraints are, in order (for the summary's active constraints).
std::vector<std::string> constraint_names(const Study& s, const Parametrization& p, const Rotor& start);

// `energy_reference_MWh`: scales the max-energy objective (the start's energy; 1 when unknown).
Evaluation evaluate(const Study& s, const Parametrization& p, const std::vector<double>& u,
                    double energy_reference_MWh = 1.0);
// The same with a design to overwrite (a copy of the start's, one per thread: copying a rotor's polars
// would cost more than the solves).
Evaluation evaluate(const Study& s, const Parametrization& p, const std::vector<double>& u, double energy_reference_MWh,
                    DesignPoint& scratch);

}  // namespace hydrobem
