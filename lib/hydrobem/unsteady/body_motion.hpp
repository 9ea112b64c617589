#pragma once
// Prescribed rigid-body motion of the turbine (model.md §7 item 1): six degrees of freedom about the
// hub's mean position, harmonic or from a table. Positions in the mean (earth-aligned) rotor frame:
// x downstream along the mean rotor axis, z up; angles roll (about x), pitch (about y), yaw (about z),
// applied as R = Rz(yaw) Ry(pitch) Rx(roll).
#include <array>
#include <vector>

namespace hydrobem {

enum class Dof { surge, sway, heave, roll, pitch, yaw };

struct HarmonicMotion {
  Dof dof = Dof::surge;
  double amplitude = 0.0;  // m (surge, sway, heave) or rad (roll, pitch, yaw)
  double period = 1.0;     // s
  double phase = 0.0;      // rad: q(t) = amplitude sin(2π t / period + phase)
};

// Sampled positions; velocities by central differences between samples (one-sided at the ends),
// both interpolated linearly in time, held beyond the table.
struct MotionTable {
  std::vector<double> time;                // s, strictly increasing, at least 2
  std::array<std::vector<double>, 6> dof;  // in Dof order: m, m, m, rad, rad, rad
};

// `external`: the caller supplies the kinematics at every step (a body it integrates, model.md §10, or a
// host program); body_kinematics() then gives the body at rest.
struct BodyMotion {
  enum class Kind { fixed, harmonic, table, external };
  Kind kind = Kind::fixed;
  std::vector<HarmonicMotion> harmonics;
  MotionTable table;
};

// The body's pose and velocity at one time.
struct BodyKinematics {
  double offset[3] = {0.0, 0.0, 0.0};            // hub displacement (m), mean frame
  double rotation[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // rotor frame → mean frame
  double velocity[3] = {0.0, 0.0, 0.0};          // hub velocity (m/s), rotor frame
  double angular_velocity[3] = {0.0, 0.0, 0.0};  // ω (rad/s), rotor frame
  bool moving = false;  // false: every field is exactly the identity/zero above
};

BodyKinematics body_kinematics(const BodyMotion& motion, double t);

// The pose dt later at constant hub velocity and angular velocity (rotor frame): offset + R v dt and
// R exp([ω]× dt) (Rodrigues).
BodyKinematics extrapolated(const BodyKinematics& k, double dt);

}  // namespace hydrobem
