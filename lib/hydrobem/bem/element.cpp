#include "hydrobem/bem/element.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "hydrobem/core/brent.hpp"
#include "hydrobem/core/constants.hpp"

namespace hydrobem {

BladeSection section(const Rotor& rotor, std::size_t i, double pitch) {
  const Element& e = rotor.elements[i];
  return {e.r, e.chord, e.twist + pitch, rotor.blades, rotor.tip_radius, rotor.hub_radius, &e.polar};
}

namespace {

// F = 0 exactly: an element at the tip (or hub) with that loss on carries no load.
bool unloaded(const BladeSection& s, const BemOptions& o) {
  return (o.tip_loss && s.r >= s.tip_radius) || (o.hub_loss && s.r <= s.hub_radius);
}

inline double reynolds(const BladeSection& s, double w, const Fluid& f) { return w * s.chord / f.kinematic_viscosity; }

ElementState state_from(const BladeSection& s, LocalInflow v, const Induction& in, double re, const Fluid& fluid,
                        ElementStatus status) {
  ElementState st;
  st.a = in.a;
  st.ap = in.ap;
  st.phi = in.phi;
  st.alpha = in.alpha;
  st.cl = in.cl;
  st.cd = in.cd;
  st.F = in.F;
  st.re = re;
  st.alpha_segment = in.alpha_segment;
  const double wx = v.vx * (1.0 - in.a), wy = v.vy * (1.0 + in.ap);
  st.inflow_speed = std::sqrt(wx * wx + wy * wy);
  const double q = 0.5 * fluid.density * st.inflow_speed * st.inflow_speed * s.chord;
  const bool trig = !std::isnan(in.sin_phi);  // the residual's own sin φ and cos φ
  const double sp = trig ? in.sin_phi : std::sin(in.phi), cp = trig ? in.cos_phi : std::cos(in.phi);
  st.normal_force = (in.cl * cp + in.cd * sp) * q;
  st.tangential_force = (in.cl * sp - in.cd * cp) * q;
  st.status = status;
  return st;
}

// Induction-free state at the geometric inflow angle (no flow, unloaded or unsolved elements).
Induction geometric(const BladeSection& s, LocalInflow v, double re, double F) {
  Induction in;
  in.phi = std::atan2(v.vx, v.vy);
  in.alpha = in.phi - s.theta;
  s.polar->lift_drag(in.alpha, re, in.cl, in.cd);
  in.F = F;
  return in;
}

// atan2(y, x) for y, x > 0 to within 1e-5 rad (Abramowitz & Stegun 4.4.49 on [0, 1], reflected above it).
inline double atan2_approx(double y, double x) {
  const bool steep = y > x;
  const double z = steep ? x / y : y / x, z2 = z * z;
  const double t = z * (0.9998660 + z2 * (-0.3302995 + z2 * (0.1801410 + z2 * (-0.0851330 + z2 * 0.0208351))));
  return steep ? 0.5 * pi - t : t;
}

// Ning's residual for one element solve, with what does not depend on φ computed once.
class Residual {
 public:
  Residual(const BladeSection& s, LocalInflow v, double re, const BemOptions& o, std::size_t alpha_segment = 0)
      : hint_(alpha_segment), s_(s), o_(o), rows_(s.polar->rows(re)), inv_lambda_r_(v.vx / v.vy),
        sigma_p_(s.blades * s.chord / (2.0 * pi * s.r)),
        loss_(loss_geometry(s, o)) {}

  Induction operator()(double phi) const {
    Induction in;
    eval(phi, in);
    return in;
  }

