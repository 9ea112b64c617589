#pragma once
// The study's variables as one vector u in [0, 1]^n, each scaled to its bounds (so NLopt's steps, its
// tolerances and the finite-difference step mean the same for a chord in metres and a twist in radians),
// and the rotor and operating point a u describes (model.md §9).
#include <optional>
#include <string>
#include <vector>

#include "hydrobem/geometry/rotor.hpp"
#include "hydrobem/optimize/study.hpp"

namespace hydrobem {

struct VariableLayout {
  std::size_t chord_begin = 0, chord_count = 0, twist_begin = 0, twist_count = 0;
  std::optional<std::size_t> pitch, speed;  // index of pitch and of tsr / rpm
  bool speed_is_omega = false;              // the rpm variable instead of tsr
  std::vector<double> lower, upper;         // SI (m, rad, rad/s; λ)
  std::vector<std::string> names;           // history columns: chord_m@0.1, twist_deg@0.3, pitch_deg, tsr | rpm
  std::size_t size() const { return lower.size(); }
};
VariableLayout variable_layout(const Study& s);

// A design: chord and twist of every analysis element, and the operating TSR and pitch.
struct DesignPoint {
  Rotor rotor;
  double tsr = 0.0;    // at the operating speed
  double pitch = 0.0;  // rad
  // The chord control values the rotor was last rebuilt for (Parametrization::apply): a design that
  // changes only twist, pitch or TSR keeps its elements' polars.
  std::vector<double> built_for_chords;
};

class Parametrization {
 public:
  Parametrization(const Study& s, Rotor start);
  const VariableLayout& layout() const { return layout_; }
  // The start blade's own values (chord and twist at the control points, the operating TSR and pitch),
  // clamped into the bounds.
  std::vector<double> start() const;
  DesignPoint apply(const std::vector<double>& u) const;
  // The same into `d`, whose rotor is a copy of the start's. The rotor is rebuilt from blade(u), as the
  // commands build it from best.json, always when the elements lie between stations, and when the chord
  // changes and the polars depend on it (a rotational correction with each element's c/r, a 360° extension
  // with AR = R/c(0.75R), model.md §2). Otherwise the elements' chord and twist are set in place, which is
  // the same rotor without copying the elements' polars again.
  void apply(const std::vector<double>& u, DesignPoint& d) const;
  // The study's blade with chord and twist of u at its stations (twist without the pitch): best.json.
  Blade blade(const std::vector<double>& u) const;
  // Physical values (history units: m, deg, deg, λ or rpm).
  std::vector<double> reported(const std::vector<double>& u) const;
  // The chord control point at which the start's chord peaks: outboard of it the chord may not grow.
  std::size_t chord_peak() const { return chord_peak_; }

 private:
  double value(const std::vector<double>& u, std::size_t k) const {
    return layout_.lower[k] + u[k] * (layout_.upper[k] - layout_.lower[k]);
  }
  std::vector<double> chord_values(const std::vector<double>& u) const;
  std::vector<double> twist_values(const std::vector<double>& u) const;

  const Study& study_;
  Rotor start_;
  VariableLayout layout_;
  std::size_t chord_peak_ = 0;
  bool between_stations_ = false;     // interpolated elements, with chord or twist variables
  bool polars_follow_chord_ = false;  // chord variables, and polars that depend on the chord
};

}  // namespace hydrobem
