// The CLI on bad input: exit code 2, a message on stderr naming the file (or "command line") and the
// field or option, and no output file written. Also --help, and `import aerodyn` end to end.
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
using hydrobem::test::run_cli;
using hydrobem::test::slurp;
using hydrobem::test::source_path;
using hydrobem::test::temp_dir;
using hydrobem::test::write_text;

using hydrobem::test::q;

using hydrobem::test::dir_listing;

const std::string rm1 = source_path("blades/rm1.json");
const std::string rm1_dat = source_path("blades/rm1/MHK_RM1_AeroDyn_Blade.dat");

std::string rm1_airfoils() {
  std::string s;
  for (const char* a : {"NACA6_1000", "NACA6_0864", "NACA6_0629", "NACA6_0444", "NACA6_0329", "NACA6_0276",
                        "NACA6_0259", "NACA6_0247", "NACA6_0240"})
    s.append(" ").append(q(source_path(std::string("blades/rm1/airfoils/") + a + ".dat")));
  return s;
}

// blades/bahaj2007.json with its polar path made absolute, for mutation.
nlohmann::json bahaj() { return hydrobem::test::shipped_blade_json("bahaj2007.json"); }

// A blade file with chord -1 at station 3, in dir.
std::string bad_blade(const std::string& dir) {
  auto j = bahaj();
  j["stations"][3]["chord_m"] = -1.0;
  const std::string path = dir + "/bad_blade.json";
  write_text(path, j.dump(2));
  return path;
}

// Runs the CLI in dir on bad input: it must exit 2.
void check_exits_2(const std::string& args, const std::string& dir) {
  const auto r = run_cli(args, dir);
  CHECK(r.exit_code == 2);
}

// Column → values of a curve CSV.
std::map<std::string, std::vector<double>> columns(const std::string& csv) {
  const auto rows = hydrobem::test::parse_csv(csv);
  REQUIRE(rows.size() >= 2);
  std::map<std::string, std::vector<double>> out;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    REQUIRE(rows[r].size() == rows[0].size());
    for (std::size_t c = 0; c < rows[0].size(); ++c) out[rows[0][c]].push_back(std::stod(rows[r][c]));
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// --help

TEST_CASE("cli: curve --help exits 0 and lists the options", "[cli][errors][help]") {
  const auto r = run_cli("curve --help");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("--speed") && Contains("--tsr") && Contains("--rpm") && Contains("--pitch") &&
                        Contains("--output") && Contains("start:stop:step"));
}

TEST_CASE("cli: loads --help exits 0 and lists the options", "[cli][errors][help]") {
  const auto r = run_cli("loads --help");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("--speed") && Contains("--tsr") && Contains("--pitch") && Contains("--output"));
}

TEST_CASE("cli: import --help and import aerodyn --help exit 0", "[cli][errors][help]") {
  const auto a = run_cli("import --help");
  CHECK(a.exit_code == 0);
  CHECK_THAT(a.out, Contains("aerodyn"));
  const auto b = run_cli("import aerodyn --help");
  CHECK(b.exit_code == 0);
  CHECK_THAT(b.out, Contains("--airfoils") && Contains("--blades") && Contains("--hub-radius") && Contains("--output"));
}

TEST_CASE("cli: no subcommand or an unknown option exits 2", "[cli][errors]") {
  const auto a = run_cli("");
  CHECK(a.exit_code == 2);
  CHECK_FALSE(a.err.empty());
  const auto b = run_cli("curve " + q(rm1) + " --tsr 5 --no-such-option");
  CHECK(b.exit_code == 2);
  CHECK_THAT(b.err, Contains("--no-such-option"));
  CHECK(b.out.empty());
  const auto c = run_cli("import");
  CHECK(c.exit_code == 2);
}

// ---------------------------------------------------------------------------------------------
// Value lists

