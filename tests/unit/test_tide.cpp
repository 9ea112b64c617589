// Harmonic tidal currents (model.md §11; issue 20 §1) against independent references: the standard speeds
// against Doodson's combinations of the astronomical rates, one constituent's ellipse traced exactly, and two
// constituents beating at their difference frequency (M2 + S2: springs and neaps every 14.765 days).
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <vector>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/inflow/tide.hpp"

using namespace hydrobem;

namespace {

constexpr double hour = 3600.0;

Constituent constituent(const char* name, double major, double minor, double inclination_deg, double phase_deg) {
  return {name, *standard_speed_deg_per_h(name) * deg / hour, major, minor, inclination_deg * deg, phase_deg * deg};
}

}  // namespace

TEST_CASE("tide: the standard speeds are Doodson's combinations of the lunar day and the mean longitudes", "[tide]") {
  // Rates (°/h) of the Moon's mean longitude s, the Sun's h, the lunar perigee p and the solar perigee p1;
  // the lunar day τ = 15 − s + h (Schureman 1958, table 1).
  const double s = 0.5490165, h = 0.0410686, p = 0.0046418, p1 = 0.0000020, tau = 15.0 - s + h;
  const struct {
    const char* name;
    double speed;
  } expected[] = {
      {"M2", 2 * tau},         {"S2", 30.0},                  {"N2", 2 * tau - s + p},      {"K2", 2 * tau + 2 * s},
      {"K1", tau + s},         {"O1", tau - s},               {"P1", tau + s - 2 * h},      {"Q1", tau - 2 * s + p},
      {"M4", 4 * tau},         {"MS4", 2 * tau + 30.0},       {"2N2", 2 * tau - 2 * s + 2 * p}, {"MU2", 2 * tau - 2 * s + 2 * h},
      {"NU2", 2 * tau - s + 2 * h - p}, {"L2", 2 * tau + s - p}, {"T2", 2 * tau + 2 * s - 3 * h + p1}, {"J1", tau + 2 * s - p},
      {"OO1", tau + 3 * s},    {"M3", 3 * tau},               {"MN4", 4 * tau - s + p},     {"M6", 6 * tau},
      {"2MS6", 4 * tau + 30.0}, {"MSf", 30.0 - 2 * tau},      {"Mm", s - p},                {"Ssa", 2 * h},
  };
  for (const auto& e : expected) {
    INFO(e.name);
    const auto speed = standard_speed_deg_per_h(e.name);
    REQUIRE(speed);
    CHECK(*speed == Approx(e.speed).margin(2e-7));  // the table's 7 decimals
  }
  CHECK(standard_speed_deg_per_h("msf") == standard_speed_deg_per_h("MSF"));  // as UTide prints it
  CHECK_FALSE(standard_speed_deg_per_h("X9"));
  CHECK_FALSE(standard_speed_deg_per_h("residual"));
}

TEST_CASE("tide: one constituent traces its ellipse: a along the inclination at the phase, b a quarter period later", "[tide]") {
  for (const double minor : {0.3, -0.3, 0.0}) {
    TidalCurrent tide;
    tide.constituents.push_back(constituent("M2", 2.0, minor, 35.0, 70.0));
    const Constituent& m2 = tide.constituents[0];
    const double period = 2.0 * pi / m2.speed;
    // ω t = g: the current is a along θ; a quarter period later b along θ + 90°.
    const double t0 = m2.phase / m2.speed;
    const std::complex<double> at_major = tidal_velocity(tide, t0), at_minor = tidal_velocity(tide, t0 + 0.25 * period);
    CHECK(std::abs(at_major - std::polar(2.0, 35.0 * deg)) < 1e-13);
    CHECK(std::abs(at_minor - std::polar(minor, 125.0 * deg)) < 1e-13);
    // Over a period the speed stays within [|b|, a] and the ellipse's equation holds in its own axes.
    double turning = 0.0;
    for (int k = 0; k < 1000; ++k) {
      const double t = period * k / 1000.0;
      const std::complex<double> w = tidal_velocity(tide, t) * std::polar(1.0, -35.0 * deg);
      CHECK(std::abs(w) <= 2.0 + 1e-12);
      CHECK(std::abs(w) >= std::fabs(minor) - 1e-12);
      if (minor != 0.0) CHECK(std::pow(w.real() / 2.0, 2) + std::pow(w.imag() / minor, 2) == Approx(1.0).epsilon(1e-12));
      const std::complex<double> next = tidal_velocity(tide, t + 1.0) * std::polar(1.0, -35.0 * deg);
      turning += w.real() * next.imag() - w.imag() * next.real();  // + when it turns counter-clockwise
    }
    if (minor > 0.0) CHECK(turning > 0.0);
    if (minor < 0.0) CHECK(turning < 0.0);
    CHECK(std::abs(tidal_velocity(tide, t0 + period) - at_major) < 1e-12);  // periodic
  }
}

