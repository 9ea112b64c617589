// Steady off-axis flow: yaw, tilt and shear by per-azimuth quasi-steady BEM (model.md §1, §6).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <vector>

#include "hydrobem/bem/off_axis.hpp"
#include "hydrobem/bem/solve.hpp"
#include "../support/rotors.hpp"

using namespace hydrobem;
using test::shipped;

namespace {

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

// The BladeSection of element i written out from the rotor's data (not via section()).
BladeSection my_section(const Rotor& rotor, std::size_t i, double pitch) {
  const Element& e = rotor.elements[i];
  return {e.r, e.chord, e.twist + pitch, rotor.blades, rotor.tip_radius, rotor.hub_radius, &e.polar};
}

// Trapezoid rule over [R_hub, r_1 … r_n, R_tip] with zero load at both ends (model.md §3), own code.
double trapezoid(const Rotor& rotor, const std::vector<double>& f) {
  std::vector<double> r{rotor.hub_radius}, y{0.0};
  for (std::size_t i = 0; i < f.size(); ++i) {
    r.push_back(rotor.elements[i].r);
    y.push_back(f[i]);
  }
  r.push_back(rotor.tip_radius);
  y.push_back(0.0);
  double s = 0.0;
  for (std::size_t k = 0; k + 1 < r.size(); ++k) s += 0.5 * (y[k] + y[k + 1]) * (r[k + 1] - r[k]);
  return s;
}

// Root flap moment ∫ N' (r − R_hub) dr of one blade from its element states.
double flap_moment(const Rotor& rotor, const std::vector<ElementState>& el) {
  std::vector<double> f;
  for (std::size_t i = 0; i < el.size(); ++i) f.push_back(el[i].normal_force * (rotor.elements[i].r - rotor.hub_radius));
  return trapezoid(rotor, f);
}

struct Loads {
  double thrust = 0.0, torque = 0.0, power = 0.0, my = 0.0, mz = 0.0;
  int unconverged = 0;  // element solves (over the azimuths) that did not converge
};

// Independent reference of a quasi-steady off-axis solve without skew correction, for precone 0:
// for each of n blade azimuths ψ_j = 2πj/n and each element, solve_element with the local velocities
// given by `inflow(r, ψ)`, then rotor loads = B × the azimuth mean of the span integrals of
//   thrust N',  torque T' r,  M_y = r N' cos ψ,  M_z = r N' sin ψ
// (moment of N' e_x at r e_r about the hub: r e_r × e_x = r (0, cos ψ, sin ψ) for e_r = (0, −sin ψ, cos ψ)).
// With gamma_skew ≠ 0 the Pitt–Peters correction of model.md §6 is applied to every converged element by hand:
// a = a0 [1 + K (r/R) tan(χ/2) cos(ψ − ψ_w)], K = 15π/32, χ = (1 + 0.6 a0) γ, ψ_w = −π/2 for γ > 0 (+π/2 for
// γ < 0: the azimuth where e_r points along the in-plane current), a' unchanged; then the loads at that a
// from the polar (hand_loads).
ElementState hand_loads(const BladeSection& s, LocalInflow v, double a, double ap, const Fluid& f);

template <class Inflow>
Loads reference_average(const Rotor& rotor, const Fluid& fluid, double omega, double pitch, int n, Inflow&& inflow,
                        double gamma_skew = 0.0) {
  BemOptions o;
  o.skew = SkewModel::none;
  Loads L;
  const double K = 15.0 * pi / 32.0, psi_w = gamma_skew > 0.0 ? -0.5 * pi : 0.5 * pi;
  for (int j = 0; j < n; ++j) {
    const double psi = 2.0 * pi * j / n;
    std::vector<double> fn, ft, fy, fz;
    for (std::size_t i = 0; i < rotor.elements.size(); ++i) {
      const double r = rotor.elements[i].r;
      const BladeSection sec = my_section(rotor, i, pitch);
      const LocalInflow v = inflow(r, psi);
      ElementState s = solve_element(sec, v, fluid, o);
      if (gamma_skew != 0.0 && s.status == ElementStatus::converged) {
        const double chi = (1.0 + 0.6 * s.a) * std::fabs(gamma_skew);
        const double a = s.a * (1.0 + K * (r / rotor.tip_radius) * std::tan(0.5 * chi) * std::cos(psi - psi_w));
        s = hand_loads(sec, v, a, s.ap, fluid);
      }
      L.unconverged += s.converged() ? 0 : 1;
      fn.push_back(s.normal_force);
      ft.push_back(s.tangential_force * r);
      fy.push_back(s.normal_force * r * std::cos(psi));
      fz.push_back(s.normal_force * r * std::sin(psi));
    }
    L.thrust += trapezoid(rotor, fn);
    L.torque += trapezoid(rotor, ft);
    L.my += trapezoid(rotor, fy);
    L.mz += trapezoid(rotor, fz);
  }
  const double scale = static_cast<double>(rotor.blades) / n;
  L.thrust *= scale;
  L.torque *= scale;
  L.my *= scale;
  L.mz *= scale;
  L.power = L.torque * omega;
  return L;
}

// Loads of an element at given induction, written out from model.md §3: φ = atan2(Vx(1 − a), Vy(1 + a')),
// α = φ − θ, cl, cd at the undisturbed Re = √(Vx² + Vy²) c/ν (what the solver uses, element.hpp),
// W² = (Vx(1 − a))² + (Vy(1 + a'))², N' = (cl cos φ + cd sin φ) ½ρW²c, T' = (cl sin φ − cd cos φ) ½ρW²c.
ElementState hand_loads(const BladeSection& s, LocalInflow v, double a, double ap, const Fluid& f) {
  ElementState e;
  e.a = a;
  e.ap = ap;
  const double wx = v.vx * (1.0 - a), wy = v.vy * (1.0 + ap);
  e.phi = std::atan2(wx, wy);
  e.alpha = e.phi - s.theta;
  e.re = std::hypot(v.vx, v.vy) * s.chord / f.kinematic_viscosity;
  const AeroCoefficients c = s.polar->lookup(e.alpha, e.re);
  e.cl = c.cl;
  e.cd = c.cd;
  const double q = 0.5 * f.density * (wx * wx + wy * wy) * s.chord;
  e.normal_force = (c.cl * std::cos(e.phi) + c.cd * std::sin(e.phi)) * q;
  e.tangential_force = (c.cl * std::sin(e.phi) - c.cd * std::cos(e.phi)) * q;
  e.inflow_speed = std::hypot(wx, wy);
  return e;
}

// The solver's rotor loads equal the reference average: thrust, torque and power to 1e-10 relative, hub
// moments to 1e-10 thrust × tip radius, and the same unconverged element solves - none.
void check_equals_reference(const RotorPerformance& p, const Loads& ref, double tip_radius) {
  CHECK(rel(p.thrust, ref.thrust) < 1e-10);
  CHECK(rel(p.torque, ref.torque) < 1e-10);
  CHECK(rel(p.power, ref.power) < 1e-10);
  const double TR = ref.thrust * tip_radius;
  CHECK(std::fabs(p.tilt_moment - ref.my) < 1e-10 * TR);
  CHECK(std::fabs(p.yaw_moment - ref.mz) < 1e-10 * TR);
  CHECK(p.unconverged_elements == ref.unconverged);
  CHECK(p.unconverged_elements == 0);
}

struct Rm1 {
  io::BladeFile bf = shipped("rm1");
  Rotor rotor = make_rotor(bf.blade);
  Environment env{bf.fluid, bf.site, {}};
  // RM1's design point (blades/rm1.json): 2 m/s at TSR 6.
  OperatingPoint design(double yaw = 0.0, double tilt = 0.0) const {
    return {2.0, 6.0 * 2.0 / rotor.tip_radius, 0.0, yaw, tilt};
  }
};

}  // namespace

