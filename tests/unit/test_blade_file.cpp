// Blade files (JSON, schema_version 1): every malformed case names the file and the JSON pointer, and
// every problem of a file is reported at once. Each case mutates a copy of blades/nrel5mw.json.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../support/input_files.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/blade_file.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Catch::Contains;
using hydrobem::test::deg_to_rad;
using hydrobem::test::Outcome;
using hydrobem::test::problem_list;
using hydrobem::test::slurp;
using hydrobem::test::source;
using hydrobem::test::write_text;

// A fresh directory per test case: <tmp>/hydrobem-unit-<pid>/blade-<name>/.
fs::path fresh_dir(const std::string& name) { return hydrobem::test::fresh_dir("blade", name); }

// blades/nrel5mw.json as text → JSON, with the polar paths made absolute (the shipped polars).
json nrel() { return hydrobem::test::shipped_blade_json("nrel5mw.json"); }

Outcome load_path(const fs::path& p) {
  return hydrobem::test::capture([&] { hydrobem::io::read_blade_file(p.string()); });
}

// Writes text as blade.json in fresh_dir(name) and reads it.
std::pair<fs::path, Outcome> load_text(const std::string& name, const std::string& text) {
  const fs::path p = hydrobem::test::write_temp("blade", name, "blade.json", text);
  return {p, load_path(p)};
}

std::pair<fs::path, Outcome> load_json(const std::string& name, const json& j) { return load_text(name, j.dump(2)); }

}  // namespace

TEST_CASE("blade file: the unmodified template loads (control for the mutation cases)", "[io][blade_file]") {
  const auto [path, o] = load_json("control", nrel());
  INFO(problem_list(o));
  CHECK_FALSE(o.threw);
}

TEST_CASE("blade file: missing required fields are reported by pointer", "[io][blade_file]") {
  SECTION("/rotor/tip_radius_m") {
    json j = nrel();
    j["rotor"].erase("tip_radius_m");
    const auto [path, o] = load_json("missing-tip", j);
    CHECK_PROBLEM(path, o, "/rotor/tip_radius_m", "is required");
    CHECK(o.problems.size() == 1);
  }
  SECTION("/stations/0/chord_m") {
    json j = nrel();
    j["stations"][0].erase("chord_m");
    const auto [path, o] = load_json("missing-chord", j);
    CHECK_PROBLEM(path, o, "/stations/0/chord_m", "is required");
    CHECK(o.problems.size() == 1);
  }
  SECTION("/schema_version") {
    json j = nrel();
    j.erase("schema_version");
    const auto [path, o] = load_json("missing-schema", j);
    CHECK_PROBLEM(path, o, "/schema_version", "is required");
    CHECK(o.problems.size() == 1);
  }
  SECTION("/rotor as a whole") {
    json j = nrel();
    j.erase("rotor");
    const auto [path, o] = load_json("missing-rotor", j);
    CHECK_PROBLEM(path, o, "/rotor", "is required");
  }
  SECTION("/airfoils/<name>/file") {
    json j = nrel();
    j["airfoils"]["DU30_A17"].erase("file");
    const auto [path, o] = load_json("missing-file-key", j);
    CHECK_PROBLEM(path, o, "/airfoils/DU30_A17/file", "is required");
  }
}

TEST_CASE("blade file: unknown keys are errors that list the allowed keys", "[io][blade_file]") {
  SECTION("top level") {
    json j = nrel();
    j["extra"] = 1;
    const auto [path, o] = load_json("unknown-top", j);
    CHECK_PROBLEM(path, o, "/extra", "unknown key");
    CHECK_THAT(o.what, Contains("stations") && Contains("airfoils"));
    CHECK(o.problems.size() == 1);
  }
  SECTION("inside a station (a typo)") {
    json j = nrel();
    j["stations"][3]["chrod_m"] = 4.5;
    const auto [path, o] = load_json("unknown-station", j);
    CHECK_PROBLEM(path, o, "/stations/3/chrod_m", "unknown key");
    CHECK_THAT(o.what, Contains("chord_m"));
    CHECK(o.problems.size() == 1);
  }
  SECTION("inside the rotor") {
    json j = nrel();
    j["rotor"]["yaw_deg"] = 0;
    const auto [path, o] = load_json("unknown-rotor", j);
    CHECK_PROBLEM(path, o, "/rotor/yaw_deg", "unknown key");
  }
  SECTION("inside the fluid") {
    json j = nrel();
    j["fluid"]["density"] = 1.2;
    const auto [path, o] = load_json("unknown-fluid", j);
    CHECK_PROBLEM(path, o, "/fluid/density", "unknown key");
  }
}

