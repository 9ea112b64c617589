#pragma once
// A quantity prescribed in time (model.md §8 "time history"): a constant, or a table of (t, value) held
// between points (step) or interpolated linearly, clamped outside the table.
#include <cstddef>
#include <vector>

#include "hydrobem/core/interp.hpp"

namespace hydrobem {

enum class Interpolation { step, linear };

struct Schedule {
  std::vector<double> time;   // s, strictly increasing; empty: the constant value.front()
  std::vector<double> value;  // SI (rad for angles)
  Interpolation interpolation = Interpolation::step;

  static Schedule constant(double v) { return {{}, {v}, Interpolation::step}; }
  bool is_constant() const { return time.empty(); }

  // The value at t; a step table takes the new value from its time on (t ≥ time[k]).
  double at(double t) const {
    if (time.empty()) return value.front();
    if (t <= time.front()) return value.front();
    if (t >= time.back()) return value.back();
    const Segment s = locate(time, t);
    if (interpolation == Interpolation::linear) return value[s.i] + s.t * (value[s.i + 1] - value[s.i]);
    return s.t >= 1.0 ? value[s.i + 1] : value[s.i];
  }
};

}  // namespace hydrobem
