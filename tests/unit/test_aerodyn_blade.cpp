// AeroDyn v15 blade files: the RM1 file as written, and malformed copies of it.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "../support/input_files.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/aerodyn_blade.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Contains;
using hydrobem::io::AeroDynNode;
using hydrobem::io::read_aerodyn_blade;
using hydrobem::test::deg_to_rad;
using hydrobem::test::Outcome;
using hydrobem::test::replaced;
using hydrobem::test::slurp;

fs::path rm1() { return hydrobem::test::source("blades/rm1/MHK_RM1_AeroDyn_Blade.dat"); }

// Writes text as <tmp>/hydrobem-unit-<pid>/aerodyn-<name>/blade.dat.
fs::path write_temp(const std::string& name, const std::string& text) {
  return hydrobem::test::write_temp("aerodyn", name, "blade.dat", text);
}

Outcome try_read(const fs::path& p) {
  return hydrobem::test::capture([&] { read_aerodyn_blade(p.string()); });
}

// Node 7 of the RM1 file (line 13), as written.
const std::string node7 =
    "1.650     0.00        0.00        0.00         12.86       1.704       6          0.0      0.2287   0.0250      "
    "0.17802    0.0      0.0      0.0      0.0      0.0\n";

}  // namespace

TEST_CASE("aerodyn blade: the RM1 file as written", "[io][aerodyn]") {
  const auto nodes = read_aerodyn_blade(rm1().string());
  REQUIRE(nodes.size() == 32);  // NumBlNds on line 4

  // Line 7, node 1: "0.000 ... 12.86  0.800  1"
  CHECK(nodes[0].span == 0.0);
  CHECK(nodes[0].chord == 0.8);
  CHECK(nodes[0].twist == Approx(12.86 * deg_to_rad).epsilon(1e-15));
  CHECK(nodes[0].airfoil_id == 1);
  CHECK(nodes[0].line == 7);

  // Line 13, node 7: "1.650 ... 12.86  1.704  6"
  CHECK(nodes[6].span == 1.65);
  CHECK(nodes[6].chord == 1.704);
  CHECK(nodes[6].twist == Approx(12.86 * deg_to_rad).epsilon(1e-15));
  CHECK(nodes[6].airfoil_id == 6);
  CHECK(nodes[6].line == 13);

  // Line 14, node 8: "1.950 ... 11.54  1.662  7"
  CHECK(nodes[7].span == 1.95);
  CHECK(nodes[7].chord == 1.662);
  CHECK(nodes[7].twist == Approx(11.54 * deg_to_rad).epsilon(1e-15));
  CHECK(nodes[7].airfoil_id == 7);

  // Line 16, node 10: "2.550 ... 9.50  1.577  9"
  CHECK(nodes[9].span == 2.55);
  CHECK(nodes[9].chord == 1.577);
  CHECK(nodes[9].airfoil_id == 9);

  // Line 38, node 32: "9.000 ... 2.18  0.626  9"
  CHECK(nodes[31].span == 9.0);
  CHECK(nodes[31].chord == 0.626);
  CHECK(nodes[31].twist == Approx(2.18 * deg_to_rad).epsilon(1e-15));
  CHECK(nodes[31].airfoil_id == 9);
  CHECK(nodes[31].line == 38);

  for (std::size_t i = 1; i < nodes.size(); ++i) {
    CHECK(nodes[i].span > nodes[i - 1].span);
    CHECK(nodes[i].line == nodes[i - 1].line + 1);
  }
}

TEST_CASE("aerodyn blade: columns are found by name in any order", "[io][aerodyn]") {
  const std::string text =
      "---- AERODYN v15 BLADE DEFINITION ----\n"
      "comment\n"
      "====== Blade Properties ======\n"
      "3   NumBlNds  - Number of blade nodes\n"
      "BlAFID\tBlChord\tBlTwist\tBlSpn\n"
      "(-)\t(m)\t(deg)\t(m)\n"
      "1\t1.5\t10\t0\n"
      "2\t1.2\t5\t2.5\n"
      "2\t0.9\t-1.5\t5\n";
  const fs::path p = write_temp("reordered", text);
  const auto nodes = read_aerodyn_blade(p.string());
  REQUIRE(nodes.size() == 3);
  CHECK(nodes[1].span == 2.5);
  CHECK(nodes[1].chord == 1.2);
  CHECK(nodes[1].twist == Approx(5.0 * deg_to_rad).epsilon(1e-15));
  CHECK(nodes[1].airfoil_id == 2);
  CHECK(nodes[2].twist == Approx(-1.5 * deg_to_rad).epsilon(1e-15));
  CHECK(nodes[2].line == 9);
}

