#pragma once
// Øye's dynamic-wake filter (model.md §7 item 5, Hansen ch. 10): two first-order lags in series,
// W_int + τ1 dW_int/dt = W_qs + k τ1 dW_qs/dt and W + τ2 dW/dt = W_int, each integrated with the exact
// exponential over a step in which its own input is held.
#include <algorithm>
#include <cmath>

namespace hydrobem {

constexpr double oye_k = 0.6;  // model.md §7 item 5

// τ1 = 1.1 R / ((1 − 1.3 ā) |V0|), ā the area-averaged axial induction capped at 0.5.
inline double oye_tau1(double tip_radius, double mean_axial_induction, double speed) {
  const double a = std::min(mean_axial_induction, 0.5);
  return 1.1 * tip_radius / ((1.0 - 1.3 * a) * speed);
}

// τ2 / τ1 = 0.39 − 0.26 (r/R)².
inline double oye_tau2_ratio(double r_over_R) { return 0.39 - 0.26 * r_over_R * r_over_R; }

// What one step of the filter shares over the mesh.
struct OyeStep {
  double lead = 0.0;    // k τ1 / Δt
  double decay1 = 0.0;  // exp(−Δt/τ1)
  OyeStep(double dt, double tau1) : lead(oye_k * tau1 / dt), decay1(std::exp(-dt / tau1)) {}
};

// One filter update of one component. qs_new, qs_old: W_qs at t_{n+1} and t_n; w_int and w (in/out):
// the intermediate and filtered states at t_n on entry, at t_{n+1} on return. decay2 = exp(−Δt/τ2).
inline void oye_update(const OyeStep& s, double decay2, double qs_new, double qs_old, double& w_int, double& w) {
  const double H = qs_new + s.lead * (qs_new - qs_old);
  w_int = H + (w_int - H) * s.decay1;
  w = w_int + (w - w_int) * decay2;
}

}  // namespace hydrobem
