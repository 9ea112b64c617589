#include "hydrobem/bem/off_axis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hydrobem/bem/cavitation.hpp"
#include "hydrobem/bem/integrate.hpp"
#include "hydrobem/bem/solve.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/vec3.hpp"

namespace hydrobem {

namespace {
}  // namespace

double skew_factor(SkewModel skew) {
  switch (skew) {
    case SkewModel::pitt_peters: return 15.0 * pi / 32.0;  // model.md §6
    case SkewModel::glauert: return 1.0;                   // model.md §7 item 6, the thesis' form
    case SkewModel::none: return 0.0;
  }
  return 0.0;
}

FlowAxes flow_axes(double yaw, double tilt) {
  const double cg = std::cos(yaw), sg = std::sin(yaw), ct = std::cos(tilt), st = std::sin(tilt);
  return {{cg * ct, sg * ct, st}, {-cg * st, -sg * st, ct}};
}

ElementFrame element_frame(double r, double psi, double precone, const FlowAxes& axes) {
  const double sl = std::sin(precone), cl = std::cos(precone);
  ElementFrame f = unit_element_frame(std::cos(psi), std::sin(psi), cl, sl);
  const double p[3] = {r * sl, r * cl * f.er[1], r * cl * f.er[2]};  // position r (cos Λ e_r + sin Λ e_x)
  f.height = dot(p, axes.up);
  return f;
}

LocalInflow off_axis_inflow(const Rotor& rotor, std::size_t i, const ElementFrame& f, const Environment& env,
                            const OperatingPoint& op, const FlowAxes& axes) {
  const double r = rotor.elements[i].r;
  const double u = op.speed * speed_ratio(env.profile, env.site, f.height);
  const double v0[3] = {u * axes.d[0], u * axes.d[1], u * axes.d[2]};
  return local_inflow(v0, f, op.omega * r * std::cos(rotor.precone));
}

namespace {

// Skewed-wake correction (Pitt–Peters or Glauert) of one element's axial induction (model.md §6).
// cos_psi_w = cos(ψ − ψ_w), ψ_w the azimuth of the downwind-most side.
void correct_skew(const BladeSection& s, LocalInflow v, double K, double gamma_eff, double cos_psi_w, double R,
                  const Fluid& fluid, ReynoldsBasis basis, ElementState& st) {
  if (st.status != ElementStatus::converged || gamma_eff == 0.0) return;
  const double chi = std::min((1.0 + 0.6 * st.a) * gamma_eff, 0.5 * pi);
  const double a = st.a * (1.0 + K * (s.r / R) * std::tan(0.5 * chi) * cos_psi_w);
  ElementState corrected = element_loads(s, v, a, st.ap, fluid, basis, st.alpha_segment);
  corrected.F = st.F;
  corrected.status = st.status;
  st = corrected;
}

}  // namespace

namespace {

// The elements' local inflow and their states before the skew correction, at blade position ψ.
struct Position {
  std::vector<LocalInflow> inflow;
  std::vector<ElementState> states;
};

Position solve_position(const Rotor& rotor, const Environment& env, const OperatingPoint& op, const BemOptions& options,
                        double psi, WarmSlot* warm) {
  const FlowAxes axes = flow_axes(op.yaw, op.tilt);
  const ElementFrame unit = element_frame(1.0, psi, rotor.precone, axes);  // the frame is r-independent but for height
  const std::size_t n = rotor.elements.size();
  Position out{std::vector<LocalInflow>(n), std::vector<ElementState>(n)};
  StartingGuesses guess(warm, n);
  for (std::size_t i = 0; i < n; ++i) {
    ElementFrame f = unit;
    f.height *= rotor.elements[i].r;
    const LocalInflow v = out.inflow[i] = off_axis_inflow(rotor, i, f, env, op, axes);
    out.states[i] = solve_element(section(rotor, i, op.pitch), v, env.fluid, options, guess(i, v));
    guess.record(i, out.states[i]);
  }
  return out;
}

// The skewed-wake correction of a position's states at ψ (model.md §6), in place.
void correct_position(const Rotor& rotor, const Environment& env, const OperatingPoint& op, const BemOptions& options,
                      double psi, const std::vector<LocalInflow>& inflow, std::vector<ElementState>& states) {
  if (options.skew == SkewModel::none) return;
  const FlowAxes axes = flow_axes(op.yaw, op.tilt);
  const double gamma_eff = std::acos(std::clamp(axes.d[0], -1.0, 1.0));
  const double psi_w = std::atan2(-axes.d[1], axes.d[2]);  // in-plane current points to e_r(ψ_w)
  const double cos_psi_w = std::cos(psi - psi_w);
  for (std::size_t i = 0; i < states.size(); ++i)
    correct_skew(section(rotor, i, op.pitch), inflow[i], skew_factor(options.skew), gamma_eff, cos_psi_w, rotor.tip_radius, env.fluid,
                 options.reynolds, states[i]);
}

}  // namespace

std::vector<ElementState> solve_elements_at(const Rotor& rotor, const Environment& env, const OperatingPoint& op,
                                            const BemOptions& options, double psi, WarmSlot* warm) {
  Position at = solve_position(rotor, env, op, options, psi, warm);
  correct_position(rotor, env, op, options, psi, at.inflow, at.states);
  return std::move(at.states);
}

std::vector<double> cavitation_margins(const Rotor& rotor, const Environment& env, const OperatingPoint& op,
                                       const std::vector<ElementState>& el, double psi, double safety_factor) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> m(el.size(), std::nan(""));
  if (!env.site.hub_depth) return m;
  const FlowAxes axes = flow_axes(op.yaw, op.tilt);
  const double unit_height = element_frame(1.0, psi, rotor.precone, axes).height;
  for (std::size_t i = 0; i < el.size(); ++i) {
    const auto& e = rotor.elements[i];
    if (!e.polar.has_cp_min()) continue;  // unavailable for this rotor, flow or not
    if (!(el[i].inflow_speed > 0.0)) m[i] = inf;  // no flow over the element: nothing can cavitate
    // F = 0 at the tip (or hub) node: no load, and its α (induction-free) says nothing of cp_min there.
    else if (el[i].status == ElementStatus::unloaded) m[i] = inf;
    else {
      const double depth = *env.site.hub_depth - e.r * unit_height;
      const double cp_min = e.polar.cp_min_at(el[i].alpha, el[i].re, el[i].alpha_segment);  // NaN beyond its data
      m[i] = cavitation_margin(cavitation_number(env.fluid, depth, el[i].inflow_speed), cp_min, safety_factor);
    }
  }
  return m;
}

