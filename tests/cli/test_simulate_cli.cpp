// `hydrobem simulate` as a user runs it (issue 7): bad case files exit 2 naming the file and the JSON pointer
// (or the other file and its line), every problem at once, before any step and without touching -o or
// --summary; the series header, row count and coefficients; bytes identical for any --threads; --help.
// Every case is short (RM1, a coarse mesh, a few hundred steps at most): each run takes well under 0.2 s.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../support/input_files.hpp"
#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Contains;
using nlohmann::json;
using hydrobem::test::parse_csv;
using Series = hydrobem::test::Table;
constexpr auto series = hydrobem::test::table;
using hydrobem::test::distinct_names;
using hydrobem::test::run_cli;
using hydrobem::test::slice;
using hydrobem::test::slurp;
using hydrobem::test::source_path;
using hydrobem::test::temp_dir;
using hydrobem::test::write_text;

constexpr double pi = 3.14159265358979323846;

const std::string series_header =
    "time_s,azimuth_deg,rpm,current_speed_mps,yaw_deg,pitch_deg,power_W,torque_Nm,thrust_N,fy_N,fz_N,tilt_moment_Nm,"
    "yaw_moment_Nm,cp,ct,mean_axial_induction,tau1_s,blade1_root_flap_Nm,blade1_root_edge_Nm,gyro_tilt_Nm,gyro_yaw_Nm,"
    "min_cavitation_margin,surface_elevation_hub_m,wave_u_hub_mps,wave_w_hub_mps";  // issue 7's, then issue 9's

using hydrobem::test::q;

using hydrobem::test::dir_listing;

// A valid one-second case: RM1 (by absolute path) at TSR 7 in 2 m/s, 20 steps of 0.05 s, 8 azimuths.
json small_case() {
  return {{"schema_version", 1},
          {"blade", source_path("blades/rm1.json")},
          {"time", {{"step_s", 0.05}, {"duration_s", 1}}},
          {"mesh", {{"azimuths", 8}}},
          {"rotor_speed_rpm", 13.369},
          {"current_speed_mps", 2.0}};
}

// The determinism case of the brief: 0.05 s x 200 steps, 12 azimuths, 15° yaw, power-law shear 1/7, a harmonic
// surge, an rpm step at 5 s; a row every 4 steps.
json transient_case() {
  json c = json::parse(R"({
    "schema_version": 1,
    "time": { "step_s": 0.05, "duration_s": 10, "output_every": 4 },
    "mesh": { "azimuths": 12 },
    "initial_wake": "steady",
    "rotor_speed_rpm": { "table": [[0, 13.369], [5, 9.5]], "interpolation": "step" },
    "current_speed_mps": 2.0,
    "yaw_deg": 15,
    "shear": "power:7",
    "body_motion": { "harmonic": [{ "dof": "surge", "amplitude": 0.3, "period_s": 4, "phase_deg": 30 }] } })");
  c["blade"] = source_path("blades/rm1.json");
  return c;
}

// The summary without the two fields that depend on the machine's speed.
json summary_without_timing(const std::string& text) {
  json j = json::parse(text);
  REQUIRE(j.contains("wall_time_s"));
  REQUIRE(j.contains("steps_per_second"));
  j.erase("wall_time_s");
  j.erase("steps_per_second");
  return j;
}

// ---------------------------------------------------------------------------------------------
// Bad case files

// One class of bad case file: how small_case() is spoiled (or the raw text written instead), the files beside
// it, and what stderr must say: `file` (the case file unless given) followed by ": " + where, and `part`.
struct BadCase {
  std::string name;
  std::function<void(json&)> spoil;
  std::string where, part;
  std::map<std::string, std::string> extra_files = {};
  std::string file = "case.json";
  std::string raw = "";
};

// The blade file of RM1 with station 3's chord negative.
std::string bad_rm1_blade() {
  json b = hydrobem::test::shipped_blade_json("rm1.json");
  b["stations"][3]["chord_m"] = -1.0;
  return b.dump(2);
}

const std::string motion_header = "time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg\n";