TEST_CASE("off-axis solver with zero yaw and tilt in uniform flow equals the axial solve", "[off_axis]") {
  for (const char* name : {"rm1", "nrel5mw"}) {
    const auto bf = shipped(name);
    const Rotor rotor = make_rotor(bf.blade);
    const Environment env{bf.fluid, bf.site, {}};
    const double U = std::string(name) == "rm1" ? 2.0 : 10.0;
    for (double tsr : {3.0, 6.0, 9.0}) {
      for (double pitch_deg : {0.0, 3.0}) {
        INFO(name << " tsr " << tsr << " pitch " << pitch_deg);
        const OperatingPoint op{U, tsr * U / rotor.tip_radius, pitch_deg * deg};
        const BemOptions o;
        const auto el = solve_elements(rotor, env.fluid, op, o);
        const RotorPerformance ax = integrate(rotor, env.fluid, op, el);
        const RotorPerformance off = solve_off_axis(rotor, env, op, o);
        // Every blade position sees exactly Vx = U, Vy = Ωr: only the order of summation differs.
        CHECK(rel(off.thrust, ax.thrust) < 1e-12);
        CHECK(rel(off.torque, ax.torque) < 1e-12);
        CHECK(rel(off.power, ax.power) < 1e-12);
        CHECK(rel(off.cp, ax.cp) < 1e-12);
        CHECK(rel(off.ct, ax.ct) < 1e-12);
        // In-plane forces and hub moments cancel over the evenly spaced azimuths (Σ cos ψ_j = Σ sin ψ_j = 0
        // up to rounding, ~1e-15 relative); every blade position has the same flap moment.
        const double TR = ax.thrust * rotor.tip_radius;
        CHECK(std::fabs(off.fy) < 1e-12 * ax.thrust);
        CHECK(std::fabs(off.fz) < 1e-12 * ax.thrust);
        CHECK(std::fabs(off.tilt_moment) < 1e-12 * TR);
        CHECK(std::fabs(off.yaw_moment) < 1e-12 * TR);
        CHECK(std::fabs(off.root_flap_moment_range) < 1e-12 * TR);
        CHECK(off.unconverged_elements == 0);

        // solve() dispatches yaw = tilt = 0 with uniform flow to §3: bit for bit the axial numbers.
        const RotorPerformance s = solve(rotor, env, op, o);
        CHECK(s.thrust == ax.thrust);
        CHECK(s.torque == ax.torque);
        CHECK(s.power == ax.power);
        CHECK(s.cp == ax.cp);
        CHECK(s.ct == ax.ct);
        CHECK(s.cq == ax.cq);
        CHECK(s.fy == 0.0);
        CHECK(s.fz == 0.0);
        CHECK(s.tilt_moment == 0.0);
        CHECK(s.yaw_moment == 0.0);

        // Continuity: a yaw of 1e-7 rad changes the loads at second order (cos γ) and through the skew
        // term (∝ tan(χ/2) ≈ 5e-8 relative): well under 1e-6.
        OperatingPoint tiny = op;
        tiny.yaw = 1e-7;
        const RotorPerformance t = solve(rotor, env, tiny, o);
        CHECK(rel(t.thrust, ax.thrust) < 1e-6);
        CHECK(rel(t.power, ax.power) < 1e-6);
      }
    }
  }
}

