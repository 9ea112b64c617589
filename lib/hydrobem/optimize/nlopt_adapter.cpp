#include "hydrobem/optimize/nlopt_adapter.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <nlopt.hpp>
#include <stdexcept>

namespace hydrobem {

bool needs_gradient(const std::string& a) { return a.rfind("LD_", 0) == 0 || a.rfind("GD_", 0) == 0; }

namespace {

std::string reason(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval reached";
    case nlopt::FTOL_REACHED: return "ftol_rel reached";
    case nlopt::XTOL_REACHED: return "xtol_rel reached";
    case nlopt::MAXEVAL_REACHED: return "max_evaluations reached";
    case nlopt::MAXTIME_REACHED: return "max time reached";
    case nlopt::ROUNDOFF_LIMITED: return "roundoff limited";
    case nlopt::FORCED_STOP: return "forced stop";
    default: return "failure";
  }
}

// One NLopt point with its gradients, shared by the objective's and the constraints' callbacks (NLopt asks
// for both at the same u).
struct Point {
  std::vector<double> u;
  double f = 0.0;
  std::vector<double> g, df, dg;  // dg: m × n, row-major
  bool valid = false;
};

class Callbacks {
 public:
  Callbacks(const NloptProblem& p, bool gradient) : p_(p), gradient_(gradient) {}

  const Point& at(const double* x) {
    const std::vector<double> u(x, x + p_.n);
    if (point_.valid && point_.u == u) return point_;
    point_.u = u;
    point_.g.assign(p_.m, 0.0);
    p_.evaluate(u, point_.f, point_.g);
    ++solves;
    ++evaluations;
    if (gradient_) differences();
    point_.valid = true;
    if (p_.record) p_.record(u, point_.f, point_.g);
    track();
    return point_;
  }
  std::exception_ptr error;
  bool stalled = false;
  std::vector<double> best_u;  // the best feasible point so far (empty: none)
  double best_f = 0.0;
  long solves = 0;
  int evaluations = 0;

 private:
  void track() {
    double violation = 0.0;
    for (double g : point_.g) violation = std::max(violation, g);
    if (violation <= 1e-6 && (best_u.empty() || point_.f < best_f - 1e-10 * std::fabs(best_f))) {
      best_u = point_.u, best_f = point_.f, since_best_ = 0;
      return;
    }
    if (!best_u.empty() && ++since_best_ >= stall_evaluations) stalled = true;
  }

  // Central differences around u, clipped to the bounds; the 2n evaluations in parallel into their own slots.
  void differences() {
    const std::size_t n = p_.n, m = p_.m;
    std::vector<double> f(2 * n), g(2 * n * m), step(n);
    std::exception_ptr failed;
    const long total = static_cast<long>(2 * n);
#pragma omp parallel for schedule(dynamic, 1)
    for (long k = 0; k < total; ++k) {
      try {
        const std::size_t i = static_cast<std::size_t>(k) / 2;
        std::vector<double> u = point_.u;
        u[i] = (k % 2 == 0) ? std::min(1.0, u[i] + fd_step) : std::max(0.0, u[i] - fd_step);
        std::vector<double> gk(m);
        p_.evaluate(u, f[k], gk);
        std::copy(gk.begin(), gk.end(), g.begin() + static_cast<long>(k * m));
      } catch (...) {
#pragma omp critical
        failed = std::current_exception();
      }
    }
    if (failed) std::rethrow_exception(failed);
    solves += total;
    point_.df.assign(n, 0.0);
    point_.dg.assign(m * n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const double hi = std::min(1.0, point_.u[i] + fd_step), lo = std::max(0.0, point_.u[i] - fd_step);
      const double inv = 1.0 / (hi - lo);
      point_.df[i] = (f[2 * i] - f[2 * i + 1]) * inv;
      for (std::size_t j = 0; j < m; ++j) point_.dg[j * n + i] = (g[2 * i * m + j] - g[(2 * i + 1) * m + j]) * inv;
    }
  }