TEST_CASE("tide: M2 and S2 beat at the spring-neap period, 360 / (30 - 28.9841042) h = 14.765 days", "[tide]") {
  TidalCurrent tide;
  tide.constituents.push_back(constituent("M2", 2.0, 0.0, 10.0, 40.0));
  tide.constituents.push_back(constituent("S2", 0.6, 0.0, 10.0, 100.0));
  tide.residual = std::polar(0.05, 10.0 * deg);
  // The peak speed of each half-cycle (the runs between reversals along the axis), sampled every minute
  // over 120 days.
  std::vector<double> peak_time, peak_speed;
  double best = 0.0, best_t = 0.0;
  bool flood = true;
  for (double t = 0.0; t < 120.0 * 86400.0; t += 60.0) {
    const std::complex<double> w = tidal_velocity(tide, t);
    const bool now = (w * std::polar(1.0, -10.0 * deg)).real() >= 0.0;
    if (now != flood) {
      peak_time.push_back(best_t), peak_speed.push_back(best);
      best = 0.0, flood = now;
    }
    if (std::abs(w) > best) best = std::abs(w), best_t = t;
  }
  // Springs: the half-cycle peaks larger than both neighbours' within a week; their spacing and sizes.
  std::vector<double> springs;
  for (std::size_t k = 14; k + 14 < peak_speed.size(); ++k) {
    bool largest = true;
    for (std::size_t j = k - 14; j <= k + 14; ++j) largest = largest && peak_speed[j] <= peak_speed[k];
    if (largest) springs.push_back(peak_time[k]);
  }
  REQUIRE(springs.size() >= 6);
  const double expected = 360.0 / (30.0 - 28.9841042) * hour;
  const double spacing = (springs.back() - springs.front()) / static_cast<double>(springs.size() - 1);
  INFO("springs every " << spacing / 86400.0 << " days over " << springs.size());
  CHECK(spacing == Approx(expected).epsilon(2e-3));  // a half-cycle's peak falls within 6.2 h of the envelope's
  double top = 0.0, bottom = 1e9;
  for (std::size_t k = 1; k + 1 < peak_speed.size(); ++k) top = std::max(top, peak_speed[k]), bottom = std::min(bottom, peak_speed[k]);
  CHECK(top == Approx(2.0 + 0.6 + 0.05).epsilon(1e-3));  // flood springs: a_M2 + a_S2 + the residual
  CHECK(bottom == Approx(2.0 - 0.6 - 0.05).epsilon(1e-3));  // ebb neaps
}

TEST_CASE("tide: the principal axis is the largest constituent's major axis", "[tide]") {
  TidalCurrent tide;
  CHECK(principal_axis(tide) == 0.0);
  tide.residual = std::polar(0.2, 1.0);
  CHECK(principal_axis(tide) == Approx(1.0).epsilon(1e-15));
  tide.constituents.push_back(constituent("S2", 0.5, 0.0, 80.0, 0.0));
  tide.constituents.push_back(constituent("M2", 1.5, 0.1, -20.0, 0.0));
  CHECK(principal_axis(tide) == Approx(-20.0 * deg).epsilon(1e-15));
}
