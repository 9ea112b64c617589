#include "hydrobem/bem/solve.hpp"

#include <cmath>

#include "hydrobem/bem/integrate.hpp"
#include "hydrobem/bem/off_axis.hpp"
#include "hydrobem/core/constants.hpp"

namespace hydrobem {

LocalInflow axial_inflow(const Rotor& rotor, std::size_t i, const OperatingPoint& op) {
  // Precone Λ (CCBlade's convention): the blade normal sees U cos Λ, the element moves at Ω r cos Λ.
  const double c = std::cos(rotor.precone);
  return {op.speed * c, op.omega * rotor.elements[i].r * c};
}

std::vector<ElementState> solve_elements(const Rotor& rotor, const Fluid& fluid, const OperatingPoint& op,
                                         const BemOptions& options, WarmSlot* warm) {
  const std::size_t n = rotor.elements.size();
  std::vector<ElementState> out(n);
  StartingGuesses guess(warm, n);
  for (std::size_t i = 0; i < n; ++i) {
    const LocalInflow v = axial_inflow(rotor, i, op);
    out[i] = solve_element(section(rotor, i, op.pitch), v, fluid, options, guess(i, v));
    guess.record(i, out[i]);
  }
  return out;
}

RotorPerformance integrate(const Rotor& rotor, const Fluid& fluid, const OperatingPoint& op,
                           const std::vector<ElementState>& el) {
  RotorPerformance p;
  const double c = std::cos(rotor.precone);
  const double B = rotor.blades;
  p.thrust = B * c * span_integral(rotor, [&](std::size_t i) { return el[i].normal_force; });
  p.torque = B * c * span_integral(rotor, [&](std::size_t i) { return el[i].tangential_force * rotor.elements[i].r; });
  for (const auto& e : el) p.unconverged_elements += e.converged() ? 0 : 1;
  finish_coefficients(rotor, fluid, op, p);
  return p;
}

void finish_coefficients(const Rotor& rotor, const Fluid& fluid, const OperatingPoint& op, RotorPerformance& p) {
  p.power = p.torque * op.omega;
  const double R = rotor.disc_radius();
  const double U = op.speed;
  p.tsr = U > 0.0 ? op.omega * R / U : 0.0;
  if (U > 0.0) {
    const double q = 0.5 * fluid.density * pi * R * R * U * U;
    p.ct = p.thrust / q;
    p.cq = p.torque / (q * R);
    p.cp = p.power / (q * U);
  }
}

bool is_axial(const Environment& env, const OperatingPoint& op) {
  return op.yaw == 0.0 && op.tilt == 0.0 && env.profile.is_uniform();
}

RotorPerformance solve(const Rotor& rotor, const Environment& env, const OperatingPoint& op, const BemOptions& options,
                       WarmStart* warm) {
  if (!is_axial(env, op)) return solve_off_axis(rotor, env, op, options, warm);
  WarmSlot* slot = nullptr;
  if (warm) {
    warm->positions.resize(1);
    slot = &warm->positions[0];
  }
  const auto el = solve_elements(rotor, env.fluid, op, options, slot);
  RotorPerformance p = integrate(rotor, env.fluid, op, el);
  // Every blade position is alike: the critical one for cavitation is the shallowest, blade up (§5).
  p.min_cavitation_margin = min_cavitation_margin(rotor, env, op, el, 0.0, options.cavitation_safety_factor);
  return p;
}

}  // namespace hydrobem
