#include "hydrobem/geometry/blade.hpp"

#include <cmath>
#include <sstream>

namespace hydrobem {

namespace {
std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

std::vector<Problem> validate(const Blade& b) {
  std::vector<Problem> p;
  const auto bad = [&](std::string where, std::string rule, double got) {
    p.push_back({std::move(where), rule + " (got " + fmt(got) + ")"});
  };
  // Physical ranges, generous (README, "Ranges"): a rotor up to 500 m in radius, chords up to its radius,
  // angles within a turn. Values beyond them only overflow the solver.
  constexpr double max_radius = 500.0;
  if (b.blades < 1) bad("/rotor/blades", "must be >= 1", b.blades);
  else if (b.blades > 100) bad("/rotor/blades", "must be <= 100", b.blades);
  const bool tip_ok = b.tip_radius > 0.0 && b.tip_radius <= max_radius;
  if (!tip_ok) bad("/rotor/tip_radius_m", "must lie within (0, 500] m", b.tip_radius);
  if (!(b.hub_radius >= 0.0)) bad("/rotor/hub_radius_m", "must be >= 0", b.hub_radius);
  else if (!(b.hub_radius < max_radius)) bad("/rotor/hub_radius_m", "must lie within [0, 500) m", b.hub_radius);
  else if (tip_ok && !(b.tip_radius > b.hub_radius))
    bad("/rotor/tip_radius_m", "must be > hub_radius_m = " + fmt(b.hub_radius), b.tip_radius);
  if (!(std::fabs(b.precone) < 0.5 * M_PI)) bad("/rotor/precone_deg", "must lie within (-90, 90)", b.precone * 180 / M_PI);
  if (!(std::fabs(b.tilt) < 0.5 * M_PI)) bad("/rotor/tilt_deg", "must lie within (-90, 90)", b.tilt * 180 / M_PI);
  if (b.stations.empty()) p.push_back({"/stations", "at least one station is required"});
  for (std::size_t i = 0; i < b.stations.size(); ++i) {
    const auto& s = b.stations[i];
    const std::string at = "/stations/" + std::to_string(i);
    // Comparisons against a bound out of its range are left to the rule on that bound.
    const bool bounds = tip_ok && b.hub_radius >= 0.0 && b.hub_radius < max_radius;
    if (!std::isfinite(s.r)) p.push_back({at + "/r_m", "must be a finite number"});
    else if (bounds && !(s.r >= b.hub_radius && s.r <= b.tip_radius))
      bad(at + "/r_m", "must lie within [hub_radius_m, tip_radius_m] = [" + fmt(b.hub_radius) + ", " + fmt(b.tip_radius) + "]", s.r);
    else if (!(s.r > 0.0)) bad(at + "/r_m", "must be > 0", s.r);
    else if (i > 0 && std::isfinite(b.stations[i - 1].r) && !(s.r > b.stations[i - 1].r))
      bad(at + "/r_m", "must be strictly increasing", s.r);
    if (!(s.chord > 0.0)) bad(at + "/chord_m", "must be > 0", s.chord);
    else if (tip_ok && !(s.chord <= b.tip_radius))
      bad(at + "/chord_m", "must be <= tip_radius_m = " + fmt(b.tip_radius) + " (a chord against the rotor's size)", s.chord);
    else if (!(s.chord <= max_radius)) bad(at + "/chord_m", "must lie within (0, 500] m", s.chord);
    if (!std::isfinite(s.twist)) p.push_back({at + "/twist_deg", "must be finite"});
    else if (!(std::fabs(s.twist) <= M_PI)) bad(at + "/twist_deg", "must lie within [-180, 180]", s.twist * 180 / M_PI);
    if (s.airfoil >= b.airfoils.size()) p.push_back({at + "/airfoil", "names no airfoil"});
  }
  if (b.rotational_correction == RotationalCorrection::du_selig && !(b.rotational_tsr > 0.0 && b.rotational_tsr < 100.0))
    bad("/rotational_correction/tsr", "must lie within (0, 100)", b.rotational_tsr);
  if (b.elements.interpolated()) {
    if (b.elements.spec.count < 1 || b.elements.spec.count > 10000) bad("/elements/count", "must lie within [1, 10000]", b.elements.spec.count);
    if (b.stations.size() < 2 && !b.stations.empty())
      p.push_back({"/elements", "interpolated elements need at least 2 stations"});
  }
  return p;
}

}  // namespace hydrobem
