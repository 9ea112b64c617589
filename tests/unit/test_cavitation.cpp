// Cavitation number and margin at the blade elements (model.md §5), axial and yawed (§6).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "hydrobem/bem/cavitation.hpp"
#include "hydrobem/bem/off_axis.hpp"
#include "hydrobem/bem/solve.hpp"
#include "../support/rotors.hpp"

using namespace hydrobem;
using test::shipped;

namespace {

struct Rm1 {
  io::BladeFile bf = shipped("rm1");
  Rotor rotor = make_rotor(bf.blade);
  Environment env{bf.fluid, bf.site, {}};
  OperatingPoint at(double tsr, double yaw = 0.0) const { return {2.0, tsr * 2.0 / rotor.tip_radius, 0.0, yaw, 0.0}; }
};

// Elements that take part in the minimum: not the hub and tip nodes where the loss factor is exactly 0
// (ElementStatus::unloaded: no load by definition, their α is the induction-free one and says nothing of the
// section's pressure), and not elements without flow.
bool counts(const ElementState& s) { return s.status != ElementStatus::unloaded && s.inflow_speed > 0.0; }

// Margin of one element written out (model.md §5): σ = (p_atm + ρ g d − p_v)/(½ρW²), m = σ + SF·cp_min(α, Re),
// W² = (Vx(1 − a))² + (Vy(1 + a'))² from the element's induction and its undisturbed local velocities.
double hand_margin(const Fluid& f, double depth, double vx, double vy, const ElementState& s, const Element& e,
                   double sf) {
  const double wx = vx * (1.0 - s.a), wy = vy * (1.0 + s.ap);
  const double w2 = wx * wx + wy * wy;
  const double sigma = (f.atmospheric_pressure + f.density * f.gravity * depth - f.vapor_pressure) / (0.5 * f.density * w2);
  return sigma + sf * e.polar.lookup(s.alpha, s.re).cp_min;
}

// Own minimum over the elements of one blade position ψ for yaw γ and tilt τ (precone 0). The current
// direction is d = (cos γ cos τ, sin γ cos τ, sin τ) and the vertical ẑ = (−cos γ sin τ, −sin γ sin τ, cos τ)
// in the rotor frame (off_axis.hpp); with e_r = (0, −sin ψ, cos ψ), e_t = (0, −cos ψ, −sin ψ) (model.md §1):
//   height of the element  r e_r·ẑ = r (sin ψ sin γ sin τ + cos ψ cos τ),  depth = hub_depth − height,
//   Vx = U d·e_x = U cos γ cos τ,   Vy = Ωr − U d·e_t = Ωr + U (sin γ cos τ cos ψ + sin τ sin ψ).
double hand_min_margin(const Rotor& rotor, const Environment& env, const OperatingPoint& op,
                       const std::vector<ElementState>& el, double psi, double sf) {
  const double sg = std::sin(op.yaw), cg = std::cos(op.yaw), st = std::sin(op.tilt), ct = std::cos(op.tilt);
  const double sp = std::sin(psi), cp = std::cos(psi), U = op.speed;
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < el.size(); ++i) {
    if (!counts(el[i])) continue;
    const double r = rotor.elements[i].r;
    const double depth = *env.site.hub_depth - r * (sp * sg * st + cp * ct);
    const double vx = U * cg * ct, vy = op.omega * r + U * (sg * ct * cp + st * sp);
    m = std::min(m, hand_margin(env.fluid, depth, vx, vy, el[i], rotor.elements[i], sf));
  }
  return m;
}

}  // namespace

TEST_CASE("cavitation number and margin follow the hand formulas", "[cavitation]") {
  const Fluid sea;  // 1025 kg/m3, p_atm 101325 Pa, p_v 2500 Pa, g 9.81
  // Tolerances 1e-14: a handful of roundings (~1e-16 each) on either side.
  // d = 15 m, W = 8 m/s: (101325 + 1025·9.81·15 − 2500)/(0.5·1025·64) = 249653.75/32800 = 7.611394817…
  CHECK(cavitation_number(sea, 15.0, 8.0) == Approx(249653.75 / 32800.0).epsilon(1e-14));
  CHECK(cavitation_number(sea, 15.0, 8.0) == Approx(7.611394817073171).epsilon(1e-14));
  // At the surface only the atmosphere holds the pressure up: (101325 − 2500)/(0.5·1025·100).
  CHECK(cavitation_number(sea, 0.0, 10.0) == Approx(98825.0 / 51250.0).epsilon(1e-14));
  // Fresh water at 20 °C: ρ = 998.2, p_v = 2339 Pa, p_atm = 100000 Pa, g = 9.80665, d = 3.5 m, W = 12.5 m/s.
  Fluid fresh;
  fresh.density = 998.2;
  fresh.vapor_pressure = 2339.0;
  fresh.atmospheric_pressure = 100000.0;
  fresh.gravity = 9.80665;
  const double expected = (100000.0 + 998.2 * 9.80665 * 3.5 - 2339.0) / (0.5 * 998.2 * 12.5 * 12.5);
  CHECK(cavitation_number(fresh, 3.5, 12.5) == Approx(expected).epsilon(1e-14));
  // σ scales with 1/W²: twice the speed, a quarter of σ.
  CHECK(cavitation_number(sea, 15.0, 16.0) == Approx(0.25 * cavitation_number(sea, 15.0, 8.0)).epsilon(1e-14));

  // m = σ + SF·cp_min.
  CHECK(cavitation_margin(2.0, -1.5, 1.0) == Approx(0.5).epsilon(1e-14));
  CHECK(cavitation_margin(2.0, -1.5, 1.2) == Approx(0.2).epsilon(1e-14));
  CHECK(cavitation_margin(1.0, -1.5, 1.0) == Approx(-0.5).epsilon(1e-14));
  CHECK(std::isnan(cavitation_margin(2.0, std::nan(""), 1.0)));
}

