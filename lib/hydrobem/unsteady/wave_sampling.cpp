#include "hydrobem/unsteady/wave_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>

#include "hydrobem/bem/off_axis.hpp"
#include "hydrobem/core/vec3.hpp"
#include "hydrobem/unsteady/case.hpp"
#include "hydrobem/unsteady/simulation.hpp"

namespace hydrobem {

namespace {

constexpr double prune_budget = 1e-3;   // Σ of the left-out components' relative amplitudes
// The interpolation's error estimate, √(Σ (r_i e_i)² / 2) with r_i a component's amplitude over the
// standard deviation and e_i the Catmull–Rom error at its wavenumber or frequency: the RMS error relative
// to the standard deviation. The tightest of these budgets whose grid costs at most `work_per_step`
// component sums per time step (counting a grid point's interpolation in time as a quarter of one),
// never looser than the last.
constexpr double budgets[] = {1e-6, 1e-5, 1e-4, 1e-3};
constexpr double work_per_step = 1500.0;
constexpr double hub_budget = 1e-5;  // one point: cheap at any budget

// Catmull–Rom weights of samples at −1, 0, 1, 2 for a point at t ∈ [0, 1].
std::array<double, 4> catmull_rom(double t) {
  const double t2 = t * t, t3 = t2 * t;
  return {0.5 * (-t3 + 2.0 * t2 - t), 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0), 0.5 * (-3.0 * t3 + 4.0 * t2 + t), 0.5 * (t3 - t2)};
}

// Relative amplitudes at depth z (velocity and dynamic pressure, each over its own standard deviation,
// the larger of the two), and with the elevation too for the hub point.
std::vector<double> relative_amplitudes(const WaveField& f, double z, bool with_elevation) {
  const std::size_t n = f.components.size();
  std::vector<double> a(n), b(n), e(n);
  double sa = 0.0, sb = 0.0, se = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const WaveComponent& w = f.components[i];
    const DepthFactors d = depth_factors(w.k, z, f.water_depth);
    a[i] = w.amplitude * std::fabs(w.sigma) * d.horizontal;
    b[i] = w.amplitude * d.pressure;
    e[i] = w.amplitude;
    sa += a[i] * a[i], sb += b[i] * b[i], se += e[i] * e[i];
  }
  const auto over = [](double v, double s2) { return s2 > 0.0 ? v / std::sqrt(0.5 * s2) : 0.0; };
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n; ++i) {
    r[i] = std::max(over(a[i], sa), over(b[i], sb));
    if (with_elevation) r[i] = std::max(r[i], over(e[i], se));
  }
  return r;
}

// e(κ) from a table (log-spaced κ, linear in log–log): the step searches call it thousands of times.
double table_error(double kappa) {
  static const auto table = [] {
    std::vector<double> v;
    for (int i = 0; i <= 600; ++i) v.push_back(std::log(catmull_rom_error(std::exp(std::log(1e-5) + i * (std::log(1e5) / 600.0)))));
    return v;
  }();
  if (!(kappa > 1e-5)) return kappa > 0.0 ? std::exp(table.front()) * std::pow(kappa / 1e-5, 3) : 0.0;  // e ∝ κ³
  const double u = std::min((std::log(kappa) - std::log(1e-5)) / (std::log(1e5) / 600.0), 599.999);
  const std::size_t i = static_cast<std::size_t>(u);
  return std::exp(table[i] + (u - static_cast<double>(i)) * (table[i + 1] - table[i]));
}

// The largest step x in [lo, hi] (spacing or interval) with err(x) ≤ budget, by bisection in log x.
template <class Error>
double largest_step(double lo, double hi, double budget, Error&& err) {
  if (err(hi) <= budget) return hi;
  for (int it = 0; it < 50; ++it) {
    const double mid = std::sqrt(lo * hi);
    (err(mid) <= budget ? lo : hi) = mid;
  }
  return lo;
}

// The rotor frame's pose at time T and the earth axes in the mean frame (model.md §1, §8).
struct Pose {
  BodyKinematics body;
  double ex[3], ey[3], ez[3];
};