TEST_CASE("yawed rotor without skew correction equals an independent azimuth average of element solves",
          "[off_axis]") {
  const Rm1 m;
  // Local velocities (model.md §1, precone 0, tilt 0): V0 = U (cos γ, sin γ, 0), e_x = (1, 0, 0),
  // e_t = (0, −cos ψ, −sin ψ). Vx = V0·e_x = U cos γ; Vy = Ωr − V0·e_t = Ωr + U sin γ cos ψ.
  // This is CCBlade's windComponents for zero tilt and precone (Vx = U cos γ, Vy = Ωr + U sin γ cos ψ with
  // its azimuth 0 blade up), in this code's ψ.
  for (double tsr : {4.0, 6.0, 8.0}) {
    for (double yaw_deg : {5.0, -5.0, 15.0, -15.0, 30.0, -30.0}) {
      INFO("tsr " << tsr << " yaw " << yaw_deg);
      const double U = 2.0, g = yaw_deg * deg, omega = tsr * U / m.rotor.tip_radius, pitch = 1.0 * deg;
      const auto inflow = [&](double r, double psi) {
        return LocalInflow{U * std::cos(g), omega * r + U * std::sin(g) * std::cos(psi)};
      };
      const Loads ref = reference_average(m.rotor, m.env.fluid, omega, pitch, 16, inflow);
      BemOptions o;
      o.skew = SkewModel::none;
      o.azimuths = 16;
      const RotorPerformance p = solve(m.rotor, m.env, {U, omega, pitch, g, 0.0}, o);
      // Both sides solve the same residual to |Δφ| ≤ 1e-12 rad (possibly from different brackets):
      // loads agree to ~1e-11 relative. TSR 4 at ±30° includes hub elements with Vy = Ωr − U |sin γ| < 0
      // near ψ = π (or 0): solved too.
      check_equals_reference(p, ref, m.rotor.tip_radius);
    }
  }
}

TEST_CASE("yawed rotor with Pitt-Peters correction equals an independent azimuth average", "[off_axis]") {
  const Rm1 m;
  for (double tsr : {5.0, 7.0}) {
    for (double yaw_deg : {10.0, -10.0, 25.0, -25.0}) {
      INFO("tsr " << tsr << " yaw " << yaw_deg);
      const double U = 2.0, g = yaw_deg * deg, omega = tsr * U / m.rotor.tip_radius, pitch = 0.0;
      const auto inflow = [&](double r, double psi) {
        return LocalInflow{U * std::cos(g), omega * r + U * std::sin(g) * std::cos(psi)};
      };
      const Loads ref = reference_average(m.rotor, m.env.fluid, omega, pitch, 16, inflow, g);
      const RotorPerformance p = solve(m.rotor, m.env, {U, omega, pitch, g, 0.0}, BemOptions{});
      // a0 to |Δφ| ≤ 1e-12 as above; the correction and the loads are closed-form: ~1e-11 relative.
      check_equals_reference(p, ref, m.rotor.tip_radius);
    }
  }
}