TEST_CASE("cli: malformed LISTs exit 2 naming the option", "[cli][errors][list]") {
  struct Case {
    std::string option, value, part;
  };
  const std::vector<Case> cases = {
      {"--tsr", "5:1:1", "must be >= its start"},
      {"--tsr", "1:5:0", "must be > 0"},
      {"--tsr", "1:5:-1", "must be > 0"},
      {"--tsr", "1:5", "start:stop:step"},
      {"--tsr", "1:2:3:4", "start:stop:step"},
      {"--tsr", "a,b", "'a' is not a finite number"},
      {"--tsr", "1,,2", "'1,,2'"},
      {"--tsr", "3,", "'3,'"},
      {"--pitch", "1e999", "'1e999' is not a finite number"},
      {"--pitch", "nan", "'nan' is not a finite number"},
      {"--speed", "2:x:1", "'x' is not a finite number"},
      {"--rpm", "0:1e12:1", "more than 10^7 values"},
  };
  for (const auto& c : cases) {
    INFO(c.option << " " << c.value);
    const auto r = run_cli("curve " + q(rm1) + " " + c.option + " " + q(c.value));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("command line: " + c.option + ": ") && Contains(c.part));
    CHECK(r.out.empty());  // not even the header
  }
}

TEST_CASE("cli: values outside their range exit 2 naming the option", "[cli][errors][list]") {
  struct Case {
    std::string args, option;
  };
  const std::vector<Case> cases = {
      {"curve BLADE --speed 0", "--speed"},
      {"curve BLADE --tsr -1", "--tsr"},
      {"curve BLADE --pitch 200", "--pitch"},
      {"curve BLADE --threads -1", "--threads"},
      {"loads BLADE --speed 2 --tsr 2000", "--tsr"},
      {"loads BLADE --speed -1 --tsr 5", "--speed"},
  };
  for (const auto& c : cases) {
    std::string args = c.args;
    args.replace(args.find("BLADE"), 5, q(rm1));
    INFO(args);
    const auto r = run_cli(args);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("command line: " + c.option));
  }
}

TEST_CASE("cli: --tsr together with --rpm exits 2", "[cli][errors][list]") {
  const auto r = run_cli("curve " + q(rm1) + " --tsr 5 --rpm 10");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("--tsr") && Contains("--rpm"));
  CHECK(r.out.empty());
}

TEST_CASE("cli: loads with a non-numeric --tsr exits 2 naming it", "[cli][errors][list]") {
  const auto r = run_cli("loads " + q(rm1) + " --speed 2 --tsr abc");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("--tsr"));
}

TEST_CASE("cli: an empty LIST is an error - not the default grid", "[cli][errors][list]") {
  // Known bug: cmd_curve.cpp treats an empty --tsr (and --rpm) as "not given" and silently runs the default
  // grid 0.5:12:0.5 (exit 0, 24 rows): `--tsr "$UNSET_VARIABLE"` goes unnoticed.
  for (const std::string option : {"--tsr", "--rpm"}) {
    INFO(option);
    const auto r = run_cli("curve " + q(rm1) + " " + option + " ''");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(option));
  }
}

// ---------------------------------------------------------------------------------------------
// Blade files

TEST_CASE("cli: a missing blade file exits 2 naming it", "[cli][errors][blade]") {
  const std::string dir = temp_dir("err-missing-blade");
  const std::string path = dir + "/no_such_rotor.json";
  const auto a = run_cli("curve " + q(path) + " --tsr 5");
  CHECK(a.exit_code == 2);
  CHECK_THAT(a.err, Contains(path) && Contains("cannot open"));
  CHECK(a.out.empty());
  const auto b = run_cli("loads " + q(path) + " --speed 2 --tsr 5");
  CHECK(b.exit_code == 2);
  CHECK_THAT(b.err, Contains(path));
}

