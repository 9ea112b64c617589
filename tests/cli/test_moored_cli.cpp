// The moored turbine at the command line (issue 19 acceptance 8 and the commands): every class of bad body or
// mooring block, each a one-key change to the thesis OCT case, exits 2 naming the case file, the pointer and
// the rule before any step, with nothing written; `equilibrium` streams one row per speed, the same bytes on
// any thread count; `simulate` adds the body's and the line's channels.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../support/input_files.hpp"
#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace hydrobem::test;

json oct_case() {
  std::ifstream in(source_path("tests/moored/cases/oct_catenary.json"));
  REQUIRE(in);
  json c = json::parse(in);
  c["blade"] = source_path("blades/snmrec-3m.json");
  c["time"]["duration_s"] = 0.2;
  return c;
}

struct Bad {
  const char* what;
  std::function<void(json&)> change;
  const char* pointer;
  const char* rule;
};

const std::vector<Bad> bad_blocks{
    {"no mass", [](json& c) { c["body"]["mass_kg"] = 0; }, "/body/mass_kg", "must be > 0"},
    {"negative volume", [](json& c) { c["body"]["displaced_volume_m3"] = -1.6; }, "/body/displaced_volume_m3", "must be > 0"},
    {"inertia not positive definite", [](json& c) { c["body"]["inertia_kgm2"]["xz"] = 3000; }, "/body/inertia_kgm2", "positive definite"},
    {"inertia no body has", [](json& c) { c["body"]["inertia_kgm2"]["xx"] = 5768.9; }, "/body/inertia_kgm2", "no body has"},
    {"a zero moment of inertia", [](json& c) { c["body"]["inertia_kgm2"]["zz"] = 0; }, "/body/inertia_kgm2/zz", "must be > 0"},
    {"a member without diameter", [](json& c) { c["body"]["members"][0]["diameter_m"] = 0; }, "/body/members/0/diameter_m", "must be > 0"},
    {"a member of no length", [](json& c) { c["body"]["members"][0]["end_b_m"] = {0, 0, 0}; }, "/body/members/0/end_b_m", "must differ"},
    {"a member through the surface", [](json& c) { c["body"]["members"][0]["end_b_m"] = {-2.805, 0, 25}; }, "/body/members/0",
     "pierces the surface"},
    {"the rotor's tips above the surface", [](json& c) { c["body"]["initial"]["position_m"] = {0, 0, -1}; },
     "/body/initial/position_m/2", "above the mean surface"},
    {"a DOF named twice", [](json& c) { c["body"]["free_dof"] = {"surge", "surge"}; }, "/body/free_dof/1", "names a DOF twice"},
    {"an unknown DOF", [](json& c) { c["body"]["free_dof"] = {"spin"}; }, "/body/free_dof/0", "\"surge\""},
    {"an unknown start", [](json& c) { c["body"]["initial"]["from"] = "rest"; }, "/body/initial/from", "\"given\" or \"equilibrium\""},
    {"a misspelt key", [](json& c) { c["body"]["masss_kg"] = 1; }, "/body/masss_kg", "unknown key"},
    {"body beside body_motion", [](json& c) { c["body_motion"] = "fixed"; }, "/body_motion", "must not be given with /body"},
    {"body beside a yaw schedule", [](json& c) { c["yaw_deg"] = 10; }, "/yaw_deg", "must not be given with /body"},
    {"a hub depth against the body's", [](json& c) { c["hub_depth_m"] = 30; }, "/hub_depth_m", "the body's start sets the hub depth"},
    {"zero segments", [](json& c) { c["mooring"]["lines"][0]["segments"] = 0; }, "/mooring/lines/0/segments", "must be >= 1"},
    {"an anchor below the seabed", [](json& c) { c["mooring"]["lines"][0]["anchor_m"] = {-105, 0, -400}; }, "/mooring/lines/0/anchor_m/2",
     "below the seabed"},
    {"an anchor above the surface", [](json& c) { c["mooring"]["lines"][0]["anchor_m"] = {-105, 0, 5}; }, "/mooring/lines/0/anchor_m/2",
     "above the mean surface"},
    {"a fairlead above the surface", [](json& c) { c["mooring"]["lines"][0]["fairlead_m"] = {-3.03, 0, 30}; },
     "/mooring/lines/0/fairlead_m", "above the mean surface"},
    {"a line too short to reach", [](json& c) { c["mooring"]["lines"][0]["length_m"] = 50; }, "/mooring/lines/0/length_m",
     "stretch a line's EA describes"},
    {"a catenary that floats", [](json& c) { c["mooring"]["lines"][0]["mass_per_length_kgpm"] = 1.0; },
     "/mooring/lines/0/mass_per_length_kgpm", "must sink"},
    {"no axial stiffness", [](json& c) { c["mooring"]["lines"][0]["ea_N"] = 0; }, "/mooring/lines/0/ea_N", "must be > 0"},
    {"an unknown line model", [](json& c) { c["mooring"]["lines"][0]["model"] = "chain"; }, "/mooring/lines/0/model", "\"lumped-mass\""},
    {"two lines of one name", [](json& c) { c["mooring"]["lines"].push_back(c["mooring"]["lines"][0]); }, "/mooring/lines/1/name",
     "must be unique"},
    {"a line step above the stability limit",
     [](json& c) {
       c["mooring"]["lines"][0]["model"] = "lumped-mass";
       c["mooring"]["line_step_s"] = 0.005;
     },
     "/mooring/line_step_s", "stability limit"},
    {"a line step above the time step", [](json& c) { c["mooring"]["line_step_s"] = 0.02; }, "/mooring/line_step_s",
     "must be <= time/step_s"},
    {"a negative seabed stiffness", [](json& c) { c["mooring"]["seabed"] = {{"stiffness_Pa_per_m", -1}}; },
     "/mooring/seabed/stiffness_Pa_per_m", "must be >= 0"},
    {"no lines", [](json& c) { c["mooring"]["lines"] = json::array(); }, "/mooring/lines", "non-empty array"},
};

}  // namespace

