#pragma once
// The settings of a power curve as a user gives them — hydrobem power-curve's options and a study's
// max-energy objective: the control law by name, rotor speeds in rpm, pitch in degrees — checked against
// power-curve's ranges and converted to ControlSettings in SI with its defaults (model.md §4).
#include <array>
#include <optional>
#include <string>

#include "hydrobem/control/power_curve.hpp"
#include "hydrobem/core/error.hpp"

namespace hydrobem::io {

struct ControlInput {
  std::string law = "variable-speed-pitch";  // "variable-speed-stall" | "fixed-speed"
  std::optional<double> rated_power_W;       // empty: missing (reported by the caller)
  double efficiency = 1.0;
  double cut_in_mps = 0.0, cut_out_mps = 1e3;
  std::optional<std::array<double, 2>> rpm_range;        // [min, max]; max is the rated speed
  std::optional<std::array<double, 2>> pitch_range_deg;  // default [0, 45] for variable-speed-pitch, else [0, 0]
  std::optional<double> rpm;                             // fixed-speed only, where it is required
  std::optional<double> tsr_design;                      // empty: auto (optimal_tsr)
};

// How messages name each input: the command-line option or the JSON pointer.
struct ControlNames {
  std::string law, rated_power, efficiency, cut_in, cut_out, rpm_range, rpm, pitch_range, tsr_design;
};

// The settings in SI; each violated rule is added to `p` under its input's name.
ControlSettings control_settings(const ControlInput& in, const ControlNames& names, Problems& p);

}  // namespace hydrobem::io
