#pragma once
// The lumped-mass mooring line (model.md §10; MoorDyn's formulation, Hall & Goupee 2015): N segments of
// unstretched length l = L/N between node 0, the anchor (fixed), and node N, the fairlead (a body point,
// prescribed). The N − 1 free nodes' positions and velocities are the caller's state arrays (3 doubles per
// node, earth frame), so that one integrator advances them with the body (state vectors, not node objects).
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "hydrobem/inflow/fluid.hpp"
#include "hydrobem/mooring/line.hpp"

namespace hydrobem {

// Built once per line: the per-node constants of model.md §10 (a free node's share ℓ = l; the fairlead's l/2).
struct LumpedLine {
  int segments = 0;
  double l = 0.0;                        // unstretched segment length (m)
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
  double ea = 0.0, ba_per_l = 0.0;       // EA (N); BA/l (N s/m), on λ̇
  double mass = 0.0;                     // μℓ (kg)
  double added_normal = 0.0, added_tangential = 0.0;  // ρ(πd²/4)ℓ Ca_n, … Ca_t (kg)
  double net_weight = 0.0;               // (μ − ρπd²/4) g ℓ (N), downward
  double drag_normal = 0.0, drag_tangential = 0.0;    // ½ρ Cd_n d ℓ, ½ρ Cd_t π d ℓ (kg/m)
  bool bed = false;                      // seabed contact below z = −bed_depth
  bool compression = false;              // segments push back when shorter than l (the rest solve's first pass only)
  double bed_depth = 0.0, bed_stiffness = 0.0, bed_damping = 0.0;  // k_b d ℓ (N/m), c_b d ℓ (N s/m)
  int free_nodes() const { return segments - 1; }
};
LumpedLine make_lumped_line(const LineProperties& p, const Eigen::Vector3d& anchor, const Fluid& fluid,
                            const std::optional<Seabed>& seabed);

// What the line passes to the body at its fairlead: the top segment's tension and damping plus the fairlead
// node's half share of weight, drag and seabed contact (earth frame); the node's inertia is `mass` (its own
// and its added mass, along the top segment), which the body carries in its mass matrix.
struct FairleadLoad {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Matrix3d mass = Eigen::Matrix3d::Zero();
  // |force| the fairlead and the anchor hold: the end segment's tension and damping with its end node's half
  // share of weight, drag and seabed (as the catenary's √(H² + V²) at its ends), without the node's inertia (N).
  double fairlead_tension = 0.0, anchor_tension = 0.0;
};

// The free nodes' accelerations (model.md §10) for positions r and velocities v (3 per free node), the
// fairlead at rf moving at vf, and the water's velocity at each node 1 … N (`water`, 3 per node; nullptr:
// still water). Writes 3 accelerations per free node.
FairleadLoad line_accelerations(const LumpedLine& line, const double* r, const double* v, const Eigen::Vector3d& rf,
                                const Eigen::Vector3d& vf, const double* water, double* accel);

// The line's mechanical energy in vacuum terms: kinetic (mass and added mass) + gravitational (net weight)
// + elastic (EA/2l (λ − l)² per taut segment) + seabed springs, for the conservation check (J).
double line_energy(const LumpedLine& line, const double* r, const double* v, const Eigen::Vector3d& rf, const Eigen::Vector3d& vf);

// The largest RK4 step (s) at which the line's fastest modes do not grow: the axial mode of two segments
// about a node, s² + (4 BA/l / m_t) s + 4 (EA/l) / m_t = 0 with m_t = μℓ + added tangential mass, and the
// seabed's vertical spring and damper on μℓ + added normal mass (model.md §10).
double line_stable_step(const LumpedLine& line);

// The line at rest (no velocities) for the fairlead at rf in this water: Newton on the free nodes' static
// balance (tension, net weight, seabed, drag of the water at rest), from `start` (3 per free node).
struct LineRest {
  std::vector<double> r;       // free nodes' positions
  FairleadLoad load;
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;       // largest node force left (N)
};
// `relax`: when Newton and its continuation fail, let the line settle dynamically first (slow: up to 60 s of line time).
LineRest line_at_rest(const LumpedLine& line, const Eigen::Vector3d& rf, const double* water, std::vector<double> start,
                      bool relax = true);

// A starting shape: the catenary's nodes where it reaches the fairlead (a sinking line), else the straight chord.
std::vector<double> line_start_shape(const LineProperties& p, const LumpedLine& line, const Eigen::Vector3d& rf, const Fluid& fluid);

}  // namespace hydrobem
