#pragma once
// The moored turbine's equations of motion (model.md §10): the body's 6 DOF and every lumped-mass line's
// free nodes in one state array, advanced by one RK4 integrator on the lines' step. The rotor's and the
// members' loads are taken at the start of each rotor step and held over it (they change on the body's and
// the flow's time scales, not the lines'); weight, buoyancy, the lines and the rotor's gyroscopic reaction
// follow every sub-step.
#include <cstddef>
#include <vector>

#include "hydrobem/core/rk4.hpp"
#include "hydrobem/moored/moored_case.hpp"
#include "hydrobem/moored/water.hpp"
#include "hydrobem/mooring/catenary.hpp"
#include "hydrobem/mooring/lumped_line.hpp"
#include "hydrobem/unsteady/body_motion.hpp"

namespace hydrobem {

// Built once: the body's mass matrix with the members' added mass, the lines, the step, the state layout.
struct MooredSystem {
  const MooredCase* mc = nullptr;
  Fluid fluid;
  bool body_free = false;             // a body is integrated; else the rotor case's body motion moves the fairleads
  Matrix6d mass = Matrix6d::Zero();   // M_RB + M_A (body axes)
  std::vector<int> free;              // the free DOFs (indices into ν)
  std::vector<int> line_kind;         // per mooring line: index into `lumped` (≥ 0) or −1 − index into `catenary`
  std::vector<LumpedLine> lumped;
  std::vector<CatenaryLine> catenary;
  std::vector<std::size_t> line_offset;  // per lumped line: its positions' first index in the state
  double rotor_inertia = 0.0;         // I_rotor about the shaft (kg m²) for h_rot = I Ω e_x; 0 when not given
  double sub_step = 0.0;              // s, dividing the rotor's Δt
  int sub_steps = 1;
  double stable_step = 0.0;           // the lumped lines' RK4 limit (s); infinite without them
  WaterField water;
  std::size_t size = 0;               // state doubles: 13 for the body (r_O, q, v, ω) + 6 per free line node
};
// Throws ModelLimit when a given line step exceeds the lines' stability limit.
MooredSystem make_moored_system(const MooredCase& mc);

// What the step holds: the rotor's loads at O (body axes; the shaft moment is what the shaft passes to the
// body) and the rotor speed, the members' loads, the water at each line node.
struct HeldLoads {
  Vector6d rotor = Vector6d::Zero(), members = Vector6d::Zero();
  double omega = 0.0;  // rotor speed Ω (rad/s) for the spin's angular momentum
  std::vector<std::vector<double>> line_water;  // per lumped line, 3 per node 1 … N (earth)
};

struct MooredState {
  double time = 0.0;
  std::vector<double> y;  // r_O (3), q (w, x, y, z), v (3, body), ω (3, body), then per lumped line r, v (3n each)
};

// The state at t = 0: the body at its start (or the prescribed pose), each lumped line at rest for it.
MooredState initial_moored_state(const MooredSystem& s, const Eigen::Vector3d& position, const Eigen::Quaterniond& attitude);

// The body's pose and velocity from a state, and from the prescribed motion when the body is not free.
struct BodyPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // earth
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // body axes
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // body axes
};
BodyPose body_pose(const MooredSystem& s, const MooredState& x);

// The loads on the body at a state, each part about O in body axes, and the lines' tensions.
struct LoadBreakdown {
  Vector6d rotor = Vector6d::Zero(), members = Vector6d::Zero(), lines = Vector6d::Zero(), hydrostatic = Vector6d::Zero();
  std::vector<double> fairlead_tension, anchor_tension;  // per line (N)
  std::vector<double> laid;                              // catenary lines: length on the seabed (m); NaN lumped
};
LoadBreakdown load_breakdown(const MooredSystem& s, const MooredState& x, const HeldLoads& held);

// The state's time derivative (for tests and the equilibrium's residual: ν̇ and the lines' node accelerations).
void moored_rates(const MooredSystem& s, double t, const double* y, const HeldLoads& held, double* dydt);

// The free body's pose and velocity at t + dt, predicted by one RK4 step of the body alone under the held
// loads, each line's pull frozen at x (the rotor's input for the step while the body and lines advance
// beside it, as co-simulation couplings extrapolate a module's inputs; the frozen pull's error is O(dt³) in
// position, O(dt²) in velocity).
BodyPose predict_pose(const MooredSystem& s, const MooredState& x, const HeldLoads& held, double dt);

// t → t + dt in sub_steps RK4 steps with the loads held; renormalises the attitude after each.
void advance_moored(const MooredSystem& s, MooredState& x, const HeldLoads& held, double dt, Rk4Workspace& w);

// The body's mechanical energy for the conservation check: ½ νᵀ M ν + weight and buoyancy's potential (J).
double body_energy(const MooredSystem& s, const MooredState& x);

// The rotor's kinematics at a pose for the §7 inputs: offset from the reference hub position, rotation
// (body → earth), hub velocity and angular velocity in body axes.
BodyKinematics rotor_kinematics(const MooredSystem& s, const BodyPose& p);

// Earth position and velocity of a body point (body frame) at the prescribed motion of time t (no free body).
void prescribed_point(const MooredSystem& s, double t, const Eigen::Vector3d& x_body, Eigen::Vector3d& r, Eigen::Vector3d& v);

}  // namespace hydrobem
