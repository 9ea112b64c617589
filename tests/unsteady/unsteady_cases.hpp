#pragma once
// Simulation cases built in code for the unsteady tests (the case-file reader has its own tests).
#include "hydrobem/unsteady/case.hpp"
#include "../support/rotors.hpp"

namespace hydrobem::test {

// A shipped rotor at constant speed U and TSR, axial uniform flow, the model switches of `curve` (Buhl's
// high-induction correction unless `h` says otherwise).
inline SimulationCase constant_case(const std::string& blade, double speed, double tsr, double dt, double duration,
                                    int azimuths = 8, HighInduction h = HighInduction::buhl) {
  const io::BladeFile bf = shipped(blade);
  SimulationCase c;
  c.rotor = make_rotor(bf.blade);
  c.env.fluid = bf.fluid;
  c.env.site = bf.site;
  c.options.high_induction = h;
  c.time = {dt, duration, 1};
  c.azimuths = azimuths;
  c.current_speed = Schedule::constant(speed);
  c.rotor_speed = Schedule::constant(tsr * speed / c.rotor.disc_radius());
  return c;
}

}  // namespace hydrobem::test