TEST_CASE("sheared axial flow equals an independent azimuth average of element solves", "[off_axis]") {
  Rm1 m;
  m.env.profile.kind = ProfileKind::power_law;
  m.env.profile.exponent = 7.0;
  // Hub 30 m above the seabed (water depth 50 m − hub depth 20 m); element at height z = r cos ψ above the hub
  // sees U ((30 + z)/30)^(1/7) along e_x: Vx = that, Vy = Ωr.
  const double H = *m.bf.site.water_depth - *m.bf.site.hub_depth;
  const OperatingPoint op = m.design();
  const auto inflow = [&](double r, double psi) {
    return LocalInflow{op.speed * std::pow((H + r * std::cos(psi)) / H, 1.0 / 7.0), op.omega * r};
  };
  const Loads ref = reference_average(m.rotor, m.env.fluid, op.omega, op.pitch, 16, inflow);
  const RotorPerformance p = solve(m.rotor, m.env, op, BemOptions{});  // no yaw: no skew correction
  CHECK(rel(p.thrust, ref.thrust) < 1e-10);
  CHECK(rel(p.power, ref.power) < 1e-10);
  CHECK(std::fabs(p.tilt_moment - ref.my) < 1e-10 * ref.thrust * m.rotor.tip_radius);
  // More thrust on the faster upper half: a positive tilt moment M_y = ∫ r N' cos ψ (nose-down).
  CHECK(p.tilt_moment > 0.0);
  CHECK(ref.my > 0.0);
  // The profile is symmetric under ψ → −ψ: no yaw moment.
  CHECK(std::fabs(p.yaw_moment) < 1e-10 * ref.thrust * m.rotor.tip_radius);
  CHECK(p.unconverged_elements == 0);
}

TEST_CASE("yaw in sheared flow with Pitt-Peters, odd and even azimuth counts, equals an independent azimuth average",
          "[off_axis][mirror]") {
  // solve_off_axis shares the solves of positions psi and -psi when there is no tilt or precone (the inflow
  // there is the same); the reference solves every position on its own.
  Rm1 m;
  m.env.profile.kind = ProfileKind::power_law;
  m.env.profile.exponent = 7.0;
  const double H = *m.bf.site.water_depth - *m.bf.site.hub_depth;
  for (int n : {7, 16}) {
    for (double yaw_deg : {15.0, -30.0}) {
      INFO("azimuths " << n << " yaw " << yaw_deg);
      const double U = 2.0, g = yaw_deg * deg, omega = 6.0 * U / m.rotor.tip_radius;
      const auto inflow = [&](double r, double psi) {
        const double u = U * std::pow((H + r * std::cos(psi)) / H, 1.0 / 7.0);
        return LocalInflow{u * std::cos(g), omega * r + u * std::sin(g) * std::cos(psi)};
      };
      const Loads ref = reference_average(m.rotor, m.env.fluid, omega, 0.0, n, inflow, g);
      BemOptions o;
      o.azimuths = n;
      const RotorPerformance p = solve(m.rotor, m.env, {U, omega, 0.0, g, 0.0}, o);
      check_equals_reference(p, ref, m.rotor.tip_radius);
    }
  }
}

TEST_CASE("yaw without skew correction has no yaw moment and loads the advancing blade more", "[off_axis]") {
  const Rm1 m;
  BemOptions o;
  o.skew = SkewModel::none;
  for (double yaw_deg : {10.0, 20.0, 30.0}) {
    INFO("yaw " << yaw_deg);
    const OperatingPoint op = m.design(yaw_deg * deg);
    const RotorPerformance p = solve(m.rotor, m.env, op, o);
    // Vy = Ωr + U sin γ cos ψ is even in ψ and no other term depends on ψ, so N'(ψ) = N'(−ψ) and
    // M_z = ∫ r N' sin ψ cancels over the symmetric azimuth set (rounding only).
    CHECK(std::fabs(p.yaw_moment) < 1e-10 * p.thrust * m.rotor.tip_radius);
    // γ > 0: at ψ = 0 the blade moves along e_t = −y, against the cross-flow U sin γ (advancing, faster).
    const auto up = solve_elements_at(m.rotor, m.env, op, o, 0.0);
    const auto down = solve_elements_at(m.rotor, m.env, op, o, pi);
    const double f_up = flap_moment(m.rotor, up), f_down = flap_moment(m.rotor, down);
    CHECK(f_up > f_down);
    CHECK(p.root_flap_moment_range >= (f_up - f_down) * (1.0 - 1e-12));
    // The advancing blade at the top carries more thrust: M_y = ∫ r N' cos ψ > 0.
    CHECK(p.tilt_moment > 0.0);
  }
}

