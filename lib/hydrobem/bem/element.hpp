#pragma once
// Per-element BEM kernel (model.md §3): local inflow → φ, α → coefficients → induction → loads.
// Nothing here assumes axial flow or one speed for the whole disc: the off-axis (§6), unsteady (§7)
// and design (§9) models call these with their own local velocities.
#include <cmath>
#include <cstddef>

#include "hydrobem/bem/options.hpp"
#include "hydrobem/geometry/rotor.hpp"
#include "hydrobem/inflow/fluid.hpp"

namespace hydrobem {

// What one element solve needs of the blade: its section and the rotor's loss geometry.
struct BladeSection {
  double r = 0.0;      // m along the blade
  double chord = 0.0;  // m
  double theta = 0.0;  // twist + pitch (rad): α = φ − θ
  int blades = 3;
  double tip_radius = 0.0, hub_radius = 0.0;
  const ElementPolar* polar = nullptr;
};

BladeSection section(const Rotor& rotor, std::size_t element, double pitch);

// Local velocities at the element (m/s): vx normal to the rotor plane (downstream +), vy in the plane,
// opposite to the blade motion (blade speed Ωr included).
struct LocalInflow {
  double vx = 0.0, vy = 0.0;
};

// Everything the residual computes at one trial φ.
struct Induction {
  double phi = 0.0, alpha = 0.0, cl = 0.0, cd = 0.0;
  double F = 1.0;           // Prandtl tip × hub loss
  double k = 0.0, kp = 0.0; // model.md §3
  double a = 0.0, ap = 0.0;
  double residual = 0.0;
};

enum class ElementStatus {
  converged,
  no_flow,       // vx = vy = 0: no load, closed form
  unloaded,      // F = 0 (element at the tip or hub with that loss on): no load by definition
  no_bracket,    // no sign change in any of Ning's brackets: not converged
  reverse_flow,  // vx < 0 (flow from behind the rotor): not handled by this solver, not converged
};

struct ElementState {
  double a = 0.0, ap = 0.0, phi = 0.0, alpha = 0.0, cl = 0.0, cd = 0.0;
  double re = 0.0;                // Reynolds number used for the polar lookup
  double F = 1.0;
  double normal_force = 0.0;      // N' (N/m), along +x
  double tangential_force = 0.0;  // T' (N/m), driving
  double inflow_speed = 0.0;      // W (m/s)
  ElementStatus status = ElementStatus::converged;
  bool converged() const { return status != ElementStatus::no_bracket && status != ElementStatus::reverse_flow; }
};

// Prandtl tip × hub loss at |sin φ| (model.md §3); 1 where the switches are off.
double loss_factor(const BladeSection& s, double sin_phi, const BemOptions& o);

// Axial induction from the loading parameter k with the chosen high-induction branch (φ > 0).
double axial_induction(double k, double F, const BemOptions& o);

// Ning's residual and the induction at a trial φ (model.md §3), polar looked up at Reynolds number re.
Induction evaluate(const BladeSection& s, LocalInflow v, double phi, double re, const BemOptions& o);

// Solve R(φ) = 0 (Brent, Ning's brackets) and return the loads at the solution. The Reynolds number
// is based on the undisturbed relative speed √(vx² + vy²), as CCBlade does by default.
// phi_guess (rad, optional) first tries a narrow bracket around it; Ning's brackets remain the fallback.
ElementState solve_element(const BladeSection& s, LocalInflow v, const Fluid& fluid, const BemOptions& o,
                           double phi_guess = std::nan(""));

// A guess of φ for an element from its neighbour's solved induction (for solve_element).
double phi_guess_from(const ElementState& neighbour, LocalInflow v);

// Loads from given induction factors (no solve): the skewed-wake correction (§6) and tests use this.
ElementState element_loads(const BladeSection& s, LocalInflow v, double a, double ap, const Fluid& fluid);

}  // namespace hydrobem