TEST_CASE("blade file: mistyped fields", "[io][blade_file]") {
  SECTION("string where a number is expected") {
    json j = nrel();
    j["rotor"]["tip_radius_m"] = "63";
    const auto [path, o] = load_json("string-number", j);
    CHECK_PROBLEM(path, o, "/rotor/tip_radius_m", "must be a number");
    CHECK_THAT(o.what, Contains("string"));
  }
  SECTION("fractional blade count") {
    json j = nrel();
    j["rotor"]["blades"] = 3.5;
    const auto [path, o] = load_json("float-blades", j);
    CHECK_PROBLEM(path, o, "/rotor/blades", "must be an integer");
    CHECK_THAT(o.what, Contains("3.5"));
  }
  SECTION("null twist") {
    json j = nrel();
    j["stations"][1]["twist_deg"] = nullptr;
    const auto [path, o] = load_json("null-twist", j);
    CHECK_PROBLEM(path, o, "/stations/1/twist_deg", "must be a number");
  }
  SECTION("number where the airfoil name is expected") {
    json j = nrel();
    j["stations"][6]["airfoil"] = 30;
    const auto [path, o] = load_json("number-airfoil", j);
    CHECK_PROBLEM(path, o, "/stations/6/airfoil", "must be a string");
  }
  SECTION("stations as an object") {
    json j = nrel();
    j["stations"] = json::object();
    const auto [path, o] = load_json("stations-object", j);
    CHECK_PROBLEM(path, o, "/stations", "must be an array");
  }
  SECTION("the document is not an object") {
    const auto [path, o] = load_text("root-array", "[1, 2, 3]\n");
    CHECK_PROBLEM(path, o, "/", "must be an object");
  }
}

TEST_CASE("blade file: schema_version other than 1", "[io][blade_file]") {
  json j = nrel();
  j["schema_version"] = 2;
  const auto [path, o] = load_json("schema-2", j);
  CHECK_PROBLEM(path, o, "/schema_version", "must be 1");
  CHECK_THAT(o.what, Contains("got 2"));
  CHECK(o.problems.size() == 1);
}

TEST_CASE("blade file: chord must be > 0", "[io][blade_file]") {
  SECTION("zero") {
    json j = nrel();
    j["stations"][2]["chord_m"] = 0.0;
    const auto [path, o] = load_json("chord-zero", j);
    CHECK_PROBLEM(path, o, "/stations/2/chord_m", "must be > 0");
    CHECK(o.problems.size() == 1);
  }
  SECTION("negative") {
    json j = nrel();
    j["stations"][9]["chord_m"] = -0.5;
    const auto [path, o] = load_json("chord-negative", j);
    CHECK_PROBLEM(path, o, "/stations/9/chord_m", "must be > 0");
    CHECK_THAT(o.what, Contains("-0.5"));
    CHECK(o.problems.size() == 1);
  }
}

TEST_CASE("blade file: station radius outside hub to tip", "[io][blade_file]") {
  SECTION("beyond the tip") {
    json j = nrel();
    j["stations"][16]["r_m"] = 70.0;  // last station; tip is 63 m
    const auto [path, o] = load_json("r-beyond-tip", j);
    CHECK_PROBLEM(path, o, "/stations/16/r_m", "must lie within");
    CHECK_THAT(o.what, Contains("70"));
    CHECK(o.problems.size() == 1);
  }
  SECTION("inside the hub") {
    json j = nrel();
    j["stations"][0]["r_m"] = 1.0;  // hub is 1.5 m
    const auto [path, o] = load_json("r-inside-hub", j);
    CHECK_PROBLEM(path, o, "/stations/0/r_m", "must lie within");
    CHECK(o.problems.size() == 1);
  }
}

TEST_CASE("blade file: station radii must increase strictly", "[io][blade_file]") {
  SECTION("repeated radius") {
    json j = nrel();
    j["stations"][5]["r_m"] = j["stations"][4]["r_m"];
    const auto [path, o] = load_json("r-repeated", j);
    CHECK_PROBLEM(path, o, "/stations/5/r_m", "strictly increasing");
    CHECK(o.problems.size() == 1);
  }
  SECTION("decreasing radius") {
    json j = nrel();
    j["stations"][8]["r_m"] = 20.0;  // station 7 is at 28.15 m, station 9 at 36.35 m
    const auto [path, o] = load_json("r-decreasing", j);
    CHECK_PROBLEM(path, o, "/stations/8/r_m", "strictly increasing");
    CHECK(o.problems.size() == 1);
  }
}

