// The case file's "waves" block and `hydrobem waves` as a user runs them (issue 9): bad blocks exit 2 naming
// the case file (or the spectrum table and its line), the JSON pointer and the rule, before any step and without
// writing an output; a good block runs; the kinematics of a regular wave follow linear theory with k from the
// dispersion relation solved here; the columns, rows and point order; realised Hs and Tp on stderr; bad options.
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
#include "../support/json_input.hpp"
#include "../support/numerics.hpp"
#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Contains;
using nlohmann::json;
using hydrobem::test::run_cli;
using hydrobem::test::slurp;
using hydrobem::test::source_path;
using hydrobem::test::distinct_names;
using hydrobem::test::slice;
using hydrobem::test::temp_dir;
using hydrobem::test::with;
using hydrobem::test::without;
using hydrobem::test::write_text;

constexpr double pi = 3.14159265358979323846;
constexpr double g = 9.81, rho = 1025.0;  // RM1's fluid
constexpr double hub_depth = 20.0, water_depth = 50.0;  // RM1's site

const std::string kinematics_header = "time_s,point,x_m,y_m,z_m,elevation_m,u_mps,v_mps,w_mps,dynamic_pressure_Pa";

using hydrobem::test::q;

using hydrobem::test::dir_listing;

// A valid one-second case (RM1 by absolute path, 20 steps of 0.05 s, 8 azimuths) with `waves`.
json wave_case(const json& waves) {
  return {{"schema_version", 1},
          {"blade", source_path("blades/rm1.json")},
          {"time", {{"step_s", 0.05}, {"duration_s", 1}}},
          {"mesh", {{"azimuths", 8}}},
          {"rotor_speed_rpm", 13.369},
          {"current_speed_mps", 2.0},
          {"waves", waves}};
}

const json jonswap = {{"spectrum", "jonswap"}, {"hs_m", 2.0}, {"tp_s", 7.0}};
const json regular = {{"spectrum", "regular"}, {"height_m", 1.0}, {"period_s", 6.0}};
const json table_spectrum = {{"table", "S.csv"}};
const std::string good_table = "omega_rad_s,density_m2s\n0.5,0\n0.9,0.6\n1.3,0.2\n2.5,0\n";

double wavenumber(double omega, double depth) { return hydrobem::test::wavenumber_newton(omega, depth, g); }

// ---------------------------------------------------------------------------------------------
// Bad waves blocks

// One class of bad block: the block (or a change to the whole case), the files beside the case, and what stderr
// must say: `file` (the case file unless given) followed by ": " + where, and `part`.
struct BadWaves {
  std::string name;
  json block;
  std::string where, part;
  std::function<void(json&)> spoil = nullptr;
  std::map<std::string, std::string> extra_files = {};
  std::string file = "case.json";
};

