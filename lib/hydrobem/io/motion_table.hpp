#pragma once
// A prescribed body-motion table (model.md §7 item 1): CSV with the header
// time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg, at least 2 rows, time strictly increasing.
#include <string>

#include "hydrobem/unsteady/body_motion.hpp"

namespace hydrobem::io {

// Angles converted to rad; InputError names the file and line of every fault.
MotionTable read_motion_table(const std::string& path);

}  // namespace hydrobem::io
