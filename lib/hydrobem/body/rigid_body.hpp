#pragma once
// The moored turbine's rigid body (model.md §10): Newton–Euler about the rotor centre O in the body frame
// (the §1 rotor frame: x along the shaft, downstream; z up at zero attitude), ν = (v, ω) both in body axes,
// the attitude a unit quaternion (body → earth; earth as §8: x downstream, z up from the mean surface).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hydrobem/inflow/fluid.hpp"

namespace hydrobem {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct RigidBody {
  double mass = 0.0;                                      // m, the rotor's included (kg)
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  // r_G from O, body frame (m)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      // about O, body axes (kg m²), rotor included
  double displaced_volume = 0.0;                          // V (m³), fully submerged
  Eigen::Vector3d center_of_buoyancy = Eigen::Vector3d::Zero();  // r_B from O (m)
};

// M_RB = [m I, −m [r_G]×; m [r_G]×, I_O] (Fossen 2011, eq. 3.44).
Matrix6d rigid_body_mass(const RigidBody& b);

// C_RB(ν) ν = [m (ω × v + ω × (ω × r_G)); ω × (I_O ω) + m r_G × (ω × v)]: what the body-frame derivative
// of the momenta leaves out; it does no work (νᵀ C ν = 0).
Vector6d coriolis_centripetal(const RigidBody& b, const Vector6d& nu);

// Weight m g at G and buoyancy ρ g V at B in the body frame at attitude q (forces and moments about O).
Vector6d weight_and_buoyancy(const RigidBody& b, const Eigen::Quaterniond& q, const Fluid& fluid);

// Their potential energy m g z_G − ρ g V z_B (earth z of G and B) for the body at r_O, q (J).
double hydrostatic_energy(const RigidBody& b, const Eigen::Vector3d& r_o, const Eigen::Quaterniond& q, const Fluid& fluid);

// The small-angle hydrostatic stiffness in roll and pitch about O, ρgV z_B − m g z_G (N m/rad), for
// G and B on the body's z axis (model.md §10's free-decay reference).
double hydrostatic_roll_pitch_stiffness(const RigidBody& b, const Fluid& fluid);

// The generalised force of a point load f (body frame) at body point x: (f, x × f).
inline Vector6d point_load(const Eigen::Vector3d& x, const Eigen::Vector3d& f) {
  Vector6d out;
  out << f, x.cross(f);
  return out;
}

// The 6 × 6 mass of a point mass matrix m (body frame, 3 × 3) at body point x: Jᵀ m J, J = [I, −[x]×].
Matrix6d point_mass(const Eigen::Vector3d& x, const Eigen::Matrix3d& m);

// Attitude q advanced by the body rate ω (body frame) over h: q ⊗ exp(ω h / 2), exactly for constant ω.
Eigen::Quaterniond rotate_by(const Eigen::Quaterniond& q, const Eigen::Vector3d& omega, double h);

// Roll, pitch, yaw (rad) of q applied yaw–pitch–roll, R = Rz(yaw) Ry(pitch) Rx(roll), and back.
Eigen::Vector3d roll_pitch_yaw(const Eigen::Quaterniond& q);
Eigen::Quaterniond from_roll_pitch_yaw(double roll, double pitch, double yaw);

}  // namespace hydrobem
