#pragma once
// The classical fourth-order Runge–Kutta step on a state held as one array of doubles, y' = f(t, y): the
// moored turbine's single integrator for the body's 6 DOF and every line node (model.md §10). Its
// stability region reaches 2.78/|λ| along the negative real axis and 2.83/|λ| along the imaginary one.
#include <complex>
#include <cstddef>
#include <vector>

namespace hydrobem {

struct Rk4Workspace {
  std::vector<double> k1, k2, k3, k4, y;
  explicit Rk4Workspace(std::size_t n = 0) : k1(n), k2(n), k3(n), k4(n), y(n) {}
};

// y(t) → y(t + h). f(t, y, dydt) writes dydt for y, both of y.size() doubles.
template <class Rates>
void rk4_step(double t, double h, std::vector<double>& y, Rk4Workspace& w, Rates&& f) {
  const std::size_t n = y.size();
  f(t, y.data(), w.k1.data());
  for (std::size_t i = 0; i < n; ++i) w.y[i] = y[i] + 0.5 * h * w.k1[i];
  f(t + 0.5 * h, w.y.data(), w.k2.data());
  for (std::size_t i = 0; i < n; ++i) w.y[i] = y[i] + 0.5 * h * w.k2[i];
  f(t + 0.5 * h, w.y.data(), w.k3.data());
  for (std::size_t i = 0; i < n; ++i) w.y[i] = y[i] + h * w.k3[i];
  f(t + h, w.y.data(), w.k4.data());
  for (std::size_t i = 0; i < n; ++i) y[i] += h / 6.0 * (w.k1[i] + 2.0 * (w.k2[i] + w.k3[i]) + w.k4[i]);
}

// RK4's amplification factor R(z) = 1 + z + z²/2 + z³/6 + z⁴/24 for the mode y' = λy, z = hλ.
inline std::complex<double> rk4_amplification(std::complex<double> z) {
  return 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)));
}

// The largest h for which the mode λ (Re λ ≤ 0) does not grow, |R(hλ)| ≤ 1: bisection from the origin
// along the ray (the stability region is star-shaped about it over these directions).
inline double rk4_stable_step(std::complex<double> lambda) {
  const double size = std::abs(lambda);
  if (!(size > 0.0)) return 1e300;
  double lo = 0.0, hi = 3.0 / size;
  while (std::abs(rk4_amplification(hi * lambda)) <= 1.0) hi *= 2.0;  // beyond the region for Re λ < 0
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (std::abs(rk4_amplification(mid * lambda)) <= 1.0 ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace hydrobem
