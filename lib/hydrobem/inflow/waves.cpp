#include "hydrobem/inflow/waves.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <stdexcept>

#include "hydrobem/core/brent.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/interp.hpp"

namespace hydrobem {

namespace {

constexpr double two_pi = 2.0 * pi;
constexpr double eps = std::numeric_limits<double>::epsilon();

// JONSWAP peak widths (model.md §8).
constexpr double sigma_below = 0.07, sigma_above = 0.09;

// ∫₀^∞ x⁻⁵ exp(−1.25 x⁻⁴) γ^r(x) dx, the JONSWAP shape in x = ω/ω_p (so it depends on γ alone). The
// Pierson–Moskowitz part is 1/5 in closed form; the peak enhancement γ^r − 1 is integrated numerically. It
// is below 1e-20 beyond 10 σ of the peak, and smooth on either side of x = 1 where σ changes, so composite
// Simpson on [1 − 10σ_a, 1] and [1, 1 + 10σ_b] converges to round-off (error ∝ h⁴ f‴ at x = 1, ~1e-14 here).
double shape_integral(double gamma) {
  if (gamma == 1.0) return 0.2;
  thread_local double cached_gamma = 1.0, cached = 0.2;  // once per γ: jonswap_density is called per frequency
  if (gamma == cached_gamma) return cached;
  const double log_gamma = std::log(gamma);
  const auto enhancement = [&](double x) {
    const double s = x <= 1.0 ? sigma_below : sigma_above, d = (x - 1.0) / s;
    const double x4 = 1.0 / (x * x * x * x);
    return x4 / x * std::exp(-1.25 * x4) * std::expm1(log_gamma * std::exp(-0.5 * d * d));
  };
  const auto simpson = [&](double a, double b) {
    constexpr int n = 4000;  // even
    const double h = (b - a) / n;
    double sum = enhancement(a) + enhancement(b);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * enhancement(a + i * h);
    return sum * h / 3.0;
  };
  cached = 0.2 + simpson(1.0 - 10.0 * sigma_below, 1.0) + simpson(1.0, 1.0 + 10.0 * sigma_above);
  cached_gamma = gamma;
  return cached;
}

double table_density(const WaveSettings& s, double omega) {
  const auto& w = s.table_omega;
  if (w.size() < 2 || omega < w.front() || omega > w.back()) return 0.0;
  return interp_linear(w, s.table_density, omega);
}

// tanh(kh) and kh sech²(kh), h infinite allowed (1 and 0); the second term is below 1e-30 beyond kh = 40
// and dropped there, before cosh² overflows (kh ≈ 355).
struct DepthTerms {
  double tanh_kh = 1.0, kh_sech2 = 0.0;
};
DepthTerms depth_terms(double k, double depth) {
  if (!std::isfinite(depth)) return {};
  const double x = k * depth;
  if (x > 40.0) return {1.0, 0.0};
  const double c = std::cosh(x);
  return {std::tanh(x), x / (c * c)};
}

// The intrinsic frequency √(g k tanh kh) and the group velocity dσ/dk = g (tanh kh + kh sech² kh)/(2σ).
double intrinsic_frequency(double k, double depth, double g) {
  return k > 0.0 ? std::sqrt(g * k * depth_terms(k, depth).tanh_kh) : 0.0;
}
double group_velocity(double k, double depth, double g) {
  const DepthTerms t = depth_terms(k, depth);
  return g * (t.tanh_kh + t.kh_sech2) / (2.0 * std::sqrt(g * k * t.tanh_kh));
}

// The n bins a spectrum is discretised into (model.md §8): n + 1 edges and each bin's frequency before any
// jitter. Uniform: equal widths, the bin centres. Equal energy: equal shares of ∫S dω over the range, each
// frequency at its bin's energy median (half the bin's energy on either side).
struct Bins {
  std::vector<double> edge, omega;
  double energy = 0.0;  // ∫S dω of each bin (equal energy)
};

// One component per sub-bin: N_freq bins of N_dir sub-bins each (make_wave_field).
int sub_bins(const WaveSettings& s) { return std::max(s.frequencies, 1) * std::max(s.directions, 1); }

Bins frequency_bins(const WaveSettings& s, int n) {
  const std::array<double, 2> range = frequency_range(s);
  const double lo = range[0], hi = range[1];  // not a structured binding: the lambdas below capture them
  Bins b;
  if (s.spacing == FrequencySpacing::uniform) {
    for (int i = 0; i <= n; ++i) b.edge.push_back(i == n ? hi : lo + (hi - lo) * i / n);
    for (int i = 0; i < n; ++i) b.omega.push_back(0.5 * (b.edge[i] + b.edge[i + 1]));
    return b;
  }
  // The cumulative ∫S dω at the nodes of a grid far finer than the bins (Simpson on each cell), with the
  // points where S has a kink among them (a table's points, the JONSWAP peak where σ changes) so that no
  // cell straddles one. Each edge and median is then found inside its cell by Brent on the cell's own
  // Simpson rule, which agrees with the cumulative at both ends of the cell (and is exact for a table).
  const int fine = std::max(4096, 32 * n);
  std::vector<double> w;
  for (int c = 0; c <= fine; ++c) w.push_back(c == fine ? hi : lo + (hi - lo) * c / fine);
  const auto kink = [&](double x) {
    if (x > lo && x < hi) w.push_back(x);
  };
  if (s.spectrum == SpectrumKind::table)
    for (double x : s.table_omega) kink(x);
  else
    kink(two_pi / s.period);
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  const int cells = static_cast<int>(w.size()) - 1;
  const auto S = [&](double x) { return spectral_density(s, x); };
  const auto simpson = [&](double a, double fa, double c) { return (c - a) / 6.0 * (fa + 4.0 * S(0.5 * (a + c)) + S(c)); };
  std::vector<double> F(cells + 1, 0.0), Sn(cells + 1);
  for (int c = 0; c <= cells; ++c) Sn[c] = S(w[c]);
  for (int c = 0; c < cells; ++c) F[c + 1] = F[c] + simpson(w[c], Sn[c], w[c + 1]);
  b.energy = F.back() / n;
  const auto invert = [&](double share) {
    const double target = share * F.back();
    const auto c = static_cast<int>(std::lower_bound(F.begin(), F.end(), target) - F.begin()) - 1;
    if (c < 0) return lo;
    const auto g = [&](double x) { return F[c] + simpson(w[c], Sn[c], x) - target; };
    return brent(g, w[c], w[c + 1], F[c] - target, F[c + 1] - target, 0.0).x;
  };
  b.edge.push_back(lo);
  for (int i = 1; i < n; ++i) b.edge.push_back(invert(static_cast<double>(i) / n));
  b.edge.push_back(hi);
  for (int i = 0; i < n; ++i) b.omega.push_back(invert((i + 0.5) / n));
  return b;
}

void add_problem(std::vector<Problem>& out, const char* where, double v, double lo, double hi, bool open_low = false) {
  if (v >= lo && v <= hi && (!open_low || v > lo)) return;
  out.push_back({where, std::string("must lie within ") + (open_low ? "(" : "[") + message_number(lo) + ", " +
                            message_number(hi) + "] (got " + message_number(v) + ")"});
}

void table_problems(const WaveSettings& s, std::vector<Problem>& out) {
  const auto& w = s.table_omega;
  const auto& d = s.table_density;
  const auto fail = [&](std::string m) { out.push_back({"table", std::move(m)}); };
  if (w.size() != d.size())
    return fail("needs as many densities as frequencies (got " + std::to_string(w.size()) + " and " + std::to_string(d.size()) + ")");
  if (w.size() < 2) return fail("needs at least 2 points (got " + std::to_string(w.size()) + ")");
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!(w[i] > 0.0 && std::isfinite(w[i])) || (i > 0 && !(w[i] > w[i - 1])))
      return fail("frequencies must be finite, > 0 and strictly increasing (got " + message_number(w[i]) + " at point " + std::to_string(i + 1) + ")");
    if (!(d[i] >= 0.0 && std::isfinite(d[i])))
      return fail("densities must be finite and >= 0 (got " + message_number(d[i]) + " at point " + std::to_string(i + 1) + ")");
  }
  if (std::all_of(d.begin(), d.end(), [](double v) { return v == 0.0; })) fail("densities must not all be zero");
}

