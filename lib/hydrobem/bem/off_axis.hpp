#pragma once
// Steady off-axis flow: yaw, tilt and sheared current, per-azimuth quasi-steady BEM with the
// Pitt–Peters skewed-wake correction (model.md §6). Axial uniform flow reduces to §3 exactly.
#include <vector>

#include "hydrobem/bem/element.hpp"
#include "hydrobem/inflow/environment.hpp"

namespace hydrobem {

struct OperatingPoint;

// Frame of blade element i at azimuth ψ (model.md §1), coning Λ included.
struct ElementFrame {
  double er[3], et[3];  // radial, direction of motion
  double n[3];          // blade normal in the plane of e_x and the blade: cos Λ e_x − sin Λ e_r
  double height;        // m above the hub, along the vertical
};

// Direction of the undisturbed current in the rotor frame, d = (cos γ cos τ, sin γ cos τ, sin τ), and the
// vertical ẑ = (−cos γ sin τ, −sin γ sin τ, cos τ) (model.md §1, §6).
struct FlowAxes {
  double d[3], up[3];
};
FlowAxes flow_axes(double yaw, double tilt);

ElementFrame element_frame(double r, double psi, double precone, const FlowAxes& axes);

// The unit vectors of that frame (height 0) from cos ψ, sin ψ and the precone's cosine and sine, for
// callers that keep them (the unsteady mesh).
inline ElementFrame unit_element_frame(double cos_psi, double sin_psi, double cos_cone, double sin_cone) {
  return {{0.0, -sin_psi, cos_psi}, {0.0, -cos_psi, -sin_psi}, {cos_cone, sin_cone * sin_psi, -sin_cone * cos_psi}, 0.0};
}

// Local inflow of an element in frame f from the undisturbed velocity v0 there (rotor frame, m/s) and the
// blade speed Ωr cos Λ: v0 projected on n and −e_t (model.md §6, §7 item 3).
inline LocalInflow local_inflow(const double v0[3], const ElementFrame& f, double blade_speed) {
  return {v0[0] * f.n[0] + v0[1] * f.n[1] + v0[2] * f.n[2], blade_speed - (v0[0] * f.et[0] + v0[1] * f.et[1] + v0[2] * f.et[2])};
}

// Local inflow of one element at azimuth ψ: the sheared current projected on n and −e_t, plus Ωr cos Λ.
LocalInflow off_axis_inflow(const Rotor& rotor, std::size_t i, const ElementFrame& f, const Environment& env,
                            const OperatingPoint& op, const FlowAxes& axes);

// One blade's loads about the hub, from its element states at blade position ψ (model.md §7 item 7):
// F = ∫(p_n n + p_t e_t) dr, M = ∫ r b × (p_n n + p_t e_t) dr, and its root bending moments.
struct BladeLoads {
  double thrust = 0.0, fy = 0.0, fz = 0.0;                 // N, rotor frame
  double torque = 0.0, tilt_moment = 0.0, yaw_moment = 0.0;  // N m
  double root_flap = 0.0;  // ∫ p_n (r − R_hub) dr (N m), bending downstream
  double root_edge = 0.0;  // ∫ p_t (r − R_hub) dr (N m), in the driving direction
};
// `unit`: element_frame(1, ψ, precone, axes) (its unit vectors only).
BladeLoads blade_loads(const Rotor& rotor, const ElementFrame& unit, const std::vector<ElementState>& elements);

// Cavitation margin σ + SF·cp_min of each element of blade position ψ at its depth there (model.md §5):
// +∞ where nothing can cavitate (no flow over the element, or F = 0 at the tip or hub), NaN where the margin
// is unavailable (no hub depth, or no cp_min at that α).
std::vector<double> cavitation_margins(const Rotor& rotor, const Environment& env, const OperatingPoint& op,
                                       const std::vector<ElementState>& elements, double psi, double safety_factor);

// Smallest cavitation margin σ + SF·cp_min over the elements of blade position ψ, at each element's
// depth there (model.md §5); NaN when the site has no hub depth, a polar has no cp_min at that α, or no
// element sees any flow.
double min_cavitation_margin(const Rotor& rotor, const Environment& env, const OperatingPoint& op,
                             const std::vector<ElementState>& elements, double psi, double safety_factor);

// Mean rotor loads over options.azimuths blade positions (model.md §6).
// `warm` (optional, in/out): see solve() in solve.hpp.
struct RotorPerformance;
struct WarmStart;
RotorPerformance solve_off_axis(const Rotor& rotor, const Environment& env, const OperatingPoint& op,
                                const BemOptions& options, WarmStart* warm = nullptr);

// Element states of blade position ψ (rad), skew correction applied. `warm` (optional, in/out): this
// position's uncorrected states at the last points of a sweep, joined by this point's (solve.hpp).
std::vector<ElementState> solve_elements_at(const Rotor& rotor, const Environment& env, const OperatingPoint& op,
                                            const BemOptions& options, double psi, WarmSlot* warm = nullptr);

}  // namespace hydrobem