TEST_CASE("cli: a bad blade file exits 2 naming the file and the pointer", "[cli][errors][blade]") {
  const std::string dir = temp_dir("err-bad-blade");
  const std::string path = bad_blade(dir);
  const auto a = run_cli("curve " + q(path) + " --tsr 5");
  CHECK(a.exit_code == 2);
  CHECK_THAT(a.err, Contains(path + ": /stations/3/chord_m: must be > 0"));
  CHECK(a.out.empty());
  const auto b = run_cli("loads " + q(path) + " --speed 2 --tsr 5");
  CHECK(b.exit_code == 2);
  CHECK_THAT(b.err, Contains(path + ": /stations/3/chord_m"));
}

TEST_CASE("cli: every problem of a blade file is printed - one line each", "[cli][errors][blade]") {
  const std::string dir = temp_dir("err-multi");
  auto j = bahaj();
  j["stations"][1]["chord_m"] = 0.0;
  j["stations"][4]["chord_m"] = -2.0;
  j["rotor"]["blades"] = 0;
  write_text(dir + "/blade.json", j.dump(2));
  const auto r = run_cli("curve blade.json --tsr 5", dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("blade.json: /stations/1/chord_m") && Contains("blade.json: /stations/4/chord_m") &&
                        Contains("blade.json: /rotor/blades"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 3);
}

TEST_CASE("cli: a bad polar exits 2 naming the polar file and line", "[cli][errors][blade]") {
  const std::string dir = temp_dir("err-bad-polar");
  auto j = bahaj();
  j["airfoils"]["NACA63815"]["file"] = "foil.csv";
  write_text(dir + "/blade.json", j.dump(2));
  write_text(dir + "/foil.csv", "alpha_deg,cl,cd\n-180,0,0.01\n0,zero,0.01\n180,0,0.01\n");
  const auto r = run_cli("curve blade.json --tsr 5", dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("foil.csv: line 3"));
}

TEST_CASE("cli: a polar the 360-degree extension cannot handle exits 2 naming the file", "[cli][errors][blade]") {
  // Known bug: a valid polar whose cl maximum does not lie in (0, 90) degrees (here a symmetric section
  // with cl = 0 on -10..10 degrees) passes read_blade_file; then extend_360 throws std::invalid_argument
  // inside make_rotor and the CLI exits 1 with "hydrobem: error: extend_360: the matching angle must lie
  // in (0°, 90°)" - naming neither the polar file nor the airfoil.
  const std::string dir = temp_dir("err-extend");
  auto j = bahaj();
  j["airfoils"]["NACA63815"]["file"] = "round.csv";
  write_text(dir + "/blade.json", j.dump(2));
  write_text(dir + "/round.csv", "alpha_deg,cl,cd\n-10,0,0.5\n-5,0,0.5\n0,0,0.5\n5,0,0.5\n10,0,0.5\n");
  const auto r = run_cli("curve blade.json --tsr 5", dir);
  INFO(r.err);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("round.csv") || Contains("NACA63815"));
}

TEST_CASE("cli: a number too large for a double in a blade file exits 2 naming the file", "[cli][errors][blade]") {
  // Known bug: nlohmann's out_of_range.406 ("number overflow parsing '1e400'") is not turned into an
  // InputError; the CLI exits 1 with "hydrobem: error: [json.exception.out_of_range.406] ...".
  const std::string dir = temp_dir("err-overflow");
  auto j = bahaj();
  j["rotor"]["tip_radius_m"] = 123456.5;
  std::string text = j.dump(2);
  text.replace(text.find("123456.5"), 8, "1e400");
  write_text(dir + "/blade.json", text);
  const auto r = run_cli("curve blade.json --tsr 5", dir);
  INFO(r.err);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("blade.json"));
}

// ---------------------------------------------------------------------------------------------
// No partial output