// g for the checks, which have no gravity of their own (the WaveField default).
const double check_gravity = WaveField{}.gravity;

}  // namespace

double jonswap_density(double omega, double hs, double tp, double gamma) {
  if (!(omega > 0.0)) return 0.0;
  // model.md §8 with α g² chosen so that ∫S dω = Hs²/16: in x = ω/ω_p, S = Hs²/16 x⁻⁵ e^{−1.25 x⁻⁴} γ^r/(ω_p I(γ)).
  const double wp = two_pi / tp, x = omega / wp, x4 = 1.0 / (x * x * x * x);
  const double pm = std::exp(-1.25 * x4);
  if (pm == 0.0) return 0.0;  // far below the peak, where x⁻⁵ could overflow
  const double s = x <= 1.0 ? sigma_below : sigma_above, d = (x - 1.0) / s;
  const double peak = gamma == 1.0 ? 1.0 : std::pow(gamma, std::exp(-0.5 * d * d));
  return hs * hs / 16.0 * x4 / x * pm * peak / (wp * shape_integral(gamma));
}

double spectral_density(const WaveSettings& s, double omega) {
  switch (s.spectrum) {
    case SpectrumKind::jonswap: return jonswap_density(omega, s.height, s.period, s.gamma);
    case SpectrumKind::pierson_moskowitz: return jonswap_density(omega, s.height, s.period, 1.0);
    case SpectrumKind::table: return table_density(s, omega);
    case SpectrumKind::regular: break;
  }
  return 0.0;
}

