#pragma once
// atan2 for the per-node kernels (model.md §7), about three times faster than libm's and within a few
// 1e-16 rad of it: z = min/max of |y|, |x| is split at the nearest k/16, atan z = atan(k/16) + atan t with
// t = (z − k/16)/(1 + z k/16), |t| ≤ 1/32, whose odd series to t¹¹ leaves a remainder below t¹³/13 < 1e-20.
#include <cmath>
#include <numbers>

namespace hydrobem {

inline double atan2_accurate(double y, double x) {
  // atan(k/16), k = 0..16, correctly rounded.
  static constexpr double base[17] = {0, 0.06241880999595735, 0.12435499454676144, 0.18534794999569476,
                                      0.24497866312686414, 0.30288486837497142, 0.35877067027057225,
                                      0.41241044159738732, 0.46364760900080609, 0.51238946031073773,
                                      0.55859931534356244, 0.60228734613496415, 0.64350110879328437,
                                      0.68231655487474807, 0.71882999962162453, 0.75315128096219441,
                                      0.78539816339744828};
  const double ax = std::fabs(x), ay = std::fabs(y);
  const bool steep = ay > ax;
  const double num = steep ? ax : ay, den = steep ? ay : ax;
  if (!(den > 0.0) || !std::isfinite(den)) return std::atan2(y, x);  // zeros, infinities, NaN: libm's rules
  const double z = num / den;
  const int k = static_cast<int>(z * 16.0 + 0.5);
  const double c = k * (1.0 / 16.0);
  const double t = (z - c) / (1.0 + z * c), t2 = t * t;
  const double series =
      t * (1.0 + t2 * (-1.0 / 3.0 + t2 * (1.0 / 5.0 + t2 * (-1.0 / 7.0 + t2 * (1.0 / 9.0 + t2 * (-1.0 / 11.0))))));
  double a = base[k] + series;
  if (steep) a = 0.5 * std::numbers::pi - a;
  if (x < 0.0) a = std::numbers::pi - a;
  return std::signbit(y) ? -a : a;
}

}  // namespace hydrobem