  // Writes every field of `in` (model.md §3), so a kept Induction can be reused without a copy.
  void eval(double phi, Induction& in) const {
    in.phi = phi;
    in.alpha = phi - s_.theta;
    s_.polar->lift_drag(in.alpha, rows_, in.cl, in.cd, hint_);
    in.alpha_segment = hint_;
    const double sp = std::sin(phi), cp = std::cos(phi);
    in.sin_phi = sp;
    in.cos_phi = cp;
    const double cd_i = o_.drag_in_induction ? in.cd : 0.0;
    const double cn = in.cl * cp + cd_i * sp, ct = in.cl * sp - cd_i * cp;
    in.F = std::max(loss_factor(loss_, sp), 1e-12);  // keeps k finite an ulp away from the tip, where acos(exp(−x)) rounds to 0
    in.k = sigma_p_ * cn / (4.0 * in.F * sp * sp);
    in.kp = o_.wake_rotation ? sigma_p_ * ct / (4.0 * in.F * sp * cp) : 0.0;
    in.ap = in.kp / (1.0 - in.kp);
    if (phi > 0.0) {  // momentum / windmill region
      in.a = axial_induction(in.k, in.F, o_);
      in.residual = sp / (1.0 - in.a) - cp * (1.0 - in.kp) * inv_lambda_r_;
    } else {  // propeller brake: a = k/(k − 1); written without the division so it stays continuous
      in.a = in.k > 1.0 ? in.k / (in.k - 1.0) : 0.0;
      in.residual = sp * (1.0 - in.k) - cp * (1.0 - in.kp) * inv_lambda_r_;
    }
  }