std::array<double, 2> frequency_range(const WaveSettings& s) {
  // A regular wave has its one frequency whatever the settings' range (which only spectra use).
  if (s.spectrum == SpectrumKind::regular) return {two_pi / s.period, two_pi / s.period};
  if (s.frequency_range) return *s.frequency_range;
  if (s.spectrum == SpectrumKind::table)
    return s.table_omega.empty() ? std::array<double, 2>{0.0, 0.0} : std::array<double, 2>{s.table_omega.front(), s.table_omega.back()};
  const double wp = two_pi / s.period;
  return {0.5 * wp, 4.0 * wp};
}

Spreading spreading(const WaveSettings& s) {
  const int n = std::max(s.directions, 1);
  Spreading out;
  if (n == 1) return {{s.direction}, {1.0}};
  double total = 0.0;
  for (int j = 0; j < n; ++j) {
    const double offset = -0.5 * pi + (j + 0.5) * pi / n;  // inside (−π/2, π/2), so cos > 0
    out.direction.push_back(s.direction + offset);
    out.weight.push_back(std::pow(std::cos(offset), s.spreading_exponent));
    total += out.weight.back();
  }
  for (double& w : out.weight) w /= total;
  return out;
}

double wavenumber(double omega, double depth, double g) {
  const double k_deep = omega * omega / g;
  if (k_deep == 0.0 || !std::isfinite(depth)) return k_deep;
  // Start within a few per cent everywhere (exact in both limits), then Newton on g k tanh(kh) − ω².
  double k = k_deep / std::sqrt(std::tanh(k_deep * depth));
  for (int it = 0; it < 50; ++it) {
    const DepthTerms t = depth_terms(k, depth);
    const double step = (g * k * t.tanh_kh - omega * omega) / (g * (t.tanh_kh + t.kh_sech2));
    k -= step;
    if (std::fabs(step) <= 4.0 * eps * k) break;
  }
  return k;
}

std::optional<double> wavenumber_doppler(double omega, double depth, double g, double u_along) {
  if (u_along == 0.0 || !(omega > 0.0)) return wavenumber(omega, depth, g);
  const double k0 = wavenumber(omega, depth, g);
  // f(k) = σ(k) − (ω − k u): −ω at k = 0 and k0 u at k0 (σ(k0) = ω).
  const auto f = [&](double k) { return intrinsic_frequency(k, depth, g) - (omega - k * u_along); };
  const double f0 = f(k0);
  if (u_along > 0.0) {  // following: f increases, the one root lies in (0, k0)
    if (!(f0 > 0.0)) return k0;  // a current so weak that k0 is the root to round-off
    return brent(f, 0.0, k0, -omega, f0, 0.0).x;
  }
  if (!(f0 < 0.0)) return k0;
  // Opposing: f is concave (the group velocity falls with k), rising while c_g > |u| to its top at
  // c_g = |u|, then falling. The root is the first crossing above k0; none if f stays negative at its top.
  const auto slope = [&](double k) { return group_velocity(k, depth, g) + u_along; };
  double lo = k0, flo = f0;
  if (!(slope(lo) > 0.0)) return std::nullopt;
  for (double hi = 2.0 * k0; std::isfinite(hi); lo = hi, hi *= 2.0) {
    const double fhi = f(hi);
    if (fhi >= 0.0) return brent(f, lo, hi, flo, fhi, 0.0).x;
    const double shi = slope(hi);
    if (!(shi > 0.0)) {  // the top lies in (lo, hi)
      const double top = brent(slope, lo, hi, slope(lo), shi, 0.0).x, ftop = f(top);
      if (ftop < 0.0) return std::nullopt;
      return brent(f, lo, top, flo, ftop, 0.0).x;
    }
    flo = fhi;
  }
  return std::nullopt;
}

