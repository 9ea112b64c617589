#pragma once
// Helpers shared by the input-file tests (polar, blade and AeroDyn readers, CLI errors): shipped files,
// temporary files, text edits, and capturing the InputError of a reader with a check on its problems.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

#include "hydrobem/core/error.hpp"

namespace hydrobem::test {

inline constexpr double deg_to_rad = 3.14159265358979323846 / 180.0;

// The `where` of each problem, in order.
inline std::vector<std::string> wheres(const std::vector<Problem>& problems) {
  std::vector<std::string> out;
  for (const auto& p : problems) out.push_back(p.where);
  return out;
}

// HYDROBEM_SOURCE_DIR / rel.
inline std::filesystem::path source(const std::string& rel) { return std::filesystem::path(HYDROBEM_SOURCE_DIR) / rel; }

// The whole file (which must open), bytes as stored.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  REQUIRE(in);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes text to p (which must open), bytes as given.
inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  REQUIRE(out);
  out << text;
}

// A fresh empty directory <tmp>/hydrobem-unit-<pid>/<area>-<name> (ctest runs each case in its own process).
inline std::filesystem::path fresh_dir(const std::string& area, const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("hydrobem-unit-" + std::to_string(::getpid())) / (area + "-" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// Writes text as <fresh_dir(area, name)>/<filename> and returns that path.
inline std::filesystem::path write_temp(const std::string& area, const std::string& name, const std::string& filename,
                                        const std::string& text) {
  const std::filesystem::path p = fresh_dir(area, name) / filename;
  write_text(p, text);
  return p;
}

// blades/<rel> parsed, with its polar paths made absolute (the shipped polars), for mutation.
inline nlohmann::json shipped_blade_json(const std::string& rel) {
  nlohmann::json j = nlohmann::json::parse(slurp(source("blades/" + rel)));
  for (auto& [name, a] : j["airfoils"].items()) a["file"] = source("blades/" + a["file"].get<std::string>()).string();
  return j;
}

// Replaces the first occurrence of `from` (which must exist).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  REQUIRE(pos != std::string::npos);
  return text.replace(pos, from.size(), to);
}

// The first n lines of text, each ended by '\n'.
inline std::string first_lines(const std::string& text, int n) {
  std::size_t pos = 0;
  for (int i = 0; i < n; ++i) {
    pos = text.find('\n', pos);
    REQUIRE(pos != std::string::npos);
    ++pos;
  }
  return text.substr(0, pos);
}

// What a reader did with one input: returned, or threw an InputError (anything else propagates).
struct Outcome {
  bool threw = false;
  std::string file, what;
  std::vector<hydrobem::Problem> problems;
};

// Calls read() and records the InputError it throws, if any.
template <class F>
Outcome capture(F&& read) {
  Outcome o;
  try {
    std::forward<F>(read)();
  } catch (const hydrobem::InputError& e) {
    o.threw = true;
    o.file = e.file();
    o.what = e.what();
    o.problems = e.problems();
  }
  return o;
}

// A problem at `where` whose message contains `part`.
inline bool has_problem(const Outcome& o, const std::string& where, const std::string& part) {
  for (const auto& p : o.problems)
    if (p.where == where && p.message.find(part) != std::string::npos) return true;
  return false;
}

// The problems one a line, for INFO.
inline std::string problem_list(const Outcome& o) {
  std::string s;
  for (const auto& p : o.problems) s += "  [" + p.where + "] " + p.message + "\n";
  return s;
}

}  // namespace hydrobem::test

// The error names the file (in file() and in what()), the location and the rule.
#define CHECK_PROBLEM(path, o, where, part)                                                                  \
  do {                                                                                                       \
    INFO("problems:\n" << ::hydrobem::test::problem_list(o));                                               \
    REQUIRE((o).threw);                                                                                      \
    CHECK((o).file == (path).string());                                                                     \
    CHECK_THAT((o).what, ::Catch::Contains((path).string() + ": " + (where)) && ::Catch::Contains(part));    \
    CHECK(::hydrobem::test::has_problem((o), (where), (part)));                                              \
  } while (0)
