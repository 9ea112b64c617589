#include "hydrobem/optimize/parametrization.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/interp.hpp"
#include "hydrobem/core/pchip.hpp"
#include "hydrobem/polar/viterna.hpp"

namespace hydrobem {

namespace {

std::string at(const char* what, double x) {
  std::ostringstream o;
  o << what << '@' << x;
  return o.str();
}

// The blade's station values of one quantity, linear in r between stations (as the elements are built).
double station_value(const Blade& b, double r, double Station::*field) {
  std::vector<double> rs, vs;
  for (const auto& st : b.stations) rs.push_back(st.r), vs.push_back(st.*field);
  return interp_linear(rs, vs, r);
}

}  // namespace

VariableLayout variable_layout(const Study& s) {
  VariableLayout l;
  const Variables& v = s.variables;
  const auto add = [&](double lo, double hi, std::string name) {
    l.lower.push_back(lo);
    l.upper.push_back(hi);
    l.names.push_back(std::move(name));
  };
  l.chord_begin = l.size();
  if (v.chord)
    for (double x : v.chord->r_over_R) add(v.chord->lower, v.chord->upper, at("chord_m", x));
  l.chord_count = l.size() - l.chord_begin;
  l.twist_begin = l.size();
  if (v.twist)
    for (double x : v.twist->r_over_R) add(v.twist->lower, v.twist->upper, at("twist_deg", x));
  l.twist_count = l.size() - l.twist_begin;
  if (v.pitch) {
    l.pitch = l.size();
    add(v.pitch->lower, v.pitch->upper, "pitch_deg");
  }
  if (v.tsr || v.omega) {
    l.speed = l.size();
    l.speed_is_omega = v.omega.has_value();
    const Interval& i = v.tsr ? *v.tsr : *v.omega;
    add(i.lower, i.upper, l.speed_is_omega ? "rpm" : "tsr");
  }
  return l;
}

Parametrization::Parametrization(const Study& s, Rotor start) : study_(s), start_(std::move(start)), layout_(variable_layout(s)) {
  const std::vector<double> u = this->start();
  for (std::size_t k = 1; k < layout_.chord_count; ++k)
    if (u[layout_.chord_begin + k] > u[layout_.chord_begin + chord_peak_]) chord_peak_ = k;
  const Blade& b = s.blade;
  bool extended = false;  // some table gets its 360° extension when the rotor is built
  for (const auto& p : b.airfoils)
    for (const auto& t : p.tables) extended = extended || !covers_360(t);
  between_stations_ = b.elements.interpolated() && (layout_.chord_count || layout_.twist_count);
  polars_follow_chord_ = layout_.chord_count && (b.rotational_correction != RotationalCorrection::none || extended);
}

std::vector<double> Parametrization::start() const {
  const VariableLayout& l = layout_;
  std::vector<double> phys(l.size());
  const Blade& b = study_.blade;
  const double R = b.tip_radius;
  for (std::size_t k = 0; k < l.chord_count; ++k)
    phys[l.chord_begin + k] = station_value(b, study_.variables.chord->r_over_R[k] * R, &Station::chord);
  for (std::size_t k = 0; k < l.twist_count; ++k)
    phys[l.twist_begin + k] = station_value(b, study_.variables.twist->r_over_R[k] * R, &Station::twist);
  if (l.pitch) phys[*l.pitch] = study_.operating.pitch;
  if (l.speed) {
    const Operating& o = study_.operating;
    const double disc = start_.disc_radius();
    const double omega = o.omega ? *o.omega : *o.tsr * o.speed / disc;
    phys[*l.speed] = l.speed_is_omega ? omega : omega * disc / o.speed;
  }
  std::vector<double> u(l.size());
  for (std::size_t k = 0; k < l.size(); ++k)
    u[k] = std::clamp((phys[k] - l.lower[k]) / (l.upper[k] - l.lower[k]), 0.0, 1.0);
  return u;
}

std::vector<double> Parametrization::chord_values(const std::vector<double>& u) const {
  std::vector<double> v;
  for (std::size_t k = 0; k < layout_.chord_count; ++k) v.push_back(value(u, layout_.chord_begin + k));
  return v;
}

std::vector<double> Parametrization::twist_values(const std::vector<double>& u) const {
  std::vector<double> v;
  for (std::size_t k = 0; k < layout_.twist_count; ++k) v.push_back(value(u, layout_.twist_begin + k));
  return v;
}

DesignPoint Parametrization::apply(const std::vector<double>& u) const {
  DesignPoint d{start_, 0.0, 0.0, {}};
  apply(u, d);
  return d;
}

void Parametrization::apply(const std::vector<double>& u, DesignPoint& d) const {
  d.pitch = study_.operating.pitch;
  const double R = start_.tip_radius;
  const bool rebuild = between_stations_ || (polars_follow_chord_ && d.built_for_chords != chord_values(u));
  if (rebuild) {
    d.rotor = make_rotor(blade(u));
    d.built_for_chords = chord_values(u);
  } else {
    if (layout_.chord_count) {
      const Pchip chord(study_.variables.chord->r_over_R, chord_values(u));
      for (auto& e : d.rotor.elements) e.chord = chord(e.r / R);
    }
    if (layout_.twist_count) {
      const Pchip twist(study_.variables.twist->r_over_R, twist_values(u));
      for (auto& e : d.rotor.elements) e.twist = twist(e.r / R);
    }
  }
  if (layout_.pitch) d.pitch = value(u, *layout_.pitch);
  const Operating& o = study_.operating;
  const double disc = start_.disc_radius();
  d.tsr = o.omega ? *o.omega * disc / o.speed : o.tsr.value_or(0.0);
  if (layout_.speed) {
    const double x = value(u, *layout_.speed);
    d.tsr = layout_.speed_is_omega ? x * disc / o.speed : x;
  }
}

Blade Parametrization::blade(const std::vector<double>& u) const {
  Blade b = study_.blade;
  const double R = b.tip_radius;
  if (layout_.chord_count) {
    const Pchip chord(study_.variables.chord->r_over_R, chord_values(u));
    for (auto& st : b.stations) st.chord = chord(st.r / R);
  }
  if (layout_.twist_count) {
    const Pchip twist(study_.variables.twist->r_over_R, twist_values(u));
    for (auto& st : b.stations) st.twist = twist(st.r / R);
  }
  return b;
}

std::vector<double> Parametrization::reported(const std::vector<double>& u) const {
  std::vector<double> v(layout_.size());
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = value(u, k);
  for (std::size_t k = 0; k < layout_.twist_count; ++k) v[layout_.twist_begin + k] /= deg;
  if (layout_.pitch) v[*layout_.pitch] /= deg;
  if (layout_.speed && layout_.speed_is_omega) v[*layout_.speed] /= 2.0 * pi / 60.0;
  return v;
}

}  // namespace hydrobem
