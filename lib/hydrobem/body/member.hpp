#pragma once
// Streamlined members of the body (model.md §10; the thesis' §3.3.2, its nacelle and buoyancy modules):
// cylinders fixed in the body frame, loaded by strip theory on the water's velocity relative to each strip.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hydrobem/body/rigid_body.hpp"

namespace hydrobem {

struct Member {
  std::string name;
  Eigen::Vector3d end_a = Eigen::Vector3d::Zero(), end_b = Eigen::Vector3d::Zero();  // body frame, from O (m)
  double diameter = 0.0;
  double cd_normal = 1.2, cd_axial = 0.0;  // Cd_a: end and skin drag together, on πD²/4
  double ca_normal = 1.0, ca_axial = 0.0;
  int strips = 20;
};

// Strip k's centre, a + (k + ½) ds t (body frame).
std::vector<Eigen::Vector3d> strip_centres(const Member& m);

// The members' added mass as a body mass matrix: ρ V_s [Ca_n (I − t tᵀ) + Ca_a t tᵀ] per strip at its centre.
Matrix6d member_added_mass(const Member& m, double density);

// The water at a strip centre: velocity and acceleration (body axes; the acceleration that of the wave field).
struct StripWater {
  Eigen::Vector3d u = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero();
};

// Drag and fluid inertia of one member about O (body frame) for body velocity ν and the water at each strip:
// normal drag ½ρ Cd_n D ds |u_n| u_n per strip, axial drag ½ρ Cd_a (πD²/4) |u_a| u_a once at the member's
// middle on the strips' mean axial flow, and ρ V_s [(1 + Ca_n) a_n + (1 + Ca_a) a_a] per strip.
Vector6d member_loads(const Member& m, const Vector6d& nu, const StripWater* water, double density);

}  // namespace hydrobem