std::vector<BadWaves> bad_blocks() {
  return {
      {"no spectrum", without(jonswap, "/spectrum"), "/waves/spectrum", "is required"},
      {"unknown spectrum", with(jonswap, "/spectrum", "bretschneider"), "/waves/spectrum",
       R"(must be "jonswap", "pierson-moskowitz", "regular" or {"table": "FILE.csv"} (got "bretschneider"))"},
      {"unknown key", with(jonswap, "/Hs", 2), "/waves/Hs", "unknown key"},
      {"hs_m with a regular wave", with(regular, "/hs_m", 1), "/waves/hs_m", "a regular wave takes height_m"},
      {"height_m with a spectrum", with(jonswap, "/height_m", 2), "/waves/height_m", "a spectrum takes hs_m"},
      {"regular wave without its period", without(regular, "/period_s"), "/waves/period_s", "is required for a regular wave"},
      {"JONSWAP without hs_m", without(jonswap, "/hs_m"), "/waves/hs_m", "is required for a JONSWAP spectrum"},
      {"gamma with pierson-moskowitz", with(with(jonswap, "/spectrum", "pierson-moskowitz"), "/gamma", 3.3), "/waves/gamma",
       "not for \"pierson-moskowitz\" (JONSWAP with gamma 1)"},
      {"tp_s with a table", with(with(jonswap, "/spectrum", table_spectrum), "/tp_s", 7), "/waves/tp_s",
       "must not be given with a spectrum table", nullptr, {{"S.csv", good_table}}},
      {"spreading_exponent long-crested", with(jonswap, "/spreading_exponent", 24), "/waves/spreading_exponent",
       "has no effect with directions 1 (long-crested waves)"},
      {"frequencies with a regular wave", with(regular, "/frequencies", 40), "/waves/frequencies",
       "must not be given with a regular wave"},
      {"directions with a regular wave", with(regular, "/directions", 10), "/waves/directions",
       "must be 1 for a regular wave (long-crested; got 10)"},
      {"discretisation unknown", with(jonswap, "/discretisation", "cosine"), "/waves/discretisation",
       R"(must be "uniform" or "equal-energy" (got "cosine"))"},
      {"sampling unknown", with(jonswap, "/sampling", "disc"), "/waves/sampling", R"(must be "distributed" or "hub" (got "disc"))"},
      {"frequency range not a pair", with(jonswap, "/frequency_range_rad_s", 2), "/waves/frequency_range_rad_s", "must be [lo, hi]"},
      {"frequency_jitter a string", with(jonswap, "/frequency_jitter", "no"), "/waves/frequency_jitter", "must be true or false"},
      {"hs_m beyond its range", with(jonswap, "/hs_m", 45), "/waves/hs_m", "(got 45)"},
      {"reversed frequency range", with(jonswap, "/frequency_range_rad_s", {2, 0.5}), "/waves/frequency_range_rad_s", "(got [2, 0.5])"},
      {"waves blocked by the current",
       {{"spectrum", "regular"}, {"height_m", 0.2}, {"period_s", 3}, {"direction_deg", 180}, {"doppler", true}}, "/waves/doppler",
       "blocks the waves"},
      {"no hub depth", jonswap, "/waves", "needs the hub depth below the mean free surface (hub_depth_m in the case or the blade file)",
       [](json& c) { c["blade"] = "blade.json"; },
       {{"blade.json", [] {
          json b = hydrobem::test::shipped_blade_json("rm1.json");
          b["rotor"].erase("hub_depth_m");
          return b.dump(2);
        }()}}},
      {"missing spectrum table", with(jonswap, "/spectrum", {{"table", "no_such_S.csv"}}), "/waves/spectrum/table",
       "no such spectrum table"},
      {"spectrum table header", {{"spectrum", table_spectrum}}, "line 1", "the header must be omega_rad_s,density_m2s", nullptr,
       {{"S.csv", "omega,S\n0.5,0\n1,1\n"}}, "S.csv"},
      {"spectrum table frequencies not increasing", {{"spectrum", table_spectrum}}, "line 4",
       "omega_rad_s must be strictly increasing (got 0.9 after 0.9)", nullptr,
       {{"S.csv", "omega_rad_s,density_m2s\n0.5,0\n0.9,0.6\n0.9,0.2\n2.5,0\n"}}, "S.csv"},
      {"spectrum table negative density", {{"spectrum", table_spectrum}}, "line 3", "density_m2s must be >= 0 (got -0.6)", nullptr,
       {{"S.csv", "omega_rad_s,density_m2s\n0.5,0\n0.9,-0.6\n2.5,0\n"}}, "S.csv"},
      {"spectrum table without energy", {{"spectrum", table_spectrum}}, "/waves/spectrum/table", "must not all be zero", nullptr,
       {{"S.csv", "omega_rad_s,density_m2s\n0.5,0\n2.5,0\n"}}},
      {"waves not an object", "jonswap", "/waves", "must be an object"},
  };
}

std::string write_bad(const BadWaves& b, const std::string& tag) {
  std::string name = "waves-bad-" + tag + "-" + b.name;
  std::replace(name.begin(), name.end(), ' ', '-');
  const std::string dir = temp_dir(name);
  json c = wave_case(b.block);
  if (b.spoil) b.spoil(c);
  write_text(dir + "/case.json", c.dump(2));
  for (const auto& [file, text] : b.extra_files) write_text(dir + "/" + file, text);
  return dir;
}

