#pragma once
// What a run's summary reports (issue 7): channel statistics over a window, and for every step in a
// schedule (and a start-up from a zero wake) the response against the new steady value.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "hydrobem/unsteady/channels.hpp"

namespace hydrobem {

struct ChannelStats {
  double mean = std::nan(""), std = std::nan(""), min = std::nan(""), max = std::nan("");
  long samples = 0;
};

// Streaming mean, standard deviation (population), min and max over t0 ≤ t ≤ t1 (Welford), constant
// memory; NaN samples (unavailable values) are skipped.
class WindowStats {
 public:
  WindowStats(double t0, double t1) : t0_(t0), t1_(t1) {}
  void add(double t, double y);
  ChannelStats stats() const;

 private:
  double t0_, t1_;
  long n_ = 0;
  double mean_ = 0.0, m2_ = 0.0, min_ = INFINITY, max_ = -INFINITY;
};

// The response of one channel to an event at t_event, until t_end (exclusive, the next event; the run's
// last sample included when t_end is its end), against the steady value `target`.
struct Response {
  double target = std::nan("");       // the new steady value
  double before = std::nan("");       // the last value before the event (the first sample for a start-up)
  double value_after = std::nan("");  // the first sample at or after the event
  double settle_5 = std::nan("");     // s after the event until it stays within 5 % of target; NaN: never
  double settle_1 = std::nan("");     // the same within 1 %
  double overshoot = std::nan("");    // largest excursion beyond target in the direction of the change (≥ 0)
  double overshoot_fraction = std::nan("");  // overshoot / |target − before|
};

class ResponseTracker {
 public:
  ResponseTracker(double t_event, double t_end, bool include_end, double target);
  void add(double t, double y);
  Response result() const;

 private:
  double t_event_, t_end_;
  bool include_end_;
  Response r_;
  double peak_hi_ = -INFINITY, peak_lo_ = INFINITY;
  double last_out_5_ = std::nan(""), last_out_1_ = std::nan("");  // last sample time outside each band
  double after_out_5_ = std::nan(""), after_out_1_ = std::nan("");  // the first sample time after it
  bool out_5_ = false, out_1_ = false, seen_ = false;
};

// A change in the schedules at one time, with the steady solution at the new conditions.
struct ScheduleChange {
  std::string schedule;  // rotor_speed, pitch, current_speed, yaw, tilt
  double before = 0.0, after = 0.0;  // SI
};
struct EventSummary {
  double time = 0.0;
  std::vector<ScheduleChange> changes;  // empty for the start-up
  double steady_omega = std::nan("");   // rad/s: the schedule's, or the free rotor's equilibrium
  bool steady_converged = true;
  Response power, thrust, rpm;  // rpm in rad/s, tracked for a free rotor only
};

struct SimulationSummary {
  double window_t0 = 0.0, window_t1 = 0.0;
  std::array<ChannelStats, channel_count> channels;  // in each column's unit (ChannelInfo::unit)
  std::vector<EventSummary> events;
  bool has_start_up = false;
  EventSummary start_up;  // from a zero wake only
  long steps = 0;
  double wall_time_s = 0.0;
  long unconverged_solves = 0;
};

}  // namespace hydrobem
