// Paths the system refuses (issue 18): a name over 255 bytes in any path an input file names — a case's
// blade and tables, a study's start, polars and fit table, a blade file's polars — is a bad input naming
// the file, the pointer and the system's limit (it was a std::filesystem error, exit code 1); so is an
// input or output file given by its own long path.
#include <catch2/catch.hpp>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <thread>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/input_files.hpp"
#include "../support/json_input.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/blade_file.hpp"
#include "hydrobem/io/file_access.hpp"
#include "hydrobem/io/output.hpp"
#include "hydrobem/io/simulation_case.hpp"
#include "hydrobem/io/study_file.hpp"
#include "hydrobem/io/text.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Catch::Contains;
using hydrobem::test::capture;
using hydrobem::test::Outcome;
using hydrobem::test::problem_list;
using hydrobem::test::with;
using hydrobem::test::write_text;

// A name of 300 bytes: over Linux's NAME_MAX of 255.
const std::string long_name = std::string(296, 'n') + ".csv";

// The limit as the messages state it.
const std::string rule = "file name too long (a name in the path is 300 bytes; the system allows 255 a name";

const hydrobem::test::JsonInput case_input{"file-access-case", "case.json",
                                           [](const std::string& p) { hydrobem::io::read_simulation_case(p); }};
const hydrobem::test::JsonInput study_input{"file-access-study", "study.json", [](const std::string& p) { hydrobem::io::read_study_file(p); }};

json minimal_case() {
  return {{"schema_version", 1},
          {"blade", "blade.json"},
          {"time", {{"step_s", 0.01}, {"duration_s", 10}}},
          {"rotor_speed_rpm", 13.369},
          {"current_speed_mps", 2.0}};
}

json minimal_study() {
  return {{"schema_version", 1},
          {"start", "blade.json"},
          {"operating", {{"speed_mps", 2.0}, {"tsr", 7.0}}},
          {"variables", {{"tsr", {{"bounds", {3, 12}}}}}},
          {"objective", "max-cp"}};
}

}  // namespace

TEST_CASE("file access: a name over 255 bytes is said with the system's limit", "[io][file_access]") {
  CHECK_FALSE(hydrobem::io::name_too_long("/tmp/" + std::string(255, 'x')));
  const auto why = hydrobem::io::name_too_long("/tmp/" + std::string(256, 'x'));
  REQUIRE(why);
  CHECK_THAT(*why, Contains("file name too long (a name in the path is 256 bytes; the system allows 255 a name, 4095 a path)"));
  std::string deep;  // every name fits, the path does not
  for (int k = 0; k < 20; ++k) deep += "/" + std::string(250, 'x');
  const auto path = hydrobem::io::name_too_long(deep);
  REQUIRE(path);
  CHECK_THAT(*path, Contains("file name too long (the path is 5020 bytes; the system allows 255 a name, 4095 a path)"));
}

TEST_CASE("file access: every path a case file names may be too long for the system", "[io][file_access][simulation_case]") {
  struct Change {
    std::string name, pointer;
    json value;
    std::string where;
  };
  const std::vector<Change> changes = {
      {"blade", "/blade", long_name, "/blade"},
      {"shear", "/shear", "table:" + long_name, "/shear"},
      {"motion", "/body_motion", {{"table", long_name}}, "/body_motion/table"},
      {"spectrum", "/waves", {{"spectrum", {{"table", long_name}}}}, "/waves/spectrum/table"},
  };
  for (const auto& c : changes) {
    SECTION(c.name) {
      json j = with(minimal_case(), c.pointer, c.value);
      if (c.name == "shear" || c.name == "spectrum") j["hub_depth_m"] = 20, j["water_depth_m"] = 50;
      const auto [path, o] = case_input.load(c.name, j);
      CHECK_PROBLEM(path, o, c.where, "'" + (path.parent_path() / long_name).string() + "': " + rule);
    }
  }
}

