#include "hydrobem/io/polar_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "hydrobem/core/error.hpp"
#include "hydrobem/io/polar_readers.hpp"
#include "hydrobem/io/text.hpp"

namespace hydrobem::io {

namespace {

// Physical ranges of a polar's values, generous (README, "Ranges"), beyond the rules of validate():
// |cl|, |cm| <= 10 and cd <= 10 hold for any section in any flow (a flat plate broadside has cd ≈ 2);
// cp_min <= 1 because no surface pressure exceeds stagnation; Re up to 1e10 (a ship's hull).
// NaN in cm and cp_min means unavailable. Tables whose columns do not match are left to validate().
std::vector<PolarFault> range_faults(const Polar& polar) {
  std::vector<PolarFault> f;
  for (std::size_t ti = 0; ti < polar.tables.size(); ++ti) {
    const PolarTable& t = polar.tables[ti];
    const int it = static_cast<int>(ti);
    if (std::isfinite(t.re) && t.re > 1e10) f.push_back({it, -1, "re", "must be <= 1e10 (got " + message_number(t.re) + ")"});
    const std::size_t n = t.alpha.size();
    if (t.cl.size() != n || t.cd.size() != n || (t.has_cm() && t.cm.size() != n) || (t.has_cp_min() && t.cp_min.size() != n))
      continue;
    // `lo_checked`: values below lo are already validate()'s fault (cd < 0).
    const auto check = [&](const std::vector<double>& v, const char* field, double lo, double hi, bool lo_checked) {
      for (std::size_t i = 0; i < v.size(); ++i)
        if (std::isfinite(v[i]) && (v[i] > hi || (v[i] < lo && !lo_checked)))
          f.push_back({it, static_cast<int>(i), field, "must lie within [" + message_number(lo) + ", " + message_number(hi) + "] (got " + message_number(v[i]) + ")"});
    };
    check(t.cl, "cl", -10.0, 10.0, false);
    check(t.cd, "cd", 0.0, 10.0, true);
    check(t.cm, "cm", -10.0, 10.0, false);
    check(t.cp_min, "cp_min", -1000.0, 1.0, false);
  }
  return f;
}

}  // namespace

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
  for (const auto& f : range_faults(parsed.polar)) problems.add(parsed.where(f.table, f.row, f.field), f.message);
  problems.throw_if_any(path);
  drop_duplicate_rows(parsed.polar);
  if (parsed.polar.name.empty()) parsed.polar.name = std::filesystem::path(path).stem().string();
  return std::move(parsed.polar);
}

}  // namespace hydrobem::io
