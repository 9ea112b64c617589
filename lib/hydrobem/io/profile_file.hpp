#pragma once
// A user current profile: CSV with header z_m,speed_mps (z above the seabed, increasing; model.md §8).
#include <string>

#include "hydrobem/inflow/current.hpp"

namespace hydrobem::io {

// A table profile (kind = table); InputError names the file and line of every fault.
CurrentProfile read_profile_table(const std::string& path);

}  // namespace hydrobem::io
