#include "hydrobem/optimize/optimize.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "hydrobem/core/error.hpp"
#include "hydrobem/geometry/rotor.hpp"
#include "hydrobem/optimize/nlopt_adapter.hpp"
#include "hydrobem/optimize/parametrization.hpp"
#include "hydrobem/optimize/transients.hpp"

namespace hydrobem {

double stated_objective(const Study& s, const Evaluation& e) {
  switch (s.objective.kind) {
    case Objective::Kind::max_cp: return e.cp;
    case Objective::Kind::max_energy: return e.energy_MWh;
    case Objective::Kind::fit: return e.objective;
  }
  return e.objective;
}

namespace {

// A non-finite objective or constraint would steer NLopt to NaN designs and reach best.json ("curve --pitch
// nan"): refused as a model limit naming the study's key, whatever the ranges let through.
void require_finite(const Study& s, const Evaluation& e, const std::string& design) {
  const auto refuse = [&](const std::string& where, const std::string& what, double v) {
    throw ModelLimit(where, what + " is not finite (got " + message_number(v) + ") at " + design +
                                ": the study's numbers overflow the model");
  };
  if (!std::isfinite(e.objective)) {
    const char* where = s.objective.kind == Objective::Kind::fit          ? "/objective/fit"
                        : s.objective.kind == Objective::Kind::max_energy ? "/objective/max-energy"
                                                                           : "/objective";
    refuse(where, "the objective", e.objective);
  }
  for (const double g : e.constraints)
    if (std::isnan(g) || std::isinf(g)) refuse("/constraints", "a constraint", g);
}

}  // namespace

OptimizeResult optimize(const Study& s, const OptimizeHooks& hooks) {
  const Rotor start_rotor = make_rotor(s.blade);
  const Parametrization par(s, start_rotor);
  OptimizeResult out;
  out.algorithm = s.algorithm.name;
  const std::vector<double> u_start = par.start();
  // The max-energy objective is scaled by the start's energy, so NLopt sees numbers near 1.
  double reference = 1.0;
  if (s.objective.kind == Objective::Kind::max_energy) {
    const double e0 = evaluate(s, par, u_start, 1.0).energy_MWh;
    if (e0 > 0.0) reference = e0;
  }
  const auto t0 = std::chrono::steady_clock::now();
  out.start = evaluate(s, par, u_start, reference);
  require_finite(s, out.start, "the start design");
  if (hooks.started) hooks.started(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());

  NloptProblem problem;
  problem.n = par.layout().size();
  problem.m = out.start.constraints.size();
  // One design per thread to overwrite (omp_get_thread_num picks it; results do not depend on which).
  std::vector<DesignPoint> scratch(static_cast<std::size_t>(omp_get_max_threads()), par.apply(u_start));
  problem.evaluate = [&](const std::vector<double>& u, double& f, std::vector<double>& g) {
    const Evaluation e = evaluate(s, par, u, reference, scratch[static_cast<std::size_t>(omp_get_thread_num())]);
    require_finite(s, e, "a design the optimiser tried");
    f = e.objective;
    g = e.constraints;
  };
  long count = 0;
  problem.record = [&](const std::vector<double>& u, double f, const std::vector<double>& g) {
    ++count;
    if (hooks.history) {
      HistoryRow row;
      row.evaluation = count;
      double violation = 0.0;
      for (double v : g) violation = std::max(violation, v);
      row.max_violation = violation;
      switch (s.objective.kind) {  // f back in the study's terms
        case Objective::Kind::max_cp: row.objective = -f; break;
        case Objective::Kind::max_energy: row.objective = -f * reference; break;
        case Objective::Kind::fit: row.objective = f; break;
      }
      row.variables = par.reported(u);
      hooks.history(row);
    }
    if (hooks.progress) hooks.progress(count);
  };

  // Multistart: the start blade first, then uniform random starts from the seed.
  std::mt19937_64 rng(s.algorithm.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> best_u;
  Evaluation best;
  bool have = false;
  constexpr double feasible_tol = 1e-6;
  for (int k = 0; k < std::max(1, s.algorithm.multistart); ++k) {
    std::vector<double> u0 = u_start;
    if (k > 0)
      for (double& x : u0) x = unit(rng);
    const NloptResult r = run_nlopt(problem, s.algorithm, u0);
    out.evaluations += r.evaluations;
    out.solves += r.solves;
    const Evaluation e = evaluate(s, par, r.u, reference);
    require_finite(s, e, "the design the optimiser returned");
    const bool feasible = e.max_violation() <= feasible_tol;
    const bool better = !have || (feasible && best.max_violation() > feasible_tol) ||
                        (feasible == (best.max_violation() <= feasible_tol) &&
                         (feasible ? e.objective < best.objective : e.max_violation() < best.max_violation()));
    if (better) {
      best = e, best_u = r.u, have = true;
      out.stop_reason = r.stop_reason;
    }
  }
  out.best = best;
  out.best_blade = par.blade(best_u);
  out.feasible = best.max_violation() <= feasible_tol;
  const auto names = constraint_names(s, par, start_rotor);
  std::size_t worst = 0;
  for (std::size_t j = 0; j < best.constraints.size() && j < names.size(); ++j) {
    // Active: within 1e-4 of its limit (Ct, cavitation margin, m or rad): SLSQP stops a few 1e-6 inside.
    if (best.constraints[j] >= -1e-4) out.active_constraints.push_back(names[j]);
    if (best.constraints[j] > best.constraints[worst]) worst = j;
  }
  if (!out.feasible && worst < names.size()) out.infeasible_constraint = names[worst];
  if (s.check_transients) out.transients = check_transients(s, par.apply(best_u), *s.check_transients);
  return out;
}

}  // namespace hydrobem
