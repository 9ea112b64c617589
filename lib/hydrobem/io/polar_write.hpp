#pragma once
// Writing the project's JSON polar (the format read_polar reads; see polar_file.hpp).
#include <nlohmann/json.hpp>
#include <string>

#include "hydrobem/polar/polar.hpp"

namespace hydrobem::io {

// {"schema_version": 1, "name", <extra's members in order>, "tables": [{"re", "alpha_deg", "cl", "cd",
// "cm"?, "cp_min"?}]}. The reader accepts "source" and "xfoil" as extra members. α is written in
// degrees rounded to 1e-9° (undoing the radian round trip: 0.5, not 0.49999999999999994).
std::string polar_json(const Polar& polar, const nlohmann::ordered_json& extra = nlohmann::ordered_json::object());

}  // namespace hydrobem::io
