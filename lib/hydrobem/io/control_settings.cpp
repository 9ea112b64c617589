#include "hydrobem/io/control_settings.hpp"

#include <cmath>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/io/json_rules.hpp"

namespace hydrobem::io {

namespace {

constexpr double rpm_to_rad_s = 2.0 * pi / 60.0;

// A value within r, else reported under `name`.
bool check(double v, const Range& r, const std::string& name, Problems& p) { return in_range(v, r, name, p).has_value(); }

// [min, max] with both within r and min <= max.
bool check_pair(const std::array<double, 2>& v, const Range& r, const std::string& name, Problems& p) {
  const bool each = check(v[0], r, name, p) && check(v[1], r, name, p);
  if (each && !(v[0] <= v[1]))
    p.add(name, "must have MIN <= MAX (got " + message_number(v[0]) + ", " + message_number(v[1]) + ")");
  return each && v[0] <= v[1];
}

}  // namespace

ControlSettings control_settings(const ControlInput& in, const ControlNames& names, Problems& p) {
  ControlSettings s;
  if (const auto law = match<ControlLaw>(in.law,
                                         {{"variable-speed-pitch", ControlLaw::variable_speed_pitch},
                                          {"variable-speed-stall", ControlLaw::variable_speed_stall},
                                          {"fixed-speed", ControlLaw::fixed_speed}},
                                         names.law, p))
    s.law = *law;
  if (in.rated_power_W && check(*in.rated_power_W, {1e-9, 1e12}, names.rated_power, p)) s.rated_power = *in.rated_power_W;
  if (check(in.efficiency, {1e-3, 1.0}, names.efficiency, p)) s.efficiency = in.efficiency;
  const bool cut_in = check(in.cut_in_mps, {0.0, 1e3}, names.cut_in, p);
  if (cut_in) s.cut_in = in.cut_in_mps;
  if (check(in.cut_out_mps, {cut_in ? in.cut_in_mps : 0.0, 1e3}, names.cut_out, p)) s.cut_out = in.cut_out_mps;
  if (in.rpm_range && check_pair(*in.rpm_range, {0.0, 1e5}, names.rpm_range, p)) {
    s.omega_min = (*in.rpm_range)[0] * rpm_to_rad_s;
    s.omega_max = (*in.rpm_range)[1] * rpm_to_rad_s;
  }
  if (s.law == ControlLaw::fixed_speed) {
    if (!in.rpm) p.add(names.rpm, "is required by fixed-speed control");
    else if (check(*in.rpm, {1e-6, 1e5}, names.rpm, p)) s.omega_fixed = *in.rpm * rpm_to_rad_s;
  } else if (in.rpm) {
    p.add(names.rpm, "applies to fixed-speed control only (use " + names.rpm_range + " for variable speed)");
  }
  const std::array<double, 2> pitch =
      in.pitch_range_deg.value_or(s.law == ControlLaw::variable_speed_pitch ? std::array{0.0, 45.0} : std::array{0.0, 0.0});
  if (check_pair(pitch, {-90.0, 90.0}, names.pitch_range, p)) {
    s.pitch_fine = pitch[0] * deg;
    s.pitch_max = pitch[1] * deg;
  }
  if (in.tsr_design && check(*in.tsr_design, {0.0, 100.0, true, true}, names.tsr_design, p)) s.tsr_design = *in.tsr_design;
  return s;
}

}  // namespace hydrobem::io
