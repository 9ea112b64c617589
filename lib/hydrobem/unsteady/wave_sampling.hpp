#pragma once
// Wave kinematics at every mesh node and blade element (model.md §7 item 2, §8) at a cost that does not
// grow with nodes × components. Direct sums (wave_kinematics) are taken only at the points of a square
// grid over the disc, in the rotor's own plane and moving with it, and only at coarse times; a step reads
// them by cubic (Catmull–Rom) interpolation in time between four coarse levels and in the plane between
// 4 × 4 grid points. Mesh nodes do not move on the grid, so their stencils are fixed. The grid spacing
// and the coarse interval follow from the components' wavenumbers and frequencies through an estimate of
// the interpolation's RMS error relative to the standard deviation at the rotor's shallowest point: the
// tightest of 1e-6 … 1e-3 that costs at most 1500 component sums per time step (the study case: 1e-3,
// which gives standard deviations and extremes within 6e-4 and 1.5e-3 of the direct sum's, tested; a
// regular wave: 1e-6). Components whose amplitudes there add up to less than 1e-3 of the standard
// deviation are left out of the grid sums. The hub point (the `hub` sampling and the hub channels) has its
// own coarse levels with every component, to 1e-5.
#include <array>
#include <cstddef>
#include <vector>

#include "hydrobem/inflow/waves.hpp"

namespace hydrobem {

struct SimulationCase;
struct Inputs;

// A point's wave velocity in the rotor frame (m/s) and dynamic pressure (Pa).
struct WaveValue {
  double u[3] = {0.0, 0.0, 0.0};
  double pressure = 0.0;
};

// Values of `width` doubles per item at coarse times T_j = j·interval, in a ring of slots (slot j mod size).
struct TimeLevels {
  double interval = 0.0;
  std::size_t items = 0, width = 0;
  std::vector<long> level;                  // j held by each slot
  std::vector<char> filled;
  std::vector<std::vector<double>> values;  // [slot][item·width + k]
};

// The four slots around a time and their Catmull–Rom weights (levels j0 − 1 … j0 + 2, j0 = ⌊t/interval⌋).
struct TimeWeights {
  std::size_t slot[4] = {0, 0, 0, 0};
  double w[4] = {0.0, 0.0, 0.0, 0.0};
};
TimeWeights time_weights(const TimeLevels& L, double t);

// The 4 × 4 grid points and weights of a point in the plane.
struct GridStencil {
  std::size_t first = 0;  // index of the stencil's first point; rows of 4 follow at +side
  double w[16] = {};
};

struct WaveSampler {
  WaveField all;    // every component (hub point)
  WaveField rotor;  // the components that reach the rotor (grid points)
  WaveSampling sampling = WaveSampling::distributed;
  std::size_t side = 0;     // grid points per side
  double origin = 0.0, spacing = 0.0;  // coordinate of grid index a: origin + a·spacing (rotor y and z)
  double tan_cone = 0.0;    // grid points lie on the coned surface x = √(y² + z²) tan Λ
  std::vector<GridStencil> node;  // per mesh node, in the mesh's j·N_r + i order
  double grid_interval = 0.0, hub_interval = 0.0;  // s
  double budget = 0.0;  // the grid's RMS error estimate, relative to the standard deviation

  bool active() const { return !all.components.empty(); }
};

// The sampler of a case (inactive without waves or with zero height); `node_y`, `node_z`: each mesh node's
// rotor-frame y and z (m).
WaveSampler make_wave_sampler(const SimulationCase& c, const std::vector<double>& node_y, const std::vector<double>& node_z);

// The case's sea as the run builds it (model.md §8), for record_note over the run's duration.
WaveField case_wave_field(const SimulationCase& c);

// Per run: the coarse levels of the grid, of the mesh nodes (the grid's values interpolated in the plane
// once per level) and of the hub point (enough levels to reach the grid's next one).
struct WaveLevels {
  TimeLevels grid, node, hub;  // grid, node: u_x, u_y, u_z (rotor frame), p; hub: see HubWave
};
WaveLevels make_wave_levels(const WaveSampler& s);

// The hub point's values: η at its position, its earth-frame u and w (channels), and its rotor-frame
// velocity and dynamic pressure (the `hub` sampling).
struct HubWave {
  double elevation = 0.0, u_earth = 0.0, w_earth = 0.0;
  WaveValue value;
};

// Whether the levels cover time t; if not, prepare_waves(t) brings them there.
bool waves_ready(const WaveLevels& w, double t);
// Call from every thread of a team (or serially): work is shared out with orphaned `omp for` loops.
void prepare_waves(const SimulationCase& c, const WaveSampler& s, double t, WaveLevels& w);
// The same with the inputs at t (their time and, for a body moved by the caller, its kinematics).
void prepare_waves(const SimulationCase& c, const WaveSampler& s, const Inputs& now, WaveLevels& w);

// What every read at one time shares (computed once per thread and step): the grid's time weights and
// the hub point's values.
struct WaveNow {
  TimeWeights grid;
  HubWave hub;
};
WaveNow wave_now(const WaveLevels& w, double t);  // t covered by the levels
HubWave hub_wave(const WaveLevels& w, double t);

// Values at mesh node m and at a point of rotor-frame (y, z). With `hub` sampling every point takes the
// hub's value.
WaveValue wave_at_node(const WaveSampler& s, const WaveLevels& w, const WaveNow& now, std::size_t m);
WaveValue wave_at_point(const WaveSampler& s, const WaveLevels& w, const WaveNow& now, double y, double z);

// max over t ∈ [0, 1] and phase of |Catmull–Rom interpolant − exact| for e^{iκs} sampled at s = −1, 0, 1, 2
// (unit amplitude): the error measure that sets the grid spacing (κ = k h) and the interval (κ = ω ΔT).
double catmull_rom_error(double kappa);

}  // namespace hydrobem
