#pragma once
// Shared fixtures for the unit tests: the shipped rotors and a synthetic linear-lift rotor.
#include <string>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/geometry/rotor.hpp"
#include "hydrobem/inflow/environment.hpp"
#include "hydrobem/io/blade_file.hpp"

namespace hydrobem::test {

inline io::BladeFile shipped(const std::string& name) {
  return io::read_blade_file(std::string(HYDROBEM_SOURCE_DIR) + "/blades/" + name + ".json");
}

// A shipped blade file as the CLI loads it: its rotor, and its fluid and site in a uniform current.
struct ShippedRotor {
  io::BladeFile file;
  Rotor rotor;
  Environment env;
};
inline ShippedRotor shipped_rotor(const std::string& name) {
  ShippedRotor x{shipped(name), {}, {}};
  x.rotor = make_rotor(x.file.blade);
  x.env = Environment{x.file.fluid, x.file.site, {}};
  return x;
}

// cl = 2π α on the whole circle (no stall), cd = cd0: the classical thin-airfoil polar.
inline Polar linear_lift_polar(double cd0 = 0.0) {
  PolarTable t;
  for (int i = 0; i <= 360; ++i) {
    const double a = -pi + 2.0 * pi * i / 360.0;
    t.alpha.push_back(a);
    t.cl.push_back(2.0 * pi * a);
    t.cd.push_back(cd0);
  }
  return Polar{"linear", {t}};
}

}  // namespace hydrobem::test
