#pragma once
// The moored turbine at rest in a steady current (model.md §10): the pose at which weight, buoyancy, the
// members' drag, the rotor's steady loads (§6 at the pose's inflow yaw and tilt) and the lines (quasi-static,
// or lumped-mass at rest) balance. Newton on the free pose variables (earth position, body-axis rotations)
// with finite-difference Jacobians and a backtracking line search.
#include <vector>

#include "hydrobem/bem/solve.hpp"
#include "hydrobem/moored/moored_case.hpp"

namespace hydrobem {

// How the rotor turns at each speed: a fixed rpm, a fixed TSR, or the free rotor's generator law (its
// torque balance Q(Ω) = Q_gen(Ω) at the pose's inflow, the first Ω from standstill, as simulate's).
struct RotorSpeedRule {
  enum class Kind { rpm, tsr, generator };
  Kind kind = Kind::rpm;
  double value = 0.0;  // rad/s (rpm) or λ (tsr)
};

struct Equilibrium {
  bool converged = false;
  int iterations = 0;
  double force_residual = 0.0, moment_residual = 0.0;  // largest free-DOF imbalance left (N, N m)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
  double omega = 0.0;                     // rad/s
  double inflow_yaw = 0.0, inflow_tilt = 0.0;  // the current's direction in body axes (rad, §1)
  double hub_speed = 0.0;                 // the current at the rotor's depth (m/s)
  RotorPerformance rotor;                 // zero in slack water
  Vector6d rotor_load = Vector6d::Zero(), members = Vector6d::Zero(), lines = Vector6d::Zero(), hydrostatic = Vector6d::Zero();
  std::vector<double> fairlead_tension, anchor_tension, laid;  // per line (N, N, m)
  std::string note;                       // why not converged
};

// At current speed `speed` (m/s at the reference depth, along earth x), from the pose `position`/`attitude`.
Equilibrium moored_equilibrium(const MooredCase& mc, double speed, const RotorSpeedRule& rule, const Eigen::Vector3d& position,
                               const Eigen::Quaterniond& attitude);

// The rule the case implies: its free rotor's generator, else its rotor speed at t = 0.
RotorSpeedRule case_speed_rule(const MooredCase& mc);

}  // namespace hydrobem
