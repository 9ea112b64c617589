#pragma once
// A validated unsteady simulation (model.md §7): the rotor, the water, the model switches, the time
// settings and what is prescribed in time. The io layer reads it from a case file.
#include <array>
#include <optional>

#include "hydrobem/bem/options.hpp"
#include "hydrobem/core/schedule.hpp"
#include "hydrobem/geometry/rotor.hpp"
#include "hydrobem/inflow/environment.hpp"
#include "hydrobem/inflow/waves.hpp"
#include "hydrobem/unsteady/body_motion.hpp"
#include "hydrobem/unsteady/rotor_speed.hpp"

namespace hydrobem {

enum class InitialWake { zero, steady };

// The speed of the momentum balance of model.md §7 item 4 (and of a = −W_n/speed): the flow normal to the
// rotor, |V0'·n + f_g W_n| (default; the steady §3/§6 balance, so steady and unsteady yawed results agree,
// as AeroDyn's DBEMT does), or the total |V0' + f_g n (n·W)| (Hansen's and the seed thesis' Glauert form,
// which in yaw induces less and loses less power). Identical in axial flow.
enum class MomentumSpeed { normal, total };

struct TimeSettings {
  double step = 0.01;       // Δt (s)
  double duration = 10.0;   // s; the run has round(duration / step) steps
  int output_every = 1;     // a series row every this many steps
};

struct SimulationCase {
  Rotor rotor;
  Environment env;
  // high_induction (buhl | spera | none; Buhl by default, as curve), skew (pitt_peters | glauert | none), tip/hub loss, wake rotation,
  // drag in induction, Reynolds basis, cavitation safety factor: the same switches as the steady solver.
  BemOptions options;
  TimeSettings time;
  int azimuths = 36;  // mesh nodes per radius
  InitialWake initial_wake = InitialWake::steady;
  bool dynamic_wake = true;
  MomentumSpeed momentum = MomentumSpeed::normal;
  Schedule rotor_speed = Schedule::constant(0.0);  // Ω (rad/s), unused when rotor_dof is set
  Schedule pitch = Schedule::constant(0.0);        // rad
  Schedule current_speed = Schedule::constant(2.0);// m/s at the hub, undisturbed
  Schedule yaw = Schedule::constant(0.0);          // rad
  Schedule tilt = Schedule::constant(0.0);         // rad
  std::optional<RotorDof> rotor_dof;
  std::optional<double> rotor_inertia;  // kg m², for the gyroscopic channel (rotor_dof's when set)
  BodyMotion body_motion;
  // Linear waves over the disc (model.md §8): the field is built from the settings, the water depth (the
  // site's, else deep water) and the current at t = 0 (for Doppler). Absent: current only.
  std::optional<WaveSettings> waves;
  std::optional<std::array<double, 2>> summary_window;  // s; default the last 25 % of the run
};

}  // namespace hydrobem
