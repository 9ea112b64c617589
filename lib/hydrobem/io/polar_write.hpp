#pragma once
// Writing the project's JSON polar (the format read_polar reads; see polar_file.hpp).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hydrobem/polar/polar.hpp"

namespace hydrobem::io {

// {"schema_version": 1, "name", <extra's members in order>, "tables": [{"re", "alpha_deg", "cl", "cd",
// "cm"?, "cp_min"?}]}. The reader accepts "source" and "xfoil" as extra members. α is written in
// degrees rounded to 1e-9° (undoing the radian round trip: 0.5, not 0.49999999999999994).
// Unavailable cm/cp_min values (NaN) are written as null.
std::string polar_json(const Polar& polar, const nlohmann::ordered_json& extra = nlohmann::ordered_json::object());

// CSV: alpha_deg,cl,cd[,cm][,cp_min],re — one row per α, the tables one after the other; unavailable
// values are empty cells. Reads back with read_polar.
std::string polar_csv(const Polar& polar);

// AeroDyn AirfoilInfo v1.01 with all tables (Re in millions) and a column heading naming Cm and Cpmin
// when present. The format has no "unavailable" marker: a column with unavailable values is left out
// and `dropped` names it.
std::string polar_aerodyn(const Polar& polar, const std::string& description, std::vector<std::string>& dropped);

}  // namespace hydrobem::io
