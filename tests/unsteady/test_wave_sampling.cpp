// Waves in the unsteady model (issue 9, model.md §7 item 2, §8): the disc's grid-and-time interpolation
// against the direct sum at the same points; zero height is the current-only run to the bit; hub and
// distributed sampling converge as the wavelength grows against the rotor; the hub channels.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/unsteady/run.hpp"
#include "hydrobem/unsteady/simulation.hpp"
#include "../support/numerics.hpp"
#include "unsteady_cases.hpp"

using namespace hydrobem;

namespace {

// The study sea state on RM1 (hub 20 m deep in 50 m of water, 2 m/s, TSR 7).
WaveSettings study_waves(double direction_deg) {
  WaveSettings w;
  w.spectrum = SpectrumKind::jonswap;
  w.height = 2.0;
  w.period = 7.0;
  w.directions = 10;
  w.spreading_exponent = 24.0;
  w.frequencies = 40;
  w.direction = direction_deg * deg;
  w.seed = 7;
  return w;
}

struct Stats {
  double mean = 0, std = 0, min = 1e300, max = -1e300;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x, s.min = std::min(s.min, x), s.max = std::max(s.max, x);
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.std += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(s.std / static_cast<double>(v.size()));
  return s;
}

}  // namespace

TEST_CASE("the wave grid and its coarse times reproduce the direct sum's statistics on the study case", "[unsteady][waves]") {
  for (const double direction : {0.0, 90.0}) {
    INFO("waves towards " << direction << " deg");
    SimulationCase c = test::constant_case("rm1", 2.0, 7.0, 0.01, 10.0, 36);
    c.waves = study_waves(direction);
    const Parameters p = make_parameters(c);
    Workspace ws = make_workspace(p);
    REQUIRE(p.waves.active());
    INFO("grid " << p.waves.side << " x " << p.waves.side << " at " << p.waves.spacing << " m; "
                 << p.waves.rotor.components.size() << " of " << p.waves.all.components.size()
                 << " components; intervals " << p.waves.grid_interval << " s, " << p.waves.hub_interval << " s");
    CHECK(p.waves.all.components.size() == 400u);
    CHECK(p.waves.grid_interval > 10 * c.time.step);  // the point of the scheme: far fewer direct sums

    // Mesh nodes over the whole disc (every 5th radius, every 6th azimuth) and points between them.
    const double hub_depth = *c.env.site.hub_depth;
    struct Probe {
      std::size_t node;  // or SIZE_MAX: a free point
      double y, z;
    };
    std::vector<Probe> probes;
    for (std::size_t j = 0; j < p.azimuths; j += 6)
      for (std::size_t i = 0; i < p.radii; i += 5) {
        const double r = c.rotor.elements[i].r;
        probes.push_back({j * p.radii + i, -r * p.sin_psi[j], r * p.cos_psi[j]});
      }
    for (double psi = 0.1; psi < 2 * pi; psi += 1.3)
      for (double r : {3.3, 7.1, 9.9}) probes.push_back({SIZE_MAX, -r * std::sin(psi), r * std::cos(psi)});

    const std::size_t n = probes.size();
    std::vector<std::array<std::vector<double>, 4>> fast(n), direct(n);
    const double dt = 0.037;  // not a multiple of the coarse intervals
    for (double t = 0.0; t < 120.0; t += dt) {
      prepare_waves(c, p.waves, t, ws.waves);
      for (std::size_t q = 0; q < n; ++q) {
        const Probe& pr = probes[q];
        const WaveNow now = wave_now(ws.waves, t);
        const WaveValue v = pr.node == SIZE_MAX ? wave_at_point(p.waves, ws.waves, now, pr.y, pr.z)
                                                : wave_at_node(p.waves, ws.waves, now, pr.node);
        // No body motion and no yaw: the rotor frame is the earth frame, the hub at z = −hub depth.
        const WaveKinematics k = wave_kinematics(p.waves.all, 0.0, pr.y, pr.z - hub_depth, t);
        const double f[4] = {v.u[0], v.u[1], v.u[2], v.pressure}, d[4] = {k.u, k.v, k.w, k.dynamic_pressure};
        for (int a = 0; a < 4; ++a) fast[q][a].push_back(f[a]), direct[q][a].push_back(d[a]);
      }
    }
    double worst_std = 0.0, worst_extreme = 0.0;
    for (std::size_t q = 0; q < n; ++q) {
      // Velocity components against the point's largest velocity standard deviation (a transverse
      // component of axial waves is small); the pressure against its own.
      const Stats su = stats(direct[q][0]), sv = stats(direct[q][1]), sw = stats(direct[q][2]);
      const double velocity_scale = std::max({su.std, sv.std, sw.std});
      for (int a = 0; a < 4; ++a) {
        const Stats d = stats(direct[q][a]), f = stats(fast[q][a]);
        const double scale = a == 3 ? d.std : velocity_scale;
        const double extreme = std::max(std::fabs(d.max), std::fabs(d.min));
        INFO("probe " << q << " (y " << probes[q].y << ", z " << probes[q].z << ") component " << a << ": std " << f.std
                      << " vs " << d.std << ", max " << f.max << " vs " << d.max << ", min " << f.min << " vs " << d.min);
        CHECK(std::fabs(f.std - d.std) <= 0.005 * scale);
        CHECK(std::fabs(f.max - d.max) <= 0.01 * extreme);
        CHECK(std::fabs(f.min - d.min) <= 0.01 * extreme);
        worst_std = std::max(worst_std, std::fabs(f.std - d.std) / scale);
        worst_extreme = std::max({worst_extreme, std::fabs(f.max - d.max) / extreme, std::fabs(f.min - d.min) / extreme});
      }
    }
    WARN("direction " << direction << " deg: worst std difference " << worst_std << ", worst extreme difference "
                      << worst_extreme << " (grid " << p.waves.side << "^2, " << p.waves.rotor.components.size()
                      << " components, intervals " << p.waves.grid_interval << " s / " << p.waves.hub_interval << " s)");
  }
}

