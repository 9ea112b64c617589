#pragma once
// A speed histogram of a site: CSV with header speed_mps,probability or speed_mps,hours (normalised).
#include <string>

#include "hydrobem/inflow/resource.hpp"

namespace hydrobem::io {

Resource read_resource_histogram(const std::string& path);

}  // namespace hydrobem::io