std::vector<Problem> wave_problems(const WaveSettings& s, double water_depth, double current_speed) {
  std::vector<Problem> out;
  const bool regular = s.spectrum == SpectrumKind::regular, table = s.spectrum == SpectrumKind::table;
  if (!regular && !table && s.spectrum != SpectrumKind::jonswap && s.spectrum != SpectrumKind::pierson_moskowitz) {
    out.push_back({"spectrum", "is not jonswap, pierson_moskowitz, regular or table"});
    return out;
  }
  if (!table) {  // a table carries its own height and period
    add_problem(out, regular ? "height_m" : "hs_m", s.height, 0.0, 30.0);
    // Below 0.1 s a "wave" is a capillary ripple (and ω = 2π/T overflows as T → 0): no gravity wave.
    add_problem(out, regular ? "period_s" : "tp_s", s.period, 0.1, 100.0);
  }
  if (s.spectrum == SpectrumKind::jonswap) add_problem(out, "gamma", s.gamma, 1.0, 20.0);
  add_problem(out, "directions", s.directions, 1, 360);
  add_problem(out, "spreading_exponent", s.spreading_exponent, 0.0, 1000.0);
  if (!regular) {
    add_problem(out, "frequencies", s.frequencies, 1, 5000);
    if (const auto& r = s.frequency_range; r && !((*r)[0] > 0.0 && (*r)[0] < (*r)[1] && std::isfinite((*r)[1])))
      out.push_back({"frequency_range_rad_s", "must satisfy 0 < low < high (got [" + message_number((*r)[0]) + ", " + message_number((*r)[1]) + "])"});
  }
  if (table) table_problems(s, out);
  if (table && out.empty()) {
    // S is linear between the table's points and zero outside them, so it is positive somewhere in the range
    // if and only if it is at an end of the range or at a table point inside it.
    const auto [lo, hi] = frequency_range(s);
    double most = std::max(spectral_density(s, lo), spectral_density(s, hi));
    for (double w : s.table_omega)
      if (w > lo && w < hi) most = std::max(most, spectral_density(s, w));
    if (!(most > 0.0)) out.push_back({"frequency_range_rad_s", "holds none of the table's energy"});
  }
  // What needs the components' frequencies: only for otherwise valid settings on water of a valid depth.
  if (!out.empty() || !(water_depth > 0.0) || (!table && s.height == 0.0)) return out;
  const double g = check_gravity;
  if (s.doppler && current_speed != 0.0) {
    // Blocking spreads to higher frequencies and stronger opposing currents, so the highest frequency
    // (a jittered one may come as close as it likes to the top edge) on the most opposing direction decides.
    double top = two_pi / s.period;
    Spreading d{{s.direction}, {1.0}};  // a regular wave has its one direction
    if (!regular) {
      const Bins bins = frequency_bins(s, sub_bins(s));
      top = s.frequency_jitter ? bins.edge.back() : bins.omega.back();
      d = spreading(s);
    }
    std::size_t worst = 0;
    for (std::size_t j = 1; j < d.direction.size(); ++j)
      if (std::cos(d.direction[j]) * current_speed < std::cos(d.direction[worst]) * current_speed) worst = j;
    const double u = current_speed * std::cos(d.direction[worst]);
    if (!wavenumber_doppler(top, water_depth, g, u))
      out.push_back({"doppler", "the current (" + message_number(u) + " m/s along waves travelling towards " +
                                    message_number(d.direction[worst] * 180.0 / pi) + " deg) blocks the waves of " + message_number(top) +
                                    " rad/s: " + (regular ? "lengthen period_s" : "narrow frequency_range_rad_s") +
                                    " or turn doppler off"});
  }
  if (regular && out.empty()) {
    const double w = two_pi / s.period;
    const double k = s.doppler ? *wavenumber_doppler(w, water_depth, g, current_speed * std::cos(s.direction)) : wavenumber(w, water_depth, g);
    const double steepness = s.height * k / two_pi;  // H/L
    if (steepness > 1.0 / 7.0)
      out.push_back({"height_m", "is steeper than the breaking limit H/L = 1/7 (H/L = " + message_number(steepness) +
                                     " with L = " + message_number(two_pi / k) + " m)"});
  }
  return out;
}

