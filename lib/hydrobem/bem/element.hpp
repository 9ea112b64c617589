#pragma once
// Per-element BEM kernel (model.md §3): local inflow → φ, α → coefficients → induction → loads.
// Nothing here assumes axial flow or one speed for the whole disc: the off-axis (§6), unsteady (§7)
// and design (§9) models call these with their own local velocities.
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "hydrobem/bem/high_induction.hpp"
#include "hydrobem/bem/options.hpp"
#include "hydrobem/core/atan2.hpp"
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
  std::size_t alpha_segment = 0;  // α's segment in the element's polar table (a lookup hint)
  double sin_phi = std::nan(""), cos_phi = std::nan("");  // NaN where φ was not evaluated by the residual
};

enum class ElementStatus {
  converged,
  no_flow,       // vx = vy = 0: no load, closed form
  unloaded,      // F = 0 (element at the tip or hub with that loss on): no load by definition
  no_bracket,    // no sign change in any of Ning's brackets: not converged
  reverse_flow,  // vx < 0 (flow from behind the rotor): not handled by this solver, not converged
  reynolds_unconverged,  // induced-speed Re (ReynoldsBasis::induced) found no fixed point: not converged
};

struct ElementState {
  double a = 0.0, ap = 0.0, phi = 0.0, alpha = 0.0, cl = 0.0, cd = 0.0;
  double re = 0.0;                // Reynolds number used for the polar lookup
  double F = 1.0;
  double normal_force = 0.0;      // N' (N/m), along +x
  double tangential_force = 0.0;  // T' (N/m), driving
  double inflow_speed = 0.0;      // W (m/s)
  std::size_t alpha_segment = 0;  // α's segment in the element's polar table: a hint for later lookups
  ElementStatus status = ElementStatus::converged;
  bool converged() const {
    return status != ElementStatus::no_bracket && status != ElementStatus::reverse_flow &&
           status != ElementStatus::reynolds_unconverged;
  }
};

// Prandtl's factor (2/π) acos(exp(−x)); exactly 1.0 in double precision once exp(−x) < 1e-17. For
// e = exp(−x) < 0.01, acos(e) = π/2 − asin(e) with asin's series to e⁷ (the next term, 35e⁹/1152, is below
// 1e-19): the same double, without acos.
inline double prandtl(double x) {
  if (x > 40.0) return 1.0;
  const double e = std::exp(-x);
  if (e >= 0.01) return (2.0 / std::numbers::pi) * std::acos(e);
  const double e2 = e * e;
  return 1.0 - (2.0 / std::numbers::pi) * e * (1.0 + e2 * (1.0 / 6.0 + e2 * (3.0 / 40.0 + e2 * (5.0 / 112.0))));
}

// The φ-independent parts of Prandtl's arguments (model.md §3): x_tip = B(R − r)/(2r) and
// x_hub = B(r − R_hub)/(2 R_hub), so that F = prandtl(x_tip/|sin φ|) prandtl(x_hub/|sin φ|); negative: off.
struct LossGeometry {
  double tip_x = -1.0, hub_x = -1.0;
};
LossGeometry loss_geometry(const BladeSection& s, const BemOptions& o);

inline double loss_factor(const LossGeometry& g, double sin_phi) {
  const double inv_sp = 1.0 / std::fabs(sin_phi);
  double F = 1.0;
  if (g.tip_x >= 0.0) F *= prandtl(g.tip_x * inv_sp);
  if (g.hub_x >= 0.0) F *= prandtl(g.hub_x * inv_sp);
  return F;
}

// Prandtl tip × hub loss at |sin φ| (model.md §3); 1 where the switches are off.
double loss_factor(const BladeSection& s, double sin_phi, const BemOptions& o);

// Ning's residual and the induction at a trial φ (model.md §3), polar looked up at Reynolds number re.
Induction evaluate(const BladeSection& s, LocalInflow v, double phi, double re, const BemOptions& o);

// Where an element solve starts (rad). The neighbour's guess φ = atan2(neighbour_y, neighbour_x) (the inner
// neighbour's solution at this element's inflow; its first bracket spans ±(2 % + 1e-4), and atan2 is
// evaluated only where it decides something); `warm`: φ from the same element at the previous, nearby
// operating point, first bracket ±warm_spread, accepted only where the neighbour's search would reach the
// same root. A guess only changes where the search starts; Ning's brackets remain the fallback (model.md §3).
struct PhiGuess {
  double neighbour_y = std::nan(""), neighbour_x = std::nan("");
  double warm = std::nan(""), warm_spread = std::nan("");
  std::size_t alpha_segment = 0;  // where the polar lookups start
};