TEST_CASE("Pitt-Peters skew correction loads the upwind side more and gives a restoring yaw moment",
          "[off_axis]") {
  const Rm1 m;
  const BemOptions pp;  // Pitt–Peters is the default
  BemOptions none;
  none.skew = SkewModel::none;
  const double K = 15.0 * pi / 32.0;
  for (double yaw_deg : {10.0, 20.0, 30.0}) {
    INFO("yaw " << yaw_deg);
    const double g = yaw_deg * deg;
    const OperatingPoint op = m.design(g);
    // γ > 0: the in-plane current points along +y = e_r(ψ = −π/2): the downwind side ψ_w = −π/2, the
    // upwind side ψ = +π/2. At both, Vy = Ωr (cos ψ = 0), so the uncorrected solves are identical.
    const auto dw = solve_elements_at(m.rotor, m.env, op, pp, -0.5 * pi);
    const auto uw = solve_elements_at(m.rotor, m.env, op, pp, 0.5 * pi);
    const auto a0 = solve_elements_at(m.rotor, m.env, op, none, -0.5 * pi);
    int loaded = 0;
    for (std::size_t i = 0; i < dw.size(); ++i) {
      if (a0[i].status != ElementStatus::converged || a0[i].a <= 0.0) continue;
      ++loaded;
      INFO("element " << i << " r " << m.rotor.elements[i].r);
      CHECK(dw[i].a > uw[i].a);
      CHECK(dw[i].normal_force < uw[i].normal_force);
      // model.md §6: a = a0 [1 + K (r/R) tan(χ/2) cos(ψ − ψ_w)], χ = (1 + 0.6 a0) γ; cos = +1 / −1 here.
      const double chi = (1.0 + 0.6 * a0[i].a) * g;
      const double d = K * (m.rotor.elements[i].r / m.rotor.tip_radius) * std::tan(0.5 * chi);
      // a0 is solved to |Δφ| ≤ 1e-12 rad; the two solves may start from different φ guesses (the library
      // guesses from the corrected neighbour), so a0 agrees to ~1e-11 relative, not to the last bit.
      CHECK(dw[i].a == Approx(a0[i].a * (1.0 + d)).epsilon(1e-10));
      CHECK(uw[i].a == Approx(a0[i].a * (1.0 - d)).epsilon(1e-10));
      // The loads are recomputed at the corrected a (same a' and Re): check them against the formulas.
      const double omega_r = op.omega * m.rotor.elements[i].r;
      const LocalInflow v{op.speed * std::cos(g), omega_r};  // cos ψ = 0 at ψ = ±π/2
      const BladeSection sec = my_section(m.rotor, i, op.pitch);
      const ElementState hd = hand_loads(sec, v, dw[i].a, dw[i].ap, m.env.fluid);
      const ElementState hu = hand_loads(sec, v, uw[i].a, uw[i].ap, m.env.fluid);
      CHECK(dw[i].normal_force == Approx(hd.normal_force).epsilon(1e-12));
      CHECK(dw[i].tangential_force == Approx(hd.tangential_force).epsilon(1e-12));
      CHECK(uw[i].normal_force == Approx(hu.normal_force).epsilon(1e-12));
      CHECK(uw[i].tangential_force == Approx(hu.tangential_force).epsilon(1e-12));
    }
    CHECK(loaded > 20);
  }

  // M_z > 0 for γ > 0 (more normal force at ψ = +π/2, lever r e_r × e_x = r (0, cos ψ, sin ψ)): it turns the
  // rotor axis x toward +y, i.e. toward the current: restoring. Mirror symmetry: the state at ψ for −γ is
  // the state at ψ + π for +γ (Vy and cos(ψ − ψ_w) both map so), so M_z(−γ) = −M_z(γ) exactly up to rounding.
  double last = 0.0;
  for (double yaw_deg : {5.0, 10.0, 15.0, 20.0, 25.0, 30.0}) {
    INFO("yaw " << yaw_deg);
    const RotorPerformance pos = solve(m.rotor, m.env, m.design(yaw_deg * deg), pp);
    const RotorPerformance neg = solve(m.rotor, m.env, m.design(-yaw_deg * deg), pp);
    CHECK(pos.yaw_moment > 0.0);
    CHECK(neg.yaw_moment < 0.0);
    CHECK(std::fabs(pos.yaw_moment + neg.yaw_moment) < 1e-9 * std::fabs(pos.yaw_moment));
    CHECK(std::fabs(pos.tilt_moment + neg.tilt_moment) < 1e-9 * std::fabs(pos.tilt_moment));
    CHECK(rel(neg.power, pos.power) < 1e-10);
    CHECK(pos.yaw_moment > last);  // |M_z| grows with |γ| over 0–30°
    last = pos.yaw_moment;
  }
}

