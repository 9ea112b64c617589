#pragma once
// Piecewise-linear lookup helpers shared by polars, geometry and (later) inflow profiles.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

namespace hydrobem {

// Segment index i and weight t with x between xs[i] and xs[i+1], clamped to the ends (t in [0, 1]).
struct Segment {
  std::size_t i = 0;
  double t = 0.0;
};

inline Segment locate(std::span<const double> xs, double x) {
  const std::size_t n = xs.size();
  if (n < 2 || x <= xs.front()) return {0, 0.0};
  if (x >= xs.back()) return {n - 2, 1.0};
  if (std::isnan(x)) return {0, x};  // NaN in, NaN out, never a segment past the table's end
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - xs.begin()) - 1;
  return {i, (x - xs[i]) / (xs[i + 1] - xs[i])};
}

// The same, starting from the segment `hint` (updated): O(1) when x moved little since the last call.
inline Segment locate(std::span<const double> xs, double x, std::size_t& hint) {
  const std::size_t n = xs.size();
  if (hint + 1 < n && x >= xs[hint] && x < xs[hint + 1])  // same segment as locate(xs, x)
    return {hint, (x - xs[hint]) / (xs[hint + 1] - xs[hint])};
  const Segment s = locate(xs, x);
  hint = s.i;
  return s;
}

inline double lerp_at(std::span<const double> ys, Segment s) {
  if (ys.size() < 2) return ys.empty() ? 0.0 : ys.front();
  return ys[s.i] + s.t * (ys[s.i + 1] - ys[s.i]);
}

// y(x) by linear interpolation, clamped outside [xs.front(), xs.back()].
inline double interp_linear(std::span<const double> xs, std::span<const double> ys, double x) {
  return lerp_at(ys, locate(xs, x));
}

}  // namespace hydrobem