// Each bad block through `simulate` (new -o and --summary targets: none may appear) and through `waves` (an
// existing -o target, run in the case's directory: its bytes must stay).
void check_bad_blocks(const std::vector<BadWaves>& blocks) {
  for (const auto& b : blocks) {
    INFO("block: " << b.name);
    {
      const std::string dir = write_bad(b, "simulate");
      const auto before = dir_listing(dir);
      const auto r = run_cli("simulate " + q(dir + "/case.json") + " -o " + q(dir + "/series.csv") + " --summary " +
                             q(dir + "/summary.json"));
      INFO("stderr: " << r.err);
      CHECK(r.exit_code == 2);
      CHECK_THAT(r.err, Contains(dir + "/" + b.file + ": " + b.where + ": ") && Contains(b.part));
      CHECK_THAT(r.err, !Contains("internal error"));
      CHECK(r.out.empty());
      CHECK(dir_listing(dir) == before);
    }
    {
      const std::string dir = write_bad(b, "waves");
      const std::string old = "kinematics that were here before\n";
      write_text(dir + "/kinematics.csv", old);
      const auto before = dir_listing(dir);
      const auto r = run_cli("waves case.json -o kinematics.csv", dir);
      INFO("stderr: " << r.err);
      CHECK(r.exit_code == 2);
      CHECK_THAT(r.err, Contains(b.file + ": " + b.where + ": ") && Contains(b.part));
      CHECK(r.out.empty());
      CHECK(slurp(dir + "/kinematics.csv") == old);
      CHECK(dir_listing(dir) == before);
    }
  }
}

}  // namespace

TEST_CASE("waves cli: at least 12 classes of bad waves block - with distinct names", "[cli][waves][errors]") {
  const auto blocks = bad_blocks();
  CHECK(blocks.size() >= 12);
  CHECK(distinct_names(blocks));
}

TEST_CASE("waves cli: bad waves blocks 1 of 3 (spectrum, keys that do not belong) exit 2 before any step - no output written", "[cli][waves][errors]") {
  check_bad_blocks(slice(bad_blocks(), 0, 3));
}

TEST_CASE("waves cli: bad waves blocks 2 of 3 (names, types, values) exit 2 before any step - no output written", "[cli][waves][errors]") {
  check_bad_blocks(slice(bad_blocks(), 1, 3));
}

TEST_CASE("waves cli: bad waves blocks 3 of 3 (hub depth, spectrum tables) exit 2 before any step - no output written", "[cli][waves][errors]") {
  check_bad_blocks(slice(bad_blocks(), 2, 3));
}

TEST_CASE("waves cli: every problem of a waves block is printed at once", "[cli][waves][errors]") {
  const std::string dir = temp_dir("waves-multi");
  json w = regular;
  w["hs_m"] = 1;           // 1
  w["frequencies"] = 40;   // 2
  w["gamma"] = 3.3;        // 3
  w["colour"] = "green";   // 4
  json c = wave_case(w);
  c["yaw_deg"] = 95;       // 5
  write_text(dir + "/case.json", c.dump(2));
  const auto r = run_cli("waves case.json -o kinematics.csv", dir);
  INFO(r.err);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("case.json: /waves/hs_m: ") && Contains("case.json: /waves/frequencies: ") &&
                        Contains("case.json: /waves/gamma: ") && Contains("case.json: /waves/colour: unknown key") &&
                        Contains("case.json: /yaw_deg: "));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 5);
  CHECK(dir_listing(dir) == std::vector<std::string>{"case.json"});
}

// ---------------------------------------------------------------------------------------------
// Good blocks

