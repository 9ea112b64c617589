#pragma once
// Internal: one reader per polar format, each returning the polar and where its data came from.
#include <functional>
#include <string>

#include "hydrobem/io/polar_file.hpp"

namespace hydrobem::io::detail {

// Names the place of (table, row, field) in the source for validation messages.
using Locator = std::function<std::string(int table, int row, const std::string& field)>;

struct ParsedPolar {
  Polar polar;
  Locator where;
};

// Each throws InputError for syntax problems; semantic checks happen in read_polar via validate().
ParsedPolar read_polar_json(const std::string& path, const std::string& text);
ParsedPolar read_polar_csv(const std::string& path, const std::string& text);
ParsedPolar read_aerodyn_airfoil(const std::string& path, const std::string& text, const PolarReadOptions& o);
ParsedPolar read_aerodyn13_airfoil(const std::string& path, const std::string& text, const PolarReadOptions& o);

}  // namespace hydrobem::io::detail
