#pragma once
// The case file's "body" and "mooring" blocks (model.md §10; issue 19): read, then judged against the rest
// of the case (the surface, the seabed, each line's reach, the lines' step), every problem with its pointer.
#include <nlohmann/json.hpp>

#include "hydrobem/core/error.hpp"
#include "hydrobem/moored/moored_case.hpp"

namespace hydrobem::io {

// Structure and each value's own rule; false when the block is not sound enough to judge further.
bool read_body_block(const nlohmann::json& j, BodySettings& b, Problems& p);
bool read_mooring_block(const nlohmann::json& j, MooringSettings& m, Problems& p);

// The rules that tie the blocks to the rotor and the site, for sound blocks: the body and its members, the
// rotor's tips, anchors and fairleads in the water column, each line able to reach, the line step within its
// stability limit. `body_motion_given`: the case has body_motion; `attitude_key`: its yaw_deg or tilt_deg
// key, nullptr when neither.
void check_moored_case(const MooredCase& mc, bool body_motion_given, const char* attitude_key, Problems& p);

}  // namespace hydrobem::io