// A body the caller moves step by step (BodyMotion::Kind::external) has no pose ahead of `now`: the grid's
// later levels take it extrapolated at constant velocity and angular velocity (model.md §10; the error is
// the body's acceleration over at most two coarse intervals against the wavelength).
Pose pose_at(const SimulationCase& c, double T, const Inputs& now) {
  Inputs in = inputs_at(c, T);
  if (c.body_motion.kind == BodyMotion::Kind::external) in.body = extrapolated(now.body, T - now.time);
  const FlowAxes axes = flow_axes(in.yaw, in.tilt);
  Pose p{in.body, {}, {}, {}};
  for (int a = 0; a < 3; ++a) p.ex[a] = axes.d[a], p.ez[a] = axes.up[a];
  cross(p.ez, p.ex, p.ey);  // y = z × x: to port
  return p;
}

// The earth position (x along the current, y to port, z up from the mean surface) of the rotor-frame
// point x at the pose.
void earth_position(const Pose& p, double hub_depth, const double x[3], double X[3]) {
  const BodyKinematics& b = p.body;
  double M[3];
  for (int a = 0; a < 3; ++a) M[a] = b.offset[a] + b.rotation[a][0] * x[0] + b.rotation[a][1] * x[1] + b.rotation[a][2] * x[2];
  X[0] = dot(M, p.ex), X[1] = dot(M, p.ey), X[2] = dot(M, p.ez) - hub_depth;
}

// Earth-frame velocity to the rotor frame: u_r = Rᵀ (u e_x + v e_y + w e_z).
void to_rotor(const Pose& p, const WaveKinematics& k, double u[3]) {
  double m[3];
  for (int a = 0; a < 3; ++a) m[a] = k.u * p.ex[a] + k.v * p.ey[a] + k.w * p.ez[a];
  for (int a = 0; a < 3; ++a) u[a] = p.body.rotation[0][a] * m[0] + p.body.rotation[1][a] * m[1] + p.body.rotation[2][a] * m[2];
}

