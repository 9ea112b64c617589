#include "hydrobem/io/constituent_file.hpp"

#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/text.hpp"

namespace hydrobem::io {

namespace {

constexpr const char* columns[] = {"name", "speed_deg_per_h", "major_mps", "minor_mps", "inclination_deg", "phase_deg"};
constexpr double hour = 3600.0;

}  // namespace

TidalCurrent read_constituents(const std::string& path) {
  const auto lines = split_lines(read_text_file(path));
  const std::size_t head = first_content_line(lines);
  const std::string header = "name,speed_deg_per_h,major_mps,minor_mps,inclination_deg,phase_deg";
  if (head == lines.size()) throw InputError(path, "line 1", "empty file: expected the header " + header);
  const auto h = fields(lines[head]);
  bool header_ok = h.size() == std::size(columns);
  for (std::size_t k = 0; header_ok && k < h.size(); ++k) header_ok = lower(h[k]) == columns[k];
  if (!header_ok) throw InputError(path, "line " + std::to_string(head + 1), "the header must be " + header);
  Problems p;
  TidalCurrent tide;
  std::map<std::string, std::size_t> seen;  // upper-case name → its line
  bool residual = false;
  for (std::size_t li = head + 1; li < lines.size(); ++li) {
    if (tokens(lines[li]).empty()) continue;
    const auto f = fields(lines[li]);
    const std::string where = "line " + std::to_string(li + 1);
    if (f.size() != std::size(columns)) {
      p.add(where, "expected 6 fields (" + header + "), got " + std::to_string(f.size()));
      continue;
    }
    const std::string name(f[0]);
    if (name.empty()) {
      p.add(where, "name must not be empty");
      continue;
    }
    std::string key;
    for (char ch : name) key += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    if (const auto [it, fresh] = seen.emplace(key, li + 1); !fresh) {
      p.add(where, "'" + name + "' is named twice (first on line " + std::to_string(it->second) + ")");
      continue;
    }
    // A number, or nothing where that is allowed; a bad one is reported and the row skipped.
    bool row_ok = true;
    const auto number = [&](std::size_t k, bool optional) -> std::optional<double> {
      if (f[k].empty()) {
        if (!optional) p.add(where, std::string(columns[k]) + " is required"), row_ok = false;
        return std::nullopt;
      }
      const auto x = parse_number(f[k]);
      if (!x) p.add(where, std::string(columns[k]) + " must be a finite number (got '" + std::string(f[k]) + "')"), row_ok = false;
      return x;
    };
    const bool is_residual = key == "RESIDUAL";
    const auto speed = number(1, true), major = number(2, false), minor = number(3, is_residual), incl = number(4, false),
               phase = number(5, is_residual);
    if (!row_ok) continue;
    const auto angle = [&](std::size_t k, double v) {
      if (!(std::fabs(v) <= 360.0)) p.add(where, std::string(columns[k]) + " must lie within [-360, 360] (got " + message_number(v) + ")"), row_ok = false;
    };
    angle(4, *incl);
    if (phase) angle(5, *phase);
    if (*major < 0.0) p.add(where, "major_mps must be >= 0 (got " + message_number(*major) + ")"), row_ok = false;
    else if (*major > tidal_current_max_mps)
      p.add(where, "major_mps must be <= " + message_number(tidal_current_max_mps) + " (got " + message_number(*major) + ")"), row_ok = false;
    if (is_residual) {
      for (std::size_t k : {std::size_t{1}, std::size_t{3}, std::size_t{5}}) {
        const std::optional<double> v = k == 1 ? speed : k == 3 ? minor : phase;
        if (v && *v != 0.0) p.add(where, std::string("the residual (mean) current has no ") + columns[k] + ": leave it empty or 0"), row_ok = false;
      }
      if (!row_ok) continue;
      tide.residual = std::polar(*major, *incl * deg);
      residual = true;
      continue;
    }
    if (minor && std::fabs(*minor) > *major)
      p.add(where, "|minor_mps| must not exceed major_mps (got minor " + message_number(*minor) + ", major " + message_number(*major) + ")"),
          row_ok = false;
    double speed_deg = 0.0;
    if (speed) {
      speed_deg = *speed;
      if (!(speed_deg > 0.0 && speed_deg <= constituent_speed_max_deg_per_h))
        p.add(where, "speed_deg_per_h must lie within (0, " + message_number(constituent_speed_max_deg_per_h) + "] (got " +
                         message_number(speed_deg) + ")"),
            row_ok = false;
    } else if (const auto standard = standard_speed_deg_per_h(name)) {
      speed_deg = *standard;
    } else {
      p.add(where, "'" + name + "' is not a constituent hydrobem knows: give its speed_deg_per_h"), row_ok = false;
    }
    if (!row_ok) continue;
    tide.constituents.push_back({name, speed_deg * deg / hour, *major, *minor, *incl * deg, *phase * deg});
  }
  if (p.empty() && tide.constituents.empty() && !residual) p.add("line " + std::to_string(head + 2), "no rows: give at least one constituent");
  p.throw_if_any(path);
  return tide;
}

}  // namespace hydrobem::io