TEST_CASE("power loss in yaw grows with yaw angle and lies between cos3 and cos scalings", "[off_axis]") {
  const Rm1 m;
  const BemOptions o;
  const double p0 = solve(m.rotor, m.env, m.design(), o).power;
  double last = 1.0;
  for (double yaw_deg : {5.0, 10.0, 15.0, 20.0, 25.0, 30.0}) {
    for (double sign : {1.0, -1.0}) {
      INFO("yaw " << sign * yaw_deg);
      const double g = sign * yaw_deg * deg;
      const double ratio = solve(m.rotor, m.env, m.design(g), o).power / p0;
      // With only the axial component U cos γ doing work, P ≈ ½ρA (U cos γ)³ Cp(λ / cos γ): the cos³γ scaling
      // at constant Cp. RM1's design TSR 6 lies below its Cp maximum (λ* ≈ 7.06, Cp 0.450 vs 0.441), so the
      // higher effective TSR raises Cp and the ratio exceeds cos³γ; the gain is bounded by
      // Cp_max / Cp(6) ≈ 1.02 < 1/cos²γ for γ ≥ 8° (and is second order in γ below), so the ratio stays under
      // cos γ, the usual upper envelope of measured yaw losses (exponent 1…3).
      CHECK(ratio < std::cos(g));
      CHECK(ratio > std::pow(std::cos(g), 3));
      CHECK(ratio < last);
    }
    last = solve(m.rotor, m.env, m.design(yaw_deg * deg), o).power / p0;
  }
}

TEST_CASE("positive tilt equals yaw of the same angle rotated by 90 degrees in the disc", "[off_axis]") {
  const Rm1 m;
  // flow_axes(0, τ): d = (cos τ, 0, sin τ). Vy = Ωr − U d·e_t = Ωr + U sin τ sin ψ, which is yaw's
  // Ωr + U sin γ cos ψ' at ψ' = ψ − π/2; the skew azimuth ψ_w = atan2(−d_y, d_z) is 0 for tilt, −π/2 for yaw:
  // again shifted by π/2. With uniform flow (height irrelevant) the tilt state at ψ is the yaw state at ψ − π/2,
  // and with 16 azimuths the shift by π/2 maps the azimuth set onto itself. Hence equal T, Q, P and
  //   M_y,tilt = Σ r N'_yaw(ψ') cos(ψ' + π/2) = −M_z,yaw,   M_z,tilt = Σ r N'_yaw(ψ') sin(ψ' + π/2) = M_y,yaw,
  //   F_y,tilt = Σ T' e_t,y(ψ' + π/2) = Σ T' sin ψ' = −F_z,yaw,   F_z,tilt = −Σ T' cos ψ' = F_y,yaw.
  // Physically: current tilted toward +z; the restoring moment turns x toward +z, which is M_y < 0.
  for (double angle_deg : {10.0, 20.0, 30.0}) {
    for (SkewModel skew : {SkewModel::pitt_peters, SkewModel::none}) {
      INFO("angle " << angle_deg << " skew " << (skew == SkewModel::none ? "none" : "pitt_peters"));
      BemOptions o;
      o.skew = skew;
      const double a = angle_deg * deg;
      const RotorPerformance yaw = solve(m.rotor, m.env, m.design(a, 0.0), o);
      const RotorPerformance tilt = solve(m.rotor, m.env, m.design(0.0, a), o);
      // Same element inputs up to rounding of sin/cos (~1e-16), solved to |Δφ| ≤ 1e-12.
      CHECK(rel(tilt.thrust, yaw.thrust) < 1e-9);
      CHECK(rel(tilt.torque, yaw.torque) < 1e-9);
      CHECK(rel(tilt.power, yaw.power) < 1e-9);
      const double TR = yaw.thrust * m.rotor.tip_radius;
      CHECK(std::fabs(tilt.tilt_moment + yaw.yaw_moment) < 1e-9 * TR);
      CHECK(std::fabs(tilt.yaw_moment - yaw.tilt_moment) < 1e-9 * TR);
      CHECK(std::fabs(tilt.fy + yaw.fz) < 1e-9 * yaw.thrust);
      CHECK(std::fabs(tilt.fz - yaw.fy) < 1e-9 * yaw.thrust);
      CHECK(std::fabs(tilt.root_flap_moment_range - yaw.root_flap_moment_range) < 1e-9 * TR);
      if (skew == SkewModel::pitt_peters) CHECK(tilt.tilt_moment < 0.0);  // restoring in tilt
    }
  }
}

TEST_CASE("sheared current gives a positive tilt moment", "[off_axis]") {
  Rm1 m;
  m.env.profile.kind = ProfileKind::power_law;
  m.env.profile.exponent = 7.0;
  for (double tsr : {4.0, 6.0, 8.0}) {
    INFO("tsr " << tsr);
    const OperatingPoint op{2.0, tsr * 2.0 / m.rotor.tip_radius, 0.0};
    const RotorPerformance p = solve(m.rotor, m.env, op, BemOptions{});
    // Upper half (ψ ≈ 0, z = r cos ψ > 0) in faster water: more thrust there, M_y = ∫ r N' cos ψ > 0.
    // (Its value is checked against the independent element average in the sheared-flow test above.)
    CHECK(p.tilt_moment > 0.0);
    CHECK(p.unconverged_elements == 0);
  }
}

