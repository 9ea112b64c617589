#include "hydrobem/io/coefficient_table.hpp"

#include <array>
#include <optional>
#include <vector>

#include "hydrobem/core/error.hpp"
#include "hydrobem/io/text.hpp"

namespace hydrobem::io {

namespace {
constexpr std::array<const char*, 4> names = {"tsr", "cp", "ct", "cq"};
constexpr std::size_t min_rows = 3;
}  // namespace

FitTarget read_coefficient_table(const std::string& path) {
  const auto lines = split_lines(read_text_file(path));
  const std::size_t head = first_content_line(lines);
  const std::string expected = "a header naming a tsr column and any of cp, ct, cq";
  if (head == lines.size()) throw InputError(path, "line 1", "empty file: expected " + expected);

  // Column index of tsr, cp, ct, cq (nullopt: absent).
  std::array<std::optional<std::size_t>, 4> col;
  Problems p;
  const std::string head_at = "line " + std::to_string(head + 1);
  const auto h = fields(lines[head]);
  for (std::size_t i = 0; i < h.size(); ++i)
    for (std::size_t k = 0; k < names.size(); ++k)
      if (lower(h[i]) == names[k]) {
        if (col[k]) p.add(head_at, std::string("the column ") + names[k] + " appears twice");
        col[k] = i;
      }
  const std::string got = " (got '" + message_excerpt(lines[head], max_quoted_length) + "')";
  if (!col[0]) p.add(head_at, "no tsr column: expected " + expected + got);
  else if (!col[1] && !col[2] && !col[3]) p.add(head_at, "no cp, ct or cq column beside tsr" + got);
  p.throw_if_any(path);

  std::array<std::vector<double>, 4> v;
  std::size_t rows = 0;
  for (std::size_t li = head + 1; li < lines.size(); ++li) {
    if (tokens(lines[li]).empty()) continue;
    ++rows;
    const auto f = fields(lines[li]);
    const std::string where = "line " + std::to_string(li + 1);
    std::array<double, 4> row{};
    bool ok = true;
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (!col[k]) continue;
      if (*col[k] >= f.size()) {
        p.add(where, std::string("no ") + names[k] + " value (" + std::to_string(f.size()) + " fields, the header has " +
                         std::to_string(h.size()) + ")");
        ok = false;
        continue;
      }
      const auto x = parse_number(f[*col[k]]);
      if (!x) {
        p.add(where, std::string(names[k]) + " must be a finite number (got '" + message_excerpt(std::string(f[*col[k]]), max_quoted_length) + "')");
        ok = false;
        continue;
      }
      row[k] = *x;
    }
    if (!ok) continue;
    // Generous physical ranges: any rotor's tip-speed ratio, coefficients far beyond any rotor's.
    if (!(row[0] > 0.0 && row[0] <= 100.0)) p.add(where, "tsr must lie within (0, 100] (got " + message_number(row[0]) + ")");
    else if (!v[0].empty() && !(row[0] > v[0].back()))
      p.add(where, "tsr must be strictly increasing (got " + message_number(row[0]) + " after " + message_number(v[0].back()) + ")");
    for (std::size_t k = 1; k < names.size(); ++k)
      if (col[k] && !(row[k] >= -10.0 && row[k] <= 10.0))
        p.add(where, std::string(names[k]) + " must lie within [-10, 10] (got " + message_number(row[k]) + ")");
    for (std::size_t k = 0; k < names.size(); ++k)
      if (col[k]) v[k].push_back(row[k]);
  }
  if (rows < min_rows && p.empty())
    p.add("line " + std::to_string(head + 2), "at least " + std::to_string(min_rows) + " rows are required (got " + std::to_string(rows) + ")");
  p.throw_if_any(path);

  FitTarget t;
  t.tsr = std::move(v[0]);
  t.cp = std::move(v[1]);
  t.ct = std::move(v[2]);
  t.cq = std::move(v[3]);
  return t;
}

}  // namespace hydrobem::io