TEST_CASE("blade file: a station naming an undefined airfoil", "[io][blade_file]") {
  json j = nrel();
  j["stations"][4]["airfoil"] = "DU99_A17";
  const auto [path, o] = load_json("unknown-airfoil", j);
  CHECK_PROBLEM(path, o, "/stations/4/airfoil", "unknown airfoil 'DU99_A17'");
  CHECK_THAT(o.what, Contains("DU35_A17"));  // the defined names are listed
  CHECK(o.problems.size() == 1);
}

TEST_CASE("blade file: a polar file that does not exist", "[io][blade_file]") {
  json j = nrel();
  j["airfoils"]["DU21_A17"]["file"] = "airfoils/no_such_polar.dat";
  const auto [path, o] = load_json("missing-polar", j);
  CHECK_PROBLEM(path, o, "/airfoils/DU21_A17/file", "no such polar file");
  CHECK_THAT(o.what, Contains("no_such_polar.dat"));
}

TEST_CASE("blade file: blade count must be >= 1", "[io][blade_file]") {
  for (int b : {0, -2}) {
    json j = nrel();
    j["rotor"]["blades"] = b;
    const auto [path, o] = load_json("blades-" + std::to_string(b + 10), j);
    CHECK_PROBLEM(path, o, "/rotor/blades", "must be >= 1");
    CHECK(o.problems.size() == 1);
  }
}

TEST_CASE("blade file: tip radius must exceed the hub radius", "[io][blade_file]") {
  json j = nrel();
  j["rotor"]["tip_radius_m"] = 1.5;  // = hub_radius_m
  const auto [path, o] = load_json("tip-le-hub", j);
  CHECK_PROBLEM(path, o, "/rotor/tip_radius_m", "must be > hub_radius_m");
  // With no room between hub and tip, every station is also out of range: all are reported.
  CHECK(has_problem(o, "/stations/0/r_m", "must lie within"));
  CHECK(has_problem(o, "/stations/16/r_m", "must lie within"));
}

TEST_CASE("blade file: negative hub radius", "[io][blade_file]") {
  json j = nrel();
  j["rotor"]["hub_radius_m"] = -1.0;
  const auto [path, o] = load_json("hub-negative", j);
  CHECK_PROBLEM(path, o, "/rotor/hub_radius_m", "must be >= 0");
}

TEST_CASE("blade file: JSON syntax errors give line and column", "[io][blade_file]") {
  SECTION("trailing comma") {
    const std::string text = "{\n  \"schema_version\": 1,\n  \"name\": \"x\",\n  \"rotor\": { \"blades\": 3, }\n}\n";
    const auto [path, o] = load_text("syntax-comma", text);
    // The offending '}' is the 27th character of line 4.
    CHECK_PROBLEM(path, o, "line 4, column 27", "invalid JSON");
  }
  SECTION("the real file cut short") {
    const std::string text = slurp(source("blades/nrel5mw.json"));
    const std::string cut = text.substr(0, text.find("\"stations\""));
    const auto lines = std::count(cut.begin(), cut.end(), '\n') + 1;
    const auto [path, o] = load_text("syntax-truncated", cut);
    REQUIRE(o.threw);
    CHECK_THAT(o.what, Contains(path.string()) && Contains("line " + std::to_string(lines) + ", column") &&
                           Contains("invalid JSON"));
  }
  SECTION("empty file") {
    const auto [path, o] = load_text("syntax-empty", "");
    CHECK_PROBLEM(path, o, "line 1, column 1", "invalid JSON");
  }
}

TEST_CASE("blade file: elements", "[io][blade_file]") {
  SECTION("count 0") {
    json j = nrel();
    j["elements"] = {{"count", 0}, {"spacing", "uniform"}};
    const auto [path, o] = load_json("elements-0", j);
    CHECK_PROBLEM(path, o, "/elements/count", "must lie within [1, 10000]");
  }
  SECTION("unknown spacing") {
    json j = nrel();
    j["elements"] = {{"count", 30}, {"spacing", "logarithmic"}};
    const auto [path, o] = load_json("elements-spacing", j);
    CHECK_PROBLEM(path, o, "/elements/spacing", "must be \"uniform\" or \"cosine\"");
    CHECK_THAT(o.what, Contains("logarithmic"));
  }
  SECTION("a valid specification is read") {
    json j = nrel();
    j["elements"] = {{"count", 30}, {"spacing", "cosine"}};
    const fs::path p = fresh_dir("elements-ok") / "blade.json";
    write_text(p, j.dump(2));
    const auto bf = hydrobem::io::read_blade_file(p.string());
    REQUIRE(bf.blade.elements.interpolated());
    CHECK(bf.blade.elements.spec.count == 30);
    CHECK(bf.blade.elements.spec.spacing == hydrobem::Spacing::cosine);
  }
}