// One grid row's values at one level (model.md §8), written as rotor-frame u_x, u_y, u_z, p per point.
// Without precone the grid is a lattice in the disc's plane: along a row each component's phase and its
// two depth exponentials change by constant factors, so the row needs one sincos and two exp per
// component instead of one per point (the same sums as wave_kinematics, up to rounding; tested). A row
// that leaves the water column (z > 0 or below the bed) or a coned grid takes wave_kinematics point by point.
void grid_row(const WaveSampler& s, const Pose& p, double hub_depth, double T, std::size_t row, double* out) {
  const std::size_t n = s.side;
  const double z_rotor = s.origin + static_cast<double>(row) * s.spacing;
  const auto earth = [&](double y, double X[3]) {
    const double x[3] = {s.tan_cone * std::sqrt(y * y + z_rotor * z_rotor), y, z_rotor};
    earth_position(p, hub_depth, x, X);
  };
  double first[3], last[3];
  earth(s.origin, first);
  earth(s.origin + static_cast<double>(n - 1) * s.spacing, last);
  const WaveField& f = s.rotor;
  const double h = f.water_depth;
  const bool lattice = s.tan_cone == 0.0 && std::max(first[2], last[2]) <= 0.0 &&
                       (!std::isfinite(h) || std::min(first[2], last[2]) >= -h);
  std::vector<double> acc(4 * n, 0.0);  // earth u, v, w, p per point
  if (!lattice) {
    for (std::size_t a = 0; a < n; ++a) {
      double X[3];
      earth(s.origin + static_cast<double>(a) * s.spacing, X);
      const WaveKinematics k = wave_kinematics(f, X[0], X[1], X[2], T);
      acc[4 * a] = k.u, acc[4 * a + 1] = k.v, acc[4 * a + 2] = k.w, acc[4 * a + 3] = k.dynamic_pressure;
    }
  } else {
    const double d[3] = {(last[0] - first[0]) / static_cast<double>(n - 1), (last[1] - first[1]) / static_cast<double>(n - 1),
                         (last[2] - first[2]) / static_cast<double>(n - 1)};
    const double rho_g = f.density * f.gravity;
    for (const WaveComponent& c : f.components) {
      const double theta = c.omega * T - c.k * (first[0] * c.cos_dir + first[1] * c.sin_dir) + c.phase;
      const double step = -c.k * (d[0] * c.cos_dir + d[1] * c.sin_dir);
      double cr = std::cos(theta), ci = std::sin(theta);
      const double sr = std::cos(step), si = std::sin(step);
      // e^{kz} and e^{−k(z+2h)} (zero in deep water) over 1 − e^{−2kh} and 1 + e^{−2kh}.
      const bool deep = !std::isfinite(h);
      double up = std::exp(c.k * first[2]), down = deep ? 0.0 : std::exp(-c.k * (first[2] + 2.0 * h));
      const double up_step = std::exp(c.k * d[2]), down_step = deep ? 0.0 : std::exp(-c.k * d[2]);
      const double e2h = deep ? 0.0 : std::exp(-2.0 * c.k * h);
      const double over_minus = deep ? 1.0 : -1.0 / std::expm1(-2.0 * c.k * h), over_plus = 1.0 / (1.0 + e2h);
      const double a_sigma = c.amplitude * c.sigma, a_p = c.amplitude * rho_g;
      for (std::size_t a = 0; a < n; ++a) {
        const double horizontal = (up + down) * over_minus, vertical = (up - down) * over_minus;
        const double along = a_sigma * horizontal * cr;
        acc[4 * a] += along * c.cos_dir;
        acc[4 * a + 1] += along * c.sin_dir;
        acc[4 * a + 2] -= a_sigma * vertical * ci;  // w = ∂η/∂t at the surface (waves.hpp)
        acc[4 * a + 3] += a_p * (up + down) * over_plus * cr;
        const double next = cr * sr - ci * si;
        ci = cr * si + ci * sr;
        cr = next;
        up *= up_step;
        down *= down_step;
      }
    }
  }
  for (std::size_t a = 0; a < n; ++a) {
    WaveKinematics k;
    k.u = acc[4 * a], k.v = acc[4 * a + 1], k.w = acc[4 * a + 2];
    double* o = out + 4 * (row * n + a);
    to_rotor(p, k, o);
    o[3] = acc[4 * a + 3];
  }
}

GridStencil stencil(const WaveSampler& s, double y, double z) {
  const auto axis = [&](double v, std::size_t& cell) {
    const double u = (v - s.origin) / s.spacing;
    const double c = std::clamp(std::floor(u), 1.0, static_cast<double>(s.side - 3));
    cell = static_cast<std::size_t>(c);
    return catmull_rom(u - c);
  };
  std::size_t cy = 0, cz = 0;
  const auto wy = axis(y, cy), wz = axis(z, cz);
  GridStencil g;
  g.first = (cz - 1) * s.side + (cy - 1);
  for (int b = 0; b < 4; ++b)
    for (int a = 0; a < 4; ++a) g.w[4 * b + a] = wy[a] * wz[b];
  return g;
}

// Σ over the stencil of the grid values of one slot, times `scale`, added to v.
void add_stencil(const WaveSampler& s, const std::vector<double>& grid, const GridStencil& g, double scale, WaveValue& v) {
  const double* base = grid.data();
  for (std::size_t b = 0; b < 4; ++b)
    for (std::size_t a = 0; a < 4; ++a) {
      const double* q = base + 4 * (g.first + b * s.side + a);
      const double wt = scale * g.w[4 * b + a];
      v.u[0] += wt * q[0], v.u[1] += wt * q[1], v.u[2] += wt * q[2], v.pressure += wt * q[3];
    }
}

long floor_index(double t, double interval) { return static_cast<long>(std::floor(t / interval)); }

std::size_t slot_of(const TimeLevels& L, long j) {
  const long n = static_cast<long>(L.level.size());
  return static_cast<std::size_t>(((j % n) + n) % n);
}

