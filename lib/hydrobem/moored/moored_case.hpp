#pragma once
// A moored turbine (model.md §10): the §7 rotor's case, the free body that carries it and the mooring lines
// that hold it. Either part may stand alone beside the rotor: lines on a prescribed body (their fairleads
// follow the case's body motion), or a body without lines.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hydrobem/body/member.hpp"
#include "hydrobem/body/rigid_body.hpp"
#include "hydrobem/mooring/line.hpp"
#include "hydrobem/unsteady/case.hpp"

namespace hydrobem {

enum class InitialPose { given, equilibrium };

struct BodyStart {
  Eigen::Vector3d position{0.0, 0.0, -20.0};  // r_O, earth (m)
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // of O, earth (m/s)
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // ω, body axes (rad/s)
  InitialPose from = InitialPose::given;
};

struct BodySettings {
  RigidBody rigid;
  std::vector<Member> members;
  BodyStart start;
  std::array<bool, 6> free{true, true, true, true, true, true};  // surge, sway, heave, roll, pitch, yaw (body axes)
};

struct MooringLine {
  LineProperties props;
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();    // earth (m)
  Eigen::Vector3d fairlead = Eigen::Vector3d::Zero();  // body frame, from O (m)
};

// The default line step's share of the lines' RK4 stability limit: RK4 damps the fastest (axial, unphysical
// at this resolution) modes below it, and the step sets the lines' cost.
inline constexpr double line_step_fraction = 0.8;

struct MooringSettings {
  Seabed seabed;                    // its depth: the case's water depth
  std::optional<double> line_step;  // s; default line_step_fraction of the lines' RK4 limit (line_stable_step)
  std::vector<MooringLine> lines;
};

struct MooredCase {
  // The rotor's case. With a body its motion is BodyMotion::Kind::external and its site's hub depth is the
  // body's starting depth (the reference of the shear profile and the waves' mean rotor position).
  SimulationCase sim;
  std::optional<BodySettings> body;
  std::optional<MooringSettings> mooring;
};

}  // namespace hydrobem