// The "model" block (issue 17 part 3): the steady switches a rotor was made under, the solvers' defaults.
TEST_CASE("blade file: the model block", "[io][blade_file][model]") {
  SECTION("absent: BemOptions' defaults, not stated") {
    const fs::path p = fresh_dir("model-absent") / "blade.json";
    write_text(p, nrel().dump(2));
    const auto bf = hydrobem::io::read_blade_file(p.string());
    CHECK_FALSE(bf.model_stated);
    CHECK(bf.model.tip_loss);
    CHECK(bf.model.hub_loss);
    CHECK(bf.model.high_induction == hydrobem::HighInduction::buhl);
  }
  SECTION("every key read; unstated keys keep the defaults") {
    json j = nrel();
    j["model"] = {{"hub_loss", false}, {"high_induction", "spera"}, {"wake_rotation", false}, {"reynolds", "induced"},
                  {"skew", "glauert"}};
    const fs::path p = fresh_dir("model-read") / "blade.json";
    write_text(p, j.dump(2));
    const auto bf = hydrobem::io::read_blade_file(p.string());
    CHECK(bf.model_stated);
    CHECK(bf.model.tip_loss);  // unstated
    CHECK_FALSE(bf.model.hub_loss);
    CHECK(bf.model.high_induction == hydrobem::HighInduction::spera);
    CHECK_FALSE(bf.model.wake_rotation);
    CHECK(bf.model.drag_in_induction);  // unstated
    CHECK(bf.model.reynolds == hydrobem::ReynoldsBasis::induced);
    CHECK(bf.model.skew == hydrobem::SkewModel::glauert);
  }
  SECTION("an unknown correction is named with the allowed ones") {
    json j = nrel();
    j["model"] = {{"high_induction", "glauert"}};
    const auto [path, o] = load_json("model-induction", j);
    CHECK_PROBLEM(path, o, "/model/high_induction", R"(must be "buhl", "spera" or "none" (got "glauert"))");
  }
  SECTION("a mistyped switch") {
    json j = nrel();
    j["model"] = {{"tip_loss", "yes"}};
    const auto [path, o] = load_json("model-type", j);
    CHECK_PROBLEM(path, o, "/model/tip_loss", "must be true or false (got string)");
  }
  SECTION("an unknown key (the cavitation factor is a site's and a command's, not the rotor's)") {
    json j = nrel();
    j["model"] = {{"cavitation_sf", 1.5}};
    const auto [path, o] = load_json("model-unknown", j);
    CHECK_PROBLEM(path, o, "/model/cavitation_sf", "unknown key (allowed: ");
  }
  SECTION("written back by blade_file_json only when stated, and read back the same") {
    auto a = hydrobem::io::read_blade_file(source("blades/rm1.json").string());
    for (auto& ref : a.airfoils) ref.file = source("blades/" + ref.file).string();  // absolute
    CHECK(json::parse(hydrobem::io::blade_file_json(a)).count("model") == 0);
    a.model.hub_loss = false;
    a.model.high_induction = hydrobem::HighInduction::none;
    a.model.skew = hydrobem::SkewModel::none;
    a.model_stated = true;
    const fs::path d = fresh_dir("model-roundtrip");
    write_text(d / "blade.json", hydrobem::io::blade_file_json(a));
    const auto b = hydrobem::io::read_blade_file((d / "blade.json").string());
    CHECK(b.model_stated);
    CHECK_FALSE(b.model.hub_loss);
    CHECK(b.model.high_induction == hydrobem::HighInduction::none);
    CHECK(b.model.skew == hydrobem::SkewModel::none);
    CHECK(b.model.tip_loss);
  }
}

