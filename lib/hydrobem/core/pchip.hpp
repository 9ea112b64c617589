#pragma once
// Monotone piecewise-cubic Hermite interpolation (Fritsch & Carlson 1980): between control points the
// curve never overshoots their values, so a monotone set of chords or twists stays monotone. Slopes:
// weighted harmonic means inside (0 where the data turn), the shape-preserving three-point formula at the
// ends; two points give a straight line. Held constant beyond the ends.
#include <cmath>
#include <cstddef>
#include <vector>

#include "hydrobem/core/interp.hpp"

namespace hydrobem {

class Pchip {
 public:
  // x strictly increasing, x.size() == y.size() ≥ 1.
  Pchip(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)), d_(x_.size(), 0.0) {
    const std::size_t n = x_.size();
    if (n < 2) return;
    std::vector<double> h(n - 1), delta(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k) {
      h[k] = x_[k + 1] - x_[k];
      delta[k] = (y_[k + 1] - y_[k]) / h[k];
    }
    if (n == 2) {
      d_[0] = d_[1] = delta[0];
      return;
    }
    for (std::size_t k = 1; k + 1 < n; ++k) {
      if (delta[k - 1] * delta[k] <= 0.0) continue;
      const double w1 = 2.0 * h[k] + h[k - 1], w2 = h[k] + 2.0 * h[k - 1];
      d_[k] = (w1 + w2) / (w1 / delta[k - 1] + w2 / delta[k]);
    }
    d_[0] = end_slope(h[0], h[1], delta[0], delta[1]);
    d_[n - 1] = end_slope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
  }

  double operator()(double t) const {
    if (x_.size() < 2 || t <= x_.front()) return y_.front();
    if (t >= x_.back()) return y_.back();
    const Segment s = locate(x_, t);
    const std::size_t k = s.i;
    const double h = x_[k + 1] - x_[k], u = s.t, u2 = u * u, u3 = u2 * u;
    return (2.0 * u3 - 3.0 * u2 + 1.0) * y_[k] + (u3 - 2.0 * u2 + u) * h * d_[k] + (-2.0 * u3 + 3.0 * u2) * y_[k + 1] +
           (u3 - u2) * h * d_[k + 1];
  }

 private:
  static double end_slope(double h0, double h1, double d0, double d1) {
    double d = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (d * d0 <= 0.0) return 0.0;
    if (d0 * d1 <= 0.0 && std::fabs(d) > 3.0 * std::fabs(d0)) d = 3.0 * d0;
    return d;
  }

  std::vector<double> x_, y_, d_;
};

}  // namespace hydrobem
