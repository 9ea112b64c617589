#include "hydrobem/inflow/current.hpp"

#include <algorithm>
#include <cmath>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/interp.hpp"

namespace hydrobem {

std::vector<std::string> profile_problems(const CurrentProfile& p, const Site& s) {
  std::vector<std::string> out;
  if (p.kind == ProfileKind::uniform) return out;
  if (!s.hub_depth || !s.water_depth) {
    out.push_back("a sheared current needs hub_depth_m and water_depth_m (blade file /rotor or --hub-depth/--water-depth)");
    return out;
  }
  const double hub_above_bed = *s.water_depth - *s.hub_depth;
  if (!(hub_above_bed > 0.0)) out.push_back("the hub must lie above the seabed (water_depth_m > hub_depth_m)");
  switch (p.kind) {
    case ProfileKind::power_law:
      if (!(p.exponent > 0.0)) out.push_back("the power-law exponent must be > 0");
      break;
    case ProfileKind::logarithmic:
      if (!(p.roughness_length > 0.0 && p.roughness_length < hub_above_bed))
        out.push_back("the roughness length must lie within (0, hub height above the seabed)");
      break;
    case ProfileKind::table: {
      if (p.height.size() < 2 || p.height.size() != p.speed.size()) out.push_back("a profile table needs at least 2 rows of z_m, speed");
      for (std::size_t i = 1; i < p.height.size(); ++i)
        if (!(p.height[i] > p.height[i - 1])) out.push_back("profile table heights must be strictly increasing");
      for (double u : p.speed)
        if (!(u >= 0.0 && std::isfinite(u))) out.push_back("profile table speeds must be finite and >= 0");
      if (out.empty() && !(interp_linear(p.height, p.speed, hub_above_bed) > 0.0))
        out.push_back("the profile table's speed at the hub must be > 0");
      break;
    }
    case ProfileKind::uniform: break;
  }
  return out;
}

double speed_ratio(const CurrentProfile& p, const Site& s, double z) {
  if (p.kind == ProfileKind::uniform) return 1.0;
  const double hub = *s.water_depth - *s.hub_depth;              // hub height above the seabed
  const double h = std::min(hub + z, *s.water_depth);            // the point's height, capped at the surface
  if (h <= 0.0) return 0.0;
  switch (p.kind) {
    case ProfileKind::power_law: return std::pow(h / hub, 1.0 / p.exponent);
    case ProfileKind::logarithmic:
      return h <= p.roughness_length ? 0.0 : std::log(h / p.roughness_length) / std::log(hub / p.roughness_length);
    case ProfileKind::table: return interp_linear(p.height, p.speed, h) / interp_linear(p.height, p.speed, hub);
    case ProfileKind::uniform: break;
  }
  return 1.0;
}

double power_weighted_ratio(const CurrentProfile& profile, const Site& site, double radius, int bins) {
  if (profile.is_uniform()) return 1.0;
  const double r2 = radius * radius;
  // The disc's area below z (from its centre): z √(R² − z²) + R² asin(z/R) + πR²/2.
  const auto below = [&](double z) { return z * std::sqrt(std::max(0.0, r2 - z * z)) + r2 * std::asin(std::clamp(z / radius, -1.0, 1.0)); };
  double sum = 0.0, previous = below(-radius);
  for (int j = 0; j < bins; ++j) {
    const double top = radius * (-1.0 + 2.0 * (j + 1) / bins), middle = radius * (-1.0 + (2.0 * j + 1.0) / bins);
    const double now = below(top), ratio = speed_ratio(profile, site, middle);
    sum += ratio * ratio * ratio * (now - previous);
    previous = now;
  }
  return std::cbrt(sum / (pi * r2));
}

}  // namespace hydrobem
