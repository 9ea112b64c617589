#pragma once
// A current profile named by a short spec, as the steady commands' --shear and a case file's "shear" write
// it: uniform | power:ALPHA | log:Z0 | table:FILE.csv (model.md §8).
#include <string>

#include "hydrobem/inflow/current.hpp"

namespace hydrobem::io {

struct ProfileSpec {
  CurrentProfile profile;  // kind and law parameters; a table's rows come from read_profile_table(table)
  std::string table;       // FILE of table:FILE as written (the caller resolves it), else empty
  std::string problem;     // non-empty: the spec is malformed, and this is the rule it broke
};

// Syntax only: profile_problems() checks the profile against a site once the table is read.
ProfileSpec parse_profile_spec(const std::string& spec);

}  // namespace hydrobem::io