std::vector<BadCase> bad_cases() {
  const json harmonic_twist = json::parse(R"({"harmonic": [{"dof": "twist", "amplitude": 1, "period_s": 4}]})");
  return {
      {"string step", [](json& c) { c["time"]["step_s"] = "0.05"; }, "/time/step_s", "must be a number (got string)"},
      {"time not an object", [](json& c) { c["time"] = 10; }, "/time", "must be an object"},
      {"boolean as string", [](json& c) { c["dynamic_wake"] = "yes"; }, "/dynamic_wake", "must be true or false"},
      {"zero step", [](json& c) { c["time"]["step_s"] = 0; }, "/time/step_s", "must be > 0 (got 0)"},
      {"negative step", [](json& c) { c["time"]["step_s"] = -0.05; }, "/time/step_s", "must be > 0 (got -0.05)"},
      {"negative duration", [](json& c) { c["time"]["duration_s"] = -1; }, "/time/duration_s", "must be > 0 (got -1)"},
      {"step not dividing the duration", [](json& c) { c["time"]["step_s"] = 0.03; }, "/time/duration_s",
       "must be a whole number of steps"},
      {"output_every 0", [](json& c) { c["time"]["output_every"] = 0; }, "/time/output_every", "must be >= 1 (got 0)"},
      {"non-increasing schedule times",
       [](json& c) { c["rotor_speed_rpm"] = {{"table", {{0, 13}, {0.5, 8}, {0.5, 7}}}}; }, "/rotor_speed_rpm/table/2/0",
       "t_s must be strictly increasing (got 0.5 after 0.5)"},
      {"negative schedule time", [](json& c) { c["current_speed_mps"] = {{"table", {{-1, 2.0}}}}; },
       "/current_speed_mps/table/0/0", "must be >= 0 (got -1)"},
      {"schedule row of three", [](json& c) { c["pitch_deg"] = {{"table", {{0, 1}, {0.5, 2, 3}}}}; }, "/pitch_deg/table/1",
       "exactly 2 numbers (got 3 elements)"},
      {"unknown top-level key", [](json& c) { c["rpm"] = 10; }, "/rpm", "unknown key"},
      {"unknown key in /time", [](json& c) { c["time"]["stepsize"] = 0.1; }, "/time/stepsize", "unknown key"},
      {"unknown key in a harmonic",
       [](json& c) { c["body_motion"] = json::parse(R"({"harmonic": [{"dof": "heave", "amplitude": 1, "period_s": 5, "freq": 1}]})"); },
       "/body_motion/harmonic/0/freq", "unknown key"},
      {"unknown key in a schedule", [](json& c) { c["pitch_deg"] = {{"table", {{0, 1}}}, {"interp", "linear"}}; },
       "/pitch_deg/interp", "unknown key"},
      {"missing blade file", [](json& c) { c["blade"] = "no_such_rotor.json"; }, "/blade", "no such blade file"},
      {"bad blade file", [](json& c) { c["blade"] = "blade.json"; }, "/stations/3/chord_m", "must be > 0",
       {{"blade.json", bad_rm1_blade()}}, "blade.json"},
      {"unknown DOF", [=](json& c) { c["body_motion"] = harmonic_twist; }, "/body_motion/harmonic/0/dof",
       R"(must be "surge", "sway", "heave", "roll", "pitch" or "yaw" (got "twist"))"},
      {"both rotor_speed_rpm and rotor",
       [](json& c) { c["rotor"] = {{"initial_rpm", 0}, {"inertia_kgm2", 1e5}, {"generator", {{"k_opt", 1.0}}}}; },
       "/rotor", "must not be given with /rotor_speed_rpm"},
      {"neither rotor_speed_rpm nor rotor", [](json& c) { c.erase("rotor_speed_rpm"); }, "/rotor_speed_rpm", "is required"},
      {"missing current", [](json& c) { c.erase("current_speed_mps"); }, "/current_speed_mps", "is required"},
      {"generator with k_opt and torque_table",
       [](json& c) {
         c.erase("rotor_speed_rpm");
         c["rotor"] = {{"initial_rpm", 0}, {"inertia_kgm2", 1e5}, {"generator", {{"k_opt", 1.0}, {"torque_table", {{0, 0}, {10, 1}}}}}};
       },
       "/rotor/generator", "must give k_opt or torque_table, not both"},
      {"bad interpolation", [](json& c) { c["pitch_deg"] = {{"table", {{0, 1}, {0.5, 2}}}, {"interpolation", "cubic"}}; },
       "/pitch_deg/interpolation", R"(must be "step" or "linear" (got "cubic"))"},
      {"bad initial_wake", [](json& c) { c["initial_wake"] = "warm"; }, "/initial_wake", R"((got "warm"))"},
      {"bad skew", [](json& c) { c["skew"] = "coleman"; }, "/skew", R"(must be "pitt-peters", "glauert" or "none" (got "coleman"))"},
      {"bad high_induction", [](json& c) { c["high_induction"] = "glauert"; }, "/high_induction", R"((got "glauert"))"},
      {"bad body_motion string", [](json& c) { c["body_motion"] = "floating"; }, "/body_motion", R"((got "floating"))"},
      {"out-of-range yaw", [](json& c) { c["yaw_deg"] = 95; }, "/yaw_deg", "must be <= 89 (got 95)"},
      {"out-of-range yaw in a table", [](json& c) { c["yaw_deg"] = {{"table", {{0, 0}, {0.5, -90}}}}; }, "/yaw_deg/table/1/1",
       "must be >= -89 (got -90)"},
      {"negative current", [](json& c) { c["current_speed_mps"] = -0.5; }, "/current_speed_mps", "must be >= 0 (got -0.5)"},
      {"too few azimuths", [](json& c) { c["mesh"]["azimuths"] = 3; }, "/mesh/azimuths", "must be >= 4 (got 3)"},
      {"summary window reversed", [](json& c) { c["summary"] = {{"window_s", {0.8, 0.5}}}; }, "/summary/window_s",
       "must have t0 < t1"},
      {"summary window beyond the duration", [](json& c) { c["summary"] = {{"window_s", {0, 5}}}; }, "/summary/window_s/1",
       "must be <= /time/duration_s = 1"},
      {"summary window not a pair", [](json& c) { c["summary"] = {{"window_s", 0.5}}; }, "/summary/window_s",
       "must be [t0_s, t1_s]"},
      {"bad motion table", [](json& c) { c["body_motion"] = {{"table", "motion.csv"}}; }, "line 3",
       "surge_m must be a finite number (got 'x')",
       {{"motion.csv", motion_header + "0,0,0,0,0,0,0\n0.5,x,0,0,0,0,0\n1,0,0,0,0,0,0\n"}}, "motion.csv"},
      {"motion table times not increasing", [](json& c) { c["body_motion"] = {{"table", "motion.csv"}}; }, "line 4",
       "time_s must be strictly increasing",
       {{"motion.csv", motion_header + "0,0,0,0,0,0,0\n0.5,0,0,0,0,0,0\n0.5,0,0,0,0,0,0\n"}}, "motion.csv"},
      {"missing motion table", [](json& c) { c["body_motion"] = {{"table", "no_such_motion.csv"}}; }, "/body_motion/table",
       "no such motion table"},
      {"bad shear spec", [](json& c) { c["shear"] = "cubic"; }, "/shear", "expected uniform, power:ALPHA, log:Z0 or table:FILE.csv"},
      {"negative power-law exponent", [](json& c) { c["shear"] = "power:-3"; }, "/shear", "must be > 0"},
      {"bad shear table", [](json& c) { c["shear"] = "table:shear.csv"; }, "line 4",
       "z_m must lie within [0, 11000] m above the seabed (got -5)", {{"shear.csv", "z_m,speed_mps\n0,0\n20,2\n-5,1\n"}},
       "shear.csv"},
      {"schema_version 2", [](json& c) { c["schema_version"] = 2; }, "/schema_version", "must be 1 (got 2)"},
      {"hub below the seabed", [](json& c) { c["hub_depth_m"] = 60; }, "/hub_depth_m", "must be < the water depth 50 m (got 60)"},
      {"invalid JSON", nullptr, "line 1, column", "invalid JSON", {}, "case.json", R"({ "schema_version": 1, })"},
      {"number overflowing a double", nullptr, "line 1", "number overflow", {}, "case.json",
       R"({ "schema_version": 1, "current_speed_mps": 1e400 })"},
  };
}