TEST_CASE("waves cli: a good waves block is accepted by simulate and by waves", "[cli][waves]") {
  const std::string dir = temp_dir("waves-good");
  json w = json::parse(R"({"spectrum": "jonswap", "hs_m": 2, "tp_s": 7, "gamma": 3.3, "direction_deg": 10, "directions": 3,
    "spreading_exponent": 24, "frequencies": 20, "frequency_range_rad_s": [0.4, 3.6], "discretisation": "uniform",
    "frequency_jitter": true, "seed": 3, "doppler": true, "sampling": "distributed"})");
  write_text(dir + "/case.json", wave_case(w).dump(2));
  {
    const auto r = run_cli("simulate case.json -o series.csv --summary summary.json", dir);
    INFO(r.err);
    CHECK(r.exit_code == 0);
    CHECK(fs::exists(dir + "/series.csv"));
  }
  {
    const auto r = run_cli("waves case.json -o kinematics.csv", dir);
    INFO(r.err);
    CHECK(r.exit_code == 0);
    CHECK(r.out.empty());
    const auto t = hydrobem::test::table(slurp(dir + "/kinematics.csv"));
    CHECK(t.rows.size() == 21);  // the case's 1 s in steps of 0.05 s, both ends
    CHECK_THAT(r.err, Contains("hydrobem waves: point 1 (0, 0, -20): realised Hs ") &&
                          Contains("(sea state: Hs 2 m, Tp 7 s; 60 components)"));
  }
  {  // the table spectrum, relative to the case file
    fs::create_directories(dir + "/sea");
    write_text(dir + "/sea/S.csv", good_table);
    write_text(dir + "/table.json", wave_case({{"spectrum", {{"table", "sea/S.csv"}}}, {"sampling", "hub"}}).dump(2));
    const auto r = run_cli("waves table.json --duration 600 --step 0.5", dir);
    INFO(r.err);
    CHECK(r.exit_code == 0);
    CHECK(r.out.rfind(kinematics_header + "\n", 0) == 0);
    CHECK_THAT(r.err, Contains("realised Hs ") && Contains("(spectrum table: Hs = 4 sqrt(m0) "));
  }
}

TEST_CASE("waves cli: a regular wave follows linear theory at every point, rows by time then point", "[cli][waves]") {
  const std::string dir = temp_dir("waves-regular");
  const double H = 1.0, T = 6.0, step = 0.25, duration = 12.0;
  write_text(dir + "/case.json", wave_case(regular).dump(2));
  const auto r = run_cli("waves case.json --step 0.25 --duration 12 --point 0,0,-20 --point=-12.5,0,-5 --point 3,7,1.5 -o kin.csv", dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.empty());
  const std::string text = slurp(dir + "/kin.csv");
  REQUIRE(text.rfind(kinematics_header + "\n", 0) == 0);
  const auto t = hydrobem::test::table(text);
  const std::size_t times = 49;  // 0, 0.25, ..., 12
  REQUIRE(t.rows.size() == 3 * times);

  const double omega = 2.0 * pi / T, k = wavenumber(omega, water_depth), a = H / 2.0;
  CHECK(k > omega * omega / g);  // finite depth: shorter than deep-water waves
  const double points[3][3] = {{0, 0, -20}, {-12.5, 0, -5}, {3, 7, 1.5}};
  for (std::size_t i = 0; i < times; ++i)
    for (std::size_t p = 0; p < 3; ++p) {
      const std::size_t row = 3 * i + p;
      INFO("row " << row);
      const double time = static_cast<double>(i) * step;
      CHECK(t.number(row, "time_s") == Approx(time).margin(1e-12));
      CHECK(t.number(row, "point") == static_cast<double>(p + 1));
      const double x = points[p][0], z = std::min(points[p][2], 0.0);  // above the surface: z = 0's values
      CHECK(t.number(row, "x_m") == x);
      CHECK(t.number(row, "y_m") == points[p][1]);
      CHECK(t.number(row, "z_m") == points[p][2]);
      const double theta = omega * time - k * x;
      const double sh = std::sinh(k * water_depth);
      CHECK(t.number(row, "elevation_m") == Approx(a * std::cos(theta)).margin(1e-9));
      CHECK(t.number(row, "u_mps") == Approx(a * omega * std::cosh(k * (z + water_depth)) / sh * std::cos(theta)).margin(1e-9));
      CHECK(t.number(row, "v_mps") == Approx(0.0).margin(1e-12));
      CHECK(t.number(row, "w_mps") == Approx(-a * omega * std::sinh(k * (z + water_depth)) / sh * std::sin(theta)).margin(1e-9));
      CHECK(t.number(row, "dynamic_pressure_Pa") ==
            Approx(rho * g * a * std::cosh(k * (z + water_depth)) / std::cosh(k * water_depth) * std::cos(theta)).margin(1e-6));
    }
  CHECK(t.number(3 * times - 1, "time_s") == duration);
  CHECK_THAT(r.err, Contains("hydrobem waves: point 1 (0, 0, -20): realised Hs ") && Contains("hydrobem waves: point 2 (-12.5, 0, -5): ") &&
                        Contains("hydrobem waves: point 3 (3, 7, 1.5): ") &&
                        Contains("(regular wave: H 1 m, T 6 s, so Hs = sqrt(2) H = 1.41 m; 1 component)") &&
                        Contains("above the mean surface"));
}

