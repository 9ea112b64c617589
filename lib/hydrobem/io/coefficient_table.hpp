#pragma once
// A rotor's coefficients against tip-speed ratio, the target of a study's fit objective: CSV with a
// header naming a `tsr` column and any of `cp`, `ct`, `cq` (other columns ignored, so `hydrobem curve`'s
// output serves), at least 3 rows, finite numbers, tsr strictly increasing.
#include <string>

#include "hydrobem/optimize/study.hpp"

namespace hydrobem::io {

// The table's columns (cp/ct/cq empty where absent); weights and file left as FitTarget's defaults.
// InputError names the file and the line of each fault.
FitTarget read_coefficient_table(const std::string& path);

}  // namespace hydrobem::io