TEST_CASE("axial minimum cavitation margin equals a hand computation over the elements", "[cavitation]") {
  const Rm1 m;
  const OperatingPoint op = m.at(6.0);
  const auto el = solve_elements(m.rotor, m.env.fluid, op, BemOptions{});
  for (double sf : {1.0, 1.5}) {
    INFO("SF " << sf);
    BemOptions o;
    o.cavitation_safety_factor = sf;
    // Blade up (ψ = 0) is the shallowest position: depth hub_depth − r (model.md §5).
    double mine = std::numeric_limits<double>::infinity();
    std::size_t critical = 0;
    int used = 0;
    for (std::size_t i = 0; i < el.size(); ++i) {
      const double r = m.rotor.elements[i].r;
      REQUIRE(m.rotor.elements[i].polar.has_cp_min());
      if (!counts(el[i])) continue;
      ++used;
      const double mi = hand_margin(m.env.fluid, *m.bf.site.hub_depth - r, op.speed, op.omega * r, el[i],
                                    m.rotor.elements[i], sf);
      REQUIRE(std::isfinite(mi));
      if (mi < mine) {
        mine = mi;
        critical = i;
      }
    }
    CHECK(used == static_cast<int>(el.size()) - 2);  // RM1 has nodes at the hub and at the tip
    INFO("hand minimum " << mine << " at r = " << m.rotor.elements[critical].r);
    const RotorPerformance p = solve(m.rotor, m.env, op, o);
    CHECK(p.min_cavitation_margin == Approx(mine).epsilon(1e-12));
    CHECK(min_cavitation_margin(m.rotor, m.env, op, el, 0.0, sf) == Approx(mine).epsilon(1e-12));
    // The margin is a difference of O(1) terms (σ ≈ 2–6, cp_min ≈ −1…−5 here), so 1e-12 relative of the
    // result is tight but above the rounding of the terms.
  }
  // A larger safety factor can only lower the margin (cp_min < 0 at the critical element).
  BemOptions o15;
  o15.cavitation_safety_factor = 1.5;
  CHECK(solve(m.rotor, m.env, op, o15).min_cavitation_margin < solve(m.rotor, m.env, op, BemOptions{}).min_cavitation_margin);
}

TEST_CASE("a deeper hub can only raise the cavitation margin", "[cavitation]") {
  Rm1 m;
  const BemOptions o;
  for (double tsr : {4.0, 6.0, 8.0}) {
    for (double yaw_deg : {0.0, 15.0, -20.0}) {
      INFO("tsr " << tsr << " yaw " << yaw_deg);
      const OperatingPoint op = m.at(tsr, yaw_deg * deg);
      // Uniform flow: the element states do not depend on depth; every element's σ grows by
      // ρ g Δd/(½ρW²) ≥ g Δd/(½ W_max²), so the minimum grows at least by that.
      double w_max = 0.0;
      for (int j = 0; j < o.azimuths; ++j)
        for (const auto& s : solve_elements_at(m.rotor, m.env, op, o, 2.0 * pi * j / o.azimuths))
          w_max = std::max(w_max, s.inflow_speed);
      double last = -std::numeric_limits<double>::infinity(), last_depth = 0.0;
      for (double depth : {20.0, 25.0, 30.0, 40.0}) {
        INFO("hub depth " << depth);
        Environment env = m.env;
        env.site.hub_depth = depth;  // water depth stays 50 m
        const double margin = solve(m.rotor, env, op, o).min_cavitation_margin;
        REQUIRE(std::isfinite(margin));
        if (last_depth > 0.0) {
          const double floor = env.fluid.gravity * (depth - last_depth) / (0.5 * w_max * w_max);
          CHECK(margin - last >= floor * (1.0 - 1e-9));
        }
        last = margin;
        last_depth = depth;
      }
    }
  }
}

