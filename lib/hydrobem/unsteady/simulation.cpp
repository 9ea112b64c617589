#include "hydrobem/unsteady/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "hydrobem/bem/cavitation.hpp"
#include "hydrobem/bem/integrate.hpp"
#include "hydrobem/bem/off_axis.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/core/vec3.hpp"
#include "hydrobem/unsteady/oye_filter.hpp"

namespace hydrobem {

Inputs inputs_at(const SimulationCase& c, double t) {
  Inputs in;
  in.time = t;
  in.omega = c.rotor_speed.at(t);
  in.pitch = c.pitch.at(t);
  in.speed = c.current_speed.at(t);
  in.yaw = c.yaw.at(t);
  in.tilt = c.tilt.at(t);
  in.body = body_kinematics(c.body_motion, t);
  return in;
}

Parameters make_parameters(const SimulationCase& c) {
  Parameters p;
  p.sim = &c;
  const Rotor& rotor = c.rotor;
  p.radii = rotor.elements.size();
  p.azimuths = static_cast<std::size_t>(std::max(1, c.azimuths));
  p.cos_cone = std::cos(rotor.precone);
  p.sin_cone = std::sin(rotor.precone);
  for (std::size_t j = 0; j < p.azimuths; ++j) {
    const double psi = 2.0 * pi * static_cast<double>(j) / static_cast<double>(p.azimuths);
    p.cos_psi.push_back(std::cos(psi));
    p.sin_psi.push_back(std::sin(psi));
  }
  // The trapezoid's weight of each element (zero load at hub and tip, model.md §3).
  std::vector<double> span_weight;
  for (std::size_t i = 0; i < p.radii; ++i)
    span_weight.push_back(span_integral(rotor, [&](std::size_t k) { return k == i ? 1.0 : 0.0; }));
  double total = 0.0;
  for (std::size_t i = 0; i < p.radii; ++i) total += rotor.elements[i].r * span_weight[i];
  for (std::size_t i = 0; i < p.radii; ++i) {
    p.area_weight.push_back(total > 0.0 ? rotor.elements[i].r * span_weight[i] / total : 0.0);
    p.tau2_ratio.push_back(oye_tau2_ratio(rotor.elements[i].r / rotor.tip_radius));
    p.loss.push_back(loss_geometry(section(rotor, i, 0.0), c.options));
    p.unloaded.push_back(!(loss_factor(p.loss.back(), 1.0) > 0.0));
  }
  // Each mesh node's place in the rotor plane, for its fixed stencil on the wave grid.
  std::vector<double> node_y, node_z;
  for (std::size_t j = 0; j < p.azimuths; ++j)
    for (std::size_t i = 0; i < p.radii; ++i) {
      const double rc = rotor.elements[i].r * p.cos_cone;
      node_y.push_back(-rc * p.sin_psi[j]);
      node_z.push_back(rc * p.cos_psi[j]);
    }
  p.waves = make_wave_sampler(c, node_y, node_z);
  return p;
}

Workspace make_workspace(const Parameters& p) {
  Workspace ws;
  const std::size_t n = p.radii * p.azimuths;
  ws.vx0.assign(n, 0.0);
  ws.vy0.assign(n, 0.0);
  ws.speed.assign(n, 0.0);
  ws.column_sum.assign(p.azimuths, 0.0);
  ws.column_unconverged.assign(p.azimuths, 0);
  const std::size_t B = static_cast<std::size_t>(p.sim->rotor.blades);
  ws.blade.assign(B, std::vector<ElementState>(p.radii));
  ws.blade_loads.assign(B, BladeLoads{});
  ws.blade_margin.assign(B, 0.0);
  ws.decay2.assign(p.radii, 0.0);
  ws.waves = make_wave_levels(p.waves);
  return ws;
}

namespace {


// The pose of the rotor frame and the current at one time: every point's inflow follows from it.
struct StepFrame {
  double d[3];         // current direction, rotor frame: Rᵀ d_mean (model.md §1)
  double up[3];        // vertical, mean frame
  double R[3][3];      // rotor frame → mean frame
  double offset[3];    // hub displacement, mean frame
  double vb[3], w[3];  // body velocity at the hub and angular velocity, rotor frame
  double speed, omega;
};

StepFrame step_frame(const Inputs& in, double omega) {
  const FlowAxes axes = flow_axes(in.yaw, in.tilt);
  const BodyKinematics& b = in.body;
  StepFrame k;
  for (int a = 0; a < 3; ++a) {
    k.d[a] = b.rotation[0][a] * axes.d[0] + b.rotation[1][a] * axes.d[1] + b.rotation[2][a] * axes.d[2];
    k.up[a] = axes.up[a];
    k.offset[a] = b.offset[a];
    k.vb[a] = b.velocity[a];
    k.w[a] = b.angular_velocity[a];
    for (int c = 0; c < 3; ++c) k.R[a][c] = b.rotation[a][c];
  }
  k.speed = in.speed;
  k.omega = omega;
  return k;
}

struct PointFlow {
  LocalInflow v;  // undisturbed local inflow, blade speed included
  double speed;   // |V0'| (m/s)
  double height;  // m above the hub's mean position, along the vertical
};

// Inflow at radius i in the unit frame f (model.md §7 items 1–2): the current at the point's actual
// position plus the waves' orbital velocity there (when given), minus the body's velocity there,
// V0' = V0 − (v + ω × x).
PointFlow point_flow(const Parameters& p, const StepFrame& k, std::size_t i, const ElementFrame& f, const WaveValue* wave) {
  const SimulationCase& c = *p.sim;
  const double r = c.rotor.elements[i].r, cl = p.cos_cone, sl = p.sin_cone;
  const double x[3] = {r * sl, r * cl * f.er[1], r * cl * f.er[2]};  // rotor frame, coned
  double X[3];
  for (int a = 0; a < 3; ++a) X[a] = k.offset[a] + k.R[a][0] * x[0] + k.R[a][1] * x[1] + k.R[a][2] * x[2];
  PointFlow pf;
  pf.height = dot(X, k.up);
  const double u = k.speed * speed_ratio(c.env.profile, c.env.site, pf.height);
  const double wx[3] = {k.w[1] * x[2] - k.w[2] * x[1], k.w[2] * x[0] - k.w[0] * x[2], k.w[0] * x[1] - k.w[1] * x[0]};
  double v0[3] = {u * k.d[0] - (k.vb[0] + wx[0]), u * k.d[1] - (k.vb[1] + wx[1]), u * k.d[2] - (k.vb[2] + wx[2])};
  if (wave)  // not a + 0.0 without waves: the current-only bits stay as they were
    for (int a = 0; a < 3; ++a) v0[a] += wave->u[a];
  pf.v = local_inflow(v0, f, k.omega * r * cl);
  pf.speed = std::sqrt(dot(v0, v0));
  return pf;
}

// Unit frame (vectors only) of azimuth ψ given by its cosine and sine.
ElementFrame unit_frame(const Parameters& p, double c, double s) { return unit_element_frame(c, s, p.cos_cone, p.sin_cone); }

// |V0'| at the hub: the advection speed of τ1 and the direction of the wake skew.
void hub_flow(const StepFrame& k, const SimulationCase& c, double v[3]) {
  const double u = k.speed * speed_ratio(c.env.profile, c.env.site, dot(k.offset, k.up));
  for (int a = 0; a < 3; ++a) v[a] = u * k.d[a] - k.vb[a];
}

// Node (i, j)'s steady §3 solution as induced velocities (model.md §7 item 9).
bool steady_node(const SimulationCase& c, const BladeSection& s, LocalInflow v, StartingGuesses& guess, std::size_t i,
                 double& wn, double& wt) {
  const ElementState st = solve_element(s, v, c.env.fluid, c.options, guess(i, v));
  guess.record(i, st);
  if (!st.converged()) return false;
  wn = -st.a * v.vx;
  wt = -st.ap * v.vy;
  return true;
}

// Every node's undisturbed inflow into ws at these inputs, unless it holds them already (a fixed body in
// unchanged conditions: the mesh does not move, model.md §7).
bool flows_current(const Workspace& ws, const Inputs& in, double omega) {
  const Inputs& a = ws.flows_at;
  return ws.flows_valid && !in.body.moving && !a.body.moving && a.speed == in.speed && a.yaw == in.yaw &&
         a.tilt == in.tilt && ws.flows_omega == omega;
}

void set_flow(const Parameters& p, const StepFrame& k, const ElementFrame& f, std::size_t i, std::size_t m, Workspace& ws,
              const WaveNow& now) {
  WaveValue wave;
  if (p.waves.active()) wave = wave_at_node(p.waves, ws.waves, now, m);
  const PointFlow pf = point_flow(p, k, i, f, p.waves.active() ? &wave : nullptr);
  ws.vx0[m] = pf.v.vx;
  ws.vy0[m] = pf.v.vy;
  ws.speed[m] = p.sim->momentum == MomentumSpeed::total ? pf.speed : std::fabs(pf.v.vx);
}

void mark_flows(Workspace& ws, const Inputs& in, double omega) {
  ws.flows_valid = true;
  ws.flows_at = in;
  ws.flows_omega = omega;
}

// a = −W_n/|V0'| weighted by area, summed over one column.
double column_induction(const Parameters& p, const State& s, const Workspace& ws, std::size_t j) {
  double sum = 0.0;
  for (std::size_t i = 0; i < p.radii; ++i) {
    const std::size_t m = j * p.radii + i;
    if (ws.speed[m] > 0.0) sum += p.area_weight[i] * (-s.wn[m] / ws.speed[m]);
  }
  return sum;
}

double column_mean(const Parameters& p, const Workspace& ws) {
  double a = 0.0;
  for (double v : ws.column_sum) a += v;  // fixed order: the same for any thread count
  return a / static_cast<double>(p.azimuths);
}

// Floor for |V0'| in τ1: a rotor in still water (or moving with it) has no advection time scale.
double tau1_at(const SimulationCase& c, const StepFrame& k, double abar) {
  double v[3];
  hub_flow(k, c, v);
  const double speed = std::max(std::sqrt(dot(v, v)), 1e-3);
  return oye_tau1(c.rotor.tip_radius, abar, speed);
}

}  // namespace

NodeInflow node_inflow(const Parameters& p, const Inputs& in, double omega, std::size_t i, std::size_t j) {
  const StepFrame k = step_frame(in, omega);
  const PointFlow pf = point_flow(p, k, i, unit_frame(p, p.cos_psi[j], p.sin_psi[j]), nullptr);
  return {pf.v, pf.speed};
}

void quasi_steady_induction(const BladeSection& s, const LossGeometry& loss, LocalInflow v0, double speed, double wn, double wt,
                            const Fluid& fluid, const BemOptions& o, std::size_t& hint, double& qs_n, double& qs_t) {
  qs_n = qs_t = 0.0;
  const LocalInflow rel{v0.vx + wn, v0.vy - wt};
  // The Reynolds number as loads_at takes it (model.md §3); a polar without Re dependence needs none.
  double re = 0.0;
  if (s.polar->re_dependent()) {
    const LocalInflow& basis = o.reynolds == ReynoldsBasis::induced ? rel : v0;
    re = std::sqrt(basis.vx * basis.vx + basis.vy * basis.vy) * s.chord / fluid.kinematic_viscosity;
  }
  const SectionForces e = section_forces(s, rel, re, fluid, hint);
  const double W = e.speed;
  if (!(W > 0.0) || !(speed > 0.0)) return;  // no flow through the node: nothing to induce
  const double F = loss_factor(loss, e.sin_phi);
  if (!(F > 0.0)) return;  // at the tip (or hub) with that loss on: no load, no induction
  // Without drag in the induction, the lift alone drives it (Hansen's form of item 4): L cos φ, L sin φ.
  const double q = 0.5 * fluid.density * W * s.chord;  // ½ρW²c / W
  const double pn = o.drag_in_induction ? e.normal : e.cl * rel.vy * q;
  const double pt = o.drag_in_induction ? e.tangential : e.cl * rel.vx * q;
  // f_g of the chosen §3 correction (model.md §7 items 4 and 10), so the steady state is `curve`'s.
  const double fg = momentum_factor(-wn / speed, F, o);
  // |V0' + f_g n (n·W)| with V0'·n = v0.vx; |v0.vx + f_g W_n| when speed = |v0.vx|.
  const double den = std::sqrt(std::max(speed * speed + fg * wn * (2.0 * v0.vx + fg * wn), 0.0));
  if (!(den > 0.0)) return;
  const double scale = -s.blades / (4.0 * pi * fluid.density * s.r * F * den);
  qs_n = scale * pn;
  qs_t = o.wake_rotation ? scale * pt : 0.0;
}

namespace {

// A free rotor whose speed changes by more than half in one step is not resolved by it (model.md §7 item 8):
// its inertia is too small for Δt against the torque's slope. Refused, not integrated into a runaway.
void check_rotor_step(const SimulationCase& c, const Inputs& next, double omega, double omega_next, double slope) {
  const double scale = std::max(std::fabs(omega), 0.1 * std::max(next.speed, 0.1) / c.rotor.disc_radius());
  if (std::isfinite(omega_next) && std::fabs(omega_next - omega) <= 0.5 * scale) return;
  const double tau = std::fabs(slope) > 0.0 ? c.rotor_dof->inertia / std::fabs(slope) : std::nan("");
  throw ModelLimit("/rotor/inertia_kgm2",
                   "the free rotor's speed changes from " + message_number(omega * 60.0 / (2.0 * pi)) + " to " +
                       message_number(omega_next * 60.0 / (2.0 * pi)) + " rpm in the step to t = " + message_number(next.time) +
                       " s: an inertia of " + message_number(c.rotor_dof->inertia) + " kg m^2 is too light for time/step_s = " +
                       message_number(c.time.step) + " s (the rotor's time constant I/|dQ/dOmega| is " + message_number(tau) +
                       " s); give a larger inertia or a step below that time constant");
}

// Spera's momentum relation is linear in a (model.md §3): in still water (current small against the induced
// velocity) it carries no mass flux, and the dynamic wake grows without bound. Buhl's (C_T ∝ a²) has that limit.
void check_induction(const SimulationCase& c, const State& s) {
  constexpr double abar_max = 2.0;  // C_T = 4(a_c² + 0.6 a) ≈ 5 there: far beyond Glauert's data
  if (c.options.high_induction != HighInduction::spera || !(std::fabs(s.mean_axial_induction) > abar_max)) return;
  throw ModelLimit("/high_induction", "at t = " + message_number(s.time) + " s the mean axial induction is " +
                                          message_number(s.mean_axial_induction) +
                                          " (the current is small against the induced velocity): Spera's correction has no still-water "
                                          "limit; use \"buhl\" or \"none\", whose momentum relations hold there");
}

// One pass over the mesh's columns (in parallel; each node's update depends on that node alone, so the
// result is the same for any thread count): the inflow at `in` where it changed, then per column
// `update = column()` and `update(i, m, v0, speed)` per node from the root out (false: a solve did not
// converge), then the column's share of ā. Sets ā in the state and counts its unconverged solves; then
// every thread of the same team runs `then(ā)` (which may share out more work: one team per step).
// `beside` (if any) takes one thread first; the columns then go to whichever thread is free.
template <class Column, class Then>
void sweep_mesh(const Parameters& p, const Inputs& in, double omega, State& s, Workspace& ws, Column&& column, Then&& then,
                const std::function<void()>& beside) {
  const StepFrame k = step_frame(in, omega);
  // With waves the inflow changes every step; their grid is brought to `in` by the same team first.
  const bool waves = p.waves.active();
  const bool reuse = !waves && flows_current(ws, in, omega);
  const bool wave_update = waves && !waves_ready(ws.waves, in.time);
  const long nj = static_cast<long>(p.azimuths);
  const bool shared = static_cast<bool>(beside);
  std::exception_ptr failed;
#pragma omp parallel
  {
    if (wave_update) prepare_waves(*p.sim, p.waves, in, ws.waves);
    const WaveNow now = waves ? wave_now(ws.waves, in.time) : WaveNow{};
    const auto sweep_column = [&](long jl) {
      const std::size_t j = static_cast<std::size_t>(jl);
      const ElementFrame f = unit_frame(p, p.cos_psi[j], p.sin_psi[j]);
      auto update = column();
      long bad = 0;
      for (std::size_t i = 0; i < p.radii; ++i) {
        const std::size_t m = j * p.radii + i;
        if (!reuse) set_flow(p, k, f, i, m, ws, now);
        if (!update(i, m, LocalInflow{ws.vx0[m], ws.vy0[m]}, ws.speed[m])) ++bad;
      }
      ws.column_unconverged[j] = bad;
      ws.column_sum[j] = column_induction(p, s, ws, j);
    };
    if (shared) {
#pragma omp single nowait
      {
        try {
          beside();
        } catch (...) {
          failed = std::current_exception();
        }
      }
#pragma omp for schedule(dynamic, 1)
      for (long jl = 0; jl < nj; ++jl) sweep_column(jl);
    } else {
#pragma omp for schedule(static)
      for (long jl = 0; jl < nj; ++jl) sweep_column(jl);
    }
    // Every thread sums ā itself (the same order, the same double), so only one records it and no
    // thread waits for it: one barrier fewer per step.
    const double abar = column_mean(p, ws);
#pragma omp single nowait
    {
      mark_flows(ws, in, omega);
      for (long b : ws.column_unconverged) s.unconverged_solves += b;  // fixed order
      s.mean_axial_induction = abar;
    }
    then(abar);
  }
  if (failed) std::rethrow_exception(failed);
}

template <class Column, class Then>
void sweep_mesh(const Parameters& p, const Inputs& in, double omega, State& s, Workspace& ws, Column&& column, Then&& then) {
  sweep_mesh(p, in, omega, s, ws, column, then, {});
}

template <class Column>
void sweep_mesh(const Parameters& p, const Inputs& in, double omega, State& s, Workspace& ws, Column&& column) {
  sweep_mesh(p, in, omega, s, ws, column, [](double) {});
}

// Every node's steady §3 solution at `in` (model.md §7 item 9). Nodes are solved from the root outward
// along each column, each starting from its inner neighbour's induction.
template <class Then>
void solve_mesh(const Parameters& p, const Inputs& in, double omega, State& s, Workspace& ws, Then&& then,
                const std::function<void()>& beside = {}) {
  const SimulationCase& c = *p.sim;
  sweep_mesh(p, in, omega, s, ws, [&] {
    return [&, guess = StartingGuesses(nullptr, p.radii)](std::size_t i, std::size_t m, LocalInflow v, double) mutable {
      const bool ok = steady_node(c, section(c.rotor, i, in.pitch), v, guess, i, s.wn[m], s.wt[m]);
      s.wn_int[m] = s.wn_qs[m] = s.wn[m];
      s.wt_int[m] = s.wt_qs[m] = s.wt[m];
      return ok;
    };
  }, then, beside);
}

}  // namespace

State initial_state(const Parameters& p, const Inputs& at0, Workspace& ws) {
  const SimulationCase& c = *p.sim;
  State s;
  s.time = at0.time;
  s.omega = c.rotor_dof ? c.rotor_dof->initial_omega : at0.omega;
  const std::size_t n = p.radii * p.azimuths;
  for (auto* v : {&s.wn, &s.wt, &s.wn_int, &s.wt_int, &s.wn_qs, &s.wt_qs}) v->assign(n, 0.0);
  s.hint.assign(n, 0);
  // Without the dynamic wake every step is quasi-steady, the first included (model.md §7 item 9).
  if (c.initial_wake == InitialWake::steady || !c.dynamic_wake)
    solve_mesh(p, at0, s.omega, s, ws, [](double) {});
  else  // a zero wake: only the inflow, for ā (= 0)
    sweep_mesh(p, at0, s.omega, s, ws, [] { return [](std::size_t, std::size_t, LocalInflow, double) { return true; }; });
  s.tau1 = tau1_at(c, step_frame(at0, s.omega), s.mean_axial_induction);
  return s;
}

namespace {
template <class Then>
void advance_then(const Parameters& p, const Inputs& now, const Outputs& now_out, const Inputs& next, State& s,
                  Workspace& ws, Then&& then, const std::function<void()>& beside = {});
void blade_team(const Parameters& p, const Inputs& in, const State& s, Workspace& ws, double abar);
Outputs collect(const Parameters& p, const Inputs& in, const State& s, const Workspace& ws);
}  // namespace

void advance(const Parameters& p, const Inputs& now, const Outputs& now_out, const Inputs& next, State& s, Workspace& ws) {
  advance_then(p, now, now_out, next, s, ws, [](double) {});
}

Outputs step(const Parameters& p, const Inputs& now, const Outputs& now_out, const Inputs& next, State& s, Workspace& ws,
             const std::function<void()>& beside) {
  // The blades' loads in the mesh update's own team: one parallel region per step.
  advance_then(p, now, now_out, next, s, ws, [&](double abar) { blade_team(p, next, s, ws, abar); }, beside);
  check_induction(*p.sim, s);
  return collect(p, next, s, ws);
}

namespace {

template <class Then>
void advance_then(const Parameters& p, const Inputs& now, const Outputs& now_out, const Inputs& next, State& s,
                  Workspace& ws, Then&& then, const std::function<void()>& beside) {
  const SimulationCase& c = *p.sim;
  const double dt = next.time - s.time;
  double omega = next.omega;
  if (c.rotor_dof) {
    // Rotor speed (model.md §7 item 8) by linearly implicit Euler: the net torque's slope in Ω (the
    // aerodynamic part at the frozen wake, by a forward difference) is taken implicitly where it damps,
    // so a light rotor on a stiff generator law stays stable at any Δt; where it drives, explicitly.
    const RotorDof& dof = *c.rotor_dof;
    const double q = now_out[Channel::torque], d = 1e-6 * std::max(std::fabs(s.omega), 1e-3);
    const double slope = (shaft_torque(p, now, s, s.omega + d, ws) - q) / d - dof.generator.slope_at(s.omega);
    omega = s.omega + dt * (q - dof.generator.torque_at(s.omega)) / (dof.inertia - dt * std::min(slope, 0.0));
    check_rotor_step(c, next, s.omega, omega, slope);
  }
  s.psi = std::remainder(s.psi + 0.5 * (s.omega + omega) * dt, 2.0 * pi);
  s.omega = omega;
  s.time = next.time;
  if (!c.dynamic_wake) {  // quasi-steady: each node's steady solution (model.md §7 item 9)
    s.tau1 = tau1_at(c, step_frame(next, omega), s.mean_axial_induction);
    solve_mesh(p, next, omega, s, ws, then, beside);
    return;
  }
  // τ1 from ā of W_n (model.md §7 item 5) and the hub's relative speed at t_{n+1}.
  s.tau1 = tau1_at(c, step_frame(next, omega), s.mean_axial_induction);
  const OyeStep step(dt, s.tau1);
  for (std::size_t i = 0; i < p.radii; ++i) ws.decay2[i] = std::exp(-dt / (p.tau2_ratio[i] * s.tau1));
  const Fluid& fluid = c.env.fluid;
  const auto filter = [&](std::size_t i, std::size_t m, LocalInflow v, double speed) {
    double qn, qt;
    quasi_steady_induction(section(c.rotor, i, next.pitch), p.loss[i], v, speed, s.wn[m], s.wt[m], fluid, c.options, s.hint[m], qn, qt);
    oye_update(step, ws.decay2[i], qn, s.wn_qs[m], s.wn_int[m], s.wn[m]);
    oye_update(step, ws.decay2[i], qt, s.wt_qs[m], s.wt_int[m], s.wt[m]);
    s.wn_qs[m] = qn;
    s.wt_qs[m] = qt;
    return true;
  };
  sweep_mesh(p, next, omega, s, ws, [&] { return filter; }, then, beside);
}

}  // namespace

namespace {

// Blade b's element states, loads and smallest cavitation margin (NaN: unavailable) at the state's time
// (model.md §7 items 3, 6, 7; §5 at each element's actual depth).
void blade_outputs(const Parameters& p, const StepFrame& k, const Inputs& in, const State& s, int b, double skew,
                   double psi_w, Workspace& ws) {
  const SimulationCase& c = *p.sim;
  const Rotor& rotor = c.rotor;
  const Fluid& fluid = c.env.fluid;
  const bool cavitation = c.env.site.hub_depth.has_value();
  const double n_psi = static_cast<double>(p.azimuths);
  const double psi_b = s.psi + 2.0 * pi * b / rotor.blades;
  const ElementFrame f = unit_frame(p, std::cos(psi_b), std::sin(psi_b));
  double u = psi_b / (2.0 * pi) * n_psi;  // position on the mesh, in node spacings
  u -= n_psi * std::floor(u / n_psi);
  std::size_t j0 = static_cast<std::size_t>(u);
  const double t = u - static_cast<double>(j0);
  if (j0 >= p.azimuths) j0 = 0;
  const std::size_t j1 = j0 + 1 == p.azimuths ? 0 : j0 + 1;
  const double factor_psi = skew * std::cos(psi_b - psi_w);
  std::vector<ElementState>& el = ws.blade[static_cast<std::size_t>(b)];
  double margin = cavitation ? std::numeric_limits<double>::infinity() : std::nan("");
  const bool waves = p.waves.active();
  const WaveNow now = waves ? wave_now(ws.waves, in.time) : WaveNow{};
  for (std::size_t i = 0; i < p.radii; ++i) {
    const double rc = rotor.elements[i].r * p.cos_cone;
    WaveValue wave;
    if (waves) wave = wave_at_point(p.waves, ws.waves, now, rc * f.er[1], rc * f.er[2]);
    const PointFlow pf = point_flow(p, k, i, f, waves ? &wave : nullptr);
    const std::size_t m0 = j0 * p.radii + i, m1 = j1 * p.radii + i;
    const double factor = 1.0 + factor_psi * rotor.elements[i].r;
    const double wn = factor * (s.wn[m0] + t * (s.wn[m1] - s.wn[m0]));
    const double wt = factor * (s.wt[m0] + t * (s.wt[m1] - s.wt[m0]));
    ElementState& e = el[i];
    e = loads_at(section(rotor, i, in.pitch), pf.v, {pf.v.vx + wn, pf.v.vy - wt}, fluid, c.options.reynolds);
    if (p.unloaded[i]) {
      e.normal_force = e.tangential_force = 0.0;
      e.status = ElementStatus::unloaded;
    }
    if (std::isnan(margin) || e.status == ElementStatus::unloaded || !(e.inflow_speed > 0.0)) continue;
    const double cp_min = rotor.elements[i].polar.cp_min_at(e.alpha, e.re, e.alpha_segment);
    if (std::isnan(cp_min)) {
      margin = std::nan("");  // the polar has no cp_min (at this α)
      continue;
    }
    // Linear theory (model.md §5, §8): p = p_atm + ρ g d + p_d, d the depth below the mean surface and
    // p_d the waves' dynamic pressure; the same as the depth below the actual surface η with p_d − ρ g η.
    const double depth = *c.env.site.hub_depth - pf.height + (waves ? wave.pressure / (fluid.density * fluid.gravity) : 0.0);
    margin = std::min(margin, cavitation_margin(cavitation_number(fluid, depth, e.inflow_speed), cp_min,
                                                c.options.cavitation_safety_factor));
  }
  ws.blade_loads[static_cast<std::size_t>(b)] = blade_loads(rotor, f, el);
  ws.blade_margin[static_cast<std::size_t>(b)] = margin;
}

}  // namespace

namespace {

// Every blade's slots in ws at these inputs and rotor speed, the blades shared out over the calling team
// (an orphaned loop: serial outside a parallel region). Each thread works out the skew itself.
void blade_loop(const Parameters& p, const Inputs& in, const State& s, double omega, double abar, Workspace& ws) {
  const SimulationCase& c = *p.sim;
  const StepFrame k = step_frame(in, omega);
  // Wake skew (model.md §7 item 6): χ = (1 + 0.6 ā) γ, γ between the hub's V0' and the rotor axis.
  double hub[3];
  hub_flow(k, c, hub);
  const double hub_speed = std::sqrt(dot(hub, hub));
  const double gamma = hub_speed > 0.0 ? std::acos(std::clamp(hub[0] / hub_speed, -1.0, 1.0)) : 0.0;
  const double chi = std::min((1.0 + 0.6 * abar) * gamma, 0.5 * pi);
  const double skew = skew_factor(c.options.skew) * std::tan(0.5 * chi) / c.rotor.tip_radius;
  const double psi_w = std::atan2(-hub[1], hub[2]);  // the downwind-most side
#pragma omp for schedule(static)
  for (int b = 0; b < c.rotor.blades; ++b) blade_outputs(p, k, in, s, b, skew, psi_w, ws);
}

void blades_at(const Parameters& p, const Inputs& in, const State& s, double omega, Workspace& ws) {
  if (p.waves.active() && !waves_ready(ws.waves, in.time)) {
#pragma omp parallel
    prepare_waves(*p.sim, p.waves, in, ws.waves);
  }
#pragma omp parallel
  blade_loop(p, in, s, omega, s.mean_axial_induction, ws);
}

void blade_team(const Parameters& p, const Inputs& in, const State& s, Workspace& ws, double abar) {
  blade_loop(p, in, s, s.omega, abar, ws);
}

}  // namespace

double shaft_torque(const Parameters& p, const Inputs& in, const State& s, double omega, Workspace& ws) {
  blades_at(p, in, s, omega, ws);
  double q = 0.0;
  for (const auto& bl : ws.blade_loads) q += bl.torque;
  return q;
}

Outputs outputs(const Parameters& p, const Inputs& in, const State& s, Workspace& ws) {
  blades_at(p, in, s, s.omega, ws);
  return collect(p, in, s, ws);
}

namespace {

// The channels from the blades' slots (summed in blade order) and the state.
Outputs collect(const Parameters& p, const Inputs& in, const State& s, const Workspace& ws) {
  const SimulationCase& c = *p.sim;
  const Rotor& rotor = c.rotor;
  const Fluid& fluid = c.env.fluid;
  const BodyKinematics& k = in.body;
  BladeLoads total;
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < ws.blade_loads.size(); ++b) {
    const BladeLoads& bl = ws.blade_loads[b];
    total.thrust += bl.thrust, total.fy += bl.fy, total.fz += bl.fz;
    total.torque += bl.torque, total.tilt_moment += bl.tilt_moment, total.yaw_moment += bl.yaw_moment;
    const double m = ws.blade_margin[b];
    margin = std::isnan(m) || std::isnan(margin) ? std::nan("") : std::min(margin, m);
  }
  total.root_flap = ws.blade_loads[0].root_flap;
  total.root_edge = ws.blade_loads[0].root_edge;
  Outputs o;
  const double R = rotor.disc_radius(), area = pi * R * R, q = 0.5 * fluid.density * area * in.speed * in.speed;
  o[Channel::time] = s.time;
  o[Channel::azimuth] = s.psi < 0.0 ? s.psi + 2.0 * pi : s.psi;
  o[Channel::rpm] = s.omega;
  o[Channel::current_speed] = in.speed;
  o[Channel::yaw] = in.yaw;
  o[Channel::pitch] = in.pitch;
  o[Channel::power] = total.torque * s.omega;
  o[Channel::torque] = total.torque;
  o[Channel::thrust] = total.thrust;
  o[Channel::fy] = total.fy;
  o[Channel::fz] = total.fz;
  o[Channel::tilt_moment] = total.tilt_moment;
  o[Channel::yaw_moment] = total.yaw_moment;
  // Slack water (issue 19): no reference speed, so no coefficients (NaN: unavailable, an empty cell).
  o[Channel::cp] = in.speed > 0.0 ? o[Channel::power] / (q * in.speed) : std::nan("");
  o[Channel::ct] = in.speed > 0.0 ? total.thrust / q : std::nan("");
  o[Channel::mean_axial_induction] = s.mean_axial_induction;
  o[Channel::tau1] = s.tau1;
  o[Channel::blade1_root_flap] = total.root_flap;
  o[Channel::blade1_root_edge] = total.root_edge;
  // Gyroscopic reaction M = −ω × (I Ω e_x) (model.md §7 item 7); unknown without the rotor's inertia.
  const double inertia = c.rotor_dof ? c.rotor_dof->inertia : c.rotor_inertia.value_or(std::nan(""));
  const double* w = k.angular_velocity;
  const bool still = w[0] == 0.0 && w[1] == 0.0 && w[2] == 0.0;
  o[Channel::gyro_tilt] = still ? 0.0 : -inertia * s.omega * w[2];
  o[Channel::gyro_yaw] = still ? 0.0 : inertia * s.omega * w[1];
  o[Channel::min_cavitation_margin] = std::isinf(margin) ? std::nan("") : margin;
  const HubWave hub = hub_wave(ws.waves, in.time);  // zeros without waves
  o[Channel::surface_elevation_hub] = hub.elevation;
  o[Channel::wave_u_hub] = hub.u_earth;
  o[Channel::wave_w_hub] = hub.w_earth;
  return o;
}

}  // namespace

}  // namespace hydrobem