// Writes the bad case (and its extra files) into a fresh directory; returns that directory.
std::string write_bad_case(const BadCase& b, const std::string& tag) {
  std::string dir_name = "sim-bad-" + tag + "-" + b.name;
  std::replace(dir_name.begin(), dir_name.end(), ' ', '-');
  const std::string dir = temp_dir(dir_name);
  json c = small_case();
  if (b.spoil) b.spoil(c);
  write_text(dir + "/case.json", b.raw.empty() ? c.dump(2) : b.raw);
  for (const auto& [name, text] : b.extra_files) write_text(dir + "/" + name, text);
  return dir;
}

// Runs every bad case of `cases` twice: with -o and --summary targets that do not exist (absolute paths; they
// must not exist afterwards, no temporary left) and with existing targets (relative paths, run in the case's
// directory, 2 threads; their bytes must be untouched).
void check_bad_cases(const std::vector<BadCase>& cases) {
  const std::string old_series = "this series was here before\n1,2,3\n", old_summary = "{\"old\": true}\n";
  for (const auto& b : cases) {
    INFO("case: " << b.name);
    {
      const std::string dir = write_bad_case(b, "new");
      const std::vector<std::string> before = dir_listing(dir);
      const auto r = run_cli("simulate " + q(dir + "/case.json") + " -o " + q(dir + "/series.csv") + " --summary " +
                             q(dir + "/summary.json"));
      INFO("stderr: " << r.err);
      CHECK(r.exit_code == 2);
      CHECK_THAT(r.err, Contains(dir + "/" + b.file + ": " + b.where) && Contains(b.part));
      CHECK_THAT(r.err, !Contains("internal error"));
      CHECK(r.out.empty());
      CHECK_FALSE(fs::exists(dir + "/series.csv"));
      CHECK_FALSE(fs::exists(dir + "/summary.json"));
      CHECK(dir_listing(dir) == before);
    }
    {
      const std::string dir = write_bad_case(b, "keep");
      write_text(dir + "/series.csv", old_series);
      write_text(dir + "/summary.json", old_summary);
      const std::vector<std::string> before = dir_listing(dir);
      const auto r = run_cli("simulate case.json -o series.csv --summary summary.json --threads 2", dir);
      INFO("stderr: " << r.err);
      CHECK(r.exit_code == 2);
      CHECK_THAT(r.err, Contains(b.file + ": " + b.where) && Contains(b.part));
      CHECK(slurp(dir + "/series.csv") == old_series);
      CHECK(slurp(dir + "/summary.json") == old_summary);
      CHECK(dir_listing(dir) == before);
    }
  }
}

}  // namespace