WaveField make_wave_field(const WaveSettings& s, double water_depth, double current_speed, double gravity, double density) {
  WaveField f;
  f.water_depth = water_depth;
  f.gravity = gravity;
  f.density = density;
  if (s.spectrum != SpectrumKind::table && s.height == 0.0) return f;
  // Without Doppler k follows from ω alone; with it from ω and U cos β (u along the wave).
  const auto component = [&](double amplitude, double omega, double beta, double phase) {
    WaveComponent c;
    c.amplitude = amplitude;
    c.omega = omega;
    c.cos_dir = std::cos(beta);
    c.sin_dir = std::sin(beta);
    c.phase = phase;
    c.k = wavenumber(omega, water_depth, gravity);
    c.sigma = omega;
    if (s.doppler && current_speed != 0.0) {
      const double u = current_speed * c.cos_dir;
      const auto k = wavenumber_doppler(omega, water_depth, gravity, u);
      if (!k) throw std::invalid_argument("make_wave_field: the current blocks waves of " + message_number(omega) + " rad/s (see wave_problems)");
      c.k = *k;
      c.sigma = omega - c.k * u;
    }
    return c;
  };
  if (s.spectrum == SpectrumKind::regular) {
    f.components.push_back(component(0.5 * s.height, two_pi / s.period, s.direction, 0.0));
    return f;
  }
  // model.md §8: no two components share a frequency, or at a fixed point the directions of a bin add into
  // one sinusoid of random amplitude and the record's variance depends on the phases (40 × 10 components
  // gave Hs 1.5–2.5 m for 2 m over an hour, seeds 1–20). So each component has a sub-bin of its own and
  // stands for the whole density there, a bin's components sampling D(β) between them: one component per
  // direction at weight w_j instead would put 92 % of a bin into 2 of its 10 sub-bins (cos^24), and that
  // lumpy point spectrum echoes at the bins' period 2π/Δω.
  const Bins bins = frequency_bins(s, sub_bins(s));
  const Spreading d = spreading(s);
  const std::size_t n = bins.omega.size(), m = d.direction.size();
  std::mt19937_64 rng(s.seed);  // draws in a fixed order, portable across standard libraries (waves.hpp)
  const auto draw = [&] { return static_cast<double>(rng() >> 11) * 0x1p-53; };
  std::vector<double> omega = bins.omega;
  if (s.frequency_jitter) {
    // Each offset uniform in its sub-bin (a guard band instead would leave an echo at 2π/Δω_sub), each step
    // at least half a sub-bin: neighbours stay ≥ Δω_sub/2 apart, so a record of 4π/Δω_sub or longer
    // resolves every pair (record_note).
    constexpr double least_step = 0.5;
    double u = draw();
    for (std::size_t q = 0; q < n; ++q) {
      if (q > 0) {
        u += least_step + (1.0 - least_step) * draw();
        u -= std::floor(u);
      }
      omega[q] = bins.edge[q] + u * (bins.edge[q + 1] - bins.edge[q]);
    }
  }
  std::vector<double> beta(n, s.direction);
  if (m > 1) {
    std::vector<double> cumulative(m + 1, 0.0);
    for (std::size_t j = 0; j < m; ++j) cumulative[j + 1] = cumulative[j] + d.weight[j];
    std::vector<std::size_t> stratum(m);
    for (std::size_t i = 0; i * m < n; ++i) {
      std::iota(stratum.begin(), stratum.end(), std::size_t{0});
      for (std::size_t j = m - 1; j > 0; --j) std::swap(stratum[j], stratum[static_cast<std::size_t>(draw() * static_cast<double>(j + 1))]);
      for (std::size_t q = 0; q < m; ++q) {
        const double v = (static_cast<double>(stratum[q]) + draw()) / static_cast<double>(m) * cumulative[m];
        std::size_t j = 0;
        while (j + 1 < m && cumulative[j + 1] <= v) ++j;  // skips directions of zero weight
        beta[i * m + q] = d.direction[j];
      }
    }
  }
  f.components.reserve(n);
  for (std::size_t q = 0; q < n; ++q) {
    // m0 of the sub-bin: S at its frequency times its width (uniform), or its share (equal energy).
    const double energy = s.spacing == FrequencySpacing::equal_energy
                              ? bins.energy
                              : spectral_density(s, omega[q]) * (bins.edge[q + 1] - bins.edge[q]);
    f.components.push_back(component(std::sqrt(2.0 * energy), omega[q], beta[q], 0.0));
  }
  for (WaveComponent& c : f.components) c.phase = two_pi * draw();
  return f;
}