TEST_CASE("cli: -o with bad input writes no file", "[cli][errors][output]") {
  const std::string dir = temp_dir("err-no-output");
  const std::string blade = bad_blade(dir);
  SECTION("bad blade file") { check_exits_2("curve " + q(blade) + " --tsr 5 -o out.csv", dir); }
  SECTION("bad LIST") { check_exits_2("curve " + q(rm1) + " --tsr 5:1:1 -o out.csv", dir); }
  SECTION("loads with a bad blade file") { check_exits_2("loads " + q(blade) + " --speed 2 --tsr 5 -o out.csv", dir); }
  CHECK_FALSE(fs::exists(dir + "/out.csv"));
  CHECK(dir_listing(dir) == std::vector<std::string>{"bad_blade.json"});  // no temporary left either
}

TEST_CASE("cli: -o with bad input leaves an existing file untouched", "[cli][errors][output]") {
  const std::string dir = temp_dir("err-keep-output");
  const std::string blade = bad_blade(dir);
  const std::string before = "this file was here before\n1,2,3\n";
  write_text(dir + "/out.csv", before);
  SECTION("bad blade file") { check_exits_2("curve " + q(blade) + " --tsr 5 -o out.csv", dir); }
  SECTION("bad LIST") { check_exits_2("curve " + q(rm1) + " --pitch 1e999 -o out.csv", dir); }
  SECTION("--tsr with --rpm") { check_exits_2("curve " + q(rm1) + " --tsr 5 --rpm 3 -o out.csv", dir); }
  SECTION("import aerodyn with a bad BlAFID") {
    std::string text = slurp(rm1_dat);
    text.replace(text.find("1.704       6"), 13, "1.704       12");
    write_text(dir + "/blade.dat", text);
    check_exits_2("import aerodyn blade.dat --airfoils" + rm1_airfoils() + " --blades 2 --hub-radius 1 -o out.csv", dir);
  }
  CHECK(slurp(dir + "/out.csv") == before);
}

TEST_CASE("cli: -o with good input replaces the file (control for the cases above)", "[cli][errors][output]") {
  const std::string dir = temp_dir("err-replace-output");
  write_text(dir + "/out.csv", "old\n");
  const auto r = run_cli("curve " + q(rm1) + " --tsr 5 -o out.csv", dir);
  REQUIRE(r.exit_code == 0);
  CHECK(slurp(dir + "/out.csv").rfind("speed_mps,tsr,rpm,", 0) == 0);
}

// ---------------------------------------------------------------------------------------------
// import aerodyn

TEST_CASE("cli: import aerodyn with BlAFID beyond the --airfoils exits 2 naming the line", "[cli][errors][import]") {
  const std::string dir = temp_dir("err-import-afid");
  SECTION("one node names airfoil 12 of 9") {
    std::string text = slurp(rm1_dat);
    text.replace(text.find("1.704       6"), 13, "1.704       12");  // node 7, line 13
    write_text(dir + "/blade.dat", text);
    const auto r = run_cli("import aerodyn blade.dat --airfoils" + rm1_airfoils() + " --blades 2 --hub-radius 1 -o out.json", dir);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("blade.dat: line 13: BlAFID = 12") && Contains("9 --airfoils"));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  SECTION("only five airfoils for ids up to 9: lines 13 to 38, the first 20 reported and the rest counted") {
    std::string five;
    for (const char* a : {"NACA6_1000", "NACA6_0864", "NACA6_0629", "NACA6_0444", "NACA6_0329"})
      five.append(" ").append(q(source_path(std::string("blades/rm1/airfoils/") + a + ".dat")));
    const auto r = run_cli("import aerodyn " + q(rm1_dat) + " --airfoils" + five + " --blades 2 --hub-radius 1 -o out.json", dir);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(rm1_dat + ": line 13: BlAFID = 6") && Contains(rm1_dat + ": line 32: BlAFID = 9"));
    CHECK_THAT(r.err, Contains(rm1_dat + ": ... and 6 more problems (the first 20 are shown)"));
    CHECK_THAT(r.err, !Contains("line 12:") && !Contains("line 33:"));
  }
  CHECK_FALSE(fs::exists(dir + "/out.json"));
}