TEST_CASE("waves of zero height give the current-only run bit for bit", "[unsteady][waves]") {
  SimulationCase c = test::constant_case("rm1", 2.0, 7.0, 0.02, 3.0, 12);
  c.yaw = Schedule::constant(10.0 * deg);
  c.env.profile.kind = ProfileKind::power_law;
  std::vector<Outputs> plain, zero;
  simulate(c, {[&](const Outputs& o) { plain.push_back(o); }, {}, {}});
  c.waves = study_waves(30.0);
  c.waves->height = 0.0;
  simulate(c, {[&](const Outputs& o) { zero.push_back(o); }, {}, {}});
  REQUIRE(plain.size() == zero.size());
  REQUIRE(plain.size() > 100u);
  for (std::size_t i = 0; i < plain.size(); ++i) REQUIRE(std::memcmp(plain[i].value.data(), zero[i].value.data(), sizeof(plain[i].value)) == 0);
}

TEST_CASE("the hub channels follow a regular wave at the hub", "[unsteady][waves]") {
  SimulationCase c = test::constant_case("rm1", 2.0, 7.0, 0.01, 20.0, 12);
  WaveSettings w;
  w.spectrum = SpectrumKind::regular;
  w.height = 1.5;
  w.period = 9.0;
  c.waves = w;
  std::vector<Outputs> rows;
  simulate(c, {[&](const Outputs& o) { rows.push_back(o); }, {}, {}});
  const double omega = 2 * pi / 9.0, h = 50.0, g = c.env.fluid.gravity;
  const double k = test::wavenumber_newton(omega, h, g);  // ω² = g k tanh(kh)
  const double z = -20.0;
  const double u_amp = 0.75 * omega * std::cosh(k * (z + h)) / std::sinh(k * h), w_amp = 0.75 * omega * std::sinh(k * (z + h)) / std::sinh(k * h);
  // The hub's coarse levels are interpolated to an RMS error of 1e-5 of the amplitude (wave_sampling.hpp);
  // the worst seen here is 1.0e-5.
  REQUIRE(rows.size() == static_cast<std::size_t>(std::lround(c.time.duration / c.time.step)) / c.time.output_every + 1);
  for (const Outputs& o : rows) {
    const double t = o[Channel::time];
    INFO("t " << t);
    CHECK(o[Channel::surface_elevation_hub] == Approx(0.75 * std::cos(omega * t)).margin(1.5e-5 * 0.75));
    CHECK(o[Channel::wave_u_hub] == Approx(u_amp * std::cos(omega * t)).margin(1.5e-5 * u_amp));
    CHECK(o[Channel::wave_w_hub] == Approx(-w_amp * std::sin(omega * t)).margin(1.5e-5 * w_amp));  // w = ∂η/∂t at z = 0
  }
}

