#include "hydrobem/inflow/tide.hpp"

#include <cctype>
#include <cmath>
#include <utility>

namespace hydrobem {

namespace {

// Schureman's speeds (°/h), the combinations of the lunar day τ, the Moon's and Sun's mean longitudes s and
// h and the lunar perigee p that Doodson's numbers give (tested against them).
constexpr std::pair<std::string_view, double> standard_speeds[] = {
    {"M2", 28.9841042},  {"S2", 30.0},          {"N2", 28.4397295},   {"K2", 30.0821373},  {"K1", 15.0410686},
    {"O1", 13.9430356},  {"P1", 14.9589314},    {"M4", 57.9682084},   {"MS4", 58.9841042}, {"2N2", 27.8953548},
    {"MU2", 27.9682084}, {"NU2", 28.5125831},   {"L2", 29.5284789},   {"T2", 29.9589333},  {"Q1", 13.3986609},
    {"J1", 15.5854433},  {"OO1", 16.1391017},   {"M3", 43.4761563},   {"MN4", 57.4238337}, {"M6", 86.9523127},
    {"2MS6", 87.9682084}, {"MSF", 1.0158958},   {"MM", 0.5443747},    {"SSA", 0.0821373},
};

bool same_name(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(a[i])) != std::toupper(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

}  // namespace

std::optional<double> standard_speed_deg_per_h(std::string_view name) {
  for (const auto& [n, speed] : standard_speeds)
    if (same_name(n, name)) return speed;
  return std::nullopt;
}

std::complex<double> tidal_velocity(const TidalCurrent& c, double t) {
  std::complex<double> w = c.residual;
  for (const Constituent& k : c.constituents) {
    const double wt = k.speed * t;
    w += 0.5 * (k.major + k.minor) * std::polar(1.0, k.inclination - k.phase + wt) +
         0.5 * (k.major - k.minor) * std::polar(1.0, k.inclination + k.phase - wt);
  }
  return w;
}

double principal_axis(const TidalCurrent& c) {
  const Constituent* largest = nullptr;
  for (const Constituent& k : c.constituents)
    if (!largest || k.major > largest->major) largest = &k;
  if (largest) return largest->inclination;
  return std::abs(c.residual) > 0.0 ? std::arg(c.residual) : 0.0;
}

TideRecord tide_record(const TidalCurrent& c, double duration, double step, double axis) {
  TideRecord r;
  const auto steps = static_cast<long>(std::floor(duration / step + 1e-9));
  for (long i = 0; i <= steps; ++i) {
    const std::complex<double> w = tidal_velocity(c, static_cast<double>(i) * step);
    (is_flood(w, axis) ? r.flood : r.ebb).push_back(std::abs(w));
  }
  return r;
}

}  // namespace hydrobem