TEST_CASE("cli: import aerodyn input errors exit 2", "[cli][errors][import]") {
  const std::string dir = temp_dir("err-import-misc");
  const std::string base = " --airfoils" + rm1_airfoils() + " -o out.json";
  SECTION("--blades 0") {
    const auto r = run_cli("import aerodyn " + q(rm1_dat) + base + " --blades 0 --hub-radius 1", dir);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--blades"));
  }
  SECTION("negative --hub-radius") {
    const auto r = run_cli("import aerodyn " + q(rm1_dat) + base + " --blades 2 --hub-radius -1", dir);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--hub-radius"));
  }
  SECTION("missing AeroDyn file") {
    const auto r = run_cli("import aerodyn no_such.dat" + base + " --blades 2 --hub-radius 1", dir);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("no_such.dat"));
  }
  SECTION("missing airfoil file") {
    const auto r = run_cli("import aerodyn " + q(rm1_dat) + " --airfoils" + rm1_airfoils() +
                               " missing_foil.dat -o out.json --blades 2 --hub-radius 1", dir);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("missing_foil.dat"));
  }
  SECTION("non-numeric BlChord") {
    std::string text = slurp(rm1_dat);
    text.replace(text.find("1.704"), 5, "1.7O4");
    write_text(dir + "/blade.dat", text);
    const auto r = run_cli("import aerodyn blade.dat" + base + " --blades 2 --hub-radius 1", dir);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("blade.dat: line 13: BlChord"));
  }
  SECTION("spans not increasing") {
    std::string text = slurp(rm1_dat);
    text.replace(text.find("1.650     0.00"), 14, "1.350     0.00");  // node 7 = node 6
    write_text(dir + "/blade.dat", text);
    const auto r = run_cli("import aerodyn blade.dat" + base + " --blades 2 --hub-radius 1", dir);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("blade.dat: line 13") && Contains("strictly increasing"));
  }
  CHECK_FALSE(fs::exists(dir + "/out.json"));
}

TEST_CASE("cli: import aerodyn of the RM1 blade reproduces blades/rm1.json", "[cli][import]") {
  const std::string dir = temp_dir("import-rm1");
  const auto imp = run_cli("import aerodyn " + q(rm1_dat) + " --airfoils" + rm1_airfoils() +
                               " --blades 2 --hub-radius 1.0 --hub-depth 20 --water-depth 50 -o rm1_imported.json",
                           dir);
  INFO(imp.err);
  REQUIRE(imp.exit_code == 0);
  REQUIRE(fs::exists(dir + "/rm1_imported.json"));

  // The written file has the geometry of the shipped one.
  const auto a = nlohmann::json::parse(slurp(dir + "/rm1_imported.json"));
  const auto b = nlohmann::json::parse(slurp(rm1));
  CHECK(a["rotor"]["blades"] == 2);
  CHECK(a["rotor"]["tip_radius_m"].get<double>() == Approx(10.0).epsilon(1e-14));
  CHECK(a["rotor"]["hub_radius_m"].get<double>() == 1.0);
  REQUIRE(a["stations"].size() == 32);
  REQUIRE(b["stations"].size() == 32);
  for (std::size_t i = 0; i < 32; ++i) {
    INFO("station " << i);
    CHECK(a["stations"][i]["r_m"].get<double>() == Approx(b["stations"][i]["r_m"].get<double>()).epsilon(1e-14));
    CHECK(a["stations"][i]["chord_m"].get<double>() == b["stations"][i]["chord_m"].get<double>());
    CHECK(a["stations"][i]["twist_deg"].get<double>() == Approx(b["stations"][i]["twist_deg"].get<double>()).epsilon(1e-14));
    CHECK(a["stations"][i]["airfoil"] == b["stations"][i]["airfoil"]);
  }
  CHECK(a["airfoils"].size() == 9);

  // It runs, from another working directory too (airfoil paths are relative to the file).
  const auto run_a = run_cli("curve " + q(dir + "/rm1_imported.json") + " --tsr 6", source_path("tests"));
  const auto run_b = run_cli("curve " + q(rm1) + " --tsr 6");
  INFO(run_a.err);
  REQUIRE(run_a.exit_code == 0);
  REQUIRE(run_b.exit_code == 0);
  const auto ca = columns(run_a.out), cb = columns(run_b.out);
  REQUIRE(ca.size() == cb.size());
  for (const char* col : {"cp", "ct", "cq", "power_W", "thrust_N", "torque_Nm", "rpm"}) {
    INFO(col);
    REQUIRE(ca.count(col) == 1);
    REQUIRE(cb.count(col) == 1);
    REQUIRE(ca.at(col).size() == 1);
    REQUIRE(cb.at(col).size() == 1);
    const double x = ca.at(col)[0], y = cb.at(col)[0];
    CHECK(std::isfinite(x));
    CHECK(std::fabs(x - y) <= 1e-12 * std::fabs(y));
  }
  CHECK(ca.at("cp")[0] > 0.3);  // a working rotor at its design TSR, not a trivially equal zero
}

