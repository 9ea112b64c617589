#include "hydrobem/optimize/evaluate.hpp"

#include <algorithm>
#include <limits>

#include "hydrobem/bem/off_axis.hpp"
#include "hydrobem/bem/solve.hpp"
#include "hydrobem/control/power_curve.hpp"
#include "hydrobem/core/constants.hpp"

namespace hydrobem {

double Evaluation::max_violation() const {
  double v = 0.0;
  for (double g : constraints) v = std::max(v, g);
  return v;
}

namespace {


// Cavitation constraints −margin per element, at each listed speed (model.md §5, blade up: the shallowest).
void cavitation(const Study& s, const DesignPoint& d, const std::vector<OperatingPoint>& ops, Evaluation& e) {
  const CavitationLimit& c = *s.constraints.cavitation;
  double least = std::numeric_limits<double>::infinity();
  for (const OperatingPoint& op : ops) {
    const auto states = solve_elements_at(d.rotor, s.env, op, s.model, 0.0);
    for (const auto& st : states) e.unconverged_elements += st.converged() ? 0 : 1;
    for (const double m : cavitation_margins(d.rotor, s.env, op, states, 0.0, c.safety_factor)) {
      // +∞: nothing to cavitate (inactive); NaN: α beyond the cp_min data, counted as touching the limit.
      e.constraints.push_back(std::isinf(m) ? -1.0 : std::isnan(m) ? 0.0 : -m);
      if (!std::isinf(m)) least = std::isnan(m) || std::isnan(least) ? std::nan("") : std::min(least, m);
    }
  }
  e.min_cavitation_margin = std::isinf(least) ? std::nan("") : least;
}

}  // namespace

std::vector<std::string> constraint_names(const Study& s, const Parametrization& p, const Rotor& start) {
  std::vector<std::string> n;
  const Constraints& c = s.constraints;
  const auto label = [](const char* what, double x) { return std::string(what) + "@" + std::to_string(x); };
  if (c.ct_max) {
    switch (s.objective.kind) {
      case Objective::Kind::max_cp: n.push_back("ct_max"); break;
      case Objective::Kind::fit:
        for (double t : s.objective.fit.tsr) n.push_back(label("ct_max@tsr", t));
        break;
      case Objective::Kind::max_energy:
        for (double v : s.objective.energy.speeds) n.push_back(label("ct_max@speed_mps", v));
        break;
    }
  }
  if (c.cavitation)
    for (double v : c.cavitation->speeds)
      for (const auto& el : start.elements) n.push_back(label("cavitation@speed_mps", v) + "@r_m=" + std::to_string(el.r));
  const VariableLayout& l = p.layout();
  if (c.twist_nonincreasing)
    for (std::size_t k = 0; k + 1 < l.twist_count; ++k) n.push_back("twist_nonincreasing@" + l.names[l.twist_begin + k + 1]);
  if (c.chord_nonincreasing_outboard_of_max)
    for (std::size_t k = p.chord_peak(); k + 1 < l.chord_count; ++k)
      n.push_back("chord_nonincreasing@" + l.names[l.chord_begin + k + 1]);
  if (c.min_tip_chord) n.push_back("min_tip_chord_m");
  if (c.max_root_chord) n.push_back("max_root_chord_m");
  if (c.max_local_solidity)
    for (std::size_t k = 0; k < l.chord_count; ++k) n.push_back("max_local_solidity@" + l.names[l.chord_begin + k]);
  return n;
}

Evaluation evaluate(const Study& s, const Parametrization& p, const std::vector<double>& u, double energy_reference) {
  DesignPoint d = p.apply(u);
  return evaluate(s, p, u, energy_reference, d);
}

Evaluation evaluate(const Study& s, const Parametrization& p, const std::vector<double>& u, double energy_reference,
                    DesignPoint& d) {
  p.apply(u, d);
  const VariableLayout& l = p.layout();
  Evaluation e;
  e.tsr = d.tsr;
  e.pitch = d.pitch;
  const double U = s.operating.speed, R = d.rotor.disc_radius();
  const auto op_at = [&](double speed, double tsr) { return OperatingPoint{speed, tsr * speed / R, d.pitch}; };
  const auto run = [&](const OperatingPoint& op) {
    const RotorPerformance r = solve(d.rotor, s.env, op, s.model);
    e.unconverged_elements += r.unconverged_elements;
    return r;
  };
  std::vector<double> ct_points;          // the thrust coefficients the ct limit applies to
  std::vector<OperatingPoint> cavitating;  // where the cavitation constraints apply
  const RotorPerformance here = run(op_at(U, d.tsr));
  e.cp = here.cp;
  e.ct = here.ct;
  const Objective& obj = s.objective;
  switch (obj.kind) {
    case Objective::Kind::max_cp:
      e.objective = -here.cp;
      ct_points.push_back(here.ct);
      break;
    case Objective::Kind::fit: {
      const FitTarget& f = obj.fit;
      double sum = 0.0;
      for (std::size_t k = 0; k < f.tsr.size(); ++k) {
        const RotorPerformance r = run(op_at(U, f.tsr[k]));
        ct_points.push_back(r.ct);
        if (!f.cp.empty()) sum += f.weight_cp * (r.cp - f.cp[k]) * (r.cp - f.cp[k]);
        if (!f.ct.empty()) sum += f.weight_ct * (r.ct - f.ct[k]) * (r.ct - f.ct[k]);
        if (!f.cq.empty()) sum += f.weight_cq * (r.cq - f.cq[k]) * (r.cq - f.cq[k]);
      }
      e.objective = sum / static_cast<double>(f.tsr.size());
      break;
    }
    case Objective::Kind::max_energy: {
      const EnergyTarget& t = obj.energy;
      ControlSettings control = t.control;
      if (l.speed) control.tsr_design = d.tsr;
      if (l.pitch) control.pitch_fine = d.pitch;
      const PowerCurve curve = power_curve(d.rotor, s.env, t.speeds, control, s.model);
      for (const auto& pt : curve.points) {
        e.unconverged_elements += pt.rotor.unconverged_elements;
        ct_points.push_back(pt.region == Region::below_rated || pt.region == Region::rated ? pt.rotor.ct : 0.0);
      }
      e.energy_MWh = annual_energy(curve.samples(), t.resource, control.rated_power).annual_energy_Wh / 1e6;
      e.objective = -e.energy_MWh / energy_reference;
      if (s.constraints.cavitation)
        for (double v : s.constraints.cavitation->speeds) {
          const PowerPoint pt = operate(d.rotor, s.env, v, curve.settings, curve.omega_rated, s.model);
          cavitating.push_back({v, pt.omega, pt.pitch});
        }
      break;
    }
  }
  const Constraints& c = s.constraints;
  if (c.ct_max)
    for (double ct : ct_points) e.constraints.push_back(ct - *c.ct_max);
  if (c.cavitation) {
    if (obj.kind != Objective::Kind::max_energy)
      for (double v : c.cavitation->speeds) cavitating.push_back(op_at(v, d.tsr));
    cavitation(s, d, cavitating, e);
  }
  // Shape constraints: linear in the control values (model.md §9).
  const auto val = [&](std::size_t k) { return l.lower[k] + u[k] * (l.upper[k] - l.lower[k]); };
  if (c.twist_nonincreasing)
    for (std::size_t k = 0; k + 1 < l.twist_count; ++k) e.constraints.push_back(val(l.twist_begin + k + 1) - val(l.twist_begin + k));
  if (c.chord_nonincreasing_outboard_of_max)
    for (std::size_t k = p.chord_peak(); k + 1 < l.chord_count; ++k)
      e.constraints.push_back(val(l.chord_begin + k + 1) - val(l.chord_begin + k));
  if (c.min_tip_chord) e.constraints.push_back(*c.min_tip_chord - val(l.chord_begin + l.chord_count - 1));
  if (c.max_root_chord) e.constraints.push_back(val(l.chord_begin) - *c.max_root_chord);
  if (c.max_local_solidity) {
    // c_k ≤ σ 2π r_k / B: linear in the control value, r_k at the control point (the hub's radius inside it).
    const Blade& b = s.blade;
    for (std::size_t k = 0; k < l.chord_count; ++k) {
      const double r = std::max(s.variables.chord->r_over_R[k] * b.tip_radius, b.hub_radius);
      e.constraints.push_back(val(l.chord_begin + k) - *c.max_local_solidity * 2.0 * pi * r / b.blades);
    }
  }
  return e;
}

}  // namespace hydrobem
