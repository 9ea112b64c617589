#include "hydrobem/io/polar_file.hpp"

#include <filesystem>

#include "hydrobem/core/error.hpp"
#include "hydrobem/io/polar_readers.hpp"
#include "hydrobem/io/text.hpp"

namespace hydrobem::io {

PolarFormat detect_polar_format(const std::string& path, const std::string& text) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  if (ext == ".json") return PolarFormat::json;
  if (ext == ".csv") return PolarFormat::csv;
  if (text.find("NumTabs") != std::string::npos || text.find("AirfoilInfo") != std::string::npos)
    return PolarFormat::aerodyn;
  return PolarFormat::aerodyn13;
}

Polar read_polar(const std::string& path, const PolarReadOptions& options) {
  const std::string text = read_text_file(path);
  detail::ParsedPolar parsed;
  switch (detect_polar_format(path, text)) {
    case PolarFormat::json: parsed = detail::read_polar_json(path, text); break;
    case PolarFormat::csv: parsed = detail::read_polar_csv(path, text); break;
    case PolarFormat::aerodyn: parsed = detail::read_aerodyn_airfoil(path, text, options); break;
    case PolarFormat::aerodyn13: parsed = detail::read_aerodyn13_airfoil(path, text, options); break;
  }
  Problems problems;
  for (const auto& f : validate(parsed.polar)) problems.add(parsed.where(f.table, f.row, f.field), f.message);
  problems.throw_if_any(path);
  drop_duplicate_rows(parsed.polar);
  if (parsed.polar.name.empty()) parsed.polar.name = std::filesystem::path(path).stem().string();
  return std::move(parsed.polar);
}

}  // namespace hydrobem::io