TEST_CASE("blade file: fluid properties", "[io][blade_file]") {
  SECTION("negative density") {
    json j = nrel();
    j["fluid"]["density_kgpm3"] = -1.0;
    const auto [path, o] = load_json("density-negative", j);
    CHECK_PROBLEM(path, o, "/fluid/density_kgpm3", "must lie within [0.1, 3000] (got -1)");
    CHECK(o.problems.size() == 1);
  }
  SECTION("zero viscosity") {
    json j = nrel();
    j["fluid"]["kinematic_viscosity_m2ps"] = 0;
    const auto [path, o] = load_json("viscosity-zero", j);
    CHECK_PROBLEM(path, o, "/fluid/kinematic_viscosity_m2ps", "must lie within [1e-08, 0.01] (got 0)");
  }
}

TEST_CASE("blade file: shaft tilt is read in degrees and limited to within 90 degrees", "[io][blade_file]") {
  json j = nrel();
  j["rotor"]["tilt_deg"] = 5.0;
  const fs::path p = fresh_dir("tilt-ok") / "blade.json";
  write_text(p, j.dump(2));
  CHECK(hydrobem::io::read_blade_file(p.string()).blade.tilt == Approx(5.0 * deg_to_rad).epsilon(1e-15));
  j["rotor"]["tilt_deg"] = 95.0;
  const auto [path, o] = load_json("tilt", j);
  CHECK_PROBLEM(path, o, "/rotor/tilt_deg", "must lie within (-90, 90)");
  CHECK(o.problems.size() == 1);
}

TEST_CASE("blade file: site depths", "[io][blade_file]") {
  SECTION("negative hub depth") {
    json j = nrel();
    j["rotor"]["hub_depth_m"] = -2.0;
    const auto [path, o] = load_json("hub-depth", j);
    CHECK_PROBLEM(path, o, "/rotor/hub_depth_m", "must be >= 0");
  }
  SECTION("water shallower than the hub") {
    json j = nrel();
    j["rotor"]["hub_depth_m"] = 20.0;
    j["rotor"]["water_depth_m"] = 10.0;
    const auto [path, o] = load_json("water-depth", j);
    CHECK_PROBLEM(path, o, "/rotor/water_depth_m", "must be > hub_depth_m");
  }
}

TEST_CASE("blade file: all rule violations of one file are reported together", "[io][blade_file]") {
  SECTION("chord -1 at station 2 and r out of range at station 5") {
    json j = nrel();
    j["stations"][2]["chord_m"] = -1.0;
    j["stations"][5]["r_m"] = 100.0;
    const auto [path, o] = load_json("multi-rules", j);
    CHECK_PROBLEM(path, o, "/stations/2/chord_m", "must be > 0");
    CHECK_PROBLEM(path, o, "/stations/5/r_m", "must lie within");
    // The rendered message has one line per problem, each naming the file.
    CHECK(static_cast<std::size_t>(std::count(o.what.begin(), o.what.end(), '\n')) + 1 == o.problems.size());
  }
  SECTION("several schema faults at once") {
    json j = nrel();
    j["rotor"].erase("tip_radius_m");
    j["rotor"]["blades"] = 2.5;
    j["stations"][7]["thickness"] = 0.25;
    j["schema_version"] = 3;
    const auto [path, o] = load_json("multi-schema", j);
    CHECK_PROBLEM(path, o, "/rotor/tip_radius_m", "is required");
    CHECK_PROBLEM(path, o, "/rotor/blades", "must be an integer");
    CHECK_PROBLEM(path, o, "/stations/7/thickness", "unknown key");
    CHECK_PROBLEM(path, o, "/schema_version", "must be 1");
    CHECK(o.problems.size() == 4);
  }
}

TEST_CASE("blade file: schema faults do not hide rule violations elsewhere in the file", "[io][blade_file]") {
  // Known bug: read_blade_file throws after the schema pass, so validate() never sees the stations.
  json j = nrel();
  j["stations"][2]["chord_m"] = -1.0;  // rule violation
  j["stations"][5]["foo"] = 1;         // schema fault
  const auto [path, o] = load_json("multi-mixed", j);
  CHECK_PROBLEM(path, o, "/stations/5/foo", "unknown key");
  CHECK_PROBLEM(path, o, "/stations/2/chord_m", "must be > 0");
}

TEST_CASE("blade file: every missing polar file is reported - not just the first", "[io][blade_file]") {
  // Known bug: the polar loop throws at the first missing file.
  json j = nrel();
  j["airfoils"]["DU21_A17"]["file"] = "missing_one.dat";
  j["airfoils"]["NACA64_A17"]["file"] = "missing_two.dat";
  const auto [path, o] = load_json("missing-polars", j);
  CHECK_PROBLEM(path, o, "/airfoils/DU21_A17/file", "no such polar file");
  CHECK_PROBLEM(path, o, "/airfoils/NACA64_A17/file", "no such polar file");
}

