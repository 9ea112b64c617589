#pragma once
// The case file of `hydrobem simulate` (JSON, schema_version 1; issue 7): the blade file it names, the
// model switches, time settings, schedules, rotor speed, shear, body motion and summary window, and the
// moored turbine's body and mooring blocks (model.md §10; issue 19).
#include <string>

#include "hydrobem/moored/moored_case.hpp"
#include "hydrobem/unsteady/case.hpp"

namespace hydrobem::io {

// Parses and validates the whole case, with the blade file and the shear and motion tables it names
// (relative to the case file), and throws one InputError listing every problem before anything runs.
MooredCase read_case(const std::string& path);

// The rotor's part of the same (with a body, its motion is BodyMotion::Kind::external).
SimulationCase read_simulation_case(const std::string& path);

}  // namespace hydrobem::io