TEST_CASE("waves cli: the default point is the hub, the times the case's, the output standard output", "[cli][waves]") {
  const std::string dir = temp_dir("waves-defaults");
  write_text(dir + "/case.json", wave_case(regular).dump(2));
  const auto r = run_cli("waves case.json", dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto t = hydrobem::test::table(r.out);
  REQUIRE(t.rows.size() == 21);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    CHECK(t.number(i, "point") == 1.0);
    CHECK(t.number(i, "z_m") == -hub_depth);
    CHECK(t.number(i, "time_s") == Approx(0.05 * static_cast<double>(i)).margin(1e-12));
  }
  CHECK(run_cli("waves case.json -o -", dir).out == r.out);
  CHECK(dir_listing(dir) == std::vector<std::string>{"case.json"});
}

TEST_CASE("waves cli: stderr shows the realised Hs and Tp of each point's record beside the sea state", "[cli][waves]") {
  const std::string dir = temp_dir("waves-realised");
  write_text(dir + "/regular.json", wave_case(regular).dump(2));
  write_text(dir + "/jonswap.json", wave_case(jonswap).dump(2));
  const auto number_after = [](const std::string& err, const std::string& label) {
    const auto at = err.find(label);
    REQUIRE(at != std::string::npos);
    return std::stod(err.substr(at + label.size()));
  };
  {  // a regular wave: Hs = 4 std = sqrt(2) H, Tp = T
    const auto r = run_cli("waves regular.json --duration 120 --step 0.25 -o /dev/null", dir);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    // Whole periods: Hs = 4·σ(η) = √2 H exactly and the periodogram's peak at T, to the 3 digits printed
    // and the peak's bin (1.42 m and 6.04 s seen).
    CHECK(number_after(r.err, "realised Hs ") == Approx(std::sqrt(2.0)).epsilon(0.01));
    CHECK(number_after(r.err, ", Tp ") == Approx(6.0).epsilon(0.01));
  }
  {  // half an hour of JONSWAP Hs 2 m, Tp 7 s (40 components) at two points
    const auto r = run_cli("waves jonswap.json --duration 1800 --step 0.5 --point 0,0,-20 --point 40,-10,-5 -o /dev/null", dir);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 2);
    CHECK_THAT(r.err, Contains("point 2 (40, -10, -5): realised Hs ") && Contains("(sea state: Hs 2 m, Tp 7 s; 40 components)"));
    // One 30-minute record of 40 components: its Hs and Tp scatter about the sea state's by a few percent
    // (2.04 m and 7.09–7.12 s seen; a 3 h record is within 0.7 %, tests/unit/test_waves.cpp).
    for (const char* point : {"point 1 (", "point 2 ("}) {
      const std::string line = r.err.substr(r.err.find(point));
      INFO(point);
      CHECK(number_after(line, "realised Hs ") == Approx(2.0).epsilon(0.03));
      CHECK(number_after(line, ", Tp ") == Approx(7.0).epsilon(0.06));
    }
  }
}