TEST_CASE("blade file: a number too large for a double is an input error naming the file", "[io][blade_file]") {
  // nlohmann reports the overflow as out_of_range.406, without a position: the reader finds the line.
  std::string text = nrel().dump(2);
  const auto pos = text.find("63.0");
  REQUIRE(pos != std::string::npos);
  text.replace(pos, 4, "1e400");
  const fs::path p = fresh_dir("overflow") / "blade.json";
  write_text(p, text);
  try {
    hydrobem::io::read_blade_file(p.string());
    FAIL("1e400 was accepted");
  } catch (const hydrobem::InputError& e) {
    CHECK(e.file() == p.string());
    CHECK_THAT(std::string(e.what()), Contains("line") || Contains("/rotor/tip_radius_m"));
  } catch (const std::exception& e) {
    FAIL("not an InputError: " << e.what());
  }
}

TEST_CASE("blade file: column numbers for a legacy AeroDyn v13 polar are honoured or rejected", "[io][blade_file]") {
  // "columns" applies to v13 polars as to v1.01 ones.
  SECTION("a column beyond the file's four is an error") {
    json j = nrel();
    j["airfoils"]["DU21_A17"]["columns"] = {{"alpha", 1}, {"cl", 2}, {"cd", 9}};
    const auto [path, o] = load_json("v13-columns-bad", j);
    REQUIRE(o.threw);
    CHECK_THAT(o.what, Contains("DU21_A17"));
  }
  SECTION("naming alpha, cl and cd only drops the cm column") {
    json j = nrel();
    j["airfoils"]["DU21_A17"]["columns"] = {{"alpha", 1}, {"cl", 2}, {"cd", 3}};
    const fs::path p = fresh_dir("v13-columns-nocm") / "blade.json";
    write_text(p, j.dump(2));
    const auto bf = hydrobem::io::read_blade_file(p.string());
    std::size_t k = 0;
    while (bf.airfoils[k].name != "DU21_A17") ++k;
    const auto& t = bf.blade.airfoils[k].tables.at(0);
    CHECK_FALSE(t.has_cm());
    std::size_t other = 0;
    while (bf.airfoils[other].name != "DU25_A17") ++other;
    CHECK(bf.blade.airfoils[other].tables.at(0).has_cm());  // the default keeps AeroDyn's 4th column
    // DU21_A17.dat line 95: "10.00  1.358  0.0255  -0.1103"
    bool found = false;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (std::fabs(t.alpha[i] - 10.0 * deg_to_rad) < 1e-12) {
        found = true;
        CHECK(t.cl[i] == Approx(1.358));
        CHECK(t.cd[i] == Approx(0.0255));
      }
    CHECK(found);
  }
}

TEST_CASE("blade file: column numbers for an AeroDyn v1.01 polar are applied", "[io][blade_file]") {
  // RM1's NACA6_0240.dat has Alpha Cl Cd Cpmin; naming only the first three drops cp_min.
  json j = nrel();
  for (auto& [name, a] : j["airfoils"].items()) a["file"] = source("blades/rm1/airfoils/NACA6_0240.dat").string();
  j["airfoils"]["DU21_A17"]["columns"] = {{"alpha", 1}, {"cl", 2}, {"cd", 3}};
  j["airfoils"]["DU25_A17"]["columns"] = {{"alpha", 1}, {"cl", 2}, {"cd", 9}};
  const auto [path, o] = load_json("v101-columns", j);
  // cd = 9 does not exist in a 4-column table: reported against the polar file's lines.
  REQUIRE(o.threw);
  CHECK_THAT(o.what, Contains("NACA6_0240.dat") && Contains("line 22") && Contains("expected at least 9 numbers"));

  j["airfoils"]["DU25_A17"].erase("columns");
  const fs::path p = fresh_dir("v101-columns-ok") / "blade.json";
  write_text(p, j.dump(2));
  const auto bf = hydrobem::io::read_blade_file(p.string());
  for (std::size_t k = 0; k < bf.airfoils.size(); ++k) {
    INFO(bf.airfoils[k].name);
    CHECK(bf.blade.airfoils[k].tables.size() == 7);
    CHECK(bf.blade.airfoils[k].has_cp_min() == (bf.airfoils[k].name != "DU21_A17"));
  }
}