TEST_CASE("simulate cli: the small valid case runs and writes both outputs (control for the bad cases)", "[cli][simulate]") {
  const std::string dir = temp_dir("sim-control");
  write_text(dir + "/case.json", small_case().dump(2));
  write_text(dir + "/series.csv", "old series\n");
  const auto r = run_cli("simulate " + q(dir + "/case.json") + " -o " + q(dir + "/series.csv") + " --summary " +
                         q(dir + "/summary.json") + " --threads 1");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.empty());
  CHECK(r.err.empty());
  CHECK(slurp(dir + "/series.csv").rfind(series_header + "\n", 0) == 0);  // replaced
  CHECK(json::parse(slurp(dir + "/summary.json")).at("steps") == 20);
  CHECK(dir_listing(dir) == std::vector<std::string>{"case.json", "series.csv", "summary.json"});
}

TEST_CASE("simulate cli: there are at least 15 classes of bad case file - with distinct names", "[cli][simulate][errors]") {
  const auto cases = bad_cases();
  CHECK(cases.size() >= 15);
  CHECK(distinct_names(cases));
}

// Four slices of bad_cases(), each run with new and with existing targets (each slice well under 2 s).
TEST_CASE("simulate cli: bad case files 1 of 4 (types, time) exit 2 naming the pointer - outputs untouched", "[cli][simulate][errors]") {
  check_bad_cases(slice(bad_cases(), 0, 4));
}

TEST_CASE("simulate cli: bad case files 2 of 4 (schedules, unknown keys, blade file) exit 2 naming the pointer - outputs untouched", "[cli][simulate][errors]") {
  check_bad_cases(slice(bad_cases(), 1, 4));
}

TEST_CASE("simulate cli: bad case files 3 of 4 (rotor speed, enumerations, ranges) exit 2 naming the pointer - outputs untouched", "[cli][simulate][errors]") {
  check_bad_cases(slice(bad_cases(), 2, 4));
}

TEST_CASE("simulate cli: bad case files 4 of 4 (summary window, motion and shear tables, schema, JSON) exit 2 naming the file - outputs untouched", "[cli][simulate][errors]") {
  check_bad_cases(slice(bad_cases(), 3, 4));
}