 private:
  mutable std::size_t hint_;  // α segment of the last lookup
  const BladeSection& s_;
  const BemOptions& o_;
  ElementPolar::ReRows rows_;  // the Re rows of the polar, located once
  double inv_lambda_r_, sigma_p_;
  LossGeometry loss_;
};

}  // namespace

LossGeometry loss_geometry(const BladeSection& s, const BemOptions& o) {
  LossGeometry g;
  if (o.tip_loss) g.tip_x = s.blades * (s.tip_radius - s.r) / (2.0 * s.r);
  if (o.hub_loss && s.hub_radius > 0.0) g.hub_x = s.blades * (s.r - s.hub_radius) / (2.0 * s.hub_radius);
  return g;
}

double loss_factor(const BladeSection& s, double sin_phi, const BemOptions& o) {
  return loss_factor(loss_geometry(s, o), sin_phi);
}


Induction evaluate(const BladeSection& s, LocalInflow v, double phi, double re, const BemOptions& o) {
  return Residual(s, v, re, o)(phi);
}

namespace {

// The element solve at a given Reynolds number.
ElementState solve_at(const BladeSection& s, LocalInflow v, const Fluid& fluid, const BemOptions& o, PhiGuess guess,
                      double re) {
  if (v.vx < 0.0)  // flow from behind the rotor: not handled by this solver
    return state_from(s, v, geometric(s, v, re, 1.0), re, fluid, ElementStatus::reverse_flow);
  if (v.vx == 0.0 && v.vy == 0.0) return state_from(s, v, geometric(s, v, re, 1.0), re, fluid, ElementStatus::no_flow);
  if (unloaded(s, o)) {
    ElementState st = state_from(s, v, geometric(s, v, re, 0.0), re, fluid, ElementStatus::unloaded);
    st.normal_force = st.tangential_force = 0.0;
    return st;
  }
  if (v.vx == 0.0) {  // spinning in still water: φ = 0, nothing to induce
    return state_from(s, v, geometric(s, v, re, loss_factor(s, 0.0, o)), re, fluid, ElementStatus::converged);
  }
  // Parked: φ = π/2 closed form, k from drag only (cos φ = 0), no wake rotation. An in-plane speed at
  // round-off level (cos 90° ≈ 6e-17 in yawed flow) counts as none: Ning's residual would put k' a few ulps
  // from 1 there, and a' = k'/(1 − k') overflows.
  if (std::fabs(v.vy) <= 1e-9 * std::fabs(v.vx)) {
    Induction in = geometric(s, v, re, loss_factor(s, 1.0, o));
    const double sigma_p = s.blades * s.chord / (2.0 * pi * s.r);
    in.k = sigma_p * (o.drag_in_induction ? in.cd : 0.0) / (4.0 * in.F);
    in.a = axial_induction(in.k, in.F, o);
    return state_from(s, v, in, re, fluid, ElementStatus::converged);
  }

  const Residual residual(s, v, re, o, guess.alpha_segment);
  // The last few evaluations are kept: Brent's answer is always one of them, so the state at the root
  // needs no evaluation of its own.
  Induction recent[3];
  int next = 0;
  for (auto& in : recent) in.phi = std::nan("");
  const auto R = [&](double phi) {
    residual.eval(phi, recent[next]);
    const double value = recent[next].residual;
    next = next == 2 ? 0 : next + 1;
    return value;
  };
  const auto solved = [&](double lo, double hi, double flo, double fhi) {
    const RootResult root = brent(R, lo, hi, flo, fhi, o.phi_tolerance);
    const ElementStatus status = root.converged ? ElementStatus::converged : ElementStatus::no_bracket;
    for (const auto& in : recent)
      if (in.phi == root.x) return state_from(s, v, in, re, fluid, status);
    return state_from(s, v, residual(root.x), re, fluid, status);
  };
  const auto brackets_root = [](double fa, double fb) { return (fa > 0.0) != (fb > 0.0) || fa == 0.0 || fb == 0.0; };
  constexpr double eps = 1e-6;

  // A narrow bracket around a guess inside the momentum region saves most evaluations; any root found
  // there is one Ning's first bracket admits. R rises through its root there (R(0⁺) < 0 < R(π/2)), so
  // a bracket lying on one side of the root is moved toward it, reusing the evaluated end. `from_guess`:
  // the guess is itself one end (a close warm guess), the residual there saying on which side to look.
  // `known`: a root already found; where the bracket reached contains it, it is the answer.
  const auto in_momentum_region = [&](double g) { return v.vy > 0.0 && g > eps && g < 0.5 * pi; };
  const auto near = [&](double g, double d, bool from_guess, int expansions,
                        const ElementState* known) -> std::optional<ElementState> {
    double lo, hi, flo, fhi;
    if (!from_guess) {
      lo = std::max(eps, g - d), hi = std::min(0.5 * pi, g + d);
      flo = R(lo), fhi = R(hi);
    } else if (const double fg = R(g); fg > 0.0) {
      hi = g, fhi = fg, lo = std::max(eps, g - d), flo = R(lo);
    } else {
      lo = g, flo = fg, hi = std::min(0.5 * pi, g + d), fhi = R(hi);
    }
    for (int step = 0; step < expansions && !brackets_root(flo, fhi); ++step) {
      d *= 4.0;
      if (flo > 0.0) {  // the root lies below
        if (lo == eps) break;
        hi = lo, fhi = flo, lo = std::max(eps, lo - d), flo = R(lo);
      } else {  // the root lies above
        if (hi == 0.5 * pi) break;
        lo = hi, flo = fhi, hi = std::min(0.5 * pi, hi + d), fhi = R(hi);
      }
    }
    if (!brackets_root(flo, fhi)) return std::nullopt;
    if (known && known->phi >= lo && known->phi <= hi) return *known;
    return solved(lo, hi, flo, fhi);
  };
  // A warm start must give the root the neighbour's guess gives (where R has several roots, the branch
  // continued from the previous point could be another): its root is the answer when it lies in that
  // guess's first bracket, or in the bracket the guess's search reaches; else that bracket is solved.
  std::optional<ElementState> warm;
  if (guess.neighbour_y > 0.0 && guess.neighbour_x > 0.0 && in_momentum_region(guess.warm)) {
    warm = near(guess.warm, guess.warm_spread, true, 6, nullptr);
    if (warm && warm->status != ElementStatus::converged) warm.reset();
    // Mostly decided by an approximation of the neighbour's φ (error < 1.2e-5 rad), well inside d ≥ 1e-4.
    const double approx = atan2_approx(guess.neighbour_y, guess.neighbour_x), margin = 3e-5;
    if (warm && approx > 1e-4 && std::fabs(warm->phi - approx) <= 0.02 * approx + 1e-4 - margin) return *warm;
  }
  const double g = std::atan2(guess.neighbour_y, guess.neighbour_x), d = 0.02 * g + 1e-4;  // NaN: no neighbour
  if (warm && in_momentum_region(g) && std::fabs(warm->phi - g) <= d) return *warm;
  if (in_momentum_region(g))
    if (const auto st = near(g, d, false, 3, warm ? &*warm : nullptr)) return *st;

  // In-plane flow faster than the blade (vy < 0, yawed flow at low speed): the geometric inflow angle
  // lies in (π/2, π), but the wake-rotation term can put the root just below π/2 (a' < −1), and near
  // π/2 neither quadrant's ends need differ in sign. The physical root is the crossing nearest π/2
  // (it tends to the closed form φ = π/2 as vy → 0), found by a scan outward from π/2, finest there.
  const double q1[2] = {eps, 0.5 * pi}, q2[2] = {-0.25 * pi, -eps}, q3[2] = {0.5 * pi, pi - eps}, q4[2] = {-pi + eps, -0.5 * pi};
  if (v.vy < 0.0) {
    constexpr int n = 48;
    double up = 0.5 * pi, f_up = R(up), down = up, f_down = f_up;
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / n, d = (0.5 * pi - eps) * t * t;
      const double x_up = 0.5 * pi + d, fx_up = R(x_up);
      if (brackets_root(f_up, fx_up)) return solved(up, x_up, f_up, fx_up);
      const double x_down = 0.5 * pi - d, fx_down = R(x_down);
      if (brackets_root(fx_down, f_down)) return solved(x_down, down, fx_down, f_down);
      up = x_up, f_up = fx_up, down = x_down, f_down = fx_down;
    }
  }
  // Ning's brackets (model.md §3).
  const double(*order[3])[2] = {&q1, &q2, &q3};
  if (v.vy < 0.0) order[0] = &q4, order[1] = &q2, order[2] = &q3;  // q1 and q3 were scanned above
  for (const auto* br : order) {
    const double fa = R((*br)[0]), fb = R((*br)[1]);
    if (brackets_root(fa, fb)) return solved((*br)[0], (*br)[1], fa, fb);
  }
  // No sign change between the ends: an even number of roots may hide inside. Scan before giving up.
  constexpr int n_scan = 24;
  for (const auto* br : order) {
    double xa = (*br)[0], fa = R(xa);
    for (int i = 1; i <= n_scan; ++i) {
      const double xb = (*br)[0] + ((*br)[1] - (*br)[0]) * i / n_scan, fb = R(xb);
      if (brackets_root(fa, fb)) return solved(xa, xb, fa, fb);
      xa = xb, fa = fb;
    }
  }
  return state_from(s, v, geometric(s, v, re, loss_factor(s, 1.0, o)), re, fluid, ElementStatus::no_bracket);
}

}  // namespace