// The levels j_first … j_last not yet in the ring, with their slots.
std::vector<std::pair<std::size_t, long>> missing(const TimeLevels& L, long j_first, long j_last) {
  std::vector<std::pair<std::size_t, long>> out;
  for (long j = j_first; j <= j_last; ++j) {
    const std::size_t slot = slot_of(L, j);
    if (!L.filled[slot] || L.level[slot] != j) out.push_back({slot, j});
  }
  return out;
}

// Asked every step: no allocation, unlike missing().
bool covers(const TimeLevels& L, double t) {
  const long j0 = floor_index(t, L.interval);
  for (long j = j0 - 1; j <= j0 + 2; ++j) {
    const std::size_t slot = slot_of(L, j);
    if (!L.filled[slot] || L.level[slot] != j) return false;
  }
  return true;
}

}  // namespace

double catmull_rom_error(double kappa) {
  double worst = 0.0;
  for (int i = 0; i <= 64; ++i) {
    const double t = i / 64.0;
    const auto w = catmull_rom(t);
    std::complex<double> v = 0.0;
    for (int m = 0; m < 4; ++m) v += w[static_cast<std::size_t>(m)] * std::polar(1.0, kappa * (m - 1));
    worst = std::max(worst, std::abs(v - std::polar(1.0, kappa * t)));
  }
  return worst;
}

WaveField case_wave_field(const SimulationCase& c) {
  if (!c.waves) return {};
  const double depth = c.env.site.water_depth.value_or(std::numeric_limits<double>::infinity());
  return make_wave_field(*c.waves, depth, c.current_speed.at(0.0), c.env.fluid.gravity, c.env.fluid.density);
}

WaveSampler make_wave_sampler(const SimulationCase& c, const std::vector<double>& node_y, const std::vector<double>& node_z) {
  WaveSampler s;
  if (!c.waves) return s;
  s.all = case_wave_field(c);
  s.sampling = c.waves->sampling;
  if (!s.active()) return s;
  const double hub_depth = c.env.site.hub_depth.value_or(0.0);
  const double R = c.rotor.disc_radius();

  // The grid's components: all but the smallest at the shallowest point the blades reach (10 % margin
  // for body motion), whose relative amplitudes add up to less than prune_budget.
  const double z_top = std::min(0.0, -hub_depth + 1.1 * c.rotor.tip_radius);
  const auto r = relative_amplitudes(s.all, z_top, false);
  std::vector<std::size_t> order(r.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return r[a] < r[b]; });
  std::vector<char> keep(r.size(), 1);
  double dropped = 0.0;
  for (std::size_t i : order) {
    if (dropped + r[i] > prune_budget) break;
    dropped += r[i];
    keep[i] = 0;
  }
  s.rotor = s.all;
  s.rotor.components.clear();
  std::vector<double> kept_r;
  for (std::size_t i = 0; i < r.size(); ++i)
    if (keep[i]) {
      s.rotor.components.push_back(s.all.components[i]);
      kept_r.push_back(r[i]);
    }

  // Spacing: along y the phase varies as k, along z the phase and the decay together (≤ √2 k).
  const auto space_error = [&](double h) {
    double e2 = 0.0;
    for (std::size_t i = 0; i < kept_r.size(); ++i) {
      const double k = s.rotor.components[i].k;
      const double e = kept_r[i] * (table_error(k * h) + table_error(std::sqrt(2.0) * k * h));
      e2 += 0.5 * e * e;
    }
    return std::sqrt(e2);
  };
  const auto time_error = [](const WaveField& f, const std::vector<double>& rel) {
    return [&f, &rel](double dt) {
      double e2 = 0.0;
      for (std::size_t i = 0; i < rel.size(); ++i) e2 += 0.5 * std::pow(rel[i] * table_error(f.components[i].omega * dt), 2);
      return std::sqrt(e2);
    };
  };
  for (const double budget : budgets) {
    const double h = largest_step(2.0 * R / 256.0, R, budget, space_error);
    const std::size_t cells = std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(2.0 * R / h)));
    s.spacing = 2.0 * R / static_cast<double>(cells);
    s.side = cells + 3;
    s.grid_interval = largest_step(1e-3, 10.0, budget, time_error(s.rotor, kept_r));
    s.budget = budget;
    // Direct sums at the coarse levels, and every step's interpolation in time (16 products a point,
    // about a quarter of one component's sum).
    const double points = static_cast<double>(s.side * s.side);
    const double work = points * (static_cast<double>(s.rotor.components.size()) * c.time.step / s.grid_interval + 0.25);
    if (work <= work_per_step) break;
  }
  s.origin = -R - s.spacing;
  s.tan_cone = std::tan(c.rotor.precone);
  const auto hub_r = relative_amplitudes(s.all, -hub_depth, true);
  s.hub_interval = largest_step(1e-3, 10.0, hub_budget, time_error(s.all, hub_r));

  for (std::size_t m = 0; m < node_y.size(); ++m) s.node.push_back(stencil(s, node_y[m], node_z[m]));
  return s;
}