TEST_CASE("blade file: polar paths are relative to the blade file - not the working directory", "[io][blade_file]") {
  const fs::path d = fresh_dir("relative");
  fs::create_directories(d / "rotor" / "polars");
  fs::copy_file(source("blades/bahaj2007/naca63815_re5e5.csv"), d / "rotor" / "polars" / "foil.csv");
  json j = json::parse(slurp(source("blades/bahaj2007.json")));
  j["airfoils"]["NACA63815"]["file"] = "polars/foil.csv";
  write_text(d / "rotor" / "blade.json", j.dump(2));
  const auto bf = hydrobem::io::read_blade_file((d / "rotor" / "blade.json").string());
  REQUIRE(bf.blade.airfoils.size() == 1);
  CHECK(bf.blade.airfoils[0].name == "NACA63815");
  CHECK(bf.airfoils[0].file == "polars/foil.csv");
  CHECK(bf.blade.airfoils[0].tables.at(0).size() == 68);
}

TEST_CASE("blade file: every shipped blade file loads", "[io][blade_file]") {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(source("blades")))
    if (e.path().extension() == ".json") files.push_back(e.path());
  REQUIRE(files.size() >= 3);
  for (const auto& f : files) {
    INFO(f.string());
    CHECK_NOTHROW(hydrobem::io::read_blade_file(f.string()));
  }
}

TEST_CASE("blade file: shipped files carry the values written in them", "[io][blade_file]") {
  SECTION("nrel5mw.json") {
    const auto bf = hydrobem::io::read_blade_file(source("blades/nrel5mw.json").string());
    const auto& b = bf.blade;
    CHECK(b.blades == 3);
    CHECK(b.tip_radius == 63.0);
    CHECK(b.hub_radius == 1.5);
    REQUIRE(b.stations.size() == 17);
    CHECK(b.stations[0].r == 2.8667);
    CHECK(b.stations[7].chord == 4.007);
    CHECK(b.stations[7].twist == Approx(7.795 * deg_to_rad).epsilon(1e-14));
    CHECK(bf.airfoils[b.stations[7].airfoil].name == "DU25_A17");
    CHECK(b.stations[16].r == 61.6333);
    CHECK(b.airfoils.size() == 8);
    CHECK(bf.fluid.density == 1.225);
    CHECK(bf.fluid.kinematic_viscosity == 1.4792326530612245e-05);
    CHECK(b.elements.source == hydrobem::Elements::Source::stations);
  }
  SECTION("rm1.json") {
    const auto bf = hydrobem::io::read_blade_file(source("blades/rm1.json").string());
    CHECK(bf.blade.blades == 2);
    CHECK(bf.blade.tip_radius == 10.0);
    CHECK(bf.blade.hub_radius == 1.0);
    CHECK(bf.blade.stations.size() == 32);
    CHECK(bf.blade.airfoils.size() == 9);
    REQUIRE(bf.site.hub_depth.has_value());
    CHECK(*bf.site.hub_depth == 20.0);
    REQUIRE(bf.site.water_depth.has_value());
    CHECK(*bf.site.water_depth == 50.0);
    CHECK(bf.fluid.density == 1025.0);
  }
  SECTION("bahaj2007.json") {
    const auto bf = hydrobem::io::read_blade_file(source("blades/bahaj2007.json").string());
    CHECK(bf.blade.blades == 3);
    CHECK(bf.blade.tip_radius == 0.4);
    CHECK(bf.blade.hub_radius == 0.08);
    CHECK(bf.blade.stations.at(0).chord == 0.05);
    CHECK(bf.fluid.density == 998.0);
  }
}

TEST_CASE("blade file: blade_file_json writes a file that reads back identically", "[io][blade_file]") {
  const auto a = hydrobem::io::read_blade_file(source("blades/rm1.json").string());
  const fs::path d = fresh_dir("roundtrip");
  hydrobem::io::BladeFile copy = a;
  for (auto& ref : copy.airfoils) ref.file = source("blades/" + ref.file).string();  // absolute
  write_text(d / "blade.json", hydrobem::io::blade_file_json(copy));
  const auto b = hydrobem::io::read_blade_file((d / "blade.json").string());
  CHECK(b.name == a.name);
  CHECK(b.blade.blades == a.blade.blades);
  CHECK(b.blade.tip_radius == a.blade.tip_radius);
  CHECK(b.blade.hub_radius == a.blade.hub_radius);
  REQUIRE(b.blade.stations.size() == a.blade.stations.size());
  for (std::size_t i = 0; i < a.blade.stations.size(); ++i) {
    CHECK(b.blade.stations[i].r == a.blade.stations[i].r);
    CHECK(b.blade.stations[i].chord == a.blade.stations[i].chord);
    CHECK(b.blade.stations[i].twist == Approx(a.blade.stations[i].twist).epsilon(1e-15));
    CHECK(b.blade.stations[i].airfoil == a.blade.stations[i].airfoil);
  }
  CHECK(b.site.hub_depth == a.site.hub_depth);
  CHECK(b.fluid.density == a.fluid.density);
}

