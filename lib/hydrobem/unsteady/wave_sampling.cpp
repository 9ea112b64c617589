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

Pose pose_at(const SimulationCase& c, double T) {
  const Inputs in = inputs_at(c, T);
  const FlowAxes axes = flow_axes(in.yaw, in.tilt);
  Pose p{in.body, {}, {}, {}};
  for (int a = 0; a < 3; ++a) p.ex[a] = axes.d[a], p.ez[a] = axes.up[a];
  cross(p.ez, p.ex, p.ey);  // y = z × x: to port
  return p;
}

// The wave kinematics at the rotor-frame point x at the pose's time: earth position, direct sum.
WaveKinematics earth_kinematics(const WaveField& f, const Pose& p, double hub_depth, const double x[3], double T) {
  const BodyKinematics& b = p.body;
  double X[3];
  for (int a = 0; a < 3; ++a) X[a] = b.offset[a] + b.rotation[a][0] * x[0] + b.rotation[a][1] * x[1] + b.rotation[a][2] * x[2];
  return wave_kinematics(f, dot(X, p.ex), dot(X, p.ey), dot(X, p.ez) - hub_depth, T);
}

// Earth-frame velocity to the rotor frame: u_r = Rᵀ (u e_x + v e_y + w e_z).
void to_rotor(const Pose& p, const WaveKinematics& k, double u[3]) {
  double m[3];
  for (int a = 0; a < 3; ++a) m[a] = k.u * p.ex[a] + k.v * p.ey[a] + k.w * p.ez[a];
  for (int a = 0; a < 3; ++a) u[a] = p.body.rotation[0][a] * m[0] + p.body.rotation[1][a] * m[1] + p.body.rotation[2][a] * m[2];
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

WaveValue at_stencil(const WaveSampler& s, const WaveLevels& w, const GridStencil& g) {
  WaveValue v;
  const double* now = w.grid.now.data();
  for (std::size_t b = 0; b < 4; ++b)
    for (std::size_t a = 0; a < 4; ++a) {
      const double* q = now + 4 * (g.first + b * s.side + a);
      const double wt = g.w[4 * b + a];
      v.u[0] += wt * q[0], v.u[1] += wt * q[1], v.u[2] += wt * q[2], v.pressure += wt * q[3];
    }
  return v;
}

long floor_index(double t, double interval) { return static_cast<long>(std::floor(t / interval)); }

// The levels of one ring still to evaluate for time t: slot k of 4 holds j ≡ k (mod 4).
std::vector<std::pair<std::size_t, long>> missing(const TimeLevels& L, double t) {
  std::vector<std::pair<std::size_t, long>> out;
  const long j0 = floor_index(t, L.interval);
  for (long j = j0 - 1; j <= j0 + 2; ++j) {
    const std::size_t slot = static_cast<std::size_t>(((j % 4) + 4) % 4);
    if (!L.filled[slot] || L.level[slot] != j) out.push_back({slot, j});
  }
  return out;
}

// now = Catmull–Rom in time over the four levels around t (every level present).
void interpolate_item(TimeLevels& L, double t, std::size_t item) {
  const long j0 = floor_index(t, L.interval);
  const auto wt = catmull_rom(t / L.interval - static_cast<double>(j0));
  for (std::size_t k = 0; k < L.width; ++k) {
    const std::size_t at = item * L.width + k;
    double v = 0.0;
    for (long d = 0; d < 4; ++d) {
      const std::size_t slot = static_cast<std::size_t>((((j0 - 1 + d) % 4) + 4) % 4);
      v += wt[static_cast<std::size_t>(d)] * L.values[slot][at];
    }
    L.now[at] = v;
  }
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

WaveSampler make_wave_sampler(const SimulationCase& c, const std::vector<double>& node_y, const std::vector<double>& node_z) {
  WaveSampler s;
  if (!c.waves) return s;
  const double depth = c.env.site.water_depth.value_or(std::numeric_limits<double>::infinity());
  s.all = make_wave_field(*c.waves, depth, c.current_speed.at(0.0), c.env.fluid.gravity, c.env.fluid.density);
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

WaveLevels make_wave_levels(const WaveSampler& s) {
  WaveLevels w;
  if (!s.active()) return w;
  const auto init = [](TimeLevels& L, double interval, std::size_t items, std::size_t width) {
    L.interval = interval, L.items = items, L.width = width;
    for (auto& v : L.values) v.assign(items * width, 0.0);
    L.now.assign(items * width, 0.0);
  };
  init(w.grid, s.grid_interval, s.side * s.side, 4);
  init(w.hub, s.hub_interval, 1, 7);
  return w;
}

void prepare_waves(const SimulationCase& c, const WaveSampler& s, double t, WaveLevels& w) {
  const double hub_depth = c.env.site.hub_depth.value_or(0.0);
  // Every thread lists the same missing levels (the rings change only in the single below).
  const auto grid_missing = missing(w.grid, t), hub_missing = missing(w.hub, t);
  if (!grid_missing.empty() || !hub_missing.empty()) {
    std::vector<Pose> grid_pose, hub_pose;
    for (const auto& [slot, j] : grid_missing) grid_pose.push_back(pose_at(c, static_cast<double>(j) * w.grid.interval));
    for (const auto& [slot, j] : hub_missing) hub_pose.push_back(pose_at(c, static_cast<double>(j) * w.hub.interval));
    const std::size_t points = w.grid.items;
    const long total = static_cast<long>(grid_missing.size() * points + hub_missing.size());
#pragma omp for schedule(static)
    for (long q = 0; q < total; ++q) {
      const std::size_t item = static_cast<std::size_t>(q);
      if (item < grid_missing.size() * points) {
        const std::size_t l = item / points, g = item % points;
        const double T = static_cast<double>(grid_missing[l].second) * w.grid.interval;
        const double y = s.origin + static_cast<double>(g % s.side) * s.spacing;
        const double z = s.origin + static_cast<double>(g / s.side) * s.spacing;
        const double x[3] = {s.tan_cone * std::sqrt(y * y + z * z), y, z};
        const WaveKinematics k = earth_kinematics(s.rotor, grid_pose[l], hub_depth, x, T);
        double* out = &w.grid.values[grid_missing[l].first][4 * g];
        to_rotor(grid_pose[l], k, out);
        out[3] = k.dynamic_pressure;
      } else {
        const std::size_t l = item - grid_missing.size() * points;
        const double T = static_cast<double>(hub_missing[l].second) * w.hub.interval;
        const double x[3] = {0.0, 0.0, 0.0};
        const WaveKinematics k = earth_kinematics(s.all, hub_pose[l], hub_depth, x, T);
        double* out = w.hub.values[hub_missing[l].first].data();
        out[0] = k.elevation, out[1] = k.u, out[2] = k.w;
        to_rotor(hub_pose[l], k, out + 3);
        out[6] = k.dynamic_pressure;
      }
    }
#pragma omp single
    {
      for (const auto& [slot, j] : grid_missing) w.grid.level[slot] = j, w.grid.filled[slot] = true;
      for (const auto& [slot, j] : hub_missing) w.hub.level[slot] = j, w.hub.filled[slot] = true;
    }
  }
  const long points = static_cast<long>(w.grid.items);
#pragma omp for schedule(static)
  for (long g = 0; g < points; ++g) interpolate_item(w.grid, t, static_cast<std::size_t>(g));
#pragma omp single
  {
    interpolate_item(w.hub, t, 0);
    w.time = t;
    w.prepared = true;
  }
}

WaveValue wave_at_node(const WaveSampler& s, const WaveLevels& w, std::size_t m) {
  if (s.sampling == WaveSampling::hub) return hub_wave(w).value;
  return at_stencil(s, w, s.node[m]);
}

WaveValue wave_at_point(const WaveSampler& s, const WaveLevels& w, double y, double z) {
  if (s.sampling == WaveSampling::hub) return hub_wave(w).value;
  return at_stencil(s, w, stencil(s, y, z));
}

HubWave hub_wave(const WaveLevels& w) {
  HubWave h;
  if (w.hub.now.size() < 7) return h;
  const double* v = w.hub.now.data();
  h.elevation = v[0], h.u_earth = v[1], h.w_earth = v[2];
  h.value.u[0] = v[3], h.value.u[1] = v[4], h.value.u[2] = v[5], h.value.pressure = v[6];
  return h;
}

}  // namespace hydrobem