ElementState solve_element(const BladeSection& s, LocalInflow v, const Fluid& fluid, const BemOptions& o,
                           PhiGuess guess) {
  ElementState st = solve_at(s, v, fluid, o, guess, reynolds(s, std::sqrt(v.vx * v.vx + v.vy * v.vy), fluid));
  if (o.reynolds == ReynoldsBasis::undisturbed || !s.polar->re_dependent() || st.status != ElementStatus::converged)
    return st;
  // Re from the induced W (model.md §3): repeat the solve from the last root until Re repeats. cl and cd
  // depend weakly on Re, so the fixed point attracts within a few repeats.
  for (int repeat = 0; repeat < 30; ++repeat) {
    const double re = reynolds(s, st.inflow_speed, fluid);
    if (std::fabs(re - st.re) <= 1e-10 * re) return st;
    st = solve_at(s, v, fluid, o, PhiGuess{std::sin(st.phi), std::cos(st.phi), st.phi, 1e-4 * st.phi + 1e-9}, re);
    if (st.status != ElementStatus::converged) return st;
  }
  st.status = ElementStatus::reynolds_unconverged;
  return st;
}

double phi_guess_from(const ElementState& n, LocalInflow v) {
  if (n.status != ElementStatus::converged) return std::nan("");  // only a solved neighbour says anything
  return std::atan2(v.vx * (1.0 - n.a), v.vy * (1.0 + n.ap));
}