TEST_CASE("off-axis results converge with the number of azimuths", "[off_axis]") {
  const Rm1 m;
  // The azimuth mean is the periodic trapezoid rule: exact for harmonics below N. The loads vary with ψ mostly
  // at 1P (U sin γ / Ωr ≈ 8 % at 30°); what is left comes from higher harmonics, partly from the kinks of
  // the piecewise-linear polars, which make the convergence irregular at the 1e-6 level (e.g. at 20° yaw the
  // thrust changes by 0.57 N from 16 to 32 azimuths and 0.97 N from 32 to 64, out of 3.6e5 N). At 30° the
  // discretisation error clearly dominates that noise, so the asymptotic decrease is checked there.
  RotorPerformance p[3];
  const int counts[3] = {16, 32, 64};
  for (int k = 0; k < 3; ++k) {
    BemOptions o;
    o.azimuths = counts[k];
    p[k] = solve(m.rotor, m.env, m.design(30.0 * deg), o);
  }
  CHECK(std::fabs(p[1].thrust - p[2].thrust) < std::fabs(p[0].thrust - p[1].thrust));
  CHECK(std::fabs(p[1].power - p[2].power) < std::fabs(p[0].power - p[1].power));
  CHECK(std::fabs(p[1].yaw_moment - p[2].yaw_moment) < std::fabs(p[0].yaw_moment - p[1].yaw_moment));
  CHECK(std::fabs(p[1].tilt_moment - p[2].tilt_moment) < std::fabs(p[0].tilt_moment - p[1].tilt_moment));
  // The 16-azimuth default is already converged far beyond the model's accuracy: the 2P and higher content
  // of the loads is a few 1e-4 of the mean, and N = 16 integrates it exactly up to 15P.
  for (double yaw_deg : {10.0, 20.0, 30.0, 40.0}) {
    INFO("yaw " << yaw_deg);
    BemOptions o16, o64;
    o64.azimuths = 64;
    const RotorPerformance a = solve(m.rotor, m.env, m.design(yaw_deg * deg), o16);
    const RotorPerformance b = solve(m.rotor, m.env, m.design(yaw_deg * deg), o64);
    CHECK(rel(a.thrust, b.thrust) < 1e-4);
    CHECK(rel(a.power, b.power) < 1e-4);
    CHECK(rel(a.yaw_moment, b.yaw_moment) < 1e-4);
  }
}

TEST_CASE("yaw sweep over TSR 1 to 12 gives finite loads and converged elements", "[off_axis]") {
  const Rm1 m;
  const BemOptions o;
  const double U = 2.0;
  int with_vy_negative = 0;
  for (int yaw_deg = -45; yaw_deg <= 45; yaw_deg += 5) {
    for (int tsr = 1; tsr <= 12; ++tsr) {
      INFO("yaw " << yaw_deg << " tsr " << tsr);
      const double g = yaw_deg * deg, omega = tsr * U / m.rotor.tip_radius;
      const RotorPerformance p = solve(m.rotor, m.env, {U, omega, 0.0, g, 0.0}, o);
      for (double v : {p.thrust, p.torque, p.power, p.cp, p.ct, p.fy, p.fz, p.tilt_moment, p.yaw_moment,
                       p.root_flap_moment_range})
        CHECK(std::isfinite(v));
      CHECK(p.unconverged_elements == 0);
      // Count (element, azimuth) pairs with Vy = Ωr + U sin γ cos ψ < 0 (in-plane flow faster than the blade,
      // near the hub at low TSR and large yaw): they are part of the sweep and must converge too.
      for (int j = 0; j < o.azimuths; ++j)
        for (const auto& e : m.rotor.elements)
          if (omega * e.r + U * std::sin(g) * std::cos(2.0 * pi * j / o.azimuths) < -1e-9) {
            ++with_vy_negative;
            break;
          }
    }
  }
  CHECK(with_vy_negative > 100);  // the sweep does reach that regime (blade positions with some Vy < 0)
}

