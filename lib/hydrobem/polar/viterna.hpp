#pragma once
// Viterna–Corrigan 360° extrapolation of a pre-/post-stall table, as in NREL AirfoilPrep (model.md §2).
#include <optional>
#include <string>

#include "hydrobem/polar/polar.hpp"

namespace hydrobem {

struct ViternaOptions {
  double aspect_ratio = 10.0;          // blade aspect ratio: CDmax = 1.11 + 0.018 AR
  std::optional<double> cd_max;        // overrides the aspect-ratio estimate
  std::optional<double> alpha_stall;   // matching angle α_s (rad); default: the cl_max point of the data
  double cd_min = 0.001;               // floor on cd everywhere
  double max_step = 1.0 * 3.141592653589793 / 180.0;  // spacing of the generated points
};

// True when the table already spans [-180°, 180°].
bool covers_360(const PolarTable& table);

// Why extend_360 cannot extend this table with these options (nullopt: it can, or it spans ±180° already).
std::optional<std::string> extension_problem(const PolarTable& table, const ViternaOptions& options);

// Keeps the data on [alpha_low, α_s] and fills the rest of [-π, π] with the Viterna form: flat plate
// beyond α_s up to 90°, mirrored with factor 0.7 to 180° − α_s, linear to cl = 0 at ±180°, the negative
// side by the same rule about −α_s. cm and cp_min are NaN (unavailable) where the data does not reach.
PolarTable extend_360(const PolarTable& table, const ViternaOptions& options);

}  // namespace hydrobem