TEST_CASE("blade file: every number has a physical range, reported with the value", "[io][blade_file][ranges]") {
  struct Case {
    const char* name;
    std::vector<std::string> keys;  // path to the field
    json value;
    const char* where;
    const char* rule;
  };
  const Case cases[] = {
      {"tip-huge", {"rotor", "tip_radius_m"}, 1e308, "/rotor/tip_radius_m", "must lie within (0, 500] m (got 1e+308)"},
      {"hub-huge", {"rotor", "hub_radius_m"}, 1e308, "/rotor/hub_radius_m", "must lie within [0, 500) m (got 1e+308)"},
      {"blades-many", {"rotor", "blades"}, 1000, "/rotor/blades", "must be <= 100 (got 1000)"},
      {"density-huge", {"fluid", "density_kgpm3"}, 1e308, "/fluid/density_kgpm3", "must lie within [0.1, 3000] (got 1e+308)"},
      {"density-vacuum", {"fluid", "density_kgpm3"}, 0.01, "/fluid/density_kgpm3", "must lie within [0.1, 3000] (got 0.01)"},
      {"viscosity-huge", {"fluid", "kinematic_viscosity_m2ps"}, 1.0, "/fluid/kinematic_viscosity_m2ps", "must lie within [1e-08, 0.01] (got 1)"},
      {"vapour-huge", {"fluid", "vapor_pressure_Pa"}, 1e308, "/fluid/vapor_pressure_Pa", "must lie within [0, 1000000] (got 1e+308)"},
      {"atm-huge", {"fluid", "atmospheric_pressure_Pa"}, 1e8, "/fluid/atmospheric_pressure_Pa", "must lie within [0, 10000000] (got 100000000)"},
      {"gravity-zero", {"fluid", "gravity_mps2"}, 0.0, "/fluid/gravity_mps2", "must lie within (0, 100] (got 0)"},
      {"hub-depth-huge", {"rotor", "hub_depth_m"}, 1e308, "/rotor/hub_depth_m", "must be <= 11000 m, the deepest ocean (got 1e+308)"},
  };
  SECTION("each field beyond its range") {
    for (const auto& c : cases) {
      INFO(c.name);
      json j = nrel();
      j[c.keys[0]][c.keys[1]] = c.value;
      const auto [path, o] = load_json(c.name, j);
      CHECK_PROBLEM(path, o, c.where, c.rule);
      CHECK(o.problems.size() == 1);
    }
  }
  SECTION("a chord longer than the rotor's radius, and a twist beyond a half turn") {
    json j = nrel();
    j["stations"][4]["chord_m"] = 63.5;  // NREL 5-MW: tip radius 63
    j["stations"][6]["twist_deg"] = 400.0;
    const auto [path, o] = load_json("chord-twist", j);
    CHECK_PROBLEM(path, o, "/stations/4/chord_m", "must be <= tip_radius_m = 63 (a chord against the rotor's size) (got 63.5)");
    CHECK_PROBLEM(path, o, "/stations/6/twist_deg", "must lie within [-180, 180] (got 400)");
    CHECK(o.problems.size() == 2);
  }
  SECTION("the limits themselves are accepted") {
    json j = nrel();
    j["fluid"] = {{"density_kgpm3", 3000}, {"kinematic_viscosity_m2ps", 1e-8}, {"vapor_pressure_Pa", 0},
                  {"atmospheric_pressure_Pa", 1e7}, {"gravity_mps2", 100}};
    j["rotor"]["hub_depth_m"] = 10999;
    j["rotor"]["water_depth_m"] = 11000;
    j["stations"][0]["twist_deg"] = -180;
    const fs::path p = fresh_dir("limits-ok") / "blade.json";
    write_text(p, j.dump(2));
    CHECK_NOTHROW(hydrobem::io::read_blade_file(p.string()));
  }
}