TEST_CASE("simulate cli: a missing case file exits 2 naming it", "[cli][simulate][errors]") {
  const std::string dir = temp_dir("sim-missing-case");
  const auto r = run_cli("simulate " + q(dir + "/no_such_case.json") + " -o " + q(dir + "/series.csv") + " --summary " +
                         q(dir + "/summary.json"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains(dir + "/no_such_case.json") && Contains("cannot open"));
  CHECK(dir_listing(dir).empty());
}

TEST_CASE("simulate cli: every problem of a case file is printed at once - one line each, in the files they belong to", "[cli][simulate][errors]") {
  const std::string dir = temp_dir("sim-multi");
  json c = small_case();
  c["schema_version"] = 2;                      // 1
  c["time"]["step_s"] = 0;                      // 2
  c["rpm"] = 10;                                // 3
  c["yaw_deg"] = 95;                            // 4
  c["skew"] = "coleman";                        // 5
  c["body_motion"] = json::parse(R"({"harmonic": [{"dof": "twist", "amplitude": 1, "period_s": 4}]})");  // 6
  c["pitch_deg"] = {{"table", {{0, 1}, {0, 2}}}, {"interpolation", "cubic"}};                            // 7, 8
  c["shear"] = "table:shear.csv";
  write_text(dir + "/shear.csv", "z_m,speed_mps\n0,0\n20,2\n35,1e308\n");  // 9
  write_text(dir + "/case.json", c.dump(2));
  const std::string case_path = dir + "/case.json";
  const auto r = run_cli("simulate " + q(case_path) + " -o series.csv --summary summary.json", dir);
  INFO(r.err);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains(case_path + ": /schema_version: ") && Contains(case_path + ": /time/step_s: ") &&
                        Contains(case_path + ": /rpm: ") && Contains(case_path + ": /yaw_deg: ") &&
                        Contains(case_path + ": /skew: ") && Contains(case_path + ": /body_motion/harmonic/0/dof: ") &&
                        Contains(case_path + ": /pitch_deg/table/1/0: ") && Contains(case_path + ": /pitch_deg/interpolation: ") &&
                        Contains(dir + "/shear.csv: line 4: speed_mps must be <= 100"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 9);
  CHECK(dir_listing(dir) == std::vector<std::string>{"case.json", "shear.csv"});
}

// ---------------------------------------------------------------------------------------------
// Outputs

TEST_CASE("simulate cli: --help exits 0 and lists the options", "[cli][simulate][help]") {
  const auto r = run_cli("simulate --help");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("--summary") && Contains("--threads") && Contains("--progress") && Contains("--output"));
}

TEST_CASE("simulate cli: series and summary are byte-identical for 1 - 2 and 3 threads", "[cli][simulate][threads]") {
  const std::string dir = temp_dir("sim-threads");
  write_text(dir + "/case.json", transient_case().dump(2));
  std::vector<std::string> csv, summary;
  for (const int threads : {1, 2, 3}) {
    const std::string n = std::to_string(threads);
    const auto r = run_cli("simulate case.json -o series" + n + ".csv --summary summary" + n + ".json --threads " + n, dir);
    INFO("threads " << n << ": " << r.err);
    REQUIRE(r.exit_code == 0);
    csv.push_back(slurp(dir + "/series" + n + ".csv"));
    summary.push_back(slurp(dir + "/summary" + n + ".json"));
  }
  REQUIRE(csv[0].rfind(series_header + "\n", 0) == 0);
  CHECK(parse_csv(csv[0]).size() == 1 + 51);
  CHECK(csv[1] == csv[0]);
  CHECK(csv[2] == csv[0]);
  const json s1 = summary_without_timing(summary[0]);
  CHECK(summary_without_timing(summary[1]) == s1);
  CHECK(summary_without_timing(summary[2]) == s1);
  // The summary saw the rpm step: one event at 5 s, over 200 steps.
  CHECK(s1.at("steps") == 200);
  REQUIRE(s1.at("events").size() == 1);
  CHECK(s1.at("events")[0].at("time_s").get<double>() == Approx(5.0).margin(1e-9));
  CHECK(s1.at("events")[0].at("changes").at("rotor_speed_rpm").at("after").get<double>() == Approx(9.5).epsilon(1e-12));
}

