#pragma once
// The water (or air) the rotor works in, and where the rotor sits in it (model.md §5).
#include <optional>

namespace hydrobem {

struct Fluid {
  double density = 1025.0;                // kg/m3, sea water
  double kinematic_viscosity = 1.06e-6;   // m2/s
  double vapor_pressure = 2500.0;         // Pa, ≈ 20 °C sea water
  double atmospheric_pressure = 101325.0; // Pa
  double gravity = 9.81;                  // m/s2
};

// Fresh water at 20 °C (IAPWS): the counterpart of the sea-water defaults for rivers and lakes.
inline Fluid fresh_water() { return {998.2, 1.004e-6, 2339.0, 101325.0, 9.81}; }

struct Site {
  std::optional<double> hub_depth;    // m below the mean free surface
  std::optional<double> water_depth;  // m
};

}  // namespace hydrobem