double min_cavitation_margin(const Rotor& rotor, const Environment& env, const OperatingPoint& op,
                             const std::vector<ElementState>& el, double psi, double safety_factor) {
  double m = std::numeric_limits<double>::infinity();
  for (const double v : cavitation_margins(rotor, env, op, el, psi, safety_factor)) {
    if (std::isnan(v)) return v;
    m = std::min(m, v);
  }
  return std::isinf(m) ? std::nan("") : m;
}

BladeLoads blade_loads(const Rotor& rotor, const ElementFrame& f, const std::vector<ElementState>& el) {
  const double cone = std::cos(rotor.precone), sl = std::sin(rotor.precone);
  const auto integral = [&](auto&& g) { return span_integral(rotor, [&](std::size_t i) { return g(rotor.elements[i].r, el[i]); }); };
  BladeLoads b;
  b.thrust = integral([&](double, const ElementState& s) { return s.normal_force * f.n[0]; });
  b.fy = integral([&](double, const ElementState& s) { return s.normal_force * f.n[1] + s.tangential_force * f.et[1]; });
  b.fz = integral([&](double, const ElementState& s) { return s.normal_force * f.n[2] + s.tangential_force * f.et[2]; });
  b.torque = integral([&](double r, const ElementState& s) { return r * s.tangential_force * cone; });
  b.tilt_moment = integral([&](double r, const ElementState& s) {
    return r * (s.normal_force * f.er[2] - s.tangential_force * sl * f.er[1]);
  });
  b.yaw_moment = integral([&](double r, const ElementState& s) {
    return r * (-s.normal_force * f.er[1] - s.tangential_force * sl * f.er[2]);
  });
  b.root_flap = integral([&](double r, const ElementState& s) { return s.normal_force * (r - rotor.hub_radius); });
  b.root_edge = integral([&](double r, const ElementState& s) { return s.tangential_force * (r - rotor.hub_radius); });
  return b;
}

RotorPerformance solve_off_axis(const Rotor& rotor, const Environment& env, const OperatingPoint& op,
                                const BemOptions& options, WarmStart* warm) {
  const int n = std::max(1, options.azimuths);
  // Without tilt and precone an element meets the same local inflow at ψ and −ψ: the cross-flow enters
  // through cos ψ and the height (for shear) is r cos ψ. Positions n − j then share the solves of
  // positions j; only their skew corrections differ.
  const bool mirrored = op.tilt == 0.0 && rotor.precone == 0.0;
  const int solved = mirrored ? n / 2 + 1 : n;
  if (warm) warm->positions.resize(static_cast<std::size_t>(solved));
  std::vector<Position> positions(static_cast<std::size_t>(solved));
  for (int j = 0; j < solved; ++j)
    positions[j] = solve_position(rotor, env, op, options, 2.0 * pi * j / n, warm ? &warm->positions[j] : nullptr);
  const FlowAxes axes = flow_axes(op.yaw, op.tilt);
  RotorPerformance p;
  double flap_min = std::numeric_limits<double>::infinity(), flap_max = -flap_min;
  double margin = std::numeric_limits<double>::infinity();
  for (int j = 0; j < n; ++j) {
    const double psi = 2.0 * pi * j / n;
    const Position& at = positions[j < solved ? j : n - j];
    std::vector<ElementState> el = at.states;
    correct_position(rotor, env, op, options, psi, at.inflow, el);
    const BladeLoads b = blade_loads(rotor, element_frame(1.0, psi, rotor.precone, axes), el);
    p.thrust += b.thrust, p.fy += b.fy, p.fz += b.fz;
    p.torque += b.torque, p.tilt_moment += b.tilt_moment, p.yaw_moment += b.yaw_moment;
    flap_min = std::min(flap_min, b.root_flap);
    flap_max = std::max(flap_max, b.root_flap);
    for (const auto& s : el) p.unconverged_elements += s.converged() ? 0 : 1;
    const double m = min_cavitation_margin(rotor, env, op, el, psi, options.cavitation_safety_factor);
    margin = std::isnan(m) || std::isnan(margin) ? std::nan("") : std::min(margin, m);
  }
  const double scale = static_cast<double>(rotor.blades) / n;  // mean over azimuth, summed over blades
  for (double* v : {&p.thrust, &p.fy, &p.fz, &p.torque, &p.tilt_moment, &p.yaw_moment}) *v *= scale;
  p.root_flap_moment_range = flap_max - flap_min;
  p.min_cavitation_margin = margin;
  finish_coefficients(rotor, env.fluid, op, p);
  return p;
}

}  // namespace hydrobem