TEST_CASE("aerodyn blade: NumBlNds larger than the rows present", "[io][aerodyn]") {
  const fs::path p = write_temp("numblnds-big", replaced(slurp(rm1()), "32        NumBlNds", "33        NumBlNds"));
  const auto o = try_read(p);
  CHECK_PROBLEM(p, o, "line 39", "file ends after 32 of NumBlNds = 33 nodes");
}

TEST_CASE("aerodyn blade: NumBlNds must be an integer >= 1", "[io][aerodyn]") {
  for (const std::string n : {"0", "-3", "2.5", "many"}) {
    INFO(n);
    const fs::path p = write_temp("numblnds-bad", replaced(slurp(rm1()), "32        NumBlNds", n + "        NumBlNds"));
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "line 4", "NumBlNds must be an integer >= 1");
  }
}

TEST_CASE("aerodyn blade: no NumBlNds keyword", "[io][aerodyn]") {
  const fs::path p = write_temp("no-keyword", "just\nsome text\n");
  const auto o = try_read(p);
  REQUIRE(o.threw);
  CHECK(o.file == p.string());
  CHECK_THAT(o.what, Contains(p.string()) && Contains("NumBlNds not found"));
}

TEST_CASE("aerodyn blade: non-numeric BlChord names the line", "[io][aerodyn]") {
  const fs::path p = write_temp("chord-text",
                                replaced(slurp(rm1()), node7, replaced(node7, "1.704", "1.7O4")));  // letter O
  const auto o = try_read(p);
  CHECK_PROBLEM(p, o, "line 13", "BlChord is missing or not a finite number");
  CHECK(o.problems.size() == 1);
}

TEST_CASE("aerodyn blade: missing BlAFID column", "[io][aerodyn]") {
  const fs::path p = write_temp("no-afid", replaced(slurp(rm1()), "BlAFID", "BlAFXX"));
  const auto o = try_read(p);
  CHECK_PROBLEM(p, o, "line 5", "BlAFID");
}

TEST_CASE("aerodyn blade: BlAFID must be an integer >= 1", "[io][aerodyn]") {
  for (const std::string id : {"0", "2.5", "-1"}) {
    INFO(id);
    std::string row = node7;
    row.replace(row.find("1.704       6"), 13, "1.704       " + id);
    const fs::path p = write_temp("afid-bad", replaced(slurp(rm1()), node7, row));
    const auto o = try_read(p);
    CHECK_PROBLEM(p, o, "line 13", "BlAFID must be an integer >= 1");
  }
}

TEST_CASE("aerodyn blade: a short row lacks the later columns", "[io][aerodyn]") {
  const fs::path p = write_temp("short-row", replaced(slurp(rm1()), node7, "1.650     0.00        0.00        0.00         12.86\n"));
  const auto o = try_read(p);
  CHECK_PROBLEM(p, o, "line 13", "BlChord is missing");
  CHECK_PROBLEM(p, o, "line 13", "BlAFID is missing");
}

TEST_CASE("aerodyn blade: every bad row is reported together", "[io][aerodyn]") {
  std::string text = slurp(rm1());
  text = replaced(text, node7, replaced(node7, "12.86", "twelve"));                       // line 13, BlTwist
  text = replaced(text, "4.350     0.00        0.00        0.00         6.04        1.322",
                  "4.350     0.00        0.00        0.00         6.04        nan  ");  // line 22, BlChord
  const fs::path p = write_temp("multi", text);
  const auto o = try_read(p);
  CHECK_PROBLEM(p, o, "line 13", "BlTwist");
  CHECK_PROBLEM(p, o, "line 22", "BlChord");
  CHECK(o.problems.size() == 2);
}

TEST_CASE("aerodyn blade: a missing file is an input error naming it", "[io][aerodyn]") {
  const fs::path p = fs::temp_directory_path() / ("hydrobem-unit-" + std::to_string(::getpid())) / "no_such_blade.dat";
  const auto o = try_read(p);
  REQUIRE(o.threw);
  CHECK_THAT(o.what, Contains("no_such_blade.dat") && Contains("cannot open"));
}

TEST_CASE("aerodyn blade: span, chord and twist beyond their physical range name the line and the value", "[io][aerodyn][ranges]") {
  std::string row = replaced(node7, "1.704", "1e308");  // BlChord
  row = replaced(row, "12.86", "400.0");               // BlTwist
  const fs::path p = write_temp("ranges", replaced(slurp(rm1()), node7, row));
  const auto o = try_read(p);
  CHECK_PROBLEM(p, o, "line 13", "BlChord (m) must lie within (0, 500] (got 1e+308)");
  CHECK_PROBLEM(p, o, "line 13", "BlTwist (deg) must lie within [-180, 180] (got 400)");
  CHECK(o.problems.size() == 2);
}
