#pragma once
// A mooring line's properties (model.md §10), shared by the lumped-mass and the quasi-static models.
#include <string>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/inflow/fluid.hpp"

namespace hydrobem {

enum class LineModel { lumped_mass, catenary };

struct LineProperties {
  std::string name;
  LineModel model = LineModel::lumped_mass;
  double length = 0.0;           // unstretched (m)
  int segments = 20;             // lumped mass: N, each of length L/N
  double diameter = 0.0;         // volume-equivalent d (m): buoyancy and added mass ρπd²/4, drag on d
  double mass_per_length = 0.0;  // μ in air (kg/m)
  double ea = 0.0;               // axial stiffness (N)
  double ba = 0.0;               // internal damping (N s): BA λ̇/l
  double cd_normal = 1.2, cd_tangential = 0.008;
  double ca_normal = 1.0, ca_tangential = 0.0;
};

// Seabed contact of the lumped-mass nodes below z = −depth (model.md §10): pressure k_b penetration − c_b ż on d ℓ.
struct Seabed {
  double depth = 0.0;      // m below the mean surface (the case's water depth)
  double stiffness = 3e6;  // k_b (Pa/m)
  double damping = 3e5;    // c_b (Pa s/m)
};

// The line's cross-section area by its volume-equivalent diameter, πd²/4.
inline double line_area(const LineProperties& l) { return 0.25 * pi * l.diameter * l.diameter; }

// Submerged weight per length w = (μ − ρπd²/4) g (N/m): positive for a line that sinks.
inline double submerged_weight(const LineProperties& l, const Fluid& f) {
  return (l.mass_per_length - f.density * line_area(l)) * f.gravity;
}

}  // namespace hydrobem