TEST_CASE("simulate cli: the series has the issue's header - a row every output_every steps from t = 0 - all cells finite", "[cli][simulate][series]") {
  const std::string dir = temp_dir("sim-series");
  // 200 steps of 0.05 s: every 4 steps gives 51 rows (t = 0, 0.2, ..., 10); every 7 gives 29 (t = 0, ..., 9.8).
  for (const int every : {1, 4, 7}) {
    INFO("output_every " << every);
    json c = transient_case();
    c["time"]["output_every"] = every;
    write_text(dir + "/case.json", c.dump(2));
    const auto r = run_cli("simulate case.json -o series.csv --threads 1", dir);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const std::string text = slurp(dir + "/series.csv");
    CHECK(text.substr(0, text.find('\n')) == series_header);
    CHECK(text.back() == '\n');
    const Series s = series(text);
    const std::size_t expected_rows = 200 / every + 1;
    REQUIRE(s.rows.size() == expected_rows);
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
      INFO("row " << i);
      CHECK(s.number(i, "time_s") == Approx(0.05 * every * static_cast<double>(i)).margin(1e-9));
      for (const char* col : {"power_W", "thrust_N", "cp", "ct", "rpm", "torque_Nm", "azimuth_deg", "current_speed_mps"})
        CHECK_FALSE(s.rows[i][s.col(col)].empty());
    }
    std::string lower = text;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    CHECK(lower.find("nan") == std::string::npos);
    CHECK(lower.find("inf") == std::string::npos);
    // The rpm step lands at 5 s: 13.369 before, 9.5 from the step on.
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
      const double t = s.number(i, "time_s");
      CHECK(s.number(i, "rpm") == Approx(t < 5.0 - 1e-9 ? 13.369 : 9.5).epsilon(1e-12));
      CHECK(s.number(i, "yaw_deg") == Approx(15.0).epsilon(1e-12));
    }
  }
}

TEST_CASE("simulate cli: -o - writes the same bytes to stdout as -o FILE", "[cli][simulate][series]") {
  const std::string dir = temp_dir("sim-stdout");
  write_text(dir + "/case.json", transient_case().dump(2));
  const auto file = run_cli("simulate case.json -o series.csv --threads 1", dir);
  const auto dash = run_cli("simulate case.json -o - --threads 1", dir);
  const auto none = run_cli("simulate case.json --threads 1", dir);  // stdout by default
  REQUIRE(file.exit_code == 0);
  REQUIRE(dash.exit_code == 0);
  REQUIRE(none.exit_code == 0);
  CHECK(file.out.empty());
  const std::string text = slurp(dir + "/series.csv");
  CHECK(dash.out == text);
  CHECK(none.out == text);
}

TEST_CASE("simulate cli: cp and ct agree with power, thrust and the current speed on every row", "[cli][simulate][series]") {
  // cp = P / (½ ρ π R² U³), ct = T / (½ ρ π R² U²): RM1's density 1025 kg/m³ and R = 10 m; U the current_speed_mps
  // column (the undisturbed hub speed), here stepping 2 → 1.6 m/s at 4 s in yaw, shear and surge.
  const std::string dir = temp_dir("sim-coefficients");
  json c = transient_case();
  c["current_speed_mps"] = {{"table", {{0, 2.0}, {4, 1.6}}}, {"interpolation", "step"}};
  c["time"]["output_every"] = 1;
  write_text(dir + "/case.json", c.dump(2));
  const auto r = run_cli("simulate case.json --threads 1", dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Series s = series(r.out);
  REQUIRE(s.rows.size() == 201);
  const double rho = 1025.0, area = pi * 10.0 * 10.0;
  bool saw_step = false;
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    INFO("row " << i << ", t = " << s.rows[i][0]);
    const double u = s.number(i, "current_speed_mps");
    saw_step = saw_step || u == 1.6;
    const double cp = s.number(i, "power_W") / (0.5 * rho * area * u * u * u);
    const double ct = s.number(i, "thrust_N") / (0.5 * rho * area * u * u);
    CHECK(s.number(i, "cp") == Approx(cp).epsilon(1e-12).margin(1e-15));
    CHECK(s.number(i, "ct") == Approx(ct).epsilon(1e-12).margin(1e-15));
    // P = Q Ω, with Ω from the rpm column.
    CHECK(s.number(i, "power_W") == Approx(s.number(i, "torque_Nm") * s.number(i, "rpm") * pi / 30.0).epsilon(1e-12).margin(1e-6));
  }
  CHECK(saw_step);
}

// ---------------------------------------------------------------------------------------------
// Known bugs found by these tests

