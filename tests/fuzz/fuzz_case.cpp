// Simulation case files (`simulate`), with the blade file and tables they name.
#include "harness.hpp"
#include "hydrobem/io/simulation_case.hpp"

namespace {
void check(const hydrobem::Schedule& s, const char* what) {
  hydrobem::fuzz::require_finite(s.time, what);
  hydrobem::fuzz::require_finite(s.value, what);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydrobem;
  return fuzz::run_reader(data, size, "case.json", [](const std::string& path) {
    const SimulationCase c = io::read_simulation_case(path);
    fuzz::require_finite(c.rotor.tip_radius, "rotor tip radius");
    for (const auto& e : c.rotor.elements) {
      fuzz::require_finite(e.r, "element r");
      fuzz::require_finite(e.chord, "element chord");
      fuzz::require_finite(e.twist, "element twist");
    }
    fuzz::check(c.env.fluid, c.env.site);
    fuzz::require_finite(c.time.step, "time step");
    fuzz::require_finite(c.time.duration, "duration");
    check(c.rotor_speed, "rotor speed");
    check(c.pitch, "pitch");
    check(c.current_speed, "current speed");
    check(c.yaw, "yaw");
    check(c.tilt, "tilt");
    if (c.rotor_inertia) fuzz::require_finite(*c.rotor_inertia, "rotor inertia");
    fuzz::require_finite(c.body_motion.table.time, "motion time");
    for (const auto& d : c.body_motion.table.dof) fuzz::require_finite(d, "motion");
    if (c.waves) {
      fuzz::require_finite(c.waves->height, "wave height");
      fuzz::require_finite(c.waves->period, "wave period");
      fuzz::require_finite(c.waves->direction, "wave direction");
      fuzz::require_finite(c.waves->table_omega, "spectrum omega");
      fuzz::require_finite(c.waves->table_density, "spectrum density");
    }
    if (c.summary_window) {
      fuzz::require_finite((*c.summary_window)[0], "summary window");
      fuzz::require_finite((*c.summary_window)[1], "summary window");
    }
  });
}
