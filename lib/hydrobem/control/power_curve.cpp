#include "hydrobem/control/power_curve.hpp"

#include <algorithm>
#include <cmath>

#include "hydrobem/core/brent.hpp"

namespace hydrobem {

namespace {

RotorPerformance at(const Rotor& rotor, const Environment& env, double u, double omega, double pitch, const BemOptions& o) {
  return solve(rotor, env, OperatingPoint{u, omega, pitch, 0.0, 0.0}, o);
}

// First x in [a, b] (scanning from a toward b in n steps) where f changes sign, refined with Brent.
template <class F>
bool first_crossing(F&& f, double a, double b, int n, double& x) {
  double xa = a, fa = f(a);
  if (fa == 0.0) return x = a, true;
  for (int i = 1; i <= n; ++i) {
    const double xb = a + (b - a) * i / n, fb = f(xb);
    if ((fa > 0.0) != (fb > 0.0) || fb == 0.0) {
      const auto r = brent(f, std::min(xa, xb), std::max(xa, xb), xa < xb ? fa : fb, xa < xb ? fb : fa, 1e-10);
      x = r.x;
      return r.converged;
    }
    xa = xb;
    fa = fb;
  }
  return false;
}

}  // namespace

double optimal_tsr(const Rotor& rotor, const Environment& env, double speed, double pitch, const BemOptions& o,
                   double lo, double hi) {
  const double R = rotor.disc_radius();
  const auto cp = [&](double tsr) { return at(rotor, env, speed, tsr * speed / R, pitch, o).cp; };
  constexpr int n = 56;
  int best = 0;
  double best_cp = -1e300;
  for (int i = 0; i <= n; ++i) {
    const double c = cp(lo + (hi - lo) * i / n);
    if (c > best_cp) best_cp = c, best = i;
  }
  // Golden section on the bracketing cells around the best sample.
  double a = lo + (hi - lo) * std::max(0, best - 1) / n, b = lo + (hi - lo) * std::min(n, best + 1) / n;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a), fc = cp(c), fd = cp(d);
  while (b - a > 1e-6) {
    if (fc > fd) b = d, d = c, fd = fc, c = b - g * (b - a), fc = cp(c);
    else a = c, c = d, fc = fd, d = a + g * (b - a), fd = cp(d);
  }
  return 0.5 * (a + b);
}

double rated_omega(const Rotor& rotor, const Environment& env, const ControlSettings& s, const BemOptions& o,
                   double max_speed) {
  const double R = rotor.disc_radius();
  const auto omega_of = [&](double u) { return std::clamp(s.tsr_design * u / R, s.omega_min, s.omega_max); };
  const auto excess = [&](double u) {
    return s.efficiency * at(rotor, env, u, omega_of(u), s.pitch_fine, o).power - s.rated_power;
  };
  double u_rated = max_speed;
  const double lo = std::max(s.cut_in, 1e-3);
  if (excess(max_speed) > 0.0 && !first_crossing(excess, lo, max_speed, 64, u_rated)) u_rated = max_speed;
  return omega_of(u_rated);
}

PowerPoint operate(const Rotor& rotor, const Environment& env, double u, const ControlSettings& s, double omega_rated,
                   const BemOptions& o) {
  PowerPoint p;
  p.speed = u;
  p.pitch = s.pitch_fine;
  if (u < s.cut_in || u > s.cut_out) {  // parked: no rotation, no power, drag thrust only
    p.region = u < s.cut_in ? Region::below_cut_in : Region::above_cut_out;
    p.rotor = at(rotor, env, u, 0.0, p.pitch, o);
    return p;
  }
  const double R = rotor.disc_radius();
  p.omega = s.law == ControlLaw::fixed_speed ? s.omega_fixed : std::clamp(s.tsr_design * u / R, s.omega_min, s.omega_max);
  p.rotor = at(rotor, env, u, p.omega, p.pitch, o);
  p.power = s.efficiency * p.rotor.power;
  p.region = Region::below_rated;
  if (p.power <= s.rated_power) return p;

  // Above rated (model.md §4): hold P_rated by pitching to feather or by slowing into stall.
  p.region = Region::rated;
  const bool by_pitch = s.law != ControlLaw::variable_speed_stall && s.pitch_max > s.pitch_fine;
  if (s.law == ControlLaw::variable_speed_pitch) p.omega = std::min(p.omega, omega_rated);
  double x = 0.0;
  bool found = false;
  if (by_pitch) {
    const auto excess = [&](double pitch) { return s.efficiency * at(rotor, env, u, p.omega, pitch, o).power - s.rated_power; };
    found = first_crossing(excess, s.pitch_fine, s.pitch_max, 90, x);
    p.pitch = found ? x : s.pitch_max;
  } else if (s.law == ControlLaw::variable_speed_stall) {
    const auto excess = [&](double omega) { return s.efficiency * at(rotor, env, u, omega, p.pitch, o).power - s.rated_power; };
    found = first_crossing(excess, p.omega, s.omega_min, 64, x);  // scanning down from the tracking speed
    p.omega = found ? x : s.omega_min;
  }
  p.rotor = at(rotor, env, u, p.omega, p.pitch, o);
  p.power = s.efficiency * p.rotor.power;
  p.limits_held = found && std::fabs(p.power - s.rated_power) <= 1e-3 * s.rated_power;
  return p;
}

PowerCurveSamples PowerCurve::samples() const {
  PowerCurveSamples c;
  c.cut_in = settings.cut_in;
  c.cut_out = settings.cut_out;
  for (const auto& p : points) {
    c.speed.push_back(p.speed);
    c.power.push_back(p.power);
    c.parked.push_back(p.region == Region::below_cut_in || p.region == Region::above_cut_out);
  }
  return c;
}

PowerCurve power_curve(const Rotor& rotor, const Environment& env, const std::vector<double>& speeds,
                       ControlSettings s, const BemOptions& o) {
  PowerCurve pc;
  if (!(s.tsr_design > 0.0)) {
    double u_ref = 0.0;
    for (double u : speeds)
      if (u >= s.cut_in && u <= s.cut_out) u_ref = std::max(u_ref, u);
    if (!(u_ref > 0.0)) u_ref = speeds.empty() ? 1.0 : std::max(1.0, speeds.back());
    s.tsr_design = optimal_tsr(rotor, env, u_ref, s.pitch_fine, o);
  }
  const double u_max = speeds.empty() ? 0.0 : std::min(speeds.back(), s.cut_out);
  if (s.law == ControlLaw::variable_speed_pitch && u_max > 0.0) pc.omega_rated = rated_omega(rotor, env, s, o, u_max);
  pc.settings = s;
  pc.points.reserve(speeds.size());
  for (double u : speeds) pc.points.push_back(operate(rotor, env, u, s, pc.omega_rated, o));
  return pc;
}

}  // namespace hydrobem