// ---------------------------------------------------------------------------------------------
// Physical ranges (README, "Ranges")

TEST_CASE("cli: a chord or a density of 1e308 in rm1.json exits 2 naming the file, pointer and rule", "[cli][errors][ranges]") {
  // Found by mutating blades/rm1.json: such values passed validation and ended in "internal error:
  // non-finite result" with exit code 1.
  const std::string dir = temp_dir("err-ranges");
  const auto run = [&](const std::string& name, const std::function<void(nlohmann::json&)>& mutate) {
    auto j = hydrobem::test::shipped_blade_json("rm1.json");
    mutate(j);
    write_text(dir + "/" + name, j.dump(2));
    const auto r = run_cli("curve " + q(dir + "/" + name) + " --speed 2 --tsr 6");
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, !Contains("internal error"));
    return r.err;
  };
  const std::string chord = run("chord.json", [](auto& j) { j["stations"][3]["chord_m"] = 1e308; });
  CHECK_THAT(chord, Contains(dir + "/chord.json: /stations/3/chord_m: must be <= tip_radius_m = 10 (a chord against "
                                   "the rotor's size) (got 1e+308)"));
  const std::string density = run("density.json", [](auto& j) { j["fluid"]["density_kgpm3"] = 1e308; });
  CHECK_THAT(density, Contains(dir + "/density.json: /fluid/density_kgpm3: must lie within [0.1, 3000] (got 1e+308)"));
  const std::string both = run("both.json", [](auto& j) {
    j["stations"][3]["chord_m"] = 1e308;
    j["fluid"]["density_kgpm3"] = 1e308;
    j["rotor"]["hub_depth_m"] = 1e308;
  });
  CHECK_THAT(both, Contains("/stations/3/chord_m") && Contains("/fluid/density_kgpm3") && Contains("/rotor/hub_depth_m"));
  CHECK(std::count(both.begin(), both.end(), '\n') == 3);  // every problem at once, one line each
}

TEST_CASE("cli: current-profile and resource tables out of range exit 2 naming the line", "[cli][errors][ranges]") {
  const std::string dir = temp_dir("err-ranges-tables");
  write_text(dir + "/shear.csv", "z_m,speed_mps\n0,0\n20,1e308\n-5,1\n");
  const auto s = run_cli("curve " + q(rm1) + " --speed 2 --tsr 6 --shear table:" + q(dir + "/shear.csv"));
  INFO(s.err);
  CHECK(s.exit_code == 2);
  CHECK_THAT(s.err, Contains("shear.csv: line 3: speed_mps must be <= 100 (got 1e+308)"));
  CHECK_THAT(s.err, Contains("shear.csv: line 4: z_m must lie within [0, 11000] m above the seabed (got -5)"));

  write_text(dir + "/resource.csv", "speed_mps,probability\n1,0.5\n2,1e308\n300,0.1\n");
  const auto p = run_cli("power-curve " + q(rm1) + " --speeds 0:3:0.5 --rated-power 500e3 --resource " +
                         q(dir + "/resource.csv"));
  INFO(p.err);
  CHECK(p.exit_code == 2);
  CHECK_THAT(p.err, Contains("resource.csv: line 3: probability must be <= 1 (a fraction, not a percentage) (got 1e+308)"));
  CHECK_THAT(p.err, Contains("resource.csv: line 4: speed_mps must be <= 100 (got 300)"));

  write_text(dir + "/hours.csv", "speed_mps,hours\n1,4000\n2,1e7\n");
  const auto h = run_cli("power-curve " + q(rm1) + " --speeds 0:3:0.5 --rated-power 500e3 --resource " + q(dir + "/hours.csv"));
  CHECK(h.exit_code == 2);
  CHECK_THAT(h.err, Contains("hours.csv: line 3: hours must be <= 1000000 (got 10000000)"));
}

