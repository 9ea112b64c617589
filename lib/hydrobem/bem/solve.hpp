#pragma once
// Steady BEM of a whole rotor (model.md §3, §6): one element solve per element, then span integration;
// off-axis or sheared inflow goes through the per-azimuth solver.
#include <cmath>
#include <vector>

#include "hydrobem/bem/element.hpp"
#include "hydrobem/inflow/environment.hpp"

namespace hydrobem {

struct OperatingPoint {
  double speed = 2.0;  // U (m/s), undisturbed, at the hub
  double omega = 0.0;  // Ω (rad/s)
  double pitch = 0.0;  // rad, toward feather > 0
  double yaw = 0.0;    // rad: current U (cos γ, sin γ, 0) in the rotor frame (model.md §1)
  double tilt = 0.0;   // rad: the same in the x–z plane
};

struct RotorPerformance {
  double thrust = 0.0;  // T (N), +x downstream
  double torque = 0.0;  // Q (N m), driving
  double power = 0.0;   // P = QΩ (W)
  double cp = 0.0, ct = 0.0, cq = 0.0;  // with A = π R_disc², model.md §1
  double tsr = 0.0;                     // λ = Ω R_disc / U
  double fy = 0.0, fz = 0.0;            // in-plane hub forces (N), rotor frame
  double tilt_moment = 0.0;             // M_y (N m)
  double yaw_moment = 0.0;              // M_z (N m), the thesis' restoring moment
  double root_flap_moment_range = 0.0;  // max − min of one blade's root flap moment over a revolution (N m)
  double min_cavitation_margin = std::nan("");  // σ + SF·cp_min, smallest over the disc; NaN: unavailable
  int unconverged_elements = 0;         // element solves (over all blade positions) that did not converge
  bool converged() const { return unconverged_elements == 0; }
};

// Element states of an axial operating point, in element order. `warm` (optional, in/out): the states
// the last points of a sweep left there (the previous points of a grid row); each element's solve starts
// from their induction, and this point's states join them. A warm start changes where the root search
// begins, never which root is accepted (model.md §3; see PhiGuess).
std::vector<ElementState> solve_elements(const Rotor& rotor, const Fluid& fluid, const OperatingPoint& op,
                                         const BemOptions& options, WarmSlot* warm = nullptr);

// The warm start of a sweep: for each blade position (one for axial uniform flow, options.azimuths
// otherwise), the element states of its last two points, before any skew correction. Empty: a cold start.
struct WarmStart {
  std::vector<WarmSlot> positions;
};

// Thrust, torque, power and coefficients from element states (any solver's).
RotorPerformance integrate(const Rotor& rotor, const Fluid& fluid, const OperatingPoint& op,
                           const std::vector<ElementState>& elements);

// True when the inflow is axial and uniform, so that one blade position stands for all (§3).
bool is_axial(const Environment& env, const OperatingPoint& op);

// The rotor's performance: axial uniform flow by §3 directly, anything else by §6.
// `warm` (optional): start from the previous point's states and leave this point's there, so that a sweep
// solved point after point in a fixed order costs fewer residual evaluations (results agree with a cold
// solve to the root tolerance).
RotorPerformance solve(const Rotor& rotor, const Environment& env, const OperatingPoint& op, const BemOptions& options,
                       WarmStart* warm = nullptr);

inline RotorPerformance solve(const Rotor& rotor, const Fluid& fluid, const OperatingPoint& op,
                              const BemOptions& options, WarmStart* warm = nullptr) {
  return solve(rotor, Environment{fluid, {}, {}}, op, options, warm);
}

// Fills tsr, cp, ct, cq and power from thrust and torque (model.md §1).
void finish_coefficients(const Rotor& rotor, const Fluid& fluid, const OperatingPoint& op, RotorPerformance& p);

// Local inflow of element i in axial flow: coning tilts the blade out of the rotor plane.
LocalInflow axial_inflow(const Rotor& rotor, std::size_t i, const OperatingPoint& op);

}  // namespace hydrobem
