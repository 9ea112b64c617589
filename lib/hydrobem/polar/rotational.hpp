#pragma once
// 3-D rotational augmentation of 2-D polars (model.md §2): Du–Selig and Snel, applied before the 360°
// extension. Both vanish as c/r → 0.
#include <optional>
#include <string>

#include "hydrobem/polar/polar.hpp"

namespace hydrobem {

enum class RotationalCorrection { none, du_selig, snel };

// cl_lin = slope (α − alpha0), fitted by least squares to the rows within [α₀ − 4°, α₀ + 8°].
struct LinearLift {
  double slope = 0.0;   // 1/rad
  double alpha0 = 0.0;  // rad, zero-lift angle
};

// nullopt when the table has no lift sign change or too few rows near it.
std::optional<LinearLift> linear_lift(const PolarTable& table);

struct RotationalFactors {
  double f_cl = 0.0, f_cd = 0.0;
};

// The factors at one station: r/R, c/r and the tip-speed ratio λ (Λ = λ/√(1 + λ²)). Negative
// Du–Selig factors (thin sections far outboard) are clamped to 0.
RotationalFactors rotational_factors(RotationalCorrection method, double r_over_R, double c_over_r, double tsr);

// cl_3D = cl + w f_cl (cl_lin − cl), cd_3D = cd − w f_cd (cd − cd₀) for α ≥ α₀, with the weight w fading
// linearly from 1 at 30° to 0 at 90°; cd₀ is the smallest cd of the table. Throws std::invalid_argument
// when no linear lift can be fitted (see linear_lift).
PolarTable correct_3d(const PolarTable& table, RotationalCorrection method, double r_over_R, double c_over_r, double tsr);

}  // namespace hydrobem