TEST_CASE("elements in yawed flow satisfy the BEM inflow relation including in-plane reverse flow",
          "[off_axis]") {
  const Rm1 m;
  BemOptions o;
  o.skew = SkewModel::none;  // the relation holds for the solved induction, before any skew correction
  // TSR 2 at 40°: Ωr = 0.4 r vs U sin γ = 1.29 m/s, so the inner elements see Vy < 0 around ψ = π.
  const double U = 2.0, g = 40.0 * deg, omega = 2.0 * U / m.rotor.tip_radius;
  const OperatingPoint op{U, omega, 0.0, g, 0.0};
  int negative = 0, checked = 0;
  for (int j = 0; j < 16; ++j) {
    const double psi = 2.0 * pi * j / 16;
    const auto el = solve_elements_at(m.rotor, m.env, op, o, psi);
    for (std::size_t i = 0; i < el.size(); ++i) {
      INFO("psi " << psi << " element " << i);
      const double vx = U * std::cos(g), vy = omega * m.rotor.elements[i].r + U * std::sin(g) * std::cos(psi);
      REQUIRE(el[i].converged());
      if (el[i].status != ElementStatus::converged) continue;  // hub and tip: unloaded by definition
      ++checked;
      // At the root of Ning's residual, tan φ = Vx (1 − a) / (Vy (1 + a')) (model.md §3): φ is the angle of
      // the induced relative flow. Brent's tolerance 1e-12 rad on φ; a, a' are functions of φ: 1e-9.
      const double phi = std::atan2(vx * (1.0 - el[i].a), vy * (1.0 + el[i].ap));
      CHECK(el[i].phi == Approx(phi).margin(1e-9));
      if (vy < 0.0) ++negative;
      // Clearly reversed in-plane flow (away from Vy ≈ 0, where k' ∝ 1/cos φ is singular and a' may pass −1):
      // the relative flow comes from the other side of the rotor plane, φ in (π/2, π).
      if (vy < -0.05) {
        CHECK(el[i].phi > 0.5 * pi);
        CHECK(el[i].phi < pi);
      }
    }
  }
  CHECK(negative > 0);
  CHECK(checked > 16 * 20);
}

// For a slightly negative Vy (|Vy| ≲ 0.03 m/s ≪ Vx) the residual is negative at both ends of Ning's (π/2, π)
// bracket (k' → ∞ at φ = π/2 makes R(π/2) < 0) and the root may lie just below π/2 (a' < −1); an early
// version took the next bracket, (−π, −π/2), and returned a spurious root with φ ≈ −179.9°, a ≈ 1.0001 and
// nearly no load. Reproduction: RM1 element 7 (r = 2.95 m, θ = 11.54°), Vx = 2 cos 40° = 1.532 m/s:
// Vy = −0.03 → φ = 90.41°, N' = 2064 N/m; Vy = 0 → φ = 90°, N' = 2059 N/m; Vy = +0.01 → φ = 88.81°.
TEST_CASE("element loads are continuous as the in-plane flow reverses", "[off_axis]") {
  const Rm1 m;
  BemOptions o;
  for (std::size_t i : {3u, 7u, 12u}) {
    const BladeSection s = my_section(m.rotor, i, 0.0);
    const double vx = 2.0 * std::cos(40.0 * deg);
    const ElementState still = solve_element(s, {vx, 0.0}, m.env.fluid, o);  // closed form, φ = π/2
    REQUIRE(still.converged());
    for (double vy : {-0.03, -0.02, -0.01, -0.0077, -0.003, -0.001, 0.001, 0.003, 0.01, 0.03}) {
      INFO("element " << i << " r " << s.r << " vy " << vy);
      const ElementState e = solve_element(s, {vx, vy}, m.env.fluid, o);
      // |Vy| ≤ 0.03 m/s changes the geometric inflow angle by ≤ 1.1°; on the correct branch N' and T' change
      // by ≤ 1.5 % (observed for |Vy| = 0.03 on both sides): 5 % allowed.
      CHECK(e.converged());
      CHECK(e.phi > -0.5 * pi);  // not the branch with the flow reversed through the disc
      CHECK(e.a < 0.5);
      CHECK(e.normal_force == Approx(still.normal_force).epsilon(0.05));
      CHECK(e.tangential_force == Approx(still.tangential_force).epsilon(0.05));
    }
  }
}

TEST_CASE("no element in the yaw sweep lands on the reversed-through-disc branch", "[off_axis]") {
  // Same bug as above, seen at the rotor level: over yaw −45…45° and TSR 1…12 (RM1, 2 m/s) 50 of the
  // 116736 element solves (skew off) return φ < −π/2 with a ≈ 1, all where −0.025 < Vy < 0 m/s,
  // e.g. yaw 40°, TSR 2, ψ = 7·22.5°, element 7.
  const Rm1 m;
  BemOptions o;
  o.skew = SkewModel::none;
  int spurious = 0;
  for (int yaw_deg = -45; yaw_deg <= 45; yaw_deg += 5) {
    for (int tsr = 1; tsr <= 12; ++tsr) {
      const OperatingPoint op{2.0, tsr * 2.0 / m.rotor.tip_radius, 0.0, yaw_deg * deg, 0.0};
      for (int j = 0; j < 16; ++j)
        for (const auto& e : solve_elements_at(m.rotor, m.env, op, o, 2.0 * pi * j / 16))
          if (e.phi < -0.5 * pi || e.a >= 1.0) ++spurious;
    }
  }
  CHECK(spurious == 0);
}