StartingGuesses::StartingGuesses(WarmSlot* warm, std::size_t elements) : warm_(warm) {
  if (!warm_ || (warm_->last.size() == elements && warm_->before.size() == elements)) return;
  ElementState unsolved;
  unsolved.status = ElementStatus::no_bracket;  // says nothing to phi_guess_from
  warm_->last.assign(elements, unsolved);
  warm_->before.assign(elements, unsolved);
}

PhiGuess StartingGuesses::operator()(std::size_t i, LocalInflow v) {
  last_ = {};
  if (i > 0 && neighbour_.status == ElementStatus::converged) {  // phi_guess_from(neighbour_, v), unevaluated
    last_.neighbour_y = v.vx * (1.0 - neighbour_.a);
    last_.neighbour_x = v.vy * (1.0 + neighbour_.ap);
  }
  if (!warm_ || warm_->last[i].status != ElementStatus::converged) return last_;
  // Linear extrapolation of φ over the sweep's last two points (a grid row has even steps); from one
  // point, its induction at this point's inflow.
  const ElementState& a = warm_->last[i];
  const ElementState& b = warm_->before[i];
  last_.warm = b.status == ElementStatus::converged ? 2.0 * a.phi - b.phi : phi_guess_from(a, v);
  last_.alpha_segment = a.alpha_segment;
  last_.warm_spread = std::isnan(last_error_) ? 1e-3 * std::fabs(last_.warm) + 1e-6 : 2.0 * last_error_ + 1e-9;
  return last_;
}

void StartingGuesses::record(std::size_t i, const ElementState& state) {
  neighbour_ = state;
  const bool warm_guess = !std::isnan(last_.warm) && state.status == ElementStatus::converged;
  last_error_ = warm_guess ? std::fabs(state.phi - last_.warm) : std::nan("");
  if (warm_) {
    std::swap(warm_->before[i], warm_->last[i]);
    warm_->last[i] = state;
  }
}

ElementState loads_at(const BladeSection& s, LocalInflow v, LocalInflow rel, const Fluid& fluid, ReynoldsBasis basis,
                      std::size_t alpha_segment) {
  const double w = std::sqrt(rel.vx * rel.vx + rel.vy * rel.vy);
  const double re = reynolds(s, basis == ReynoldsBasis::induced ? w : std::sqrt(v.vx * v.vx + v.vy * v.vy), fluid);
  const SectionForces f = section_forces(s, rel, re, fluid, alpha_segment);
  ElementState st;
  st.phi = f.phi;
  st.alpha = f.alpha;
  st.cl = f.cl;
  st.cd = f.cd;
  st.re = re;
  st.alpha_segment = alpha_segment;
  st.inflow_speed = f.speed;
  st.normal_force = f.normal;
  st.tangential_force = f.tangential;
  return st;
}

ElementState element_loads(const BladeSection& s, LocalInflow v, double a, double ap, const Fluid& fluid,
                           ReynoldsBasis basis, std::size_t alpha_segment) {
  ElementState st = loads_at(s, v, {v.vx * (1.0 - a), v.vy * (1.0 + ap)}, fluid, basis, alpha_segment);
  st.a = a;
  st.ap = ap;
  return st;
}

}  // namespace hydrobem