TEST_CASE("hub and distributed sampling converge as the wavelength grows against the rotor (kD -> 0)", "[unsteady][waves]") {
  // A regular wave on RM1 (D = 20 m) in 50 m of water, periods 6 to 60 s: kD from about 2.2 to 0.1.
  // The standard deviations of power and thrust over the last two periods, hub against distributed.
  std::vector<double> kd, power_diff, thrust_diff;
  for (const double period : {6.0, 12.0, 24.0, 60.0}) {
    double std_p[2], std_t[2];
    double k = 0.0;
    for (int sampling = 0; sampling < 2; ++sampling) {
      SimulationCase c = test::constant_case("rm1", 2.0, 7.0, 0.05, 4.0 * period, 12);
      WaveSettings w;
      w.spectrum = SpectrumKind::regular;
      w.height = 1.0;
      w.period = period;
      w.sampling = sampling ? WaveSampling::hub : WaveSampling::distributed;
      c.waves = w;
      std::vector<double> power, thrust;
      simulate(c, {[&](const Outputs& o) {
                     if (o[Channel::time] >= 2.0 * period) power.push_back(o[Channel::power]), thrust.push_back(o[Channel::thrust]);
                   },
                   {}, {}});
      std_p[sampling] = stats(power).std;
      std_t[sampling] = stats(thrust).std;
      k = make_parameters(c).waves.all.components.at(0).k;
    }
    kd.push_back(k * 20.0);
    power_diff.push_back(std::fabs(std_p[1] - std_p[0]) / std_p[0]);
    thrust_diff.push_back(std::fabs(std_t[1] - std_t[0]) / std_t[0]);
    WARN("T " << period << " s, kD " << kd.back() << ": power std hub/distributed " << std_p[1] / std_p[0] << ", thrust "
              << std_t[1] / std_t[0]);
  }
  for (std::size_t i = 1; i < kd.size(); ++i) {
    CHECK(power_diff[i] < power_diff[i - 1]);
    CHECK(thrust_diff[i] < thrust_diff[i - 1]);
  }
  CHECK(power_diff.back() < 0.01);
  CHECK(thrust_diff.back() < 0.01);
}

