#include "hydrobem/polar/rotational.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hydrobem/core/constants.hpp"

namespace hydrobem {

std::optional<LinearLift> linear_lift(const PolarTable& t) {
  // First upward zero crossing of cl, then a least-squares line through the attached-flow rows around it.
  std::optional<double> a0;
  for (std::size_t i = 0; i + 1 < t.size() && !a0; ++i)
    if (t.cl[i] <= 0.0 && t.cl[i + 1] > 0.0 && std::fabs(t.alpha[i]) < 0.5 * pi)
      a0 = t.alpha[i] + (0.0 - t.cl[i]) * (t.alpha[i + 1] - t.alpha[i]) / (t.cl[i + 1] - t.cl[i]);
  if (!a0) return std::nullopt;
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t.alpha[i] >= *a0 - 4.0 * deg && t.alpha[i] <= *a0 + 8.0 * deg) {
      n += 1, sx += t.alpha[i], sy += t.cl[i], sxx += t.alpha[i] * t.alpha[i], sxy += t.alpha[i] * t.cl[i];
    }
  if (n < 3) return std::nullopt;
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  if (!(slope > 0.0)) return std::nullopt;
  return LinearLift{slope, -(sy - slope * sx) / n / slope};
}

RotationalFactors rotational_factors(RotationalCorrection m, double r_over_R, double c_over_r, double tsr) {
  switch (m) {
    case RotationalCorrection::none: return {};
    case RotationalCorrection::snel: return {3.0 * c_over_r * c_over_r, 0.0};
    case RotationalCorrection::du_selig: {
      const double Lambda = tsr / std::sqrt(1.0 + tsr * tsr);  // ΩR/√(U² + (ΩR)²)
      const double n = 1.0 / (Lambda * r_over_R);              // R/(Λ r)
      const auto f = [&](double e) {
        const double p = std::pow(c_over_r, e);
        return std::max(0.0, (1.6 * c_over_r / 0.1267 * (1.0 - p) / (1.0 + p) - 1.0) / (2.0 * pi));
      };
      return {f(n), f(0.5 * n)};
    }
  }
  return {};
}

PolarTable correct_3d(const PolarTable& t, RotationalCorrection m, double r_over_R, double c_over_r, double tsr) {
  if (m == RotationalCorrection::none) return t;
  const auto lin = linear_lift(t);
  if (!lin) throw std::invalid_argument("correct_3d: no zero-lift crossing with attached-flow rows around it to fit cl_lin");
  const RotationalFactors f = rotational_factors(m, r_over_R, c_over_r, tsr);
  const double cd0 = *std::min_element(t.cd.begin(), t.cd.end());
  PolarTable out = t;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double a = t.alpha[i];
    if (a < lin->alpha0 || a > 0.5 * pi) continue;
    const double w = a <= 30.0 * deg ? 1.0 : (90.0 * deg - a) / (60.0 * deg);  // fade out 30°…90°
    const double cl_lin = lin->slope * (a - lin->alpha0);
    out.cl[i] = t.cl[i] + w * f.f_cl * (cl_lin - t.cl[i]);
    out.cd[i] = t.cd[i] - w * f.f_cd * (t.cd[i] - cd0);
  }
  return out;
}

}  // namespace hydrobem