// ---------------------------------------------------------------------------------------------
// Paths the system refuses (issue 18: a name over 255 bytes was "filesystem error: File name too long",
// exit code 1, naming neither the option nor the pointer)

TEST_CASE("cli: a name over 255 bytes in any input or output path exits 2 naming the option or pointer and the limit",
          "[cli][errors][paths]") {
  const std::string dir = temp_dir("err-long-names");
  const std::string name = std::string(295, 'n') + ".json";  // 300 bytes
  const std::string rule = "file name too long (a name in the path is 300 bytes; the system allows 255 a name, 4095 a path)";
  nlohmann::json c = nlohmann::json::parse(slurp(source_path("studies/transients-rm1/cases/c_current_step.json")));
  c["blade"] = name;
  write_text(dir + "/case.json", c.dump(2));
  nlohmann::json s = nlohmann::json::parse(slurp(source_path("studies/rm1-optimize/study.json")));
  s["start"] = rm1;
  write_text(dir + "/study.json", s.dump(2));
  s["objective"] = {{"fit", {{"target", name}}}};
  write_text(dir + "/fit.json", s.dump(2));
  const std::vector<std::string> inputs = {"case.json", "fit.json", "study.json"};
  const std::string design = "design --tsr 6 --blades 3 --tip-radius 5 --hub-radius 0.5 --airfoils 0.2:" +
                             q(source_path("blades/polars/naca44xx/naca4412.json")) + ",1:" +
                             q(source_path("blades/polars/naca44xx/naca4421.json"));
  struct Run {
    std::string args, expected;
  };
  const std::vector<Run> runs = {
      {"curve " + q(rm1) + " --tsr 7 -o " + name, "command line: -o: '" + name + "': cannot create the output file: " + rule},
      {"loads " + q(rm1) + " --tsr 7 -o " + name, "command line: -o: '" + name + "'"},
      {"power-curve " + q(rm1) + " --speeds 1:2:0.5 --rated-power 5e5 --resource rayleigh:1.5 --summary " + name,
       "command line: --summary: '" + name + "': cannot create the output file: " + rule},
      {"simulate case.json", "case.json: /blade: cannot open the blade file '" + name + "': " + rule},
      {"optimize fit.json", "fit.json: /objective/fit/target: cannot open the fit table '" + name + "': " + rule},
      {"optimize study.json -o " + name, "command line: -o: '" + name + "': cannot create the output file: " + rule},
      {"optimize study.json -o best.json --history " + name, "command line: --history: '" + name + "'"},
      {"optimize study.json -o " + std::string(248, 'b') + ".json",
       "command line: -o: cannot create the directory for its polars '" + std::string(248, 'b') + "_airfoils': file name too long"},
      {design + " -o " + name, "command line: -o: '" + name + "': cannot create the output file: " + rule},
      {"export aerodyn " + q(rm1) + " -o " + name, "command line: -o: cannot create the directory '" + name + "': " + rule},
      {"polar info " + name, "input: cannot open the polar file '" + name + "': " + rule},
      {"import aerodyn " + q(rm1_dat) + " --airfoils" + rm1_airfoils() + " --blades 2 --hub-radius 1 -o " + name,
       "command line: -o: '" + name + "': cannot create the output file: " + rule},
      {"curve " + name, name + ": cannot open file: " + rule},
  };
  for (const auto& r : runs) {
    const auto out = run_cli(r.args, dir);
    INFO(r.args.substr(0, 80) << "\n" << out.err);
    CHECK(out.exit_code == 2);
    CHECK_THAT(out.err, Contains(r.expected));
    CHECK_THAT(out.err, !Contains("filesystem error"));
    CHECK(dir_listing(dir) == inputs);  // no output, temporary or directory left behind
  }
}

