#pragma once
// The moored turbine's run (model.md §10): the §7 time loop (simulate()) driven by the body and its lines,
// integrated under each step's rotor and member loads; every row carries the rotor's channels and the body's.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "hydrobem/moored/dynamics.hpp"
#include "hydrobem/unsteady/run.hpp"

namespace hydrobem {

// The body's and the lines' channels after the rotor's, in the series' order: CSV names with their unit
// suffix, values in those units (degrees at the edge).
std::vector<std::string> moored_channel_names(const MooredCase& mc);

class MooredDriver final : public InputsDriver {
 public:
  // The body starts at `position`/`attitude` (its given start, or the equilibrium's pose).
  MooredDriver(const MooredSystem& s, const Eigen::Vector3d& position, const Eigen::Quaterniond& attitude);
  Inputs start(const SimulationCase& c) override;
  // The rotor's inputs at t_next with the free body's predicted pose (predict_pose); the body and its lines
  // advance to t_next beside the rotor's step (beside()), from the same state and the same held loads.
  Inputs next(const SimulationCase& c, const Inputs& now, const Outputs& now_out, double t_next) override;
  std::function<void()> beside() override;
  // The moored equilibrium at the conditions of time t (the free body's steady state), from the body's start.
  bool steady(const SimulationCase& c, double t, double& omega, double& power, double& thrust, bool& converged) override;
  // The extra channels at the state's time, the rotor's outputs `o` being those of that time.
  std::vector<double> row(const Outputs& o);
  const MooredState& state() const { return x_; }

 private:
  void hold(const Outputs& o);  // held_: the rotor's from the outputs, the rest from refresh()
  void refresh();  // what the state alone sets (members' loads, the lines' water, the load breakdown), beside the step
  void check_state(double t) const;
  void advance_to(double t);  // the body and lines over the step next() set up, then refresh()
  const MooredSystem& s_;
  MooredState x_;
  Rk4Workspace w_;
  HeldLoads held_;                 // the loads row() found, reused by the step that starts there
  HeldLoads at_state_;             // refresh()'s: the rotor's part zero
  LoadBreakdown breakdown_;        // refresh()'s, at the state's held loads
  std::vector<StripWater> strips_;  // refresh()'s scratch
  double held_time_ = std::nan("");
  double pending_ = std::nan("");  // the time next() predicted for, not yet advanced to
};

struct MooredHooks {
  std::function<void(const Outputs&, const std::vector<double>&)> row;  // every time.output_every steps
  std::function<void(long done, long total)> progress;
};

struct MooredSummary {
  SimulationSummary rotor;
  std::vector<ChannelStats> extra;  // per moored_channel_names(), over the rotor's window
};

// Starts the body from its given pose (`initial.from` equilibrium: the caller's pose via `start`).
MooredSummary simulate_moored(const MooredCase& mc, const MooredHooks& hooks = {});
MooredSummary simulate_moored(const MooredCase& mc, const Eigen::Vector3d& position, const Eigen::Quaterniond& attitude,
                              const MooredHooks& hooks = {});

}  // namespace hydrobem
