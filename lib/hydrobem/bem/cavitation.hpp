#pragma once
// Cavitation inception at a blade element (model.md §5).
#include <cmath>

#include "hydrobem/inflow/fluid.hpp"

namespace hydrobem {

// σ = (p_atm + ρ g d − p_v) / (½ ρ W²) at depth d (m below the free surface) and relative speed W.
inline double cavitation_number(const Fluid& f, double depth, double w) {
  return (f.atmospheric_pressure + f.density * f.gravity * depth - f.vapor_pressure) / (0.5 * f.density * w * w);
}

// m = σ + SF·cp_min(α): cavitation-free when m ≥ 0. NaN when cp_min is unavailable.
inline double cavitation_margin(double sigma, double cp_min, double safety_factor) {
  return sigma + safety_factor * cp_min;
}

}  // namespace hydrobem
