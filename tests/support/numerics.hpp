#pragma once
// Small numerical references for the tests, written independently of the library: Simpson's rule and
// the linear-wave dispersion relation solved by Newton's method.
#include <cmath>

namespace hydrobem::test {

// Composite Simpson of f on [a, b] with n (even) intervals.
template <class F>
double simpson(F&& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}

// k with ω² = g k tanh(k h): Newton from the deep-water k, to round-off.
inline double wavenumber_newton(double omega, double depth, double g) {
  double k = omega * omega / g;
  for (int i = 0; i < 50; ++i) {
    const double t = std::tanh(k * depth);
    const double step = (g * k * t - omega * omega) / (g * t + g * k * depth * (1.0 - t * t));
    k -= step;
    if (std::fabs(step) < 1e-15 * k) break;
  }
  return k;
}

}  // namespace hydrobem::test