TEST_CASE("cavitation margin is unavailable without hub depth or without cp_min", "[cavitation]") {
  const Rm1 m;
  for (double yaw_deg : {0.0, 10.0}) {
    INFO("yaw " << yaw_deg);
    const OperatingPoint op = m.at(6.0, yaw_deg * deg);
    // With the shipped site the margin is a number...
    CHECK(std::isfinite(solve(m.rotor, m.env, op, BemOptions{}).min_cavitation_margin));
    // ...without a hub depth it is NaN (not zero, not infinity).
    const Environment no_depth{m.bf.fluid, Site{}, {}};
    const RotorPerformance p = solve(m.rotor, no_depth, op, BemOptions{});
    CHECK(std::isnan(p.min_cavitation_margin));
    CHECK(std::isfinite(p.power));  // the rest of the solve is unaffected
    const Environment water_only{m.bf.fluid, Site{std::nullopt, 50.0}, {}};
    CHECK(std::isnan(solve(m.rotor, water_only, op, BemOptions{}).min_cavitation_margin));
  }
  const auto el = solve_elements(m.rotor, m.env.fluid, m.at(6.0), BemOptions{});
  CHECK(std::isnan(min_cavitation_margin(m.rotor, Environment{m.bf.fluid, Site{}, {}}, m.at(6.0), el, 0.0, 1.0)));

  // NREL 5-MW polars carry no cp_min: NaN even with a hub depth.
  const auto nrel = shipped("nrel5mw");
  const Rotor rotor = make_rotor(nrel.blade);
  REQUIRE_FALSE(rotor.elements.front().polar.has_cp_min());
  const Environment env{nrel.fluid, Site{20.0, 50.0}, {}};
  for (double yaw_deg : {0.0, 10.0}) {
    INFO("yaw " << yaw_deg);
    const OperatingPoint op{10.0, 7.5 * 10.0 / rotor.tip_radius, 0.0, yaw_deg * deg, 0.0};
    const RotorPerformance p = solve(rotor, env, op, BemOptions{});
    CHECK(std::isnan(p.min_cavitation_margin));
    CHECK(std::isfinite(p.power));
  }
}

TEST_CASE("yawed cavitation margin is the minimum over azimuths and not above the axial margin", "[cavitation]") {
  const Rm1 m;
  // The shipped site (hub 20 m deep) and a deep one (hub 200 m deep in 250 m), where the ±r·ρg change of the
  // static pressure over the disc (±5 %) is smaller than the cross-flow's change of W² (±2 U sin γ/Ωr ≈ ±17 % at
  // the tip, 30°, TSR 6): there the critical position for γ < 0 is the advancing blade near the bottom, ψ ≈ π.
  for (double hub_depth : {20.0, 200.0}) {
    Environment env = m.env;
    env.site = Site{hub_depth, hub_depth + 50.0};
    for (double tsr : {6.0, 7.0}) {
      const double axial = solve(m.rotor, env, m.at(tsr), BemOptions{}).min_cavitation_margin;
      // Yaw, tilt, and both.
      const double cases[][2] = {{5, 0}, {10, 0}, {20, 0}, {30, 0}, {-10, 0}, {-30, 0}, {0, 20}, {0, -20}, {15, 15}};
      for (const auto& c : cases) {
        for (double sf : {1.0, 1.5}) {
          INFO("hub depth " << hub_depth << " tsr " << tsr << " yaw " << c[0] << " tilt " << c[1] << " SF " << sf);
          BemOptions o;
          o.cavitation_safety_factor = sf;
          OperatingPoint op = m.at(tsr, c[0] * deg);
          op.tilt = c[1] * deg;
          double mine = std::numeric_limits<double>::infinity();
          int critical = 0;
          for (int j = 0; j < o.azimuths; ++j) {
            const double psi = 2.0 * pi * j / o.azimuths;
            const double mj = hand_min_margin(m.rotor, env, op, solve_elements_at(m.rotor, env, op, o, psi), psi, sf);
            if (mj < mine) {
              mine = mj;
              critical = j;
            }
          }
          INFO("hand minimum " << mine << " at azimuth " << critical << "/16");
          const RotorPerformance p = solve(m.rotor, env, op, o);
          CHECK(p.min_cavitation_margin == Approx(mine).epsilon(1e-12));
          if (hub_depth == 200.0 && c[0] == -30.0) CHECK(std::abs(critical - 8) <= 2);  // near ψ = π
          // γ > 0, τ = 0: at ψ = 0, the shallowest position, the blade moves along −y against the cross-flow
          // (advancing): Vy = Ωr + U sin γ > Ωr, a faster flow where the static pressure is lowest, so the
          // disc minimum is at most the axial one (which is set at ψ = 0). For γ < 0 the advancing blade is at
          // the bottom, up to 2r deeper, and no such bound holds (RM1 at TSR 6: 0.86 at −5° vs 0.80 axial).
          if (c[0] > 0.0 && c[1] == 0.0) CHECK(p.min_cavitation_margin <= axial);
        }
      }
    }
  }
}
