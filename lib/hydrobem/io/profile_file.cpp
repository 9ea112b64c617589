#include "hydrobem/io/profile_file.hpp"

#include <cstdio>

#include "hydrobem/core/error.hpp"
#include "hydrobem/io/text.hpp"

namespace hydrobem::io {

CurrentProfile read_profile_table(const std::string& path) {
  const auto lines = split_lines(read_text_file(path));
  Problems p;
  const std::size_t head = first_content_line(lines);
  if (head == lines.size()) throw InputError(path, "line 1", "empty file: expected the header z_m,speed_mps");
  const auto h = fields(lines[head]);
  if (h.size() != 2 || lower(h[0]) != "z_m" || lower(h[1]) != "speed_mps")
    throw InputError(path, "line " + std::to_string(head + 1), "the header must be z_m,speed_mps");
  CurrentProfile prof;
  prof.kind = ProfileKind::table;
  for (std::size_t li = head + 1; li < lines.size(); ++li) {
    if (tokens(lines[li]).empty()) continue;
    const auto f = fields(lines[li]);
    const std::string where = "line " + std::to_string(li + 1);
    const auto z = f.size() == 2 ? parse_number(f[0]) : std::nullopt;
    const auto u = f.size() == 2 ? parse_number(f[1]) : std::nullopt;
    if (!z || !u) {
      p.add(where, "expected two finite numbers z_m,speed_mps");
      continue;
    }
    if (!prof.height.empty() && !(*z > prof.height.back())) p.add(where, "z_m must be strictly increasing");
    // Physical ranges (README, "Ranges"): heights within the deepest ocean, speeds of any current.
    if (!(*z >= 0.0 && *z <= 11000.0)) p.add(where, "z_m must lie within [0, 11000] m above the seabed (got " + message_number(*z) + ")");
    if (*u < 0.0) p.add(where, "speed_mps must be >= 0");
    else if (*u > 100.0) p.add(where, "speed_mps must be <= 100 (got " + message_number(*u) + ")");
    prof.height.push_back(*z);
    prof.speed.push_back(*u);
  }
  if (prof.height.size() < 2 && p.empty()) p.add("line " + std::to_string(head + 2), "at least 2 rows are required");
  p.throw_if_any(path);
  return prof;
}

}  // namespace hydrobem::io