std::string record_note(const WaveField& f, double duration) {
  std::vector<double> w;
  for (const WaveComponent& c : f.components) w.push_back(c.omega);
  if (w.size() < 2) return {};
  std::sort(w.begin(), w.end());
  double least = w[1] - w[0], most = least;
  for (std::size_t i = 2; i < w.size(); ++i) least = std::min(least, w[i] - w[i - 1]), most = std::max(most, w[i] - w[i - 1]);
  const auto three = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    return std::string(b);
  };
  // Evenly spaced (to round-off): the envelope comes back after 2π/Δω.
  if (least > 0.0 && most - least <= 1e-9 * most && two_pi / least < duration)
    return "the frequencies are evenly spaced " + three(least) + " rad/s apart (frequency_jitter off), so the record repeats every " +
           three(two_pi / least) + " s, within its " + three(duration) + " s (model.md §8); turn frequency_jitter on";
  if (least * duration >= two_pi) return {};
  const std::string why = least > 0.0 ? "two components are " + three(least) + " rad/s apart: they take " + three(two_pi / least) +
                                            " s to beat once, longer than this " + three(duration) + " s record,"
                                      : "two components share a frequency,";
  return why + " so its statistics at a point depend on the phases (model.md §8); record for longer, or use fewer frequencies or " +
         "directions (" + std::to_string(f.components.size()) + " components)";
}

DepthFactors depth_factors(double k, double z, double depth) {
  z = std::min(z, 0.0);  // above the mean surface: the surface's values (no stretching)
  if (!std::isfinite(depth)) {
    const double e = std::exp(k * z);
    return {e, e, e};
  }
  z = std::max(z, -depth);  // below the seabed: the bed's values
  // k = 0 only for ω = 0, where σ = 0: horizontal 0 in place of the 1/(kh) pole so that σ·factor stays 0
  // (not 0·∞); vertical and pressure take their limits (z + h)/h and 1.
  if (k == 0.0) return {0.0, (z + depth) / depth, 1.0};
  // cosh, sinh over sinh or cosh multiplied through by e^{−kh}: the incident e^{kz} and the wave reflected
  // at the bed e^{−k(z+2h)}, with expm1 where they nearly cancel (kh small, or z near the bed).
  const double incident = std::exp(k * z), reflected = std::exp(-k * (z + 2.0 * depth));
  const double one_minus = -std::expm1(-2.0 * k * depth);  // 1 − e^{−2kh}
  return {(incident + reflected) / one_minus, -incident * std::expm1(-2.0 * k * (z + depth)) / one_minus,
          (incident + reflected) / (1.0 + std::exp(-2.0 * k * depth))};
}

WaveKinematics wave_kinematics(const WaveField& f, double x, double y, double z, double t) {
  WaveKinematics out;
  for (const WaveComponent& c : f.components) {
    const double theta = c.omega * t - c.k * (x * c.cos_dir + y * c.sin_dir) + c.phase;
    const double cos_t = std::cos(theta), sin_t = std::sin(theta);
    const DepthFactors d = depth_factors(c.k, z, f.water_depth);
    const double along = c.amplitude * c.sigma * d.horizontal * cos_t;
    out.elevation += c.amplitude * cos_t;
    out.u += along * c.cos_dir;
    out.v += along * c.sin_dir;
    // w = ∂η/∂t + U ∂η/∂x at the surface (the kinematic condition): −A σ sin θ, so −A σ f_v sin θ below.
    out.w -= c.amplitude * c.sigma * d.vertical * sin_t;
    out.dynamic_pressure += c.amplitude * d.pressure * cos_t;
  }
  out.dynamic_pressure *= f.density * f.gravity;
  return out;
}