TEST_CASE("waves cli: a record too short for its components to hold the sea state says so on stderr", "[cli][waves]") {
  // 40 × 10 components (the thesis' sea) at least 0.0039 rad/s apart: an hour resolves every pair, 600 s cannot
  // (it would need 0.0105 rad/s, more than 400 components leave in 3.14 rad/s; model.md §8).
  const std::string dir = temp_dir("waves-record-note");
  json w = jonswap;
  w["directions"] = 10;
  w["spreading_exponent"] = 24;
  write_text(dir + "/case.json", wave_case(w).dump(2));
  const auto short_run = run_cli("waves case.json --duration 600 --step 0.5 -o /dev/null", dir);
  INFO(short_run.err);
  REQUIRE(short_run.exit_code == 0);
  CHECK_THAT(short_run.err, Contains("(sea state: Hs 2 m, Tp 7 s; 400 components)") &&
                                Contains("\nhydrobem waves: warning: two components are 0.00") && Contains("longer than this 600 s record") &&
                                Contains("depend on the phases"));
  CHECK(std::count(short_run.err.begin(), short_run.err.end(), '\n') == 2);
  const auto hour = run_cli("waves case.json --duration 3600 --step 1 -o /dev/null", dir);
  INFO(hour.err);
  REQUIRE(hour.exit_code == 0);
  CHECK_THAT(hour.err, !Contains("warning"));
  CHECK(std::count(hour.err.begin(), hour.err.end(), '\n') == 1);
}

TEST_CASE("waves cli: bad options and a case without waves exit 2 naming them - no output written", "[cli][waves][errors]") {
  const std::string dir = temp_dir("waves-bad-options");
  write_text(dir + "/case.json", wave_case(regular).dump(2));
  json plain = wave_case(regular);
  plain.erase("waves");
  write_text(dir + "/plain.json", plain.dump(2));
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--point 1,2", "--point: must be x,y,z: three finite numbers in m (got '1,2')"},
      {"--point 1,2,3,4", "--point: must be x,y,z"},
      {"--point 1,two,3", "--point: must be x,y,z"},
      {"--point 0,0,nan", "--point: must be x,y,z"},
      {"--point 0,0,inf", "--point: must be x,y,z"},
      {"--point 0,0,-20 --point 0,0,-60", "--point: z must be >= -50, the seabed (got '0,0,-60')"},
      {"--duration 0", "--duration: must be > 0 s (got 0)"},
      {"--duration=-5", "--duration: must be > 0 s (got -5)"},
      {"--duration abc", "--duration"},
      {"--step 0", "--step: must be > 0 s (got 0)"},
      {"--step=-0.1", "--step: must be > 0 s (got -0.1)"},
      {"--step 2 --duration 1", "--step: the step must not exceed the duration"},
      {"--step 1e-7 --duration 100", "--step: at most 1e7 rows"},
      {"--duration 1e6", "--duration: at most 1e7 rows"},
  };
  for (const auto& [options, part] : bad) {
    INFO("options: " << options);
    const auto r = run_cli("waves case.json -o kin.csv " + options, dir);
    INFO("stderr: " << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(part));
    CHECK(r.out.empty());
    CHECK(dir_listing(dir) == (std::vector<std::string>{"case.json", "plain.json"}));
  }
  const auto r = run_cli("waves plain.json -o kin.csv", dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("plain.json: /waves: is required"));
  CHECK(dir_listing(dir) == (std::vector<std::string>{"case.json", "plain.json"}));
}

TEST_CASE("waves cli: --help exits 0 and lists the options and the columns", "[cli][waves][help]") {
  const auto r = run_cli("waves --help");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("--point") && Contains("--duration") && Contains("--step") && Contains("--output") &&
                        Contains("dynamic_pressure_Pa"));
  CHECK_THAT(run_cli("--help").out, Contains("waves"));
}
