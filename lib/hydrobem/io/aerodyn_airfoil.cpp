// AeroDyn airfoil files: AirfoilInfo v1.01 (AeroDyn 15, "value keyword ! comment" lines, NumTabs tables of
// NumAlf rows) and the legacy AeroDyn v13 format (3 title lines, table count, per table 9 header lines
// and rows up to EOT).
#include <algorithm>
#include <cmath>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/polar_readers.hpp"
#include "hydrobem/io/text.hpp"

namespace hydrobem::io::detail {

namespace {

std::string line_name(std::size_t i) { return "line " + std::to_string(i + 1); }

bool is_comment_or_blank(const std::string& l) {
  const auto t = tokens(l);
  return t.empty() || t.front().front() == '!';
}

// Column numbers from a heading comment such as "!   Alpha   Cl   Cd   Cpmin".
std::optional<PolarColumns> columns_from_heading(const std::string& line) {
  auto t = tokens(line);
  if (!t.empty() && t.front() == "!") t.erase(t.begin());
  else if (!t.empty() && t.front().front() == '!') t.front().remove_prefix(1);
  PolarColumns c{0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::string n = lower(t[i]);
    const int col = static_cast<int>(i + 1);
    if (n == "alpha" || n == "aoa") c.alpha = col;
    else if (n == "cl") c.cl = col;
    else if (n == "cd") c.cd = col;
    else if (n == "cm") c.cm = col;
    else if (n == "cpmin" || n == "cp_min") c.cp_min = col;
  }
  if (c.alpha == 0 || c.cl == 0 || c.cd == 0) return std::nullopt;
  return c;
}

void push_row(PolarTable& t, const std::vector<double>& v, const PolarColumns& c) {
  t.alpha.push_back(v[c.alpha - 1] * deg);
  t.cl.push_back(v[c.cl - 1]);
  t.cd.push_back(v[c.cd - 1]);
  if (c.cm) t.cm.push_back(v[c.cm - 1]);
  if (c.cp_min) t.cp_min.push_back(v[c.cp_min - 1]);
}

// "value keyword ..." (a header line), as opposed to a row of numbers.
bool looks_like_keyword(const std::string& l) {
  const auto t = tokens(l);
  return t.size() >= 2 && !parse_number(t[1]);
}

int max_column(const PolarColumns& c) { return std::max({c.alpha, c.cl, c.cd, c.cm, c.cp_min}); }

// Numbers of a data row, or a problem naming the line.
std::optional<std::vector<double>> row_numbers(const std::string& l, std::size_t li, int need, Problems& p) {
  const auto t = tokens(l);
  if (static_cast<int>(t.size()) < need) {
    p.add(line_name(li), "expected at least " + std::to_string(need) + " numbers, found " + std::to_string(t.size()));
    return std::nullopt;
  }
  std::vector<double> v;
  for (int i = 0; i < need; ++i) {
    const auto x = parse_number(t[i]);
    if (!x) {
      p.add(line_name(li), "field " + std::to_string(i + 1) + " ('" + std::string(t[i]) + "') is not a finite number");
      return std::nullopt;
    }
    v.push_back(*x);
  }
  return v;
}

Locator locator(std::vector<std::vector<int>> line_of, std::vector<int> table_line) {
  return [line_of = std::move(line_of), table_line = std::move(table_line)](int table, int row, const std::string& field) {
    if (table < 0) return std::string("tables");
    if (row >= 0) return "line " + std::to_string(line_of[table][row]) + " (table " + std::to_string(table + 1) + "), " + field;
    return "line " + std::to_string(table_line[table]) + " (table " + std::to_string(table + 1) + "), " + field;
  };
}

}  // namespace

ParsedPolar read_aerodyn_airfoil(const std::string& path, const std::string& text, const PolarReadOptions& o) {
  const auto lines = split_lines(text);
  std::size_t li = 0;
  // Next "value keyword" line; returns the value token, sets li past it.
  const auto keyword = [&](const std::string& key) -> std::pair<std::string, std::size_t> {
    for (; li < lines.size(); ++li) {
      if (is_comment_or_blank(lines[li])) continue;
      const auto t = tokens(lines[li]);
      if (t.size() >= 2 && lower(t[1]) == lower(key)) return {std::string(t[0]), li++};
    }
    throw InputError(path, line_name(lines.size()), "keyword " + key + " not found");
  };
  const auto count = [&](const std::string& key, int lo, int hi) {
    const auto [v, at] = keyword(key);
    const auto x = parse_number(v);
    if (!x || *x < lo || *x > hi || *x != std::floor(*x))  // range first: a cast beyond int is undefined
      throw InputError(path, line_name(at), key + " must be an integer in [" + std::to_string(lo) + ", " +
                                                std::to_string(hi) + "] (got '" + v + "')");
    return static_cast<int>(*x);
  };

  ParsedPolar out;
  std::vector<std::vector<int>> line_of;
  std::vector<int> table_line;
  Problems problems;
  const int num_tabs = count("NumTabs", 1, 1000);
  for (int ti = 0; ti < num_tabs; ++ti) {
    const auto [re_text, re_line] = keyword("Re");
    const auto re = parse_number(re_text);
    if (!re || *re < 0.0) throw InputError(path, line_name(re_line), "Re must be a number >= 0 (got '" + re_text + "')");
    const int num_alf = count("NumAlf", 0, 100000);
    PolarColumns cols = o.columns.value_or(PolarColumns{});
    bool named = o.columns.has_value();
    PolarTable t;
    t.re = *re * 1e6;  // the file gives millions
    line_of.emplace_back();
    table_line.push_back(static_cast<int>(re_line + 1));
    for (int row = 0; row < num_alf; ++row) {
      for (; li < lines.size() && is_comment_or_blank(lines[li]); ++li)
        if (!named)
          if (const auto c = columns_from_heading(lines[li])) cols = *c, named = true;
      if (li == lines.size())
        throw InputError(path, line_name(li), "table " + std::to_string(ti + 1) + " ends after " + std::to_string(row) +
                                                  " of NumAlf = " + std::to_string(num_alf) + " rows");
      if (!named && row == 0 && tokens(lines[li]).size() >= 4) cols.cm = 4;  // AeroDyn's default 4th column
      named = true;
      if (const auto v = row_numbers(lines[li], li, max_column(cols), problems)) push_row(t, *v, cols);
      else if (looks_like_keyword(lines[li]))
        problems.add(line_name(li), "table " + std::to_string(ti + 1) + " has only " + std::to_string(row) +
                                        " data rows but NumAlf = " + std::to_string(num_alf));
      line_of.back().push_back(static_cast<int>(li + 1));
      ++li;
      if (!problems.empty()) break;
    }
    // A further numeric row means NumAlf undercounts the table (its last rows would be lost).
    std::size_t next = li;
    while (next < lines.size() && is_comment_or_blank(lines[next])) ++next;
    if (problems.empty() && next < lines.size() && !looks_like_keyword(lines[next]))
      problems.add(line_name(next), "table " + std::to_string(ti + 1) + " has more data rows than NumAlf = " +
                                        std::to_string(num_alf));
    problems.throw_if_any(path);  // later keyword searches would only hide the cause
    out.polar.tables.push_back(std::move(t));
  }
  problems.throw_if_any(path);
  out.where = locator(std::move(line_of), std::move(table_line));
  return out;
}

ParsedPolar read_aerodyn13_airfoil(const std::string& path, const std::string& text, const PolarReadOptions& o) {
  const auto lines = split_lines(text);
  if (lines.size() < 4) throw InputError(path, line_name(lines.size()), "too short for an AeroDyn v13 airfoil file");
  const auto nt = tokens(lines[3]);
  const auto num = nt.empty() ? std::nullopt : parse_number(nt[0]);
  if (!num || *num < 1 || *num > 1000 || *num != std::floor(*num))
    throw InputError(path, line_name(3), "expected the number of airfoil tables (an integer in [1, 1000])");
  ParsedPolar out;
  std::vector<std::vector<int>> line_of;
  std::vector<int> table_line;
  Problems problems;
  std::size_t li = 4;
  for (int ti = 0; ti < static_cast<int>(*num); ++ti) {
    if (li + 9 > lines.size()) throw InputError(path, line_name(lines.size()), "table " + std::to_string(ti + 1) + " header is incomplete");
    const auto rt = tokens(lines[li]);
    const auto re = rt.empty() ? std::nullopt : parse_number(rt[0]);
    if (!re || *re < 0.0) throw InputError(path, line_name(li), "expected the Reynolds number in millions");
    PolarTable t;
    t.re = *re * 1e6;
    table_line.push_back(static_cast<int>(li + 1));
    line_of.emplace_back();
    li += 9;  // Re, control setting, stall angle, zero-lift angle, Cn slope, Cn stall ±, α(cd_min), cd_min
    // AeroDyn v13 columns are α, cl, cd[, cm]; explicit column numbers override them.
    for (bool first = true; li < lines.size(); ++li) {
      const auto tk = tokens(lines[li]);
      if (tk.empty()) continue;
      if (lower(tk.front()).rfind("eot", 0) == 0) { ++li; break; }
      PolarColumns c = o.columns.value_or(PolarColumns{1, 2, 3, tk.size() >= 4 ? 4 : 0, 0});
      if (!o.columns && !first && t.has_cm() != (c.cm != 0)) {
        problems.add(line_name(li), "has a different number of columns than the table's first row");
        c.cm = t.has_cm() ? 4 : 0;
      }
      first = false;
      if (const auto v = row_numbers(lines[li], li, max_column(c), problems)) push_row(t, *v, c);
      line_of.back().push_back(static_cast<int>(li + 1));
    }
    out.polar.tables.push_back(std::move(t));
  }
  problems.throw_if_any(path);
  out.where = locator(std::move(line_of), std::move(table_line));
  return out;
}

}  // namespace hydrobem::io::detail