WaveFlow wave_flow(const WaveField& f, double x, double y, double z, double t) {
  WaveFlow out;
  for (const WaveComponent& c : f.components) {
    const double theta = c.omega * t - c.k * (x * c.cos_dir + y * c.sin_dir) + c.phase;
    const double cos_t = std::cos(theta), sin_t = std::sin(theta);
    const DepthFactors d = depth_factors(c.k, z, f.water_depth);
    const double speed = c.amplitude * c.sigma;
    const double along = speed * d.horizontal * cos_t, along_rate = -speed * c.omega * d.horizontal * sin_t;
    out.u[0] += along * c.cos_dir, out.u[1] += along * c.sin_dir, out.u[2] -= speed * d.vertical * sin_t;
    out.a[0] += along_rate * c.cos_dir, out.a[1] += along_rate * c.sin_dir, out.a[2] -= speed * c.omega * d.vertical * cos_t;
  }
  return out;
}

RealisedSeaState realised_sea_state(const std::vector<double>& elevation, double dt) {
  RealisedSeaState out;
  const std::size_t n = elevation.size();
  if (n < 2 || !(dt > 0.0)) return out;
  double mean = 0.0;
  for (double e : elevation) mean += e;
  mean /= static_cast<double>(n);
  std::vector<double> x(n);
  double variance = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = elevation[i] - mean;
    variance += x[i] * x[i];
  }
  variance /= static_cast<double>(n);
  out.hs = 4.0 * std::sqrt(variance);
  if (variance == 0.0) return out;

  // The periodogram by direct DFT at the Fourier frequencies m Δω up to min(Nyquist, 10 rad/s). A record
  // with more than max_bins of them there is cut into segments of one length whose periodograms are
  // averaged (Welch, rectangular window, no overlap; the samples after the last whole segment are unused),
  // so the cost stays N × max_bins and the average steadies the estimate.
  constexpr std::size_t max_bins = 512;
  constexpr int half_band = 2;  // band average over 5 neighbouring frequencies
  const double top = std::min(pi / dt, 10.0);
  std::size_t len = n;
  if (top * static_cast<double>(n) * dt / two_pi > max_bins)
    len = std::min(n, static_cast<std::size_t>(std::ceil(two_pi * max_bins / (top * dt))));
  const double dw = two_pi / (static_cast<double>(len) * dt);
  const auto bins = static_cast<std::size_t>(top / dw);  // ≤ len/2
  if (bins < 1) return out;
  std::vector<double> cos_q(len), sin_q(len);  // e^{−2πi q/len}: the DFT's phasors, exact for every m
  for (std::size_t q = 0; q < len; ++q) {
    cos_q[q] = std::cos(two_pi * static_cast<double>(q) / static_cast<double>(len));
    sin_q[q] = std::sin(two_pi * static_cast<double>(q) / static_cast<double>(len));
  }
  std::vector<double> power(bins + 1, 0.0);
  for (std::size_t start = 0; start + len <= n; start += len)
    for (std::size_t m = 1; m <= bins; ++m) {
      double re = 0.0, im = 0.0;
      for (std::size_t j = 0, q = 0; j < len; ++j) {
        re += x[start + j] * cos_q[q];
        im -= x[start + j] * sin_q[q];
        q += m;
        if (q >= len) q -= len;
      }
      power[m] += re * re + im * im;
    }
  std::vector<double> band(bins + 1, 0.0);
  std::size_t peak = 1;
  for (std::size_t m = 1; m <= bins; ++m) {
    const std::size_t a = m > static_cast<std::size_t>(half_band) ? m - half_band : 1, b = std::min(bins, m + half_band);
    for (std::size_t i = a; i <= b; ++i) band[m] += power[i];
    band[m] /= static_cast<double>(b - a + 1);
    if (band[m] > band[peak]) peak = m;
  }
  // Between grid frequencies: the top of the parabola through the peak and its neighbours.
  double offset = 0.0;
  if (peak > 1 && peak < bins) {
    const double lo = band[peak - 1], mid = band[peak], hi = band[peak + 1], curvature = lo - 2.0 * mid + hi;
    if (curvature < 0.0) offset = std::clamp(0.5 * (lo - hi) / curvature, -0.5, 0.5);
  }
  out.tp = two_pi / ((static_cast<double>(peak) + offset) * dw);
  return out;
}

}  // namespace hydrobem
