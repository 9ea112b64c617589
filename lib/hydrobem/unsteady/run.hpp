#pragma once
// The time loop (model.md §7): outputs at t_0, then advance and outputs step after step, rows streamed
// to the caller and the summary (issue 7) collected on the way in constant memory.
#include <cstddef>
#include <functional>

#include "hydrobem/bem/solve.hpp"
#include "hydrobem/unsteady/case.hpp"
#include "hydrobem/unsteady/simulation.hpp"
#include "hydrobem/unsteady/channels.hpp"
#include "hydrobem/unsteady/summary.hpp"

namespace hydrobem {

struct RunHooks {
  std::function<void(const Outputs&)> row;                   // every time.output_every steps, from step 0
  std::function<void(long done, long total)> progress;       // every few hundred steps
  std::function<void(const Outputs&)> step;                  // every step, from step 0, before `row`
};

// What moves the rotor's inputs from step to step. Without one, the case's schedules and prescribed motion
// (inputs_at); a body integrated under the rotor's loads (model.md §10) hands over its kinematics instead,
// with the case's body motion BodyMotion::Kind::external.
class InputsDriver {
 public:
  virtual ~InputsDriver() = default;
  virtual Inputs start(const SimulationCase& c) = 0;  // at t = 0
  // At t_next, from the inputs and the outputs (rotor loads) at the step's start.
  virtual Inputs next(const SimulationCase& c, const Inputs& now, const Outputs& now_out, double t_next) = 0;
  // Work to run while the rotor steps to the inputs next() returned, beside it in the step's team (a
  // driver advancing its own model over the step, next() having predicted its inputs); none by default.
  virtual std::function<void()> beside() { return {}; }
  // The steady state the conditions of time t lead to, for the summary's event targets: rotor speed,
  // power and thrust (false: use the steady solution at the case's nominal pose, steady_at).
  virtual bool steady(const SimulationCase& c, double t, double& omega, double& power, double& thrust, bool& converged) {
    (void)c, (void)t, (void)omega, (void)power, (void)thrust, (void)converged;
    return false;
  }
};

SimulationSummary simulate(const SimulationCase& c, const RunHooks& hooks = {}, InputsDriver* driver = nullptr);

// Number of steps of the run, and the time of step n.
long step_count(const TimeSettings& t);
double step_time(long n, double step);

// The steady solution (model.md §3, §6) at the conditions prescribed at time t, with the case's model
// switches, at rotor speed omega.
RotorPerformance steady_at(const SimulationCase& c, double t, double omega);

// A free rotor's steady speed at the conditions of time t: the first Ω, counted up from standstill, at
// which the aerodynamic torque falls to the generator's (NaN when there is none below λ = 20).
double free_rotor_equilibrium(const SimulationCase& c, double t);

// The times in (0, duration) at which a schedule changes value (a step, or the end of a ramp), merged.
std::vector<EventSummary> schedule_events(const SimulationCase& c);

}  // namespace hydrobem
