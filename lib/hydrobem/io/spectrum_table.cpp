#include "hydrobem/io/spectrum_table.hpp"

#include "hydrobem/core/error.hpp"
#include "hydrobem/io/text.hpp"

namespace hydrobem::io {

namespace {
constexpr const char* header = "omega_rad_s,density_m2s";
// Physical ranges (README, "Ranges"): ω up to 100 rad/s (a 0.06 s period, beyond any gravity wave a rotor
// sees); S up to 1e6 m²·s/rad (a 30 m, 25 s storm peaks near 1e4).
constexpr double omega_max = 100.0, density_max = 1e6;
}  // namespace

SpectrumTable read_spectrum_table(const std::string& path) {
  const auto lines = split_lines(read_text_file(path));
  const std::size_t head = first_content_line(lines);
  if (head == lines.size()) throw InputError(path, "line 1", std::string("empty file: expected the header ") + header);
  const auto h = fields(lines[head]);
  if (h.size() != 2 || lower(h[0]) != "omega_rad_s" || lower(h[1]) != "density_m2s")
    throw InputError(path, "line " + std::to_string(head + 1),
                     std::string("the header must be ") + header + " (ω in rad/s, S(ω) in m²·s/rad; got '" + lines[head] + "')");
  Problems p;
  SpectrumTable t;
  for (std::size_t li = head + 1; li < lines.size(); ++li) {
    if (tokens(lines[li]).empty()) continue;
    const auto f = fields(lines[li]);
    const std::string where = "line " + std::to_string(li + 1);
    if (f.size() != 2) {
      p.add(where, "expected two comma-separated numbers omega_rad_s,density_m2s (got " + std::to_string(f.size()) + " fields)");
      continue;
    }
    const auto w = parse_number(f[0]), s = parse_number(f[1]);
    if (!w) p.add(where, "omega_rad_s must be a finite number (got '" + std::string(f[0]) + "')");
    if (!s) p.add(where, "density_m2s must be a finite number (got '" + std::string(f[1]) + "')");
    if (!w || !s) continue;
    const std::size_t faults = p.list().size();
    if (!(*w > 0.0)) p.add(where, "omega_rad_s must be > 0 (got " + message_number(*w) + ")");
    else if (*w > omega_max) p.add(where, "omega_rad_s must be <= " + message_number(omega_max) + " (got " + message_number(*w) + ")");
    else if (!t.omega.empty() && !(*w > t.omega.back()))
      p.add(where, "omega_rad_s must be strictly increasing (got " + message_number(*w) + " after " + message_number(t.omega.back()) + ")");
    if (*s < 0.0) p.add(where, "density_m2s must be >= 0 (got " + message_number(*s) + ")");
    else if (*s > density_max) p.add(where, "density_m2s must be <= " + message_number(density_max) + " (got " + message_number(*s) + ")");
    if (p.list().size() > faults) continue;  // later rows are compared with the last good one
    t.omega.push_back(*w);
    t.density.push_back(*s);
  }
  if (t.omega.size() < 2 && p.empty()) p.add("line " + std::to_string(head + 2), "at least 2 rows are required");
  p.throw_if_any(path);
  return t;
}

}  // namespace hydrobem::io