// Solve R(φ) = 0 (Brent, Ning's brackets) and return the loads at the solution. The Reynolds number
// follows o.reynolds: the undisturbed relative speed √(vx² + vy²), or the induced W, solved again from
// the last root until Re repeats to 1e-10 (a fixed point; a polar without Re dependence needs no repeat).
ElementState solve_element(const BladeSection& s, LocalInflow v, const Fluid& fluid, const BemOptions& o,
                           PhiGuess guess = {});

// A guess of φ for an element from its neighbour's solved induction (for solve_element).
double phi_guess_from(const ElementState& neighbour, LocalInflow v);

// One blade position's element states at the last two points of a sweep (the warm start's memory).
struct WarmSlot {
  std::vector<ElementState> last, before;
};

// Starting guesses for the elements of one blade position, solved in order from the root: the inner
// neighbour's solution at this point (its own, before a skew correction) and, with `warm`, the same
// element's φ extrapolated from the last two points of the sweep, with a first bracket twice as wide as
// the last element's warm guess was off.
class StartingGuesses {
 public:
  // `warm` (optional, in/out): read for the guesses and updated by record() as the elements are solved;
  // states of another rotor size are dropped.
  StartingGuesses(WarmSlot* warm, std::size_t elements);
  // Before solving element i, the elements before it solved and recorded.
  PhiGuess operator()(std::size_t i, LocalInflow v);
  // After solving element i, before any skew correction: the guesses use the solve's own induction.
  void record(std::size_t i, const ElementState& state);

 private:
  WarmSlot* warm_;
  ElementState neighbour_;  // the last recorded element
  PhiGuess last_;
  double last_error_ = std::nan("");
};

// A section's forces at relative velocity w (vx, vy including any induced velocity): φ = atan2(w.vx, w.vy),
// α = φ − θ, cl and cd at Reynolds number re, N' = cn ½ρW²c and T' = ct ½ρW²c (model.md §3, §7 item 3).
// The per-node kernel of the unsteady model; `alpha_segment` (in/out) is the polar lookup's hint.
struct SectionForces {
  double phi = 0.0, alpha = 0.0, cl = 0.0, cd = 0.0;
  double speed = 0.0;             // W (m/s)
  double sin_phi = 0.0, cos_phi = 0.0;  // 0 and 0 when W = 0
  double normal = 0.0, tangential = 0.0;  // N/m
};
inline SectionForces section_forces(const BladeSection& s, LocalInflow w, double re, const Fluid& fluid,
                                    std::size_t& alpha_segment) {
  SectionForces f;
  f.speed = std::sqrt(w.vx * w.vx + w.vy * w.vy);
  f.phi = atan2_accurate(w.vx, w.vy);
  f.alpha = f.phi - s.theta;
  s.polar->lift_drag(f.alpha, s.polar->rows(re), f.cl, f.cd, alpha_segment);
  if (!(f.speed > 0.0)) return f;
  const double inv = 1.0 / f.speed, q = 0.5 * fluid.density * f.speed * s.chord;  // ½ρW²c / W
  f.sin_phi = w.vx * inv;
  f.cos_phi = w.vy * inv;
  // cn ½ρW²c = (cl cos φ + cd sin φ) ½ρW²c = (cl w.vy + cd w.vx) ½ρWc, and likewise for ct.
  f.normal = (f.cl * w.vy + f.cd * w.vx) * q;
  f.tangential = (f.cl * w.vx - f.cd * w.vy) * q;
  return f;
}

// Loads at a given relative velocity `w` (vx, vy already including any induced velocity; no solve): φ, α,
// cl, cd and N', T' (model.md §3, §7 item 3). `v`: the undisturbed local inflow, for the Reynolds number of
// ReynoldsBasis::undisturbed; a and ap are left 0. `alpha_segment`: where the polar lookup starts.
ElementState loads_at(const BladeSection& s, LocalInflow v, LocalInflow w, const Fluid& fluid,
                      ReynoldsBasis basis = ReynoldsBasis::undisturbed, std::size_t alpha_segment = 0);

// Loads from given induction factors (no solve): the skewed-wake correction (§6) and tests use this.
// Re from the undisturbed speed, or from the induced W these factors give (ReynoldsBasis::induced).
// `alpha_segment`: where the polar lookup starts (a hint, e.g. the solved state's).
ElementState element_loads(const BladeSection& s, LocalInflow v, double a, double ap, const Fluid& fluid,
                           ReynoldsBasis basis = ReynoldsBasis::undisturbed, std::size_t alpha_segment = 0);

}  // namespace hydrobem