TEST_CASE("cli: an output name that fits is written though its temporary's would not (control)", "[cli][errors][paths]") {
  const std::string dir = temp_dir("err-long-name-fits");
  const std::string name = std::string(251, 'f') + ".csv";  // 255 bytes, the most a name may have
  const auto r = run_cli("curve " + q(rm1) + " --tsr 7 -o " + name, dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(slurp(dir + "/" + name).rfind("speed_mps,tsr,rpm,", 0) == 0);
  CHECK(dir_listing(dir) == std::vector<std::string>{name});
}

// ---------------------------------------------------------------------------------------------
// JSON text (issue 18: a repeated key passed with the last value winning; a trailing NUL passed unread)

TEST_CASE("cli: a repeated key or a NUL byte in a JSON input exits 2 naming the file, pointer or line", "[cli][errors][json]") {
  const std::string dir = temp_dir("err-json-text");
  // The shipped current-step case with "yaw_deg" written a second time, as a typo's duplicate would be.
  std::string c = slurp(source_path("studies/transients-rm1/cases/c_current_step.json"));
  c = hydrobem::test::replaced(c, "\"../../../blades/rm1.json\"", "\"" + rm1 + "\"");
  c = hydrobem::test::replaced(c, "  \"yaw_deg\": 0,\n", "  \"yaw_deg\": 0,\n  \"yaw_deg\": 80,\n");
  write_text(dir + "/case.json", c);
  const auto dup = run_cli("simulate case.json -o series.csv", dir);
  INFO(dup.err);
  CHECK(dup.exit_code == 2);
  CHECK_THAT(dup.err, Contains("hydrobem: case.json: /yaw_deg: duplicate key 'yaw_deg' on line 15 (also on line 14): a key may "
                               "appear once in an object\n"));
  // RM1's blade file with a NUL byte after it.
  write_text(dir + "/rotor.json", slurp(rm1) + std::string(1, '\0'));
  const auto nul = run_cli("curve rotor.json --tsr 7 -o curve.csv", dir);
  INFO(nul.err);
  CHECK(nul.exit_code == 2);
  const std::string text = slurp(rm1);
  const auto last = std::count(text.begin(), text.end(), '\n') + 1;
  CHECK_THAT(nul.err, Contains("hydrobem: rotor.json: line " + std::to_string(last) + ": a NUL byte (JSON text holds none"));
  CHECK(dir_listing(dir) == std::vector<std::string>{"case.json", "rotor.json"});
}

TEST_CASE("cli: a device or a directory as the blade file exits 2 at once naming it, nothing written", "[cli][errors][file_access]") {
  const std::string dir = temp_dir("cli-device");
  const auto zero = run_cli("curve /dev/zero --tsr 5 -o out.csv", dir);  // was read until memory ran out
  CHECK(zero.exit_code == 2);
  CHECK_THAT(zero.err, Contains("/dev/zero: is not a regular file"));
  const auto directory = run_cli("curve . --tsr 5 -o out.csv", dir);
  CHECK(directory.exit_code == 2);
  CHECK_THAT(directory.err, Contains(".: is a directory, not a file"));
  CHECK(!std::filesystem::exists(dir + "/out.csv"));
}
