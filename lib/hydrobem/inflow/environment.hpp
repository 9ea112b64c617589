#pragma once
// Everything about the water a steady solve needs: the fluid, where the rotor sits, the current's shape.
#include "hydrobem/inflow/current.hpp"
#include "hydrobem/inflow/fluid.hpp"

namespace hydrobem {

struct Environment {
  Fluid fluid;
  Site site;
  CurrentProfile profile;  // uniform by default
};

}  // namespace hydrobem