  const NloptProblem& p_;
  bool gradient_;
  Point point_;
  int since_best_ = 0;
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto& cb = *static_cast<std::pair<Callbacks*, nlopt::opt*>*>(data);
  try {
    const Point& pt = cb.first->at(x);
    if (grad) std::copy(pt.df.begin(), pt.df.begin() + n, grad);
    if (cb.first->stalled) cb.second->force_stop();
    return pt.f;
  } catch (...) {
    cb.first->error = std::current_exception();
    cb.second->force_stop();
    return 0.0;
  }
}

void constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto& cb = *static_cast<std::pair<Callbacks*, nlopt::opt*>*>(data);
  try {
    const Point& pt = cb.first->at(x);
    std::copy(pt.g.begin(), pt.g.begin() + m, result);
    if (grad) std::copy(pt.dg.begin(), pt.dg.begin() + static_cast<long>(m * n), grad);
  } catch (...) {
    cb.first->error = std::current_exception();
    cb.second->force_stop();
  }
}

}  // namespace

NloptResult run_nlopt(const NloptProblem& p, const AlgorithmSettings& a, std::vector<double> u0) {
  const unsigned n = static_cast<unsigned>(p.n);
  nlopt::opt opt;
  try {
    opt = nlopt::opt(a.name.c_str(), n);
  } catch (const std::exception&) {
    throw std::invalid_argument("unknown NLopt algorithm '" + a.name + "'");
  }
  const bool gradient = needs_gradient(a.name) || (!a.local.empty() && needs_gradient(a.local));
  Callbacks cb(p, gradient);
  std::pair<Callbacks*, nlopt::opt*> data{&cb, &opt};
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_min_objective(objective, &data);
  if (a.xtol_rel > 0.0) opt.set_xtol_rel(a.xtol_rel);
  if (a.ftol_rel > 0.0) opt.set_ftol_rel(a.ftol_rel);
  opt.set_maxeval(a.max_evaluations);
  if (!a.local.empty()) {
    nlopt::opt local(a.local.c_str(), n);
    if (a.xtol_rel > 0.0) local.set_xtol_rel(a.xtol_rel);
    if (a.ftol_rel > 0.0) local.set_ftol_rel(a.ftol_rel);
    opt.set_local_optimizer(local);
  }
  nlopt::srand(a.seed);  // the stochastic algorithms' generator: a study and its seed repeat exactly
  try {
    if (p.m > 0) opt.add_inequality_mconstraint(constraints, &data, std::vector<double>(p.m, 1e-9));
  } catch (const std::exception&) {
    throw std::invalid_argument(a.name + " does not handle inequality constraints; use LD_SLSQP, LD_MMA, LN_COBYLA, "
                                "GN_ISRES, or AUGLAG with it as the local algorithm");
  }
  NloptResult r;
  double f = 0.0;
  nlopt::result status = nlopt::FAILURE;
  try {
    status = opt.optimize(u0, f);
  } catch (const nlopt::roundoff_limited&) {
    status = nlopt::ROUNDOFF_LIMITED;  // u0 holds the best point found
  } catch (const nlopt::forced_stop&) {
    status = nlopt::FORCED_STOP;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(a.name + ": NLopt refused the problem (" + e.what() + ")");
  }
  if (cb.error) std::rethrow_exception(cb.error);
  r.u = u0;
  r.f = f;
  r.stop_reason = cb.stalled ? "no improvement in " + std::to_string(stall_evaluations) + " evaluations" : reason(status);
  // NLopt's answer may be its last point, not the best feasible one.
  if (!cb.best_u.empty() && (cb.stalled || status == nlopt::FORCED_STOP || cb.best_f < f)) r.u = cb.best_u, r.f = cb.best_f;
  r.evaluations = cb.evaluations;
  r.solves = cb.solves;
  return r;
}

}  // namespace hydrobem
