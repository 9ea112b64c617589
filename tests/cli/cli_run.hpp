#pragma once
// Runs the built hydrobem CLI for tests: exit code, stdout and stderr captured.
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace hydrobem::test {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

// args are passed through the shell; quote them as needed. Runs in `cwd` if given.
CliResult run_cli(const std::string& args, const std::string& cwd = "");

// As run_cli, with stderr on a pseudo-terminal in raw mode (so isatty(2) holds and `err` is the bytes the
// program wrote, without the terminal's \n -> \r\n).
CliResult run_cli_on_terminal(const std::string& args);

// A fresh empty directory under the build tree's temp area, removed by the OS eventually.
std::string temp_dir(const std::string& name);

std::string source_path(const std::string& relative);  // HYDROBEM_SOURCE_DIR / relative

// 's' in single quotes, for run_cli's shell (paths without a quote of their own).
inline std::string q(const std::string& s) { return "'" + s + "'"; }

// The names in a directory, sorted (to see that a failed run wrote nothing).
std::vector<std::string> dir_listing(const std::string& dir);

// CSV rows as strings; the header is row 0.
std::vector<std::vector<std::string>> parse_csv(const std::string& text);

// A CSV as header + rows, with cells by column name (a test failure for an unknown column, a row of another
// width, or an empty cell read as a number).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const std::string& name) const;
  bool empty_cell(std::size_t row, const std::string& name) const { return rows.at(row).at(col(name)).empty(); }
  double number(std::size_t row, const std::string& name) const;
};
Table table(const std::string& csv);

// Slice k of `of` of a list of bad inputs, in its order (so one test case stays short).
template <class T>
std::vector<T> slice(const std::vector<T>& all, std::size_t k, std::size_t of) {
  const std::size_t n = (all.size() + of - 1) / of, begin = std::min(all.size(), k * n), end = std::min(all.size(), begin + n);
  return {all.begin() + static_cast<std::ptrdiff_t>(begin), all.begin() + static_cast<std::ptrdiff_t>(end)};
}

// Whether the items' `name`s differ (they become directory names).
template <class T>
bool distinct_names(const std::vector<T>& items) {
  std::vector<std::string> names;
  for (const auto& i : items) names.push_back(i.name);
  std::sort(names.begin(), names.end());
  return std::adjacent_find(names.begin(), names.end()) == names.end();
}

}  // namespace hydrobem::test