TEST_CASE("moored CLI: every class of bad body or mooring block exits 2 naming the file, pointer and rule, writing nothing",
          "[cli][moored]") {
  CHECK(bad_blocks.size() >= 20);
  for (const Bad& b : bad_blocks) {
    json c = oct_case();
    b.change(c);
    const std::string dir = temp_dir(std::string("moored-bad-") + std::to_string(&b - bad_blocks.data()));
    write_text(fs::path(dir) / "case.json", c.dump(2));
    const CliResult r = run_cli("simulate case.json -o series.csv --summary summary.json", dir);
    INFO(b.what << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(std::string("case.json: ") + b.pointer + ":") != std::string::npos);
    CHECK(r.err.find(b.rule) != std::string::npos);
    CHECK(dir_listing(dir) == std::vector<std::string>{"case.json"});
    // The equilibrium reads the same file the same way.
    const CliResult e = run_cli("equilibrium case.json --speeds 1.6 -o table.csv", dir);
    CHECK(e.exit_code == 2);
    CHECK(dir_listing(dir) == std::vector<std::string>{"case.json"});
  }
}

TEST_CASE("moored CLI: equilibrium streams a row per speed, the same bytes on one thread and two", "[cli][moored]") {
  const std::string dir = temp_dir("moored-equilibrium");
  write_text(fs::path(dir) / "case.json", oct_case().dump(2));
  const CliResult one = run_cli("equilibrium case.json --speeds 0.5:2.5:0.5 --threads 1 -o one.csv", dir);
  const CliResult two = run_cli("equilibrium case.json --speeds 0.5:2.5:0.5 --threads 2 -o two.csv", dir);
  INFO(one.err << two.err);
  REQUIRE(one.exit_code == 0);
  REQUIRE(two.exit_code == 0);
  const std::string a = slurp(fs::path(dir) / "one.csv"), b = slurp(fs::path(dir) / "two.csv");
  CHECK(a == b);
  const auto rows = parse_csv(a);
  REQUIRE(rows.size() == 6);
  const std::vector<std::string> head{"speed_mps", "x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg"};
  for (std::size_t k = 0; k < head.size(); ++k) CHECK(rows[0][k] == head[k]);
  CHECK(rows[0][7] == "line_cable_fairlead_tension_N");
  const auto column = [&](const std::string& name) {
    for (std::size_t k = 0; k < rows[0].size(); ++k)
      if (rows[0][k] == name) return k;
    FAIL("no column " << name);
    return std::size_t{0};
  };
  // Every speed converged; the tension grows with the speed and the rotor's torque rolls the body more.
  double last_tension = 0.0, last_roll = -1.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    CHECK(rows[i][column("converged")] == "1");
    const double tension = std::stod(rows[i][column("line_cable_fairlead_tension_N")]), roll = std::stod(rows[i][column("roll_deg")]);
    if (i > 2) CHECK(tension > last_tension);
    if (i > 2) CHECK(roll > last_roll);
    last_tension = tension, last_roll = roll;
  }
  // A case without a body has no equilibrium to find.
  json fixed = oct_case();
  fixed.erase("body");
  write_text(fs::path(dir) / "fixed.json", fixed.dump(2));
  const CliResult none = run_cli("equilibrium fixed.json --speeds 1.6", dir);
  CHECK(none.exit_code == 2);
  CHECK(none.err.find("fixed.json: /body:") != std::string::npos);
}

