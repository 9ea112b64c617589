#pragma once
// Brent's bracketing root finder (Brent 1973, "zero"); guaranteed convergence on a sign-change bracket.
#include <cmath>
#include <limits>

namespace hydrobem {

struct RootResult {
  double x = 0.0;
  double fx = 0.0;
  int evaluations = 0;
  bool converged = false;
};

// f(a) and f(b) must have opposite signs (or one be zero). Template so the hot path inlines f.
// Ends when the bracket is narrower than xtol, or when the iteration converges superlinearly and the next
// secant step is below a quarter of it (the root is then known far better than xtol).
template <class F>
RootResult brent(F&& f, double a, double b, double fa, double fb, double xtol = 1e-13, int max_iter = 100) {
  RootResult out;
  if (fa == 0.0) return {a, fa, 0, true};
  if (fb == 0.0) return {b, fb, 0, true};
  if ((fa > 0.0) == (fb > 0.0)) return {a, fa, 0, false};
  const double eps = std::numeric_limits<double>::epsilon();
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 0; it < max_iter; ++it) {
    if ((fb > 0.0) == (fc > 0.0)) {  // keep the root between b and c
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::fabs(fc) < std::fabs(fb)) {  // b is the best estimate
      a = b; b = c; c = a;
      fa = fb; fb = fc; fc = fa;
    }
    const double tol = 2.0 * eps * std::fabs(b) + 0.5 * xtol;
    const double m = 0.5 * (c - b);
    if (std::fabs(m) <= tol || fb == 0.0) return {b, fb, it, true};
    if (std::fabs(e) >= tol && std::fabs(fa) > std::fabs(fb)) {
      double p, q, r;
      const double s = fb / fa;
      if (a == c) {  // secant
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {  // inverse quadratic interpolation
        q = fa / fc;
        r = fb / fc;
        p = s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0));
        q = (q - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q; else p = -p;
      if (2.0 * p < std::fmin(3.0 * m * q - std::fabs(tol * q), std::fabs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += (std::fabs(d) > tol) ? d : (m > 0.0 ? tol : -tol);
    fb = f(b);
    // Converging superlinearly (the last step was small) and the next secant step would be far below the
    // tolerance: b is the root to well within xtol, and the step that only shrinks the bracket is saved.
    if (fb != fa && std::fabs(b - a) < 1e-6 && std::fabs(fb * (b - a) / (fb - fa)) < 0.25 * tol) return {b, fb, it + 1, true};
  }
  out = {b, fb, max_iter, false};
  return out;
}

}  // namespace hydrobem
