#pragma once
// The unsteady BEM on a body-fixed disc mesh (model.md §7), split as OpenFAST splits a module: parameters
// fixed for the run, inputs prescribed at each time, a state advanced from t to t + Δt, outputs computed
// from the state. Induced velocities W = (W_n along the blade normal, W_t along e_t) live on N_r × N_ψ
// nodes that do not rotate; blade elements read them by linear interpolation in azimuth.
#include <cstddef>
#include <functional>
#include <vector>

#include "hydrobem/bem/element.hpp"
#include "hydrobem/bem/off_axis.hpp"
#include "hydrobem/unsteady/case.hpp"
#include "hydrobem/unsteady/channels.hpp"
#include "hydrobem/unsteady/wave_sampling.hpp"

namespace hydrobem {

// What the schedules and the body motion prescribe at one time (model.md §7 items 1–2).
struct Inputs {
  double time = 0.0;
  double omega = 0.0;  // scheduled Ω (rad/s); with a rotor DOF the state's Ω is used instead
  double pitch = 0.0, speed = 0.0, yaw = 0.0, tilt = 0.0;
  BodyKinematics body;
};
Inputs inputs_at(const SimulationCase& c, double t);

// Fixed for the run, built once: the mesh's azimuths, span weights and filter constants.
struct Parameters {
  const SimulationCase* sim = nullptr;  // the case outlives its parameters
  std::size_t radii = 0, azimuths = 0;
  std::vector<double> cos_psi, sin_psi;  // node azimuths ψ_j = 2πj/N_ψ
  double cos_cone = 1.0, sin_cone = 0.0;  // precone
  std::vector<double> area_weight;       // per radius, r_i w_i / Σ r w (w: model.md §3's trapezoid weights)
  std::vector<double> tau2_ratio;        // τ2/τ1 per radius (model.md §7 item 5)
  std::vector<LossGeometry> loss;        // Prandtl's arguments per radius
  std::vector<char> unloaded;            // F = 0 at that radius (tip or hub with that loss on)
  WaveSampler waves;                     // inactive without waves (model.md §8)
};
Parameters make_parameters(const SimulationCase& c);

// Node arrays are indexed j·N_r + i (azimuth j, radius i).
struct State {
  double time = 0.0;
  double psi = 0.0;    // azimuth of blade 1 (rad)
  double omega = 0.0;  // Ω (rad/s)
  std::vector<double> wn, wt;          // W, filtered
  std::vector<double> wn_int, wt_int;  // Øye's intermediate states
  std::vector<double> wn_qs, wt_qs;    // the quasi-steady input of the last update
  std::vector<std::size_t> hint;       // α segment of each node's last polar lookup (speed only)
  double mean_axial_induction = 0.0;   // ā over the disc, of W at the state's time
  double tau1 = 0.0;                   // s, at the last update
  long unconverged_solves = 0;         // node solves (steady start, quasi-steady mode) that did not converge
};

// Scratch space of one run (allocated once): node inflow and one blade's element states.
struct Workspace {
  std::vector<double> vx0, vy0, speed;  // undisturbed local inflow per node, its momentum speed (MomentumSpeed)
  bool flows_valid = false;             // vx0, vy0, speed hold the inflow of `flows_at` (a fixed body)
  Inputs flows_at;
  double flows_omega = 0.0;
  std::vector<double> decay2;           // exp(−Δt/τ2) per radius
  std::vector<double> column_sum;       // per-azimuth partial sums, reduced in a fixed order
  std::vector<std::vector<ElementState>> blade;  // per blade
  std::vector<BladeLoads> blade_loads;
  std::vector<double> blade_margin;
  std::vector<long> column_unconverged;
  WaveLevels waves;                     // the wave grid's coarse levels and its values at one time
};
Workspace make_workspace(const Parameters& p);

// The state at t = 0: a zero wake, or the steady §3 solution of every node (model.md §7 item 5; always
// the latter without the dynamic wake).
State initial_state(const Parameters& p, const Inputs& at0, Workspace& ws);

// t_n → t_{n+1}: Ω (scheduled, or I dΩ/dt = Q − Q_gen with Q from `now_out`, the outputs at `now`),
// azimuth, then the mesh: W_qs from each node's W (or the node's steady solution without the dynamic
// wake) and Øye's filter.
void advance(const Parameters& p, const Inputs& now, const Outputs& now_out, const Inputs& next, State& s, Workspace& ws);

// advance() then outputs() at `next`, in one parallel team (the per-step synchronisation halved).
// `beside`: work for one thread of that team while the others start on the mesh (an input driver advancing
// its own model over the step; it must not touch the rotor's state). What it throws is rethrown after the step.
Outputs step(const Parameters& p, const Inputs& now, const Outputs& now_out, const Inputs& next, State& s, Workspace& ws,
             const std::function<void()>& beside = {});

// The shaft torque at the state's wake and azimuth but rotor speed omega (the free rotor's slope).
double shaft_torque(const Parameters& p, const Inputs& in, const State& s, double omega, Workspace& ws);

// Rotor loads and every channel at the state's time (model.md §7 items 3, 6, 7).
Outputs outputs(const Parameters& p, const Inputs& in, const State& s, Workspace& ws);

// Undisturbed inflow at node (i, j) for these inputs and rotor speed: vx, vy (blade speed included) and
// |V0'|, with V0' = V0 − V_b (model.md §7 items 1–2), the current only (no waves). For tests and diagnostics.
struct NodeInflow {
  LocalInflow v;
  double speed = 0.0;
};
NodeInflow node_inflow(const Parameters& p, const Inputs& in, double omega, std::size_t i, std::size_t j);

// Øye's W_qs at one node from its W (model.md §7 item 4): the blade-element force over the momentum
// mass flux 4πρrF|V0' + f_g n (n·W)|, `speed` = |V0'| (MomentumSpeed::total) or |V0'·n| (normal: then the
// same expression is |V0'·n + f_g W_n|). `hint`: the polar lookup's segment (in/out).
void quasi_steady_induction(const BladeSection& s, const LossGeometry& loss, LocalInflow v0, double speed, double wn, double wt,
                            const Fluid& fluid, const BemOptions& o, std::size_t& hint, double& qs_n, double& qs_t);

}  // namespace hydrobem
