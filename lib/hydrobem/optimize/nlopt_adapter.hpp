#pragma once
// The one place NLopt is seen (style.md): minimise f(u) over u in [0, 1]^n subject to g(u) ≤ 0, any NLopt
// algorithm by name. Gradient-based algorithms get central differences, evaluated in parallel.
#include <functional>
#include <string>
#include <vector>

#include "hydrobem/optimize/study.hpp"

namespace hydrobem {

struct NloptProblem {
  std::size_t n = 0, m = 0;  // variables, inequality constraints
  // f and g at u; called concurrently for the finite differences, so it must not share state.
  std::function<void(const std::vector<double>& u, double& f, std::vector<double>& g)> evaluate;
  // Each evaluation NLopt asks for, in order (not the finite-difference ones): the history.
  std::function<void(const std::vector<double>& u, double f, const std::vector<double>& g)> record;
};

struct NloptResult {
  std::vector<double> u;
  double f = 0.0;
  std::string stop_reason;  // NLopt's, in words
  int evaluations = 0;      // NLopt's evaluations (each with its finite differences, if any)
  long solves = 0;          // every evaluation, finite differences included
};

// True for the LD_* and GD_* algorithms, which need gradients.
bool needs_gradient(const std::string& algorithm);

// Central-difference step in u: f is computed to about 1e-12 relative (the element solves' root tolerance),
// so h = (1e-12)^(1/3) ≈ 1e-4 balances the h² truncation against the noise/h rounding, both near 1e-8.
constexpr double fd_step = 1e-4;

// A run also stops when the best feasible objective (every g ≤ 1e-6) has not improved by more than 1e-10
// relative over this many evaluations: with a constraint that is smooth only piecewise (cavitation margins
// follow cp_min's linear table in α), SLSQP can otherwise wander around a converged design for thousands
// of evaluations. The best feasible point seen is returned whatever NLopt's last point was.
constexpr int stall_evaluations = 100;

// Runs from u0. Throws std::invalid_argument naming the algorithm when NLopt refuses the problem (e.g. an
// algorithm without inequality constraints given some).
NloptResult run_nlopt(const NloptProblem& p, const AlgorithmSettings& a, std::vector<double> u0);

}  // namespace hydrobem
