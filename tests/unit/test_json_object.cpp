// JSON input text (issue 18): a key repeated within one object was accepted with the last value winning, so
// a typo's duplicate passed; a NUL byte ended nlohmann's input, so it and whatever followed passed unread.
// Both are bad input naming the file, the line and (for a duplicate) its JSON pointer, in every JSON reader:
// blade, polar, case and study files.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/input_files.hpp"
#include "../support/json_input.hpp"
#include "hydrobem/io/blade_file.hpp"
#include "hydrobem/io/json_object.hpp"
#include "hydrobem/io/polar_file.hpp"
#include "hydrobem/io/simulation_case.hpp"
#include "hydrobem/io/study_file.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Catch::Contains;
using hydrobem::test::capture;
using hydrobem::test::Outcome;
using hydrobem::test::replaced;
using hydrobem::test::write_text;

// Writes `text` as `name` in a fresh directory (beside RM1's blade.json) and reads it with `read`.
std::pair<fs::path, Outcome> read_text(const std::string& area, const std::string& name, const std::string& text,
                                       const std::function<void(const std::string&)>& read) {
  const hydrobem::test::JsonInput input{"json-text", name, read};
  const fs::path dir = input.dir(area);
  write_text(dir / name, text);
  return {dir / name, input.read(dir / name)};
}

const auto read_blade = [](const std::string& p) { hydrobem::io::read_blade_file(p); };
const auto read_polar = [](const std::string& p) { hydrobem::io::read_polar(p); };
const auto read_case = [](const std::string& p) { hydrobem::io::read_simulation_case(p); };
const auto read_study = [](const std::string& p) { hydrobem::io::read_study_file(p); };

// Each reader's file as a user writes it, one key to a line.
std::string blade_text() { return hydrobem::test::shipped_blade_json("rm1.json").dump(2); }
std::string polar_text() { return json::parse(hydrobem::test::slurp(hydrobem::test::source("blades/polars/naca44xx/naca4412.json"))).dump(2); }
std::string case_text() {
  return json{{"schema_version", 1}, {"blade", "blade.json"}, {"time", {{"step_s", 0.01}, {"duration_s", 10}}},
              {"rotor_speed_rpm", 13.369}, {"current_speed_mps", 2.0}, {"yaw_deg", 0}}
      .dump(2);
}
std::string study_text() {
  return json{{"schema_version", 1}, {"start", "blade.json"}, {"operating", {{"speed_mps", 2.0}, {"tsr", 7.0}}},
              {"variables", {{"tsr", {{"bounds", {3, 12}}}}}}, {"objective", "max-cp"}, {"algorithm", {{"seed", 1}}}}
      .dump(2);
}

// The line (from 1) on which `needle` first appears.
std::size_t line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  REQUIRE(pos != std::string::npos);
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

}  // namespace

TEST_CASE("JSON text: a key repeated within an object is refused in every reader, with its pointer and both lines",
          "[io][json][duplicates]") {
  struct Reader {
    std::string name, file;
    std::string text;
    std::function<void(const std::string&)> read;
    std::string first, where;  // the repeated member's text as dumped, and its pointer
  };
  const std::vector<Reader> readers = {
      {"blade", "rotor.json", blade_text(), read_blade, "\"tip_radius_m\": 10.0", "/rotor/tip_radius_m"},
      {"blade station", "rotor.json", blade_text(), read_blade, "\"chord_m\": ", "/stations/0/chord_m"},
      {"polar", "foil.json", polar_text(), read_polar, "\"re\": ", "/tables/0/re"},
      {"case", "case.json", case_text(), read_case, "\"yaw_deg\": 0", "/yaw_deg"},
      {"study", "study.json", study_text(), read_study, "\"seed\": 1", "/algorithm/seed"},
  };
  for (const auto& r : readers) {
    SECTION(r.name) {
      // The one-key change: the member written twice, the second (on the next line) with another value.
      const std::size_t at = r.text.find(r.first);
      REQUIRE(at != std::string::npos);
      const std::size_t end = r.text.find('\n', at);
      const std::string member = r.text.substr(at, end - at);  // e.g. "tip_radius_m": 10.0,
      const std::string key = member.substr(1, member.find('"', 1) - 1);
      const std::string indent = r.text.substr(r.text.rfind('\n', at) + 1, at - r.text.rfind('\n', at) - 1);
      const std::string twice = r.text.substr(0, end) + (member.back() == ',' ? "" : ",") + "\n" + indent + "\"" + key + "\": 7" +
                                (member.back() == ',' ? "," : "") + r.text.substr(end);
      const std::size_t first_line = line_of(twice, r.first);
      const auto [path, o] = read_text(r.name, r.file, twice, r.read);
      CHECK_PROBLEM(path, o, r.where, "duplicate key '" + key + "' on line " + std::to_string(first_line + 1) + " (also on line " +
                                          std::to_string(first_line) + "): a key may appear once in an object");
      CHECK(o.problems.size() == 1);
      const auto [good, fine] = read_text(r.name + "-once", r.file, r.text, r.read);  // the file as it was: read
      INFO(hydrobem::test::problem_list(fine));
      CHECK_FALSE(fine.threw);
    }
  }
}

TEST_CASE("JSON text: duplicates are told apart by object, and escapes are decoded", "[io][json][duplicates]") {
  const std::string text = "{\n \"a\": {\"x\": 1},\n \"b\": {\"x\": 2},\n \"list\": [{\"k/~\": 1}, {\"k/~\": 1,\n \"k\\u002F~\": 2}]\n}";
  const auto [path, o] = read_text("escapes", "blade.json", text, read_blade);
  REQUIRE(o.threw);
  CHECK(o.problems.size() == 1);  // "x" in two objects is no duplicate
  CHECK_PROBLEM(path, o, "/list/1/k~1~0", "duplicate key 'k/~' on line 5 (also on line 4)");
}

TEST_CASE("JSON text: a NUL byte is refused in every reader, naming the file and its line", "[io][json][nul]") {
  struct Reader {
    std::string name, file, text;
    std::function<void(const std::string&)> read;
  };
  const std::vector<Reader> readers = {{"blade", "rotor.json", blade_text(), read_blade},
                                       {"polar", "foil.json", polar_text(), read_polar},
                                       {"case", "case.json", case_text(), read_case},
                                       {"study", "study.json", study_text(), read_study}};
  for (const auto& r : readers) {
    SECTION(r.name) {
      const std::size_t lines = 2 + static_cast<std::size_t>(std::count(r.text.begin(), r.text.end(), '\n'));  // after one more
      const auto [path, o] = read_text(r.name, r.file, r.text + "\n" + std::string(1, '\0'), r.read);  // the trailing NUL
      CHECK_PROBLEM(path, o, "line " + std::to_string(lines), "a NUL byte (JSON text holds none");
      const auto [inner, oi] = read_text(r.name + "-inner", r.file, replaced(r.text, "\n", std::string("\n\0", 2)), r.read);
      CHECK_PROBLEM(inner, oi, "line 2", "a NUL byte");
    }
  }
  SECTION("other bytes after the value: nlohmann's own error, with line and column") {
    const auto [path, o] = read_text("trailing", "case.json", case_text() + "\nx", read_case);
    REQUIRE(o.threw);
    CHECK_THAT(o.what, Contains(path.string() + ": line ") && Contains("invalid JSON: syntax error") && Contains("expected end of input"));
  }
}
