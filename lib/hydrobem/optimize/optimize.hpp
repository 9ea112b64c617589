#pragma once
// Runs a study (model.md §9): NLopt from the start blade (and multistart − 1 seeded random starts), the
// best feasible design, and its transients checked with the unsteady model.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hydrobem/optimize/evaluate.hpp"
#include "hydrobem/optimize/study.hpp"
#include "hydrobem/unsteady/summary.hpp"

namespace hydrobem {

struct HistoryRow {
  long evaluation = 0;
  double objective = 0.0;  // as the study states it: Cp, energy (MWh), or the fit's weighted mean square
  double max_violation = 0.0;
  std::vector<double> variables;  // Parametrization::reported units
};

struct TransientReport {
  std::string name;  // "current_step" or "rpm_step"
  double step = 0.0;  // relative change
  EventSummary event;
  double tau1 = 0.0;  // s, at the start of the run
};

struct OptimizeResult {
  Blade best_blade;
  Evaluation start, best;
  std::vector<std::string> active_constraints;  // within 1e-4 of their limit at the best design
  std::string algorithm, stop_reason;
  int evaluations = 0;
  long solves = 0;
  bool feasible = false;
  std::string infeasible_constraint;  // the most violated one, when not feasible
  std::vector<TransientReport> transients;
};

struct OptimizeHooks {
  std::function<void(const HistoryRow&)> history;
  std::function<void(long evaluations)> progress;
  std::function<void(double seconds)> started;  // the start design's evaluation took this long (wall time)
};

OptimizeResult optimize(const Study& s, const OptimizeHooks& hooks = {});

// The objective as the study states it (Cp, MWh, weighted mean square) from an evaluation.
double stated_objective(const Study& s, const Evaluation& e);

}  // namespace hydrobem
