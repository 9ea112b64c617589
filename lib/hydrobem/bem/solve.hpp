#pragma once
// Steady axial BEM of a whole rotor (model.md §3): one element solve per element, then span integration.
#include <vector>

#include "hydrobem/bem/element.hpp"

namespace hydrobem {

struct OperatingPoint {
  double speed = 2.0;  // U (m/s), undisturbed, along the rotor axis
  double omega = 0.0;  // Ω (rad/s)
  double pitch = 0.0;  // rad, toward feather > 0
};

struct RotorPerformance {
  double thrust = 0.0;  // T (N), +x downstream
  double torque = 0.0;  // Q (N m), driving
  double power = 0.0;   // P = QΩ (W)
  double cp = 0.0, ct = 0.0, cq = 0.0;  // with A = π R_disc², model.md §1
  double tsr = 0.0;                     // λ = Ω R_disc / U
  int unconverged_elements = 0;
  bool converged() const { return unconverged_elements == 0; }
};

// Element states of an axial operating point, in element order.
std::vector<ElementState> solve_elements(const Rotor& rotor, const Fluid& fluid, const OperatingPoint& op,
                                         const BemOptions& options);

// Thrust, torque, power and coefficients from element states (any solver's).
RotorPerformance integrate(const Rotor& rotor, const Fluid& fluid, const OperatingPoint& op,
                           const std::vector<ElementState>& elements);

inline RotorPerformance solve(const Rotor& rotor, const Fluid& fluid, const OperatingPoint& op,
                              const BemOptions& options) {
  return integrate(rotor, fluid, op, solve_elements(rotor, fluid, op, options));
}

// Local inflow of element i in axial flow: coning tilts the blade out of the rotor plane.
LocalInflow axial_inflow(const Rotor& rotor, std::size_t i, const OperatingPoint& op);

}  // namespace hydrobem
