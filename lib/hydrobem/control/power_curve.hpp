#pragma once
// Control laws that pick (Ω, pitch) for each current speed, and the resulting power curve (model.md §4).
#include <limits>
#include <vector>

#include "hydrobem/bem/solve.hpp"
#include "hydrobem/inflow/resource.hpp"

namespace hydrobem {

enum class ControlLaw {
  variable_speed_pitch,  // track λ* below rated, then hold rated speed and pitch to feather
  variable_speed_stall,  // track λ* below rated, then slow down (stall side) at fixed pitch
  fixed_speed,           // one speed; above rated pitch to feather if a pitch range is given
};

struct ControlSettings {
  ControlLaw law = ControlLaw::variable_speed_pitch;
  double rated_power = 0.0;  // W, electrical
  double efficiency = 1.0;   // electrical / shaft power
  double omega_min = 0.0;    // rad/s
  double omega_max = std::numeric_limits<double>::infinity();
  double omega_fixed = 0.0;  // rad/s (fixed_speed)
  double tsr_design = 0.0;   // λ* (see optimal_tsr)
  double pitch_fine = 0.0;   // rad, below rated
  double pitch_max = 0.0;    // rad, feathering limit (pitch_max ≤ pitch_fine: no pitch control)
  double cut_in = 0.0, cut_out = std::numeric_limits<double>::infinity();  // m/s
};

enum class Region { below_cut_in = 1, below_rated = 2, rated = 3, above_cut_out = 4 };

struct PowerPoint {
  double speed = 0.0, omega = 0.0, pitch = 0.0;
  double power = 0.0;        // W, electrical = efficiency × shaft power
  RotorPerformance rotor;    // shaft-side performance (thrust, torque, cp, ct, cavitation margin…)
  Region region = Region::below_cut_in;
  bool limits_held = true;   // rated power held within 0.1 % inside the rpm and pitch limits
};

// λ maximising Cp at the given pitch and speed, searched in [lo, hi] (coarse scan, then golden section).
double optimal_tsr(const Rotor& rotor, const Environment& env, double speed, double pitch, const BemOptions& options,
                   double lo = 1.0, double hi = 15.0);

// Rotor speed the settings hold above rated (variable_speed_pitch): where λ* tracking meets rated power
// or the speed limit, whichever comes first.
double rated_omega(const Rotor& rotor, const Environment& env, const ControlSettings& s, const BemOptions& options,
                   double max_speed);

// The operating point at one current speed (`omega_rated` from rated_omega for variable_speed_pitch).
PowerPoint operate(const Rotor& rotor, const Environment& env, double speed, const ControlSettings& s,
                   double omega_rated, const BemOptions& options);

struct PowerCurve {
  ControlSettings settings;    // with tsr_design resolved
  double omega_rated = 0.0;    // rad/s held above rated (variable_speed_pitch), else 0
  std::vector<PowerPoint> points;
  PowerCurveSamples samples() const;  // for annual_energy
};

// The whole curve over increasing speeds. tsr_design ≤ 0 means auto: optimal_tsr at the fastest
// operating speed listed (Cp(λ) depends on U only through Re).
PowerCurve power_curve(const Rotor& rotor, const Environment& env, const std::vector<double>& speeds,
                       ControlSettings settings, const BemOptions& options);

}  // namespace hydrobem