TEST_CASE("file access: every path a study file names may be too long for the system", "[io][file_access][study_file]") {
  SECTION("start") {
    const auto [path, o] = study_input.load("start", with(minimal_study(), "/start", long_name));
    CHECK_PROBLEM(path, o, "/start", "cannot open the blade file '" + (path.parent_path() / long_name).string() + "': " + rule);
  }
  SECTION("fit target") {
    json s = with(minimal_study(), "/objective", {{"fit", {{"target", long_name}}}});
    const auto [path, o] = study_input.load("fit", s);
    CHECK_PROBLEM(path, o, "/objective/fit/target", "cannot open the fit table '" + (path.parent_path() / long_name).string() + "': " + rule);
  }
  SECTION("design polar") {
    const json design = {{"tsr", 6.0}, {"blades", 3}, {"tip_radius_m", 5.0}, {"hub_radius_m", 0.5},
                         {"airfoils", {{{"r_over_R", 0.2}, {"file", long_name}}}}};
    const auto [path, o] = study_input.load("design", with(minimal_study(), "/start", {{"design", design}}));
    CHECK_PROBLEM(path, o, "/start/design/airfoils/0/file", "cannot open the polar file '" + (path.parent_path() / long_name).string() + "': " + rule);
  }
  SECTION("resource histogram") {
    const json energy = {{"speeds_mps", {1.0, 2.0}}, {"rated_power_W", 5e5}, {"resource", long_name}};
    const auto [path, o] = study_input.load("resource", with(minimal_study(), "/objective", {{"max-energy", energy}}));
    CHECK_PROBLEM(path, o, "/objective/max-energy/resource", "cannot open the resource histogram '" + (path.parent_path() / long_name).string() + "': " + rule);
  }
}

TEST_CASE("file access: a blade file's polar path may be too long for the system", "[io][file_access][blade_file]") {
  json b = hydrobem::test::shipped_blade_json("rm1.json");
  b["airfoils"]["NACA6_1000"]["file"] = long_name;
  const fs::path path = hydrobem::test::write_temp("file-access", "blade", "blade.json", b.dump(2));
  const Outcome o = capture([&] { hydrobem::io::read_blade_file(path.string()); });
  CHECK_PROBLEM(path, o, "/airfoils/NACA6_1000/file", "cannot open the polar file '" + (path.parent_path() / long_name).string() + "': " + rule);
}

TEST_CASE("file access: an input file's own long path names the file and the limit", "[io][file_access]") {
  const fs::path path = hydrobem::test::fresh_dir("file-access", "own") / long_name;
  const Outcome o = capture([&] { hydrobem::io::read_text_file(path.string()); });
  REQUIRE(o.threw);
  CHECK(o.file == path.string());
  CHECK_THAT(o.what, Contains(path.string() + ": cannot open file: " + rule));
}

TEST_CASE("file access: an output file's long name is refused naming its option, and nothing is created", "[io][file_access][output]") {
  const fs::path dir = hydrobem::test::fresh_dir("file-access", "output");
  const fs::path path = dir / long_name;
  const Outcome o = capture([&] { hydrobem::io::OutputFile out(path.string(), "-o"); });
  REQUIRE(o.threw);
  CHECK(o.file == "command line");
  CHECK_THAT(o.what, Contains("command line: -o: '" + path.string() + "': cannot create the output file: " + rule));
  CHECK(fs::is_empty(dir));
  // A name that fits is written, though its temporary's would not fit unshortened.
  const fs::path fits = dir / (std::string(251, 'f') + ".csv");
  {
    hydrobem::io::OutputFile out(fits.string(), "-o");
    out.write("x\n");
    out.commit();
  }
  CHECK(hydrobem::test::slurp(fits) == "x\n");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
}

// Found by reading the readers for the fuzz targets: /dev/zero as an input was read until memory ran out,
// a directory read as empty text ("invalid JSON ... unexpected end of input").
TEST_CASE("file access: a device or a directory given as an input is refused at once, a pipe is read", "[io][file_access]") {
  const Outcome device = capture([] { hydrobem::io::read_text_file("/dev/zero"); });
  REQUIRE(device.threw);
  CHECK(device.file == "/dev/zero");
  CHECK_THAT(device.what, Contains("/dev/zero: is not a regular file (a device or a socket)"));

  const fs::path dir = hydrobem::test::fresh_dir("file-access", "directory");
  const Outcome directory = capture([&] { hydrobem::io::read_text_file(dir.string()); });
  REQUIRE(directory.threw);
  CHECK_THAT(directory.what, Contains(dir.string() + ": is a directory, not a file"));

  // A shell's <(...) is a pipe: its bytes are read like a file's.
  const fs::path fifo = dir / "blade.fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  std::thread writer([&] { std::ofstream(fifo) << "abc\n"; });
  const std::string text = hydrobem::io::read_text_file(fifo.string());
  writer.join();
  CHECK(text == "abc\n");
}
