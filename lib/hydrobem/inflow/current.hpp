#pragma once
// Vertical profiles of the undisturbed current over the disc (model.md §8). Coefficients use the hub
// speed as the reference, so a profile is a shape: speed_ratio(hub) = 1.
#include <string>
#include <vector>

#include "hydrobem/inflow/fluid.hpp"

namespace hydrobem {

enum class ProfileKind { uniform, power_law, logarithmic, table };

struct CurrentProfile {
  ProfileKind kind = ProfileKind::uniform;
  double exponent = 7.0;          // power law U ∝ ((z − z_bed)/(z_hub − z_bed))^(1/exponent)
  double roughness_length = 0.0;  // m, logarithmic law U ∝ ln(z_above_bed / z0)
  std::vector<double> height;     // table: m above the seabed, increasing
  std::vector<double> speed;      // table: any unit (only the shape is used)

  bool is_uniform() const { return kind == ProfileKind::uniform; }
};

// Every problem of the profile for this site ("where" names the profile's fields).
std::vector<std::string> profile_problems(const CurrentProfile& profile, const Site& site);

// U(z)/U(hub) at `z` metres above the hub (up positive). Zero at and below the seabed; above the
// free surface the surface value holds. Requires profile_problems() to be empty.
double speed_ratio(const CurrentProfile& profile, const Site& site, double z);

// The power-weighted speed over the swept disc (IEC TS 62600-200; model.md §11) as a ratio to the hub's:
// [Σ_j r_j³ A_j / A]^{1/3} over `bins` equal-height bins across the disc of radius R, A_j the disc's exact
// area in bin j and r_j the speed ratio at its middle (the standard's depth bins; the midpoint rule on the
// exact strip areas converges as bins⁻²). 1 for a uniform current.
double power_weighted_ratio(const CurrentProfile& profile, const Site& site, double radius, int bins = 1000);

}  // namespace hydrobem