TimeWeights time_weights(const TimeLevels& L, double t) {
  TimeWeights tw;
  const long j0 = floor_index(t, L.interval);
  const auto w = catmull_rom(t / L.interval - static_cast<double>(j0));
  for (int d = 0; d < 4; ++d) {
    tw.slot[d] = slot_of(L, j0 - 1 + d);
    tw.w[d] = w[static_cast<std::size_t>(d)];
  }
  return tw;
}

WaveLevels make_wave_levels(const WaveSampler& s) {
  WaveLevels w;
  if (!s.active()) return w;
  const auto init = [](TimeLevels& L, double interval, std::size_t slots, std::size_t items, std::size_t width) {
    L.interval = interval, L.items = items, L.width = width;
    L.level.assign(slots, 0);
    L.filled.assign(slots, 0);
    L.values.assign(slots, std::vector<double>(items * width, 0.0));
  };
  init(w.grid, s.grid_interval, 4, s.side * s.side, 4);
  init(w.node, s.grid_interval, 4, s.node.size(), 4);
  // The hub's levels for every time up to the grid's next level (prepared with it: no extra team work).
  init(w.hub, s.hub_interval, static_cast<std::size_t>(std::ceil(s.grid_interval / s.hub_interval)) + 6, 1, 7);
  return w;
}

bool waves_ready(const WaveLevels& w, double t) { return covers(w.grid, t) && covers(w.hub, t); }

void prepare_waves(const SimulationCase& c, const WaveSampler& s, double t, WaveLevels& w) {
  prepare_waves(c, s, inputs_at(c, t), w);
}

