#pragma once
// Harmonic tidal currents (model.md §11): constituents as a harmonic analysis (UTide, t_tide) gives them,
// each a current ellipse turning at its own speed, plus a residual (mean) current.
#include <complex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hydrobem {

struct Constituent {
  std::string name;
  double speed = 0.0;        // ω (rad/s)
  double major = 0.0;        // semi-major axis a (m/s, ≥ 0)
  double minor = 0.0;        // semi-minor axis b (m/s, |b| ≤ a; + counter-clockwise)
  double inclination = 0.0;  // θ, the major axis counter-clockwise from east (rad)
  double phase = 0.0;        // g (rad): the current is a along θ when ω t = g
};

struct TidalCurrent {
  std::vector<Constituent> constituents;
  std::complex<double> residual = 0.0;  // the mean current u + i v (m/s)
};

// The speed (°/h) of a constituent a harmonic analysis names (M2, S2, N2, K2, K1, O1, P1, M4, MS4 and 2N2, MU2,
// NU2, L2, T2, Q1, J1, OO1, M3, MN4, M6, 2MS6, MSf, Mm, Ssa; in any case, as UTide prints MSF); none for others.
std::optional<double> standard_speed_deg_per_h(std::string_view name);

// u + i v (east, north; m/s) at t seconds from the phases' origin:
// Σ_k [½(a_k + b_k) e^{i(θ_k − g_k)} e^{iω_k t} + ½(a_k − b_k) e^{i(θ_k + g_k)} e^{−iω_k t}] + residual.
std::complex<double> tidal_velocity(const TidalCurrent& c, double t);

// The principal axis (rad, counter-clockwise from east): the major axis of the constituent with the largest
// one (the first of equals); the residual's direction without constituents, 0 in still water. Flood is the
// flow along it (u cos θ + v sin θ ≥ 0), ebb against it.
double principal_axis(const TidalCurrent& c);

// Flood: the flow along the axis θ (rad), u cos θ + v sin θ ≥ 0; else ebb.
inline bool is_flood(std::complex<double> w, double axis) { return (w * std::polar(1.0, -axis)).real() >= 0.0; }

// The speeds (m/s) of a record at t = 0, step, …, up to the duration, split into flood and ebb about the axis
// (rad): each sample an equal share of the record's time.
struct TideRecord {
  std::vector<double> flood, ebb;
  std::size_t samples() const { return flood.size() + ebb.size(); }
};
TideRecord tide_record(const TidalCurrent& c, double duration, double step, double axis);

}  // namespace hydrobem