TEST_CASE("simulate cli: a non-physical harmonic body motion is a bad-input error - not an exit 0 with empty power cells", "[cli][simulate][errors][ranges]") {
  // Known bug: /body_motion/harmonic/*/amplitude has no range and period_s only > 0, against README's "Ranges"
  // rule. An amplitude of 1e300 m (or a period of 1e-300 s) is accepted and the run steps: it exited 0 with
  // empty power_W, thrust_N, cp, ct ... cells (NaN written as "unavailable") and null summary statistics; since
  // the guard in cmd_simulate.cpp it exits 1 "internal error: non-finite power_W at t = 0 s". Expected: exit 2
  // naming the harmonic's pointer before any step.
  struct Case {
    std::string name, harmonic, pointer;
  };
  const std::vector<Case> cases = {
      {"amplitude", R"({"dof": "surge", "amplitude": 1e300, "period_s": 4})", "/body_motion/harmonic/0/amplitude"},
      {"angle amplitude", R"({"dof": "pitch", "amplitude": 1e300, "period_s": 4})", "/body_motion/harmonic/0/amplitude"},
      {"period", R"({"dof": "surge", "amplitude": 1, "period_s": 1e-300})", "/body_motion/harmonic/0/"},
  };
  for (const auto& k : cases) {
    INFO(k.name);
    const std::string dir = temp_dir("sim-harmonic-range-" + std::to_string(&k - cases.data()));
    json c = small_case();
    c["body_motion"] = {{"harmonic", {json::parse(k.harmonic)}}};
    write_text(dir + "/case.json", c.dump(2));
    const auto r = run_cli("simulate case.json -o series.csv --summary summary.json --threads 1", dir);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("case.json: " + k.pointer));
    CHECK_FALSE(fs::exists(dir + "/series.csv"));
  }
}

TEST_CASE("simulate cli: a motion-table or generator value of 1e300 is a bad-input error", "[cli][simulate][errors][ranges]") {
  // Known bug: the motion table's positions/angles and the generator's k_opt and torque_table torques have
  // no range; 1e300 passes and the run steps (it exited 0 with empty NaN cells; now exit 1, internal error).
  const std::string dir = temp_dir("sim-other-ranges");
  write_text(dir + "/motion.csv", motion_header + "0,0,0,0,0,0,0\n0.5,1e300,0,0,0,0,0\n1,0,0,0,0,0,0\n");
  json m = small_case();
  m["body_motion"] = {{"table", "motion.csv"}};
  write_text(dir + "/motion_case.json", m.dump(2));
  const auto a = run_cli("simulate motion_case.json -o series.csv --threads 1", dir);
  INFO(a.err);
  CHECK(a.exit_code == 2);
  CHECK_THAT(a.err, Contains("motion.csv: line 3"));

  json g = small_case();
  g.erase("rotor_speed_rpm");
  g["rotor"] = {{"initial_rpm", 13}, {"inertia_kgm2", 1e5}, {"generator", {{"k_opt", 1e300}}}};
  write_text(dir + "/generator_case.json", g.dump(2));
  const auto b = run_cli("simulate generator_case.json -o series.csv --threads 1", dir);
  INFO(b.err);
  CHECK(b.exit_code == 2);
  CHECK_THAT(b.err, Contains("generator_case.json: /rotor/generator/k_opt"));
  CHECK_FALSE(fs::exists(dir + "/series.csv"));
}

TEST_CASE("simulate cli: a light free rotor with a k_opt generator stays finite - or the case is refused", "[cli][simulate][rotor]") {
  // Known bug: the rotor speed (model.md §7 item 8) is advanced by explicit Euler, stable only while
  // Δt (2 k_opt Ω − ∂Q/∂Ω) / I < 2. RM1 with inertia 1000 kg m² and k_opt = 2.3e5 N m s² (about its steady
  // optimum) at Δt = 0.05 s: Δt 2 k Ω / I ≈ 32, the rpm oscillates and overflows (power_W inf at t = 0.3 s,
  // rpm NaN after). The run exited 0 with those cells "inf" or empty; since the guard in cmd_simulate.cpp it
  // exits 1 "internal error: non-finite power_W at t = 0.3 s". Expected: a stable (e.g. implicit) update with
  // finite rows, or exit 2 naming /time/step_s or /rotor before any step.
  const std::string dir = temp_dir("sim-light-rotor");
  json c = small_case();
  c.erase("rotor_speed_rpm");
  c["rotor"] = {{"initial_rpm", 13}, {"inertia_kgm2", 1e3}, {"generator", {{"k_opt", 2.3e5}}}};
  write_text(dir + "/case.json", c.dump(2));
  const auto r = run_cli("simulate case.json -o series.csv --threads 1", dir);
  INFO(r.err);
  if (r.exit_code == 2) {
    CHECK_THAT(r.err, Contains("case.json: /time/step_s") || Contains("case.json: /rotor"));
    CHECK_FALSE(fs::exists(dir + "/series.csv"));
    return;
  }
  REQUIRE(r.exit_code == 0);
  const Series s = series(slurp(dir + "/series.csv"));
  REQUIRE(s.rows.size() == 21);
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    INFO("row " << i);
    for (const char* col : {"rpm", "power_W", "cp"}) {
      INFO(col);
      REQUIRE_FALSE(s.rows[i][s.col(col)].empty());
      CHECK(std::isfinite(std::stod(s.rows[i][s.col(col)])));
    }
  }
}

