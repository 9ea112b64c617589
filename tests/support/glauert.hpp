#pragma once
// Glauert's ideal rotor with wake rotation (Burton et al., Wind Energy Handbook §3.7; Manwell et al. §3.7),
// computed here independently of the library: at each local speed ratio x the induction a solves
// 16a³ − 24a² + a(9 − 3x²) − 1 + x² = 0 in (1/4, 1/3), a' = (1 − 3a)/(4a − 1), and
// Cp = (8/λ²) ∫ a'(1 − a) x³ dx from the hub's x to λ.
#include <cmath>

#include "numerics.hpp"

namespace hydrobem::test {

inline double glauert_a(double x) {
  const auto f = [x](double a) { return 16 * a * a * a - 24 * a * a + a * (9 - 3 * x * x) - 1 + x * x; };
  double lo = 0.25, hi = 1.0 / 3.0;  // f(1/4) = x²/4 > 0 > f(1/3) = −2/27
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Ideal Cp at tip-speed ratio λ with a hub at hub_fraction of the radius (Simpson's rule, 4000 panels).
inline double glauert_cp(double tsr, double hub_fraction = 0.0) {
  const auto g = [](double x) {
    if (x <= 0.0) return 0.0;
    const double a = glauert_a(x), ap = (1 - 3 * a) / (4 * a - 1);
    return ap * (1 - a) * x * x * x;
  };
  return 8.0 / (tsr * tsr) * simpson(g, hub_fraction * tsr, tsr, 4000);
}

}  // namespace hydrobem::test