TEST_CASE("with body motion the grid moves with the rotor and still matches the direct sum", "[unsteady][waves]") {
  SimulationCase c = test::constant_case("rm1", 2.0, 7.0, 0.01, 10.0, 12);
  c.waves = study_waves(45.0);
  c.body_motion.kind = BodyMotion::Kind::harmonic;
  c.body_motion.harmonics = {{Dof::surge, 1.5, 11.0, 0.0}, {Dof::heave, 1.0, 7.0, 0.5}, {Dof::pitch, 4.0 * deg, 9.0, 1.0},
                             {Dof::yaw, 5.0 * deg, 13.0, 0.0}};
  c.yaw = Schedule::constant(15.0 * deg);
  const Parameters p = make_parameters(c);
  Workspace ws = make_workspace(p);
  const double hub_depth = *c.env.site.hub_depth;
  double worst = 0.0, scale = 0.0;
  for (double t = 0.0; t < 60.0; t += 0.053) {
    prepare_waves(c, p.waves, t, ws.waves);
    const Inputs in = inputs_at(c, t);
    const FlowAxes axes = flow_axes(in.yaw, in.tilt);
    double ey[3] = {axes.up[1] * axes.d[2] - axes.up[2] * axes.d[1], axes.up[2] * axes.d[0] - axes.up[0] * axes.d[2],
                    axes.up[0] * axes.d[1] - axes.up[1] * axes.d[0]};
    for (std::size_t m = 0; m < p.radii * p.azimuths; m += 37) {
      const std::size_t i = m % p.radii, j = m / p.radii;
      const double r = c.rotor.elements[i].r, x[3] = {0.0, -r * p.sin_psi[j], r * p.cos_psi[j]};
      double X[3], U[3];
      for (int a = 0; a < 3; ++a) X[a] = in.body.offset[a] + in.body.rotation[a][0] * x[0] + in.body.rotation[a][1] * x[1] + in.body.rotation[a][2] * x[2];
      const double xe = X[0] * axes.d[0] + X[1] * axes.d[1] + X[2] * axes.d[2];
      const double ye = X[0] * ey[0] + X[1] * ey[1] + X[2] * ey[2];
      const double ze = X[0] * axes.up[0] + X[1] * axes.up[1] + X[2] * axes.up[2] - hub_depth;
      const WaveKinematics k = wave_kinematics(p.waves.all, xe, ye, ze, t);
      // Earth → mean frame → rotor frame (Rᵀ).
      double M[3];
      for (int a = 0; a < 3; ++a) M[a] = k.u * axes.d[a] + k.v * ey[a] + k.w * axes.up[a];
      for (int a = 0; a < 3; ++a) U[a] = in.body.rotation[0][a] * M[0] + in.body.rotation[1][a] * M[1] + in.body.rotation[2][a] * M[2];
      const WaveValue v = wave_at_node(p.waves, ws.waves, wave_now(ws.waves, t), m);
      for (int a = 0; a < 3; ++a) worst = std::max(worst, std::fabs(v.u[a] - U[a])), scale = std::max(scale, std::fabs(U[a]));
    }
  }
  INFO("worst velocity difference " << worst << " m/s against a largest velocity of " << scale << " m/s");
  CHECK(scale > 0.1);
  CHECK(worst < 1.5e-3 * scale);  // the grid's RMS budget is 1e-3 of the standard deviation; 1.4e-3 of the peak seen
}

