#include "hydrobem/unsteady/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "hydrobem/core/brent.hpp"
#include "hydrobem/unsteady/simulation.hpp"

namespace hydrobem {

long step_count(const TimeSettings& t) { return std::lround(t.duration / t.step); }

double step_time(long n, double step) {
  // n·Δt, snapped to the nearest nanosecond when that is within rounding (0.01 × 2890 is 28.900000000000002).
  const double t = static_cast<double>(n) * step, snapped = std::round(t * 1e9) / 1e9;
  return std::fabs(snapped - t) <= 1e-12 * std::max(t, 1.0) ? snapped : t;
}

RotorPerformance steady_at(const SimulationCase& c, double t, double omega) {
  const Inputs in = inputs_at(c, t);
  BemOptions o = c.options;
  o.azimuths = c.azimuths;
  return solve(c.rotor, c.env, OperatingPoint{in.speed, omega, in.pitch, in.yaw, in.tilt}, o);
}

double free_rotor_equilibrium(const SimulationCase& c, double t) {
  if (!c.rotor_dof) return std::nan("");
  const Generator& g = c.rotor_dof->generator;
  const double per_tsr = c.current_speed.at(t) / c.rotor.disc_radius();
  return first_torque_balance([&](double omega) { return steady_at(c, t, omega).torque - g.torque_at(omega); }, per_tsr, 1e-10);
}

std::vector<EventSummary> schedule_events(const SimulationCase& c) {
  const double end = step_time(step_count(c.time), c.time.step);
  struct Named {
    const char* name;
    const Schedule* s;
  };
  std::vector<Named> schedules{{"pitch", &c.pitch}, {"current_speed", &c.current_speed}, {"yaw", &c.yaw}, {"tilt", &c.tilt}};
  if (!c.rotor_dof) schedules.insert(schedules.begin(), Named{"rotor_speed", &c.rotor_speed});
  std::vector<EventSummary> events;
  for (const auto& [name, s] : schedules)
    for (std::size_t k = 1; k < s->time.size(); ++k) {
      const double t = s->time[k];
      if (t <= 0.0 || t >= end || s->value[k] == s->value[k - 1]) continue;
      auto it = std::find_if(events.begin(), events.end(), [&](const EventSummary& e) { return e.time == t; });
      if (it == events.end()) {
        events.push_back({});
        it = events.end() - 1;
        it->time = t;
      }
      // Before: the value just before t (a ramp's start value for a linear table).
      const double before = s->interpolation == Interpolation::step ? s->value[k - 1] : s->at(s->time[k - 1]);
      it->changes.push_back({name, before, s->value[k]});
    }
  std::sort(events.begin(), events.end(), [](const EventSummary& a, const EventSummary& b) { return a.time < b.time; });
  return events;
}

namespace {

// The steady targets of an event at time t: power and thrust at the new conditions (the driver's steady state
// when it has one: a moored body's equilibrium, model.md §10).
void set_targets(const SimulationCase& c, EventSummary& e, std::vector<ResponseTracker>& trackers, double t_end,
                 bool include_end, InputsDriver* driver) {
  double power = std::nan(""), thrust = std::nan("");
  if (driver && driver->steady(c, e.time, e.steady_omega, power, thrust, e.steady_converged)) {
    if (!e.steady_converged) power = thrust = std::nan("");
  } else {
    e.steady_omega = c.rotor_dof ? free_rotor_equilibrium(c, e.time) : c.rotor_speed.at(e.time);
    if (!std::isnan(e.steady_omega)) {
      const RotorPerformance p = steady_at(c, e.time, e.steady_omega);
      e.steady_converged = p.converged();
      power = p.power, thrust = p.thrust;
    } else {
      e.steady_converged = false;
    }
  }
  trackers.emplace_back(e.time, t_end, include_end, power);
  trackers.emplace_back(e.time, t_end, include_end, thrust);
  trackers.emplace_back(e.time, t_end, include_end, c.rotor_dof ? e.steady_omega : std::nan(""));
}

}  // namespace

SimulationSummary simulate(const SimulationCase& c, const RunHooks& hooks, InputsDriver* driver) {
  const auto wall0 = std::chrono::steady_clock::now();
  const long steps = step_count(c.time);
  const double dt = c.time.step, end = step_time(steps, dt);

  SimulationSummary sum;
  sum.steps = steps;
  sum.window_t0 = c.summary_window ? (*c.summary_window)[0] : 0.75 * end;
  sum.window_t1 = c.summary_window ? (*c.summary_window)[1] : end;
  std::vector<WindowStats> stats(channel_count, WindowStats(sum.window_t0, sum.window_t1));

  // Events and their trackers (power, thrust, rpm per event), the start-up first when there is one.
  sum.events = schedule_events(c);
  std::vector<ResponseTracker> trackers;
  sum.has_start_up = c.initial_wake == InitialWake::zero;
  if (sum.has_start_up) {
    const double t_end = sum.events.empty() ? end : sum.events.front().time;
    set_targets(c, sum.start_up, trackers, t_end, sum.events.empty(), driver);
  }
  for (std::size_t k = 0; k < sum.events.size(); ++k) {
    const bool last = k + 1 == sum.events.size();
    set_targets(c, sum.events[k], trackers, last ? end : sum.events[k + 1].time, last, driver);
  }

  const Parameters p = make_parameters(c);
  Workspace ws = make_workspace(p);
  Inputs in = driver ? driver->start(c) : inputs_at(c, 0.0);
  State s = initial_state(p, in, ws);
  const auto record = [&](long n, const Outputs& o) {
    for (std::size_t ch = 0; ch < channel_count; ++ch) stats[ch].add(s.time, o.value[ch] / channel_info(ch).unit);
    for (std::size_t k = 0; k < trackers.size(); k += 3) {
      trackers[k].add(s.time, o[Channel::power]);
      trackers[k + 1].add(s.time, o[Channel::thrust]);
      trackers[k + 2].add(s.time, o[Channel::rpm]);
    }
    if (hooks.step) hooks.step(o);
    if (hooks.row && n % c.time.output_every == 0) hooks.row(o);
  };
  Outputs out = outputs(p, in, s, ws);
  record(0, out);
  const std::function<void()> beside = driver ? driver->beside() : std::function<void()>{};
  for (long n = 1; n <= steps; ++n) {
    const double t = step_time(n, dt);
    const Inputs next = driver ? driver->next(c, in, out, t) : inputs_at(c, t);
    out = step(p, in, out, next, s, ws, beside);
    in = next;
    record(n, out);
    if (hooks.progress && (n % 500 == 0 || n == steps)) hooks.progress(n, steps);
  }

  for (std::size_t ch = 0; ch < channel_count; ++ch) sum.channels[ch] = stats[ch].stats();
  std::size_t k = 0;
  const auto take = [&](EventSummary& e) {
    e.power = trackers[k].result();
    e.thrust = trackers[k + 1].result();
    e.rpm = trackers[k + 2].result();
    k += 3;
  };
  if (sum.has_start_up) take(sum.start_up);
  for (auto& e : sum.events) take(e);
  sum.unconverged_solves = s.unconverged_solves;
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return sum;
}

}  // namespace hydrobem
