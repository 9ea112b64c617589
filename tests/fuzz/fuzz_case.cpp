// Simulation case files (`simulate`, `equilibrium`), with the blade file and tables they name, and the moored
// body and mooring blocks.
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
    const MooredCase mc = io::read_case(path);
    const SimulationCase& c = mc.sim;
    if (mc.body) {  // the moored body and its lines (model.md §10)
      const RigidBody& b = mc.body->rigid;
      fuzz::require_finite(std::vector<double>{b.mass, b.displaced_volume, b.center_of_mass.norm(), b.center_of_buoyancy.norm(),
                                               b.inertia.norm(), mc.body->start.position.norm(), mc.body->start.attitude.norm()},
                           "body");
      for (const Member& m : mc.body->members)
        fuzz::require_finite(std::vector<double>{m.end_a.norm(), m.end_b.norm(), m.diameter, m.cd_normal, m.cd_axial, m.ca_normal, m.ca_axial},
                             "member");
    }
    if (mc.mooring)
      for (const MooringLine& l : mc.mooring->lines)
        fuzz::require_finite(std::vector<double>{l.anchor.norm(), l.fairlead.norm(), l.props.length, l.props.diameter, l.props.mass_per_length,
                                                 l.props.ea, l.props.ba},
                             "mooring line");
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
