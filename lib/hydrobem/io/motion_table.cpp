#include "hydrobem/io/motion_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/text.hpp"

namespace hydrobem::io {

namespace {
// Time, then the six DOFs in Dof order.
constexpr std::array<std::string_view, 7> columns = {"time_s", "surge_m", "sway_m", "heave_m", "roll_deg", "pitch_deg", "yaw_deg"};
constexpr const char* header = "time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg";
}  // namespace

MotionTable read_motion_table(const std::string& path) {
  const auto lines = split_lines(read_text_file(path));
  const std::size_t head = first_content_line(lines);
  if (head == lines.size()) throw InputError(path, "line 1", std::string("empty file: expected the header ") + header);
  const auto h = fields(lines[head]);
  if (!std::equal(h.begin(), h.end(), columns.begin(), columns.end()))
    throw InputError(path, "line " + std::to_string(head + 1), std::string("the header must be ") + header + " (got '" + lines[head] + "')");

  Problems p;
  MotionTable table;
  for (std::size_t li = head + 1; li < lines.size(); ++li) {
    if (tokens(lines[li]).empty()) continue;
    const auto f = fields(lines[li]);
    const std::string where = "line " + std::to_string(li + 1);
    if (f.size() != columns.size()) {
      p.add(where, "expected " + std::to_string(columns.size()) + " comma-separated numbers (got " + std::to_string(f.size()) + ")");
      continue;
    }
    std::array<double, 7> v{};
    bool ok = true;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const auto x = parse_number(f[c]);
      if (!x) p.add(where, std::string(columns[c]) + " must be a finite number (got '" + std::string(f[c]) + "')");
      ok = ok && x;
      v[c] = x.value_or(0.0);
    }
    if (!ok) continue;
    if (!table.time.empty() && !(v[0] > table.time.back()))
      p.add(where, "time_s must be strictly increasing (got " + message_number(v[0]) + " after " + message_number(table.time.back()) + ")");
    // Translations within ±1000 m and angles within ±90°, as the case file's harmonic amplitudes.
    for (std::size_t c = 1; c < columns.size(); ++c) {
      const double limit = c < 4 ? 1000.0 : 90.0;
      if (!(std::fabs(v[c]) <= limit))
        p.add(where, std::string(columns[c]) + " must be within ±" + message_number(limit) + " (got " + message_number(v[c]) + ")");
    }
    table.time.push_back(v[0]);
    for (std::size_t k = 0; k < 6; ++k) table.dof[k].push_back(k < 3 ? v[k + 1] : v[k + 1] * deg);
  }
  if (table.time.size() < 2 && p.empty()) p.add("line " + std::to_string(head + 2), "at least 2 rows are required");
  p.throw_if_any(path);
  return table;
}

}  // namespace hydrobem::io
