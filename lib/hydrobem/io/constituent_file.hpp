#pragma once
// A tidal constituents file (model.md §11), CSV with the header
//   name,speed_deg_per_h,major_mps,minor_mps,inclination_deg,phase_deg
// one row per constituent (speed_deg_per_h may be empty for the standard names standard_speed_deg_per_h
// knows) and at most one `residual` row: the mean current, major_mps along inclination_deg (its speed,
// minor and phase empty or 0). Bad rows are InputErrors naming the file and the line.
#include <string>

#include "hydrobem/inflow/tide.hpp"

namespace hydrobem::io {

TidalCurrent read_constituents(const std::string& path);

// The rows' ranges: speeds of a constituent with a period of at least an hour; currents as elsewhere.
inline constexpr double constituent_speed_max_deg_per_h = 360.0;
inline constexpr double tidal_current_max_mps = 100.0;

}  // namespace hydrobem::io
