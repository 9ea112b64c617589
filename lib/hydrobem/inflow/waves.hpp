#pragma once
// Linear (Airy) waves on water of depth h (model.md §8): sea states, their discretisation into
// components, dispersion, and the kinematics at a point. Earth frame: x downstream along the current,
// y to port, z up from the mean free surface (so the hub is at z = −hub_depth).
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "hydrobem/core/error.hpp"

namespace hydrobem {

enum class SpectrumKind { jonswap, pierson_moskowitz, regular, table };
enum class FrequencySpacing { uniform, equal_energy };
// Where a rotor's wave kinematics come from: every node and element at its own position, or the hub's
// for the whole disc (the seed thesis' OrcaFlex interface, kept for comparison).
enum class WaveSampling { distributed, hub };

struct WaveSettings {
  SpectrumKind spectrum = SpectrumKind::jonswap;
  double height = 0.0;  // m: Hs (spectra) or H (regular)
  double period = 0.0;  // s: Tp (spectra) or T (regular); unused for a table
  double gamma = 3.3;   // JONSWAP peak enhancement (1: Pierson–Moskowitz)
  // A user spectrum S(ω): ω in rad/s (increasing, > 0) and S in m²·s/rad, linear between points and zero
  // outside; used as given (its own m0), not rescaled.
  std::vector<double> table_omega, table_density;
  double direction = 0.0;  // rad: the mean direction the waves travel towards, from x towards y
  int directions = 1;      // N_dir (1: long-crested)
  double spreading_exponent = 2.0;  // n of D(β) ∝ cos^n(β − β0) on |β − β0| ≤ π/2 (used when directions > 1)
  int frequencies = 40;    // N_freq (a regular wave has one)
  // rad/s; default [0.5 ω_p, 4 ω_p] for JONSWAP/PM (m0 lost < 0.5 %), the table's own range for a table.
  std::optional<std::array<double, 2>> frequency_range;
  FrequencySpacing spacing = FrequencySpacing::uniform;
  // Each component's frequency drawn inside its sub-bin (from `seed`, see make_wave_field) instead of at the
  // sub-bin's centre (or energy median), so that an even spacing Δω does not make the record repeat after 2π/Δω.
  bool frequency_jitter = true;
  unsigned seed = 1;
  bool doppler = false;  // (ω − k·U)² = g k tanh(kh) with the current U along +x
  WaveSampling sampling = WaveSampling::distributed;
};

// One component: η = A cos(θ), θ = ω t − k (x cos β + y sin β) + ε.
struct WaveComponent {
  double amplitude = 0.0;  // A (m)
  double omega = 0.0;      // ω (rad/s), absolute (earth-frame) frequency
  double sigma = 0.0;      // intrinsic frequency ω − k U cos β (= ω without Doppler); orbital speeds scale with it
  double k = 0.0;          // wavenumber (rad/m)
  double cos_dir = 1.0, sin_dir = 0.0;  // direction β of travel
  double phase = 0.0;      // ε (rad)
};

struct WaveField {
  std::vector<WaveComponent> components;
  double water_depth = std::numeric_limits<double>::infinity();  // m (infinite: deep water)
  double gravity = 9.81;   // m/s²
  double density = 1025.0; // kg/m³ (dynamic pressure)
};

// ---- spectra (model.md §8) ----

// JONSWAP S(ω) with Hs and Tp, α set so that 4√m0 = Hs over (0, ∞); γ = 1 is Pierson–Moskowitz.
// σ = 0.07 for ω ≤ ω_p, 0.09 above.
double jonswap_density(double omega, double hs, double tp, double gamma);
// The settings' S(ω) (JONSWAP, PM or the table); 0 for a regular wave.
double spectral_density(const WaveSettings& s, double omega);
// The frequency range the settings discretise (rad/s).
std::array<double, 2> frequency_range(const WaveSettings& s);
// Directions β_j = β0 − π/2 + (j + ½)π/N and weights ∝ cos^n(β_j − β0) summing to 1 (one direction: β0, 1).
struct Spreading {
  std::vector<double> direction, weight;
};
Spreading spreading(const WaveSettings& s);

// ---- dispersion ----

// k with ω² = g k tanh(k h) (h infinite: k = ω²/g), Newton's method to round-off.
double wavenumber(double omega, double depth, double g);
// With a current of u_along = U cos β along the wave's direction: (ω − k u_along)² = g k tanh(k h), the root
// with ω − k u_along > 0 that becomes wavenumber() as U → 0; nullopt when the current blocks the wave.
std::optional<double> wavenumber_doppler(double omega, double depth, double g, double u_along);

// ---- the sea state ----

// Every problem of the settings, each naming its field ("spectrum", "hs_m", "height_m", "tp_s", "period_s",
// "gamma", "directions", "spreading_exponent", "frequencies", "frequency_range_rad_s", "table", "doppler"):
// the water depth (m, infinite when unknown) and the current (m/s along +x, for Doppler) are needed to see
// whether waves are blocked (with g = 9.81 m/s², the WaveField default). With Doppler, the highest frequency
// the discretisation can use (the top of the range when jittered) must not be blocked in any direction.
std::vector<Problem> wave_problems(const WaveSettings& s, double water_depth, double current_speed);

// The components (valid settings), each at its own frequency so that a fixed point's record is ergodic
// (model.md §8): the N_freq bins are split into N_dir sub-bins each (uniform: equal widths; equal energy:
// equal shares of m0), one component per sub-bin in increasing frequency (index i·N_dir + q). A component
// stands for its sub-bin's whole density, A = √(2 S(ω) Δω_sub) (S at its own ω) or √(2 m0/(N_freq N_dir)),
// and takes one of spreading()'s directions: bin i's sub-bins take the N_dir strata of the directions'
// cumulative weight in a random order, each the direction at a uniform point of its stratum (a bin holds
// D(β) to 1/N_dir; long-crested: β0). Jittered, sub-bin q's frequency lies at the fraction u_q of its width,
// u_0 uniform and u_q = frac(u_{q−1} + ½ + ½ r_q) (each uniform, neighbours at least half a sub-bin apart);
// else at its centre (uniform) or energy median. A regular wave: one, A = H/2, ε = 0. Draws (the same
// components for the same settings everywhere): std::mt19937_64(seed), each 2⁻⁵³·(draw >> 11); u_0 and
// r_1 … r_{N−1} when jittered, then bin by bin for N_dir > 1 the strata's order (Fisher–Yates: entry
// j = N_dir−1 … 1 swapped with entry ⌊draw·(j+1)⌋) and one draw per sub-bin, then the phases ε = 2π·draw in
// component order. Zero height (JONSWAP, PM, regular) gives no components; a table ignores height.
// Throws std::invalid_argument when Doppler meets a blocked component (wave_problems reports it first).
WaveField make_wave_field(const WaveSettings& s, double water_depth, double current_speed, double gravity, double density);

// Whether a fixed point's record of `duration` s holds the sea state (model.md §8): empty when it does, else a
// note saying why not. Two components closer than 2π/duration do not go through one beat within the record,
// so they act as one of random amplitude and the record's variance depends on the phases; evenly spaced
// frequencies (frequency_jitter off) repeat after 2π/Δω.
std::string record_note(const WaveField& f, double duration);

// ---- kinematics ----

// cosh(k(z+h))/sinh(kh), sinh(k(z+h))/sinh(kh), cosh(k(z+h))/cosh(kh) at z ≤ 0, in forms that neither
// overflow in deep water nor lose precision (h infinite: e^{kz} each). z > 0 counts as 0 and z < −h as −h.
// k = 0 (only for ω = 0, where σ = 0) gives horizontal 0 in place of the 1/(kh) pole, so σ·factor stays 0.
struct DepthFactors {
  double horizontal = 0.0, vertical = 0.0, pressure = 0.0;
};
DepthFactors depth_factors(double k, double z, double depth);

struct WaveKinematics {
  double elevation = 0.0;         // η at (x, y) (m)
  // Orbital velocity, earth frame (m/s): along β, A σ f_h cos θ; up, w = −A σ f_v sin θ (at z = 0 the
  // kinematic condition w = ∂η/∂t + U ∂η/∂x).
  double u = 0.0, v = 0.0, w = 0.0;
  double dynamic_pressure = 0.0;  // ρ g Σ A f_p cos θ (Pa): the pressure beyond the hydrostatic −ρ g z
};
// The direct sum over every component at (x, y, z) and time t. Above the mean surface (z > 0) the values at
// z = 0 hold (no stretching).
WaveKinematics wave_kinematics(const WaveField& f, double x, double y, double z, double t);

// The orbital velocity and its local time derivative ∂u/∂t at a fixed point (earth frame), the fluid
// acceleration of Morison's inertia term (model.md §10; linear waves, no convective part): along β,
// −A σ ω f_h sin θ; up, −A σ ω f_v cos θ.
struct WaveFlow {
  double u[3] = {0.0, 0.0, 0.0}, a[3] = {0.0, 0.0, 0.0};
};
WaveFlow wave_flow(const WaveField& f, double x, double y, double z, double t);

// ---- statistics of a record ----

// Hs = 4 √(variance) and Tp = 2π/ω at the peak of a band-averaged periodogram of η sampled every dt: direct
// DFT at the Fourier frequencies up to min(Nyquist, 10 rad/s), averaged over non-overlapping segments when
// the record has more than 512 of them there, then over 5 neighbouring frequencies, the peak refined by a
// parabola through its neighbours. Fewer than 2 samples or a constant record: Tp = 0.
struct RealisedSeaState {
  double hs = 0.0, tp = 0.0;
};
RealisedSeaState realised_sea_state(const std::vector<double>& elevation, double dt);

}  // namespace hydrobem
