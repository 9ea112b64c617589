// CSV polar: one header row naming columns alpha_deg, cl, cd and optionally cm, cp_min, re (case-insensitive);
// XFoil's extra columns cdp, xtr_top, xtr_bot are allowed and ignored. Rows with several re values
// form one table per value, in file order.
#include <cmath>
#include <map>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/polar_readers.hpp"
#include "hydrobem/io/text.hpp"

namespace hydrobem::io::detail {

ParsedPolar read_polar_csv(const std::string& path, const std::string& text) {
  const auto lines = split_lines(text);
  Problems problems;
  const std::size_t head = first_content_line(lines);
  if (head == lines.size()) throw InputError(path, "line 1", "empty file: expected a header row");

  enum Col { alpha, cl, cd, cm, cp_min, re, ignored };
  static const std::map<std::string, Col> names{
      {"alpha_deg", alpha}, {"alpha", alpha}, {"cl", cl},         {"cd", cd},           {"cm", cm},
      {"cp_min", cp_min},   {"cpmin", cp_min}, {"re", re},        {"cdp", ignored},     {"xtr_top", ignored},
      {"xtr_bot", ignored}};
  const auto header = fields(lines[head]);
  std::vector<Col> cols;
  std::map<Col, int> index;
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string name = lower(header[i]);
    const auto it = names.find(name);
    if (it == names.end()) {
      problems.add("line " + std::to_string(head + 1),
                   "unknown column '" + name + "' (allowed: alpha_deg, cl, cd, cm, cp_min, re, cdp, xtr_top, xtr_bot)");
      cols.push_back(ignored);
      continue;
    }
    if (it->second != ignored && index.count(it->second))
      problems.add("line " + std::to_string(head + 1), "column '" + name + "' appears twice");
    cols.push_back(it->second);
    if (it->second != ignored) index[it->second] = static_cast<int>(i);
  }
  for (const auto& [c, n] : {std::pair{alpha, "alpha_deg"}, {cl, "cl"}, {cd, "cd"}})
    if (!index.count(c)) problems.add("line " + std::to_string(head + 1), std::string("missing column '") + n + "'");
  problems.throw_if_any(path);

  ParsedPolar out;
  std::vector<std::vector<int>> line_of;  // [table][row] → 1-based line
  for (std::size_t li = head + 1; li < lines.size(); ++li) {
    if (tokens(lines[li]).empty()) continue;
    const auto tok = fields(lines[li]);
    const std::string where = "line " + std::to_string(li + 1);
    if (tok.size() != cols.size()) {
      problems.add(where, "has " + std::to_string(tok.size()) + " fields, the header has " + std::to_string(cols.size()));
      continue;
    }
    double v[ignored] = {};
    bool ok = true;
    for (std::size_t i = 0; i < cols.size(); ++i) {
      if (cols[i] == ignored) continue;
      if ((cols[i] == cm || cols[i] == cp_min) && tok[i].empty()) {  // an empty cell: unavailable there
        v[cols[i]] = std::nan("");
        continue;
      }
      const auto x = parse_number(tok[i]);
      if (!x) {
        problems.add(where, "field " + std::to_string(i + 1) + " ('" + std::string(tok[i]) + "') is not a finite number");
        ok = false;
      } else {
        v[cols[i]] = *x;
      }
    }
    if (!ok) continue;
    const double row_re = index.count(re) ? v[re] : 0.0;
    if (out.polar.tables.empty() || out.polar.tables.back().re != row_re) {
      out.polar.tables.push_back({});
      out.polar.tables.back().re = row_re;
      line_of.emplace_back();
    }
    auto& t = out.polar.tables.back();
    t.alpha.push_back(v[alpha] * deg);
    t.cl.push_back(v[cl]);
    t.cd.push_back(v[cd]);
    if (index.count(cm)) t.cm.push_back(v[cm]);
    if (index.count(cp_min)) t.cp_min.push_back(v[cp_min]);
    line_of.back().push_back(static_cast<int>(li + 1));
  }
  if (out.polar.tables.empty() && problems.empty()) problems.add("line " + std::to_string(head + 2), "no data rows");
  problems.throw_if_any(path);
  out.where = [line_of, head](int table, int row, const std::string& field) {
    if (table >= 0 && row >= 0) return "line " + std::to_string(line_of[table][row]) + ", column " + field;
    if (table >= 0 && !line_of[table].empty()) return "line " + std::to_string(line_of[table].front()) + ", column " + field;
    return "line " + std::to_string(head + 1);
  };
  return out;
}

}  // namespace hydrobem::io::detail
