#pragma once
// Reading airfoil polar files: the project's JSON, CSV (one table), AeroDyn AirfoilInfo v1.01 and the
// legacy AeroDyn v13 format. Each format has exactly one reader; all report lines or JSON pointers.
#include <optional>
#include <string>

#include "hydrobem/polar/polar.hpp"

namespace hydrobem::io {

enum class PolarFormat { json, csv, aerodyn, aerodyn13 };

// 1-based column numbers of an AeroDyn table (AeroDyn's InCol_*); 0 = the column is absent.
struct PolarColumns {
  int alpha = 1, cl = 2, cd = 3, cm = 0, cp_min = 0;
};

struct PolarReadOptions {
  // Default: named by the column-heading comment above an AeroDyn table, else alpha, cl, cd[, cm].
  std::optional<PolarColumns> columns;
};

PolarFormat detect_polar_format(const std::string& path, const std::string& text);

// Reads and validates; InputError names the file and the line or JSON pointer of each fault.
Polar read_polar(const std::string& path, const PolarReadOptions& options = {});

}  // namespace hydrobem::io
