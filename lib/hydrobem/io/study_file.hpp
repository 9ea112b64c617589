#pragma once
// The study file of `hydrobem optimize` (JSON, schema_version 1; issue 8, model.md §9): the starting
// blade (a blade file or a design), the operating point, the model switches, the variables, the
// objective, the constraints, the NLopt settings and the transient check.
#include <string>

#include "hydrobem/optimize/study.hpp"

namespace hydrobem::io {

// Parses and validates the whole study with every file it names (blade file, polars of a design, fit
// table, resource histogram; relative to the study file), designs the start when asked, and throws one
// InputError listing every problem (file, JSON pointer or line, rule) before anything is evaluated.
Study read_study_file(const std::string& path);

}  // namespace hydrobem::io