TEST_CASE("simulate cli: a run whose state goes non-finite never exits 0 with empty power or rpm cells", "[cli][simulate][errors]") {
  // The inputs of the three known bugs above. Before the guard in cmd_simulate.cpp, each exited 0 and wrote NaN
  // as empty cells (the "unavailable" marker) in rpm, power_W, cp ... and "inf" in others. Now: refused (exit 2)
  // or an internal error (exit 1) naming the channel and time, and no output file.
  struct Case {
    std::string name;
    std::function<void(json&)> spoil;
  };
  const std::vector<Case> cases = {
      {"harmonic amplitude 1e300",
       [](json& c) { c["body_motion"] = json::parse(R"({"harmonic": [{"dof": "surge", "amplitude": 1e300, "period_s": 4}]})"); }},
      {"k_opt 1e300",
       [](json& c) {
         c.erase("rotor_speed_rpm");
         c["rotor"] = {{"initial_rpm", 13}, {"inertia_kgm2", 1e5}, {"generator", {{"k_opt", 1e300}}}};
       }},
      {"light free rotor",
       [](json& c) {
         c.erase("rotor_speed_rpm");
         c["rotor"] = {{"initial_rpm", 13}, {"inertia_kgm2", 1e3}, {"generator", {{"k_opt", 2.3e5}}}};
       }},
  };
  for (const auto& k : cases) {
    INFO(k.name);
    const std::string dir = temp_dir("sim-non-finite-" + std::to_string(&k - cases.data()));
    json c = small_case();
    k.spoil(c);
    write_text(dir + "/case.json", c.dump(2));
    const auto r = run_cli("simulate case.json -o series.csv --summary summary.json --threads 1", dir);
    INFO(r.err);
    if (r.exit_code == 0) {  // then it must be a proper result
      const Series s = series(slurp(dir + "/series.csv"));
      for (std::size_t i = 0; i < s.rows.size(); ++i)
        for (const char* col : {"rpm", "power_W", "thrust_N", "cp", "ct"}) {
          INFO("row " << i << " " << col);
          REQUIRE_FALSE(s.rows[i][s.col(col)].empty());
          CHECK(std::isfinite(std::stod(s.rows[i][s.col(col)])));
        }
      continue;
    }
    CHECK((r.exit_code == 2 || r.exit_code == 1));
    if (r.exit_code == 1) CHECK_THAT(r.err, Contains("internal error: non-finite"));
    CHECK_FALSE(fs::exists(dir + "/series.csv"));
    CHECK_FALSE(fs::exists(dir + "/summary.json"));
    CHECK(dir_listing(dir) == std::vector<std::string>{"case.json"});
  }
}

TEST_CASE("simulate cli: a run of many steps says its work on stderr before the first step (issue 18)", "[cli][simulate][limits]") {
  // 5e6 steps of RM1's 32 x 36 nodes: ~14 min on one thread. The output's missing directory then refuses
  // the run before any step, so the test does not wait for it.
  const std::string dir = temp_dir("sim-estimate");
  json c = small_case();
  c["time"] = {{"step_s", 1e-4}, {"duration_s", 500}, {"output_every", 1000}};
  c["mesh"] = {{"azimuths", 36}};
  write_text(dir + "/case.json", c.dump(2));
  const auto r = run_cli("simulate case.json -o missing/series.csv", dir);
  INFO(r.err);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("hydrobem simulate: 5000000 steps of 1152 nodes: about 14 min on one thread, less on more\n"));
  CHECK_THAT(r.err, Contains("command line: -o: 'missing/series.csv': cannot create the output file: no such file or directory"));
  c["time"] = {{"step_s", 1e-6}, {"duration_s", 100}};  // the issue's 10^8 steps: refused with the bound
  write_text(dir + "/case.json", c.dump(2));
  const auto many = run_cli("simulate case.json -o series.csv", dir);
  CHECK(many.exit_code == 2);
  CHECK_THAT(many.err, Contains("case.json: /time/duration_s: must be at most 1e7 steps of step_s (got 100000000 steps)"));
  CHECK(dir_listing(dir) == std::vector<std::string>{"case.json"});
}