void prepare_waves(const SimulationCase& c, const WaveSampler& s, const Inputs& now, WaveLevels& w) {
  const double t = now.time;
  const double hub_depth = c.env.site.hub_depth.value_or(0.0);
  // Every thread lists the same missing levels (the rings change only in the single below).
  const long j0 = floor_index(t, w.grid.interval);
  const auto grid_missing = missing(w.grid, j0 - 1, j0 + 2);
  const double horizon = static_cast<double>(j0 + 1) * w.grid.interval;  // the grid's next level event
  const auto hub_missing = missing(w.hub, floor_index(t, w.hub.interval) - 1,
                                   std::min(floor_index(horizon, w.hub.interval) + 2,
                                            floor_index(t, w.hub.interval) - 2 + static_cast<long>(w.hub.level.size())));
  if (grid_missing.empty() && hub_missing.empty()) return;
  std::vector<Pose> grid_pose, hub_pose;
  for (const auto& [slot, j] : grid_missing) grid_pose.push_back(pose_at(c, static_cast<double>(j) * w.grid.interval, now));
  for (const auto& [slot, j] : hub_missing) hub_pose.push_back(pose_at(c, static_cast<double>(j) * w.hub.interval, now));
  const std::size_t rows = s.side, grid_items = grid_missing.size() * rows;
  const long total = static_cast<long>(grid_items + hub_missing.size());
#pragma omp for schedule(dynamic, 1)  // rows and hub levels differ in cost; each item writes its own slots
  for (long q = 0; q < total; ++q) {
    const std::size_t item = static_cast<std::size_t>(q);
    if (item < grid_items) {
      const std::size_t l = item / rows, row = item % rows;
      const double T = static_cast<double>(grid_missing[l].second) * w.grid.interval;
      grid_row(s, grid_pose[l], hub_depth, T, row, w.grid.values[grid_missing[l].first].data());
    } else {
      const std::size_t l = item - grid_items;
      const double T = static_cast<double>(hub_missing[l].second) * w.hub.interval;
      const double x[3] = {0.0, 0.0, 0.0};
      double X[3];
      earth_position(hub_pose[l], hub_depth, x, X);
      const WaveKinematics k = wave_kinematics(s.all, X[0], X[1], X[2], T);
      double* out = w.hub.values[hub_missing[l].first].data();
      out[0] = k.elevation, out[1] = k.u, out[2] = k.w;
      to_rotor(hub_pose[l], k, out + 3);
      out[6] = k.dynamic_pressure;
    }
  }
  // The mesh nodes' values at the new levels: each node's fixed stencil, once per level.
  const std::size_t nodes = w.node.items;
  const long node_items = static_cast<long>(grid_missing.size() * nodes);
#pragma omp for schedule(static)
  for (long q = 0; q < node_items; ++q) {
    const std::size_t l = static_cast<std::size_t>(q) / nodes, m = static_cast<std::size_t>(q) % nodes;
    WaveValue v;
    add_stencil(s, w.grid.values[grid_missing[l].first], s.node[m], 1.0, v);
    double* out = &w.node.values[grid_missing[l].first][4 * m];
    out[0] = v.u[0], out[1] = v.u[1], out[2] = v.u[2], out[3] = v.pressure;
  }
#pragma omp single
  {
    for (const auto& [slot, j] : grid_missing) {
      w.grid.level[slot] = w.node.level[slot] = j;
      w.grid.filled[slot] = w.node.filled[slot] = 1;
    }
    for (const auto& [slot, j] : hub_missing) w.hub.level[slot] = j, w.hub.filled[slot] = 1;
  }
}

WaveNow wave_now(const WaveLevels& w, double t) {
  WaveNow now;
  if (w.grid.values.empty()) return now;
  now.grid = time_weights(w.grid, t);
  now.hub = hub_wave(w, t);
  return now;
}

WaveValue wave_at_node(const WaveSampler& s, const WaveLevels& w, const WaveNow& now, std::size_t m) {
  if (s.sampling == WaveSampling::hub) return now.hub.value;
  const TimeWeights& tw = now.grid;
  WaveValue v;
  for (int d = 0; d < 4; ++d) {
    const double* q = &w.node.values[tw.slot[d]][4 * m];
    v.u[0] += tw.w[d] * q[0], v.u[1] += tw.w[d] * q[1], v.u[2] += tw.w[d] * q[2], v.pressure += tw.w[d] * q[3];
  }
  return v;
}

WaveValue wave_at_point(const WaveSampler& s, const WaveLevels& w, const WaveNow& now, double y, double z) {
  if (s.sampling == WaveSampling::hub) return now.hub.value;
  const GridStencil g = stencil(s, y, z);
  WaveValue v;
  for (int d = 0; d < 4; ++d) add_stencil(s, w.grid.values[now.grid.slot[d]], g, now.grid.w[d], v);
  return v;
}

HubWave hub_wave(const WaveLevels& w, double t) {
  HubWave h;
  if (w.hub.values.empty()) return h;
  const TimeWeights tw = time_weights(w.hub, t);
  double v[7] = {};
  for (int d = 0; d < 4; ++d)
    for (int k = 0; k < 7; ++k) v[k] += tw.w[d] * w.hub.values[tw.slot[d]][static_cast<std::size_t>(k)];
  h.elevation = v[0], h.u_earth = v[1], h.w_earth = v[2];
  h.value.u[0] = v[3], h.value.u[1] = v[4], h.value.u[2] = v[5], h.value.pressure = v[6];
  return h;
}

}  // namespace hydrobem