TEST_CASE("at a grid point and a coarse time the grid holds the direct sum (its row recurrences are exact)", "[unsteady][waves]") {
  SimulationCase c = test::constant_case("rm1", 2.0, 7.0, 0.01, 10.0, 12);
  c.waves = study_waves(60.0);
  c.yaw = Schedule::constant(20.0 * deg);  // the earth axes turned against the rotor's
  const Parameters p = make_parameters(c);
  Workspace ws = make_workspace(p);
  const WaveSampler& s = p.waves;
  const double hub_depth = *c.env.site.hub_depth;
  const FlowAxes axes = flow_axes(c.yaw.at(0.0), 0.0);
  double worst = 0.0, scale = 0.0;
  for (long j = 3; j < 40; j += 7) {
    const double t = static_cast<double>(j) * s.grid_interval;
    prepare_waves(c, s, t, ws.waves);
    const WaveNow now = wave_now(ws.waves, t);
    for (std::size_t b = 1; b + 2 < s.side; b += 3)
      for (std::size_t a = 1; a + 2 < s.side; a += 2) {
        const double y = s.origin + static_cast<double>(a) * s.spacing, z = s.origin + static_cast<double>(b) * s.spacing;
        const WaveValue v = wave_at_point(s, ws.waves, now, y, z);
        // Earth position of rotor point (0, y, z): x along the current d, y = up × d, z up.
        const double X[3] = {0.0, y, z};
        const double ey[3] = {axes.up[1] * axes.d[2] - axes.up[2] * axes.d[1], axes.up[2] * axes.d[0] - axes.up[0] * axes.d[2],
                              axes.up[0] * axes.d[1] - axes.up[1] * axes.d[0]};
        const double xe = X[0] * axes.d[0] + X[1] * axes.d[1] + X[2] * axes.d[2];
        const double ye = X[0] * ey[0] + X[1] * ey[1] + X[2] * ey[2];
        const double ze = X[0] * axes.up[0] + X[1] * axes.up[1] + X[2] * axes.up[2] - hub_depth;
        const WaveKinematics k = wave_kinematics(s.rotor, xe, ye, ze, t);
        const double U[3] = {k.u * axes.d[0] + k.v * ey[0] + k.w * axes.up[0], k.u * axes.d[1] + k.v * ey[1] + k.w * axes.up[1],
                             k.u * axes.d[2] + k.v * ey[2] + k.w * axes.up[2]};
        for (int q = 0; q < 3; ++q) worst = std::max(worst, std::fabs(v.u[q] - U[q])), scale = std::max(scale, std::fabs(U[q]));
        CHECK(v.pressure == Approx(k.dynamic_pressure).margin(1e-9 * 1025 * 9.81));
      }
  }
  INFO("worst " << worst << " m/s of " << scale << " m/s");
  CHECK(scale > 0.05);
  CHECK(worst < 1e-12 * scale);  // rounding only (3.6e-16 m/s here)
}

TEST_CASE("under a crest the cavitation margin is the current-only margin at the crest's speed and head (hub sampling)", "[unsteady][waves]") {
  // Quasi-steady steps and hub sampling: at a crest of a regular wave along the current every node and
  // element sees u = +u_amp (w = 0) and the dynamic pressure ρ g A f_p, the same as a current faster by
  // u_amp with the hub deeper by A f_p (model.md §5, §8). Both runs at the same rotor speed and azimuth.
  const double H = 1.0, T = 9.0, h = 50.0, z = -20.0, g = 9.81, omega = 2 * pi / T;
  const double k = test::wavenumber_newton(omega, h, g);  // ω² = g k tanh(kh)
  const double u_amp = 0.5 * H * omega * std::cosh(k * (z + h)) / std::sinh(k * h);
  const double head = 0.5 * H * std::cosh(k * (z + h)) / std::cosh(k * h);
  const auto margin_at = [](const SimulationCase& c, double t) {
    double m = std::nan("");
    simulate(c, {[&](const Outputs& o) {
                   if (std::fabs(o[Channel::time] - t) < 1e-9) m = o[Channel::min_cavitation_margin];
                 },
                 {}, {}});
    return m;
  };
  SimulationCase c = test::constant_case("rm1", 2.0, 7.0, 0.05, T, 12);
  c.dynamic_wake = false;
  WaveSettings w;
  w.spectrum = SpectrumKind::regular;
  w.height = H;
  w.period = T;
  w.sampling = WaveSampling::hub;
  c.waves = w;
  const double with_waves = margin_at(c, T);  // θ = 2π at the hub: a crest
  SimulationCase plain = c;
  plain.waves.reset();
  plain.current_speed = Schedule::constant(2.0 + u_amp);
  plain.env.site.hub_depth = 20.0 + head;
  const double current_only = margin_at(plain, T);
  SimulationCase still = c;
  still.waves.reset();
  INFO("u_amp " << u_amp << " m/s, head " << head << " m: margins " << with_waves << " (crest), " << current_only
                << " (current only), " << margin_at(still, T) << " (no waves)");
  REQUIRE(std::isfinite(with_waves));
  CHECK(with_waves == Approx(current_only).margin(1e-6));
  CHECK(std::fabs(with_waves - margin_at(still, T)) > 1e-3);  // the waves do move it
}