TEST_CASE("moored CLI: simulate writes the body's and the line's channels after the rotor's, the same bytes on one thread and two",
          "[cli][moored]") {
  const std::string dir = temp_dir("moored-simulate");
  json c = oct_case();
  c["time"]["duration_s"] = 1.0;
  write_text(fs::path(dir) / "case.json", c.dump(2));
  const CliResult r = run_cli("simulate case.json -o series.csv --summary summary.json --threads 1", dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto rows = parse_csv(slurp(fs::path(dir) / "series.csv"));
  REQUIRE(rows.size() == 102);
  const auto& h = rows[0];
  CHECK(std::find(h.begin(), h.end(), "body_z_m") != h.end());
  CHECK(std::find(h.begin(), h.end(), "body_roll_deg") != h.end());
  CHECK(std::find(h.begin(), h.end(), "line_cable_fairlead_tension_N") != h.end());
  CHECK(std::find(h.begin(), h.end(), "load_weight_buoyancy_fz_N") != h.end());
  for (std::size_t i = 1; i < rows.size(); ++i) {
    REQUIRE(rows[i].size() == h.size());
    for (const auto& cell : rows[i])
      if (!cell.empty()) CHECK(std::isfinite(std::stod(cell)));
  }
  const json s = json::parse(slurp(fs::path(dir) / "summary.json"));
  CHECK(s["channels"].contains("body_z_m"));
  CHECK(s["channels"]["line_cable_fairlead_tension_N"]["mean"].get<double>() > 0.0);
  // The body and a lumped line advance beside the rotor's step on the second thread: the same bytes.
  c["mooring"]["lines"][0]["model"] = "lumped-mass";
  c["mooring"]["lines"][0]["segments"] = 20;
  c["time"]["duration_s"] = 0.5;
  write_text(fs::path(dir) / "lumped.json", c.dump(2));
  const CliResult one = run_cli("simulate lumped.json -o one.csv --threads 1", dir);
  const CliResult two = run_cli("simulate lumped.json -o two.csv --threads 2", dir);
  INFO(one.err << two.err);
  REQUIRE(one.exit_code == 0);
  REQUIRE(two.exit_code == 0);
  const std::string a = slurp(fs::path(dir) / "one.csv");
  CHECK(parse_csv(a).size() == 52);
  CHECK(a == slurp(fs::path(dir) / "two.csv"));
}

TEST_CASE("moored CLI: slack water (a current of 0) runs, fixed or moored, with empty coefficients and a warning", "[cli][moored]") {
  const std::string dir = temp_dir("moored-slack");
  json moored = oct_case();
  moored["current_speed_mps"] = 0;
  moored["time"]["duration_s"] = 1.0;
  json fixed = moored;
  fixed.erase("body");
  fixed.erase("mooring");
  json step = fixed;
  step["current_speed_mps"] = {{"table", {{0, 1.6}, {0.5, 0}}}, {"interpolation", "step"}};
  for (const auto& [name, c] : {std::pair<std::string, json>{"moored", moored}, {"fixed", fixed}, {"step", step}}) {
    write_text(fs::path(dir) / (name + ".json"), c.dump(2));
    const CliResult r = run_cli("simulate " + name + ".json -o " + name + ".csv --threads 1", dir);
    INFO(name << ": " << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.find("slack water") != std::string::npos);
    const auto rows = parse_csv(slurp(fs::path(dir) / (name + ".csv")));
    const auto& h = rows[0];
    const std::size_t cp = std::find(h.begin(), h.end(), "cp") - h.begin(), u = std::find(h.begin(), h.end(), "current_speed_mps") - h.begin();
    for (std::size_t i = 1; i < rows.size(); ++i)
      for (std::size_t k = 0; k < rows[i].size(); ++k) {
        if (rows[i][k].empty()) {
          CHECK(std::stod(rows[i][u]) == 0.0);  // only the coefficients without a current are empty
          CHECK((k == cp || h[k] == "ct" || h[k].find("gyro") == 0 || h[k] == "min_cavitation_margin"));
        } else {
          CHECK(std::isfinite(std::stod(rows[i][k])));
        }
      }
  }
  // The equilibrium in slack water: the body floats up against its line.
  write_text(fs::path(dir) / "eq.json", oct_case().dump(2));
  const CliResult e = run_cli("equilibrium eq.json --speeds 0 --columns speed_mps,z_m,converged -o eq.csv", dir);
  REQUIRE(e.exit_code == 0);
  const auto rows = parse_csv(slurp(fs::path(dir) / "eq.csv"));
  REQUIRE(rows.size() == 2);
  CHECK(rows[1][2] == "1");
}
