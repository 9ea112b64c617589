// The study file of `hydrobem optimize` (issue 8): valid studies convert to SI with their defaults (from a
// blade file and from a design); every malformed study names the study file (or the file it names) and the
// JSON pointer or line, with the rule, all problems at once and before anything is evaluated. Each study is
// written, with RM1's blade file beside it, into its own temporary directory.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../support/input_files.hpp"
#include "../support/json_input.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/polar_file.hpp"
#include "hydrobem/io/study_file.hpp"
#include "hydrobem/optimize/algorithms.hpp"
#include "hydrobem/optimize/design.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Catch::Contains;
using hydrobem::test::deg_to_rad;
using hydrobem::test::Outcome;
using hydrobem::test::problem_list;
using hydrobem::test::source;
using hydrobem::test::write_text;

using hydrobem::test::rpm_to_rad_s;
using hydrobem::test::with;
using hydrobem::test::without;

const hydrobem::test::JsonInput input{"study", "study.json", [](const std::string& p) { hydrobem::io::read_study_file(p); }};
fs::path study_dir(const std::string& name) { return input.dir(name); }

// The smallest valid study: RM1's TSR free in [3, 12] from 7, at 2 m/s, for the best Cp.
json minimal() {
  return {{"schema_version", 1},
          {"start", "blade.json"},
          {"operating", {{"speed_mps", 2.0}, {"tsr", 7.0}}},
          {"variables", {{"tsr", {{"bounds", {3, 12}}}}}},
          {"objective", "max-cp"}};
}

// The issue's example study, as studies/rm1-optimize/study.json holds it, starting from the blade.json beside it.
json example() {
  json s = json::parse(hydrobem::test::slurp(source("studies/rm1-optimize/study.json")));
  s["start"] = "blade.json";
  return s;
}

// A design start from two shipped NACA 44xx polars.
json design_block() {
  return {{"tsr", 6.0},
          {"blades", 3},
          {"tip_radius_m", 5.0},
          {"hub_radius_m", 0.5},
          {"airfoils",
           {{{"r_over_R", 0.2}, {"file", source("blades/polars/naca44xx/naca4421.json").string()}},
            {{"r_over_R", 1.0}, {"file", source("blades/polars/naca44xx/naca4412.json").string()}}}}};
}

Outcome read(const fs::path& p) { return input.read(p); }
std::pair<fs::path, Outcome> load_in(const fs::path& dir, const json& s) { return input.load_in(dir, s); }
std::pair<fs::path, Outcome> load(const std::string& name, const json& s) { return input.load(name, s); }
json with(const std::string& pointer, const json& value) { return with(minimal(), pointer, value); }

hydrobem::Study read_good(const fs::path& dir, const json& s) {
  write_text(dir / "study.json", s.dump(2));
  const Outcome o = read(dir / "study.json");
  INFO(problem_list(o));
  REQUIRE_FALSE(o.threw);
  return hydrobem::io::read_study_file((dir / "study.json").string());
}

// A fit table in the format of `hydrobem curve` (extra columns, an empty cell where a value is unavailable).
const std::string curve_csv =
    "speed_mps,tsr,rpm,pitch_deg,yaw_deg,cp,ct,cq,power_W,min_cavitation_margin\n"
    "2,4,7.6,0,0,0.35,0.62,0.0875,1e5,\n"
    "2,6,11.5,0,0,0.45,0.80,0.075,1.3e5,0.5\n"
    "2,8,15.3,0,0,0.42,0.92,0.0525,1.2e5,\n";

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// Valid studies

TEST_CASE("study file: the minimal study loads with its defaults", "[io][study_file]") {
  const fs::path dir = study_dir("minimal");
  const hydrobem::Study s = read_good(dir, minimal());
  CHECK(s.name == (dir / "study.json").string());
  // The start: RM1's blade, fluid and site.
  CHECK(s.blade.blades == 2);
  CHECK(s.blade.tip_radius == 10.0);
  CHECK(s.env.fluid.density == 1025.0);
  CHECK(s.env.site.hub_depth == 20.0);
  CHECK(s.env.site.water_depth == 50.0);
  // The operating point; the pitch defaults to 0.
  CHECK(s.operating.speed == 2.0);
  CHECK(s.operating.tsr == 7.0);
  CHECK_FALSE(s.operating.omega);
  CHECK(s.operating.pitch == 0.0);
  // The model as BemOptions.
  const hydrobem::BemOptions defaults;
  CHECK(s.model.tip_loss == defaults.tip_loss);
  CHECK(s.model.hub_loss == defaults.hub_loss);
  CHECK(s.model.high_induction == defaults.high_induction);
  CHECK(s.model.wake_rotation == defaults.wake_rotation);
  CHECK(s.model.drag_in_induction == defaults.drag_in_induction);
  CHECK(s.model.reynolds == defaults.reynolds);
  // One variable.
  CHECK_FALSE(s.variables.chord);
  CHECK_FALSE(s.variables.twist);
  CHECK_FALSE(s.variables.pitch);
  CHECK_FALSE(s.variables.omega);
  REQUIRE(s.variables.tsr);
  CHECK(s.variables.tsr->lower == 3.0);
  CHECK(s.variables.tsr->upper == 12.0);
  CHECK(s.objective.kind == hydrobem::Objective::Kind::max_cp);
  // No constraints, AlgorithmSettings' defaults, no transient check.
  CHECK_FALSE(s.constraints.ct_max);
  CHECK_FALSE(s.constraints.cavitation);
  CHECK_FALSE(s.constraints.chord_nonincreasing_outboard_of_max);
  CHECK_FALSE(s.constraints.twist_nonincreasing);
  CHECK_FALSE(s.constraints.min_tip_chord);
  CHECK_FALSE(s.constraints.max_root_chord);
  const hydrobem::AlgorithmSettings a;
  CHECK(s.algorithm.name == a.name);
  CHECK(s.algorithm.local.empty());
  CHECK(s.algorithm.xtol_rel == a.xtol_rel);
  CHECK(s.algorithm.ftol_rel == a.ftol_rel);
  CHECK(s.algorithm.max_evaluations == a.max_evaluations);
  CHECK(s.algorithm.multistart == a.multistart);
  CHECK(s.algorithm.seed == a.seed);
  CHECK_FALSE(s.check_transients);
}

// The start blade's "model" block is the study's default model; the study's "model" overrides it key by key.
TEST_CASE("study file: the start blade's model block, overridden by the study's model", "[io][study_file][model]") {
  const fs::path dir = study_dir("blade-model");
  json blade = hydrobem::test::shipped_blade_json("rm1.json");
  blade["model"] = {{"hub_loss", false}, {"high_induction", "spera"}};
  write_text(dir / "fitted.json", blade.dump(2));
  json st = with("/start", "fitted.json");
  const hydrobem::Study inherited = read_good(dir, st);
  CHECK_FALSE(inherited.model.hub_loss);
  CHECK(inherited.model.high_induction == hydrobem::HighInduction::spera);
  CHECK(inherited.model.tip_loss);
  st["model"] = {{"high_induction", "none"}};
  const hydrobem::Study overridden = read_good(dir, st);
  CHECK_FALSE(overridden.model.hub_loss);  // still the blade file's
  CHECK(overridden.model.high_induction == hydrobem::HighInduction::none);
}

TEST_CASE("study file: the issue's example converts to SI", "[io][study_file]") {
  json e = example();
  e["model"] = {{"tip_loss", false}, {"hub_loss", false}, {"high_induction", "spera"}, {"wake_rotation", false},
                {"drag_in_induction", false}, {"reynolds", "induced"}};
  e["operating"]["pitch_deg"] = 2.5;
  e["constraints"]["cavitation"]["sf"] = 1.5;
  e["algorithm"] = {{"name", "AUGLAG"}, {"local", "LN_COBYLA"}, {"xtol_rel", 1e-5}, {"ftol_rel", 1e-9},
                    {"max_evaluations", 300}, {"multistart", 4}, {"seed", 42}};
  const hydrobem::Study s = read_good(study_dir("example"), e);
  CHECK_FALSE(s.model.tip_loss);
  CHECK_FALSE(s.model.hub_loss);
  CHECK(s.model.high_induction == hydrobem::HighInduction::spera);
  CHECK_FALSE(s.model.wake_rotation);
  CHECK_FALSE(s.model.drag_in_induction);
  CHECK(s.model.reynolds == hydrobem::ReynoldsBasis::induced);
  CHECK(s.operating.pitch == Approx(2.5 * deg_to_rad).epsilon(1e-14));

  const std::vector<double> r = {0.1, 0.3, 0.5, 0.7, 0.9, 1.0};
  REQUIRE(s.variables.chord);
  CHECK(s.variables.chord->r_over_R == r);
  CHECK(s.variables.chord->lower == 0.1);  // m
  CHECK(s.variables.chord->upper == 2.0);
  REQUIRE(s.variables.twist);
  CHECK(s.variables.twist->r_over_R == r);
  CHECK(s.variables.twist->lower == Approx(-10.0 * deg_to_rad).epsilon(1e-14));  // deg → rad
  CHECK(s.variables.twist->upper == Approx(40.0 * deg_to_rad).epsilon(1e-14));
  REQUIRE(s.variables.pitch);
  CHECK(s.variables.pitch->lower == Approx(-10.0 * deg_to_rad).epsilon(1e-14));
  CHECK(s.variables.pitch->upper == Approx(20.0 * deg_to_rad).epsilon(1e-14));
  REQUIRE(s.variables.tsr);
  CHECK(s.variables.tsr->upper == 12.0);

  const hydrobem::Constraints& c = s.constraints;
  CHECK(c.ct_max == 0.85);
  REQUIRE(c.cavitation);
  CHECK(c.cavitation->safety_factor == 1.5);
  CHECK(c.cavitation->speeds == std::vector<double>{3.0});
  CHECK(c.chord_nonincreasing_outboard_of_max);
  CHECK(c.twist_nonincreasing);
  CHECK(c.min_tip_chord == 0.1);
  CHECK(c.max_root_chord == 1.5);

  CHECK(s.algorithm.name == "AUGLAG");
  CHECK(s.algorithm.local == "LN_COBYLA");
  CHECK(s.algorithm.xtol_rel == 1e-5);
  CHECK(s.algorithm.ftol_rel == 1e-9);
  CHECK(s.algorithm.max_evaluations == 300);
  CHECK(s.algorithm.multistart == 4);
  CHECK(s.algorithm.seed == 42u);
  REQUIRE(s.check_transients);
  CHECK(s.check_transients->current_step == -0.1);
  CHECK(s.check_transients->rpm_step == -0.5);
}

TEST_CASE("study file: rpm instead of tsr converts to rad/s, and starts a free TSR", "[io][study_file]") {
  SECTION("a free rpm") {
    json s = with("/operating", {{"speed_mps", 2.0}, {"rpm", 13.369}});
    s["variables"] = {{"rpm", {{"bounds", {5, 20}}}}};
    const hydrobem::Study st = read_good(study_dir("rpm"), s);
    REQUIRE(st.operating.omega);
    CHECK_FALSE(st.operating.tsr);
    CHECK(*st.operating.omega == Approx(13.369 * rpm_to_rad_s).epsilon(1e-14));
    REQUIRE(st.variables.omega);
    CHECK_FALSE(st.variables.tsr);
    CHECK(st.variables.omega->lower == Approx(5.0 * rpm_to_rad_s).epsilon(1e-14));
    CHECK(st.variables.omega->upper == Approx(20.0 * rpm_to_rad_s).epsilon(1e-14));
  }
  SECTION("a free TSR from an rpm (13.369 rpm on RM1's 10 m at 2 m/s: TSR 7.0)") {
    const hydrobem::Study st = read_good(study_dir("rpm-tsr"), with("/operating", {{"speed_mps", 2.0}, {"rpm", 13.369}}));
    CHECK(*st.operating.omega == Approx(13.369 * rpm_to_rad_s).epsilon(1e-14));
    REQUIRE(st.variables.tsr);
  }
}

TEST_CASE("study file: a max-energy objective takes power-curve's settings", "[io][study_file]") {
  const fs::path dir = study_dir("energy");
  fs::create_directories(dir / "site");
  write_text(dir / "site" / "hours.csv", "speed_mps,hours\n0.5,1000\n1.5,3000\n2.5,1000\n");
  SECTION("variable-speed pitch control by default, a Weibull resource, speeds as a range") {
    json e = minimal();
    e["objective"] = {{"max-energy",
                       {{"speeds_mps", "0.5:3:0.5"}, {"rated_power_W", 5e5}, {"rpm_range", {0, 11.5}}, {"cut_in_mps", 0.5},
                        {"cut_out_mps", 3.0}, {"efficiency", 0.95}, {"resource", {{"weibull", {{"k", 2.0}, {"c", 1.7}}}}}}}};
    const hydrobem::Study s = read_good(dir, e);
    REQUIRE(s.objective.kind == hydrobem::Objective::Kind::max_energy);
    const hydrobem::EnergyTarget& t = s.objective.energy;
    CHECK(t.speeds == std::vector<double>{0.5, 1.0, 1.5, 2.0, 2.5, 3.0});
    CHECK(t.control.law == hydrobem::ControlLaw::variable_speed_pitch);
    CHECK(t.control.rated_power == 5e5);
    CHECK(t.control.efficiency == 0.95);
    CHECK(t.control.cut_in == 0.5);
    CHECK(t.control.cut_out == 3.0);
    CHECK(t.control.omega_min == 0.0);
    CHECK(t.control.omega_max == Approx(11.5 * rpm_to_rad_s).epsilon(1e-14));
    CHECK(t.control.pitch_fine == 0.0);  // power-curve's default pitch range 0:45
    CHECK(t.control.pitch_max == Approx(45.0 * deg_to_rad).epsilon(1e-14));
    CHECK(t.control.tsr_design == 0.0);  // auto
    CHECK(t.resource.kind == hydrobem::Resource::Kind::weibull);
    CHECK(t.resource.shape == 2.0);
    CHECK(t.resource.scale == 1.7);
  }
  SECTION("fixed speed, a pitch range, a design TSR, a Rayleigh resource, speeds as a list") {
    json e = minimal();
    e["objective"] = {{"max-energy",
                       {{"speeds_mps", {1.0, 1.5, 2.5}}, {"rated_power_W", 3e5}, {"control", "fixed-speed"}, {"rpm", 11.5},
                        {"pitch_range_deg", {-2, 30}}, {"tsr_design", 6.5}, {"resource", {{"rayleigh", {{"mean_mps", 1.5}}}}}}}};
    const hydrobem::Study s = read_good(dir, e);
    const hydrobem::EnergyTarget& t = s.objective.energy;
    CHECK(t.speeds == std::vector<double>{1.0, 1.5, 2.5});
    CHECK(t.control.law == hydrobem::ControlLaw::fixed_speed);
    CHECK(t.control.omega_fixed == Approx(11.5 * rpm_to_rad_s).epsilon(1e-14));
    CHECK(t.control.pitch_fine == Approx(-2.0 * deg_to_rad).epsilon(1e-14));
    CHECK(t.control.pitch_max == Approx(30.0 * deg_to_rad).epsilon(1e-14));
    CHECK(t.control.tsr_design == 6.5);
    CHECK(t.control.cut_out == 1e3);  // power-curve's default
    const hydrobem::Resource rayleigh = hydrobem::Resource::rayleigh(1.5);
    CHECK(t.resource.kind == hydrobem::Resource::Kind::weibull);
    CHECK(t.resource.shape == rayleigh.shape);
    CHECK(t.resource.scale == rayleigh.scale);
  }
  SECTION("stall control (no pitch range by default), a histogram relative to the study file") {
    json e = minimal();
    e["objective"] = {{"max-energy", {{"speeds_mps", "0.5:2.5:1"}, {"rated_power_W", 3e5}, {"control", "variable-speed-stall"},
                                      {"resource", "site/hours.csv"}}}};
    const hydrobem::Study s = read_good(dir, e);
    const hydrobem::EnergyTarget& t = s.objective.energy;
    CHECK(t.control.law == hydrobem::ControlLaw::variable_speed_stall);
    CHECK(t.control.pitch_fine == 0.0);
    CHECK(t.control.pitch_max == 0.0);
    CHECK(t.resource.kind == hydrobem::Resource::Kind::histogram);
    CHECK(t.resource.speed == std::vector<double>{0.5, 1.5, 2.5});
    CHECK(t.resource.probability[1] == Approx(0.6));
  }
}

TEST_CASE("study file: a fit objective reads its table relative to the study file", "[io][study_file]") {
  const fs::path dir = study_dir("fit");
  fs::create_directories(dir / "data");
  write_text(dir / "data" / "curve.csv", curve_csv);
  write_text(dir / "data" / "cp_ct.csv", "tsr,ct,cp\n4,0.62,0.35\n6,0.80,0.45\n8,0.92,0.42\n9,0.95,0.40\n");
  SECTION("a curve CSV with weights: columns beyond tsr, cp, ct, cq ignored, weights not given are 0") {
    const hydrobem::Study s =
        read_good(dir, with("/objective", {{"fit", {{"target", "data/curve.csv"}, {"weights", {{"cp", 1}, {"ct", 0.5}}}}}}));
    REQUIRE(s.objective.kind == hydrobem::Objective::Kind::fit);
    const hydrobem::FitTarget& f = s.objective.fit;
    CHECK(f.file == "data/curve.csv");
    CHECK(f.tsr == std::vector<double>{4, 6, 8});
    CHECK(f.cp == std::vector<double>{0.35, 0.45, 0.42});
    CHECK(f.ct == std::vector<double>{0.62, 0.80, 0.92});
    CHECK(f.cq == std::vector<double>{0.0875, 0.075, 0.0525});
    CHECK(f.weight_cp == 1.0);
    CHECK(f.weight_ct == 0.5);
    CHECK(f.weight_cq == 0.0);
  }
  SECTION("without weights: 1 for each column the table has; columns in any order") {
    const hydrobem::Study s = read_good(dir, with("/objective", {{"fit", {{"target", "data/cp_ct.csv"}}}}));
    const hydrobem::FitTarget& f = s.objective.fit;
    CHECK(f.cp == std::vector<double>{0.35, 0.45, 0.42, 0.40});
    CHECK(f.ct == std::vector<double>{0.62, 0.80, 0.92, 0.95});
    CHECK(f.cq.empty());
    CHECK(f.weight_cp == 1.0);
    CHECK(f.weight_ct == 1.0);
    CHECK(f.weight_cq == 0.0);
  }
  SECTION("a zero weight for a column the table lacks is no error") {
    const hydrobem::Study s =
        read_good(dir, with("/objective", {{"fit", {{"target", "data/cp_ct.csv"}, {"weights", {{"cp", 1}, {"ct", 0.5}, {"cq", 0}}}}}}));
    CHECK(s.objective.fit.weight_cq == 0.0);
  }
}

TEST_CASE("study file: paths resolve relative to the study file, the blade's polars relative to the blade", "[io][study_file]") {
  const fs::path dir = hydrobem::test::fresh_dir("study", "relative") / "studies" / "rm1";
  fs::create_directories(dir);
  const fs::path blade = fs::relative(source("blades/rm1.json"), dir);  // the shipped file, polars relative to it
  const hydrobem::Study s = read_good(dir, with("/start", blade.string()));
  CHECK(s.blade.blades == 2);
  REQUIRE(s.blade.airfoils.size() == 9);
  for (const auto& a : s.blade.airfoils) CHECK_FALSE(a.tables.empty());
}

TEST_CASE("study file: a design start is the design command's blade", "[io][study_file]") {
  json d = design_block();
  d["method"] = "betz";
  d["alpha_design_deg"] = 5.0;
  d["stations"] = 12;
  d["fluid"] = "freshwater";
  d["hub_depth_m"] = 8.0;
  d["water_depth_m"] = 20.0;
  json e = example();
  e["start"] = {{"design", d}};
  e["variables"]["chord"]["bounds_m"] = {0.05, 1.5};
  e["constraints"]["max_root_chord_m"] = 1.2;
  const fs::path dir = study_dir("design");
  const hydrobem::Study s = read_good(dir, e);

  hydrobem::DesignSettings settings;
  settings.tsr = 6.0;
  settings.blades = 3;
  settings.tip_radius = 5.0;
  settings.hub_radius = 0.5;
  settings.airfoil_r_over_R = {0.2, 1.0};
  settings.airfoils = {hydrobem::io::read_polar(source("blades/polars/naca44xx/naca4421.json").string()),
                       hydrobem::io::read_polar(source("blades/polars/naca44xx/naca4412.json").string())};
  settings.method = hydrobem::DesignMethod::betz;
  settings.alpha_design = 5.0 * deg_to_rad;
  settings.stations = 12;
  REQUIRE(hydrobem::validate(settings).empty());
  const hydrobem::Blade expected = hydrobem::design_blade(settings);

  CHECK(s.blade.blades == 3);
  CHECK(s.blade.tip_radius == 5.0);
  CHECK(s.blade.hub_radius == 0.5);
  REQUIRE(s.blade.stations.size() == expected.stations.size());
  for (std::size_t i = 0; i < expected.stations.size(); ++i) {
    CHECK(s.blade.stations[i].r == expected.stations[i].r);
    CHECK(s.blade.stations[i].chord == expected.stations[i].chord);
    CHECK(s.blade.stations[i].twist == expected.stations[i].twist);
    CHECK(s.blade.stations[i].airfoil == expected.stations[i].airfoil);
  }
  REQUIRE(s.blade.airfoils.size() == expected.airfoils.size());  // the two and their blends
  CHECK(s.blade.airfoils.size() > 2);
  CHECK(s.blade.airfoils[1].name == settings.airfoils[1].name);
  CHECK(s.env.fluid.density == hydrobem::fresh_water().density);
  CHECK(s.env.fluid.kinematic_viscosity == hydrobem::fresh_water().kinematic_viscosity);
  CHECK(s.env.site.hub_depth == 8.0);
  CHECK(s.env.site.water_depth == 20.0);
  REQUIRE(s.constraints.cavitation);  // the design's hub depth serves the cavitation constraint

  SECTION("defaults: Schmitz, best cl/cd, 20 stations, sea water, no site") {
    json e2 = minimal();
    e2["start"] = {{"design", design_block()}};
    const hydrobem::Study s2 = read_good(dir, e2);
    hydrobem::DesignSettings d2 = settings;
    d2.method = hydrobem::DesignMethod::schmitz;
    d2.alpha_design.reset();
    d2.stations = 20;
    const hydrobem::Blade b2 = hydrobem::design_blade(d2);
    REQUIRE(s2.blade.stations.size() == 20);
    CHECK(s2.blade.stations[7].chord == b2.stations[7].chord);
    CHECK(s2.blade.stations[7].twist == b2.stations[7].twist);
    CHECK(s2.env.fluid.density == 1025.0);
    CHECK_FALSE(s2.env.site.hub_depth);
  }
}

// ---------------------------------------------------------------------------------------------------------
// Bad studies: each class names the study file, the pointer (or the named file and its line) and the rule.

TEST_CASE("study file: wrong types", "[io][study_file]") {
  SECTION("a string where a number belongs") {
    const auto [path, o] = load("type-speed", with("/operating/speed_mps", "2"));
    CHECK_PROBLEM(path, o, "/operating/speed_mps", "must be a number (got string)");
    CHECK(o.problems.size() == 1);
  }
  SECTION("a switch that is not a boolean") {
    const auto [path, o] = load("type-bool", with("/model", {{"tip_loss", "yes"}}));
    CHECK_PROBLEM(path, o, "/model/tip_loss", "must be true or false");
  }
  SECTION("sections that are not objects") {
    json s = with("/variables", 7);
    s["algorithm"] = "LD_SLSQP";
    const auto [path, o] = load("type-objects", s);
    CHECK_PROBLEM(path, o, "/variables", "must be an object (got number)");
    CHECK_PROBLEM(path, o, "/algorithm", "must be an object (got string)");
  }
  SECTION("a start that is neither a path nor a design") {
    const auto [path, o] = load("type-start", with("/start", 3));
    CHECK_PROBLEM(path, o, "/start", "must be a blade file (a path) or {\"design\": {...}}");
  }
  SECTION("an integer that is not whole") {
    const auto [path, o] = load("type-integer", with("/algorithm", {{"multistart", 1.5}}));
    CHECK_PROBLEM(path, o, "/algorithm/multistart", "must be an integer (got 1.5)");
  }
  SECTION("bounds that are not a pair") {
    const auto [path, o] = load("type-bounds", with("/variables/tsr/bounds", {3, 6, 12}));
    CHECK_PROBLEM(path, o, "/variables/tsr/bounds", "must be [lower, upper] (got [3,6,12])");
  }
}

TEST_CASE("study file: missing required keys", "[io][study_file]") {
  for (const std::string key : {"schema_version", "start", "operating", "variables", "objective"}) {
    DYNAMIC_SECTION(key) {
      const auto [path, o] = load("missing-" + key, without(minimal(), "/" + key));
      CHECK_PROBLEM(path, o, "/" + key, "is required");
      CHECK(o.problems.size() == 1);
    }
  }
  SECTION("nested keys") {
    json s = without(minimal(), "/operating/speed_mps");
    s["variables"] = {{"chord", {{"bounds_m", {0.1, 2}}}}};
    const auto [path, o] = load("missing-nested", s);
    CHECK_PROBLEM(path, o, "/operating/speed_mps", "is required");
    CHECK_PROBLEM(path, o, "/variables/chord/r_over_R", "is required");
  }
}

TEST_CASE("study file: unknown keys at every level", "[io][study_file]") {
  SECTION("top level, listing the allowed keys") {
    const auto [path, o] = load("unknown-top", with("/constraint", {{"ct_max", 0.8}}));
    CHECK_PROBLEM(path, o, "/constraint", "unknown key");
    CHECK_THAT(o.what, Contains("constraints") && Contains("check_transients"));
  }
  SECTION("nested") {
    json s = with("/variables/chord", {{"r_over_R", {0.2, 1.0}}, {"bounds", {0.1, 2}}});
    s["algorithm"] = {{"maxeval", 100}};
    s["model"] = {{"tiploss", false}};
    s["operating"]["yaw_deg"] = 10;
    const auto [path, o] = load("unknown-nested", s);
    CHECK_PROBLEM(path, o, "/variables/chord/bounds", "unknown key");
    CHECK_PROBLEM(path, o, "/variables/chord/bounds_m", "is required");
    CHECK_PROBLEM(path, o, "/algorithm/maxeval", "unknown key (allowed: ");
    CHECK_PROBLEM(path, o, "/model/tiploss", "unknown key");
    CHECK_PROBLEM(path, o, "/operating/yaw_deg", "unknown key");
  }
  SECTION("inside the objective and the start") {
    json s = with("/objective", {{"max-energy", {{"speeds_mps", {1, 2}}, {"rated_power", 5e5}, {"rated_power_W", 5e5},
                                                 {"resource", {{"weibull", {{"k", 2}, {"c", 1.5}, {"shape", 2}}}}}}}});
    json d = design_block();
    d["radius"] = 5;
    s["start"] = {{"design", d}, {"blade", "blade.json"}};
    const auto [path, o] = load("unknown-deep", s);
    CHECK_PROBLEM(path, o, "/objective/max-energy/rated_power", "unknown key");
    CHECK_PROBLEM(path, o, "/objective/max-energy/resource/weibull/shape", "unknown key");
    CHECK_PROBLEM(path, o, "/start/design/radius", "unknown key");
    CHECK_PROBLEM(path, o, "/start/blade", "unknown key");
  }
}

TEST_CASE("study file: schema_version must be 1", "[io][study_file]") {
  const auto [path, o] = load("schema-2", with("/schema_version", 2));
  CHECK_PROBLEM(path, o, "/schema_version", "must be 1 (got 2)");
  CHECK(o.problems.size() == 1);
}

TEST_CASE("study file: invalid JSON names the line", "[io][study_file]") {
  const fs::path p = hydrobem::test::write_temp("study", "syntax", "study.json", "{ \"schema_version\": 1,\n  \"start\": }\n");
  const Outcome o = read(p);
  REQUIRE(o.threw);
  CHECK_THAT(o.what, Contains(p.string() + ": line 2") && Contains("invalid JSON"));
}

TEST_CASE("study file: variable bounds", "[io][study_file]") {
  SECTION("reversed") {
    const auto [path, o] = load("bounds-reversed", with("/variables/tsr/bounds", {12, 3}));
    CHECK_PROBLEM(path, o, "/variables/tsr/bounds", "must have lower < upper (got [12, 3])");
  }
  SECTION("equal") {
    const auto [path, o] = load("bounds-equal", with("/variables/pitch_deg", {{"bounds", {5, 5}}}));
    CHECK_PROBLEM(path, o, "/variables/pitch_deg/bounds", "must have lower < upper (got [5, 5])");
  }
  SECTION("a chord bound <= 0, a twist bound beyond 90 deg, a TSR bound <= 0") {
    json s = with("/variables/chord", {{"r_over_R", {0.2, 1.0}}, {"bounds_m", {0, 2}}});
    s["variables"]["twist"] = {{"r_over_R", {0.2, 1.0}}, {"bounds_deg", {-10, 95}}};
    s["variables"]["tsr"]["bounds"] = {-1, 12};
    const auto [path, o] = load("bounds-range", s);
    CHECK_PROBLEM(path, o, "/variables/chord/bounds_m/0", "must be > 0 (got 0)");
    CHECK_PROBLEM(path, o, "/variables/twist/bounds_deg/1", "must be <= 90 (got 95)");
    CHECK_PROBLEM(path, o, "/variables/tsr/bounds/0", "must be > 0 (got -1)");
  }
  SECTION("a chord bound beyond the blade's tip radius") {
    const auto [path, o] = load("bounds-chord-tip", with("/variables/chord", {{"r_over_R", {0.2, 1.0}}, {"bounds_m", {0.1, 12}}}));
    CHECK_PROBLEM(path, o, "/variables/chord/bounds_m/1", "must be <= the tip radius 10 m");
  }
}

TEST_CASE("study file: control points", "[io][study_file]") {
  SECTION("not increasing") {
    const auto [path, o] = load("points-order", with("/variables/chord", {{"r_over_R", {0.2, 0.5, 0.5, 1.0}}, {"bounds_m", {0.1, 2}}}));
    CHECK_PROBLEM(path, o, "/variables/chord/r_over_R/2", "must be strictly increasing (got 0.5 after 0.5)");
  }
  SECTION("outside (0, 1]") {
    json s = with("/variables/twist", {{"r_over_R", {0.0, 0.5, 1.2}}, {"bounds_deg", {-10, 40}}});
    const auto [path, o] = load("points-range", s);
    CHECK_PROBLEM(path, o, "/variables/twist/r_over_R/0", "must be > 0 (got 0)");
    CHECK_PROBLEM(path, o, "/variables/twist/r_over_R/2", "must be <= 1 (got 1.2)");
  }
  SECTION("fewer than 2") {
    const auto [path, o] = load("points-few", with("/variables/chord", {{"r_over_R", {0.5}}, {"bounds_m", {0.1, 2}}}));
    CHECK_PROBLEM(path, o, "/variables/chord/r_over_R", "must be an array of at least 2 control points");
  }
}

TEST_CASE("study file: tsr and rpm, never both", "[io][study_file]") {
  SECTION("in the operating point") {
    const auto [path, o] = load("both-operating", with("/operating/rpm", 13.0));
    CHECK_PROBLEM(path, o, "/operating", "must give tsr or rpm, not both");
  }
  SECTION("neither in the operating point") {
    const auto [path, o] = load("neither-operating", without(minimal(), "/operating/tsr"));
    CHECK_PROBLEM(path, o, "/operating", "needs tsr or rpm");
  }
  SECTION("as variables") {
    const auto [path, o] = load("both-variables", with("/variables/rpm", {{"bounds", {5, 20}}}));
    CHECK_PROBLEM(path, o, "/variables/rpm", "must not be given with /variables/tsr");
  }
}

TEST_CASE("study file: at least one variable", "[io][study_file]") {
  const auto [path, o] = load("no-variables", with("/variables", json::object()));
  CHECK_PROBLEM(path, o, "/variables", "at least one variable is required (chord, twist, pitch_deg, tsr or rpm)");
  CHECK(o.problems.size() == 1);
}

TEST_CASE("study file: a free variable starts inside its bounds", "[io][study_file]") {
  SECTION("the operating TSR") {
    const auto [path, o] = load("start-tsr", with("/operating/tsr", 14.0));
    CHECK_PROBLEM(path, o, "/operating/tsr", "must lie within /variables/tsr/bounds [3, 12], where the free variable starts (got 14)");
  }
  SECTION("the default pitch 0") {
    const auto [path, o] = load("start-pitch", with("/variables/pitch_deg", {{"bounds", {2, 10}}}));
    CHECK_PROBLEM(path, o, "/operating/pitch_deg", "[2, 10], where the free variable starts (got 0, the default)");
  }
  SECTION("an rpm starting a free TSR (26.7 rpm on RM1 at 2 m/s: TSR 14)") {
    const auto [path, o] = load("start-rpm", with("/operating", {{"speed_mps", 2.0}, {"rpm", 26.738}}));
    CHECK_PROBLEM(path, o, "/operating/rpm", "must lie within /variables/tsr/bounds [3, 12]");
    CHECK_THAT(o.what, Contains("as a TSR"));
  }
}

TEST_CASE("study file: operating point and model ranges and names", "[io][study_file]") {
  json s = with("/operating", {{"speed_mps", 0}, {"tsr", 7}, {"pitch_deg", 200}});
  s["model"] = {{"high_induction", "glauert"}, {"reynolds", "local"}};
  const auto [path, o] = load("operating-range", s);
  CHECK_PROBLEM(path, o, "/operating/speed_mps", "must be > 0 (got 0)");
  CHECK_PROBLEM(path, o, "/operating/pitch_deg", "must be <= 180 (got 200)");
  CHECK_PROBLEM(path, o, "/model/high_induction", R"(must be "buhl", "spera" or "none" (got "glauert"))");
  CHECK_PROBLEM(path, o, "/model/reynolds", R"(must be "undisturbed" or "induced" (got "local"))");
}

TEST_CASE("study file: the NLopt algorithm", "[io][study_file]") {
  SECTION("an unknown name lists the valid ones") {
    const auto [path, o] = load("algo-unknown", with("/algorithm", {{"name", "SLSQP"}}));
    CHECK_PROBLEM(path, o, "/algorithm/name", "unknown NLopt algorithm \"SLSQP\" (valid: ");
    CHECK_THAT(o.what, Contains("LD_SLSQP") && Contains("LN_COBYLA") && Contains("G_MLSL_LDS") && Contains("GN_ISRES"));
  }
  SECTION("an algorithm this NLopt was built without") {
    if (!hydrobem::nlopt_algorithm_description("GN_AGS").empty() && !hydrobem::is_nlopt_algorithm("GN_AGS")) {
      const auto [path, o] = load("algo-not-compiled", with("/algorithm", {{"name", "GN_AGS"}}));
      CHECK_PROBLEM(path, o, "/algorithm/name", "\"GN_AGS\" is not compiled into the linked NLopt");
    }
  }
  SECTION("G_MLSL_LDS without its local algorithm") {
    const auto [path, o] = load("algo-local-missing", with("/algorithm", {{"name", "G_MLSL_LDS"}}));
    CHECK_PROBLEM(path, o, "/algorithm/local", "is required by G_MLSL_LDS");
    CHECK(o.problems.size() == 1);
  }
  SECTION("AUGLAG without its local algorithm") {
    const auto [path, o] = load("algo-auglag", with("/algorithm", {{"name", "AUGLAG"}}));
    CHECK_PROBLEM(path, o, "/algorithm/local", "is required by AUGLAG");
  }
  SECTION("a local algorithm where none runs") {
    const auto [path, o] = load("algo-local-extra", with("/algorithm", {{"name", "LD_SLSQP"}, {"local", "LN_COBYLA"}}));
    CHECK_PROBLEM(path, o, "/algorithm/local", "must not be given: LD_SLSQP runs no local algorithm");
  }
  SECTION("a global algorithm as the local one") {
    const auto [path, o] = load("algo-local-global", with("/algorithm", {{"name", "G_MLSL"}, {"local", "GN_ISRES"}}));
    CHECK_PROBLEM(path, o, "/algorithm/local", "must be a local NLopt algorithm (got \"GN_ISRES\"; valid: ");
    CHECK_THAT(o.what, Contains("LN_BOBYQA"));
  }
  SECTION("gradient-free or gradient-based alike; the older MLSL takes a local one or NLopt's default") {
    for (const char* name : {"LN_BOBYQA", "LD_MMA", "GN_ISRES", "GN_MLSL_LDS"}) {
      const auto [path, o] = load(std::string("algo-") + name, with("/algorithm", {{"name", name}}));
      INFO(name << "\n" << problem_list(o));
      CHECK_FALSE(o.threw);
    }
  }
  SECTION("one that takes no inequality constraints, given some") {
    json s = with("/algorithm", {{"name", "LN_BOBYQA"}});
    s["constraints"] = {{"ct_max", 0.85}};
    const auto [path, o] = load("algo-constraints", s);
    CHECK_PROBLEM(path, o, "/algorithm/name", "LN_BOBYQA takes no inequality constraints and the study has ct_max");
    CHECK_THAT(o.what, Contains("LN_COBYLA") && Contains("; or AUGLAG with local LN_BOBYQA)"));
  }
  SECTION("G_MLSL_LDS given constraints and no local algorithm: both at once") {
    json s = with("/algorithm", {{"name", "G_MLSL_LDS"}});
    s["constraints"] = {{"ct_max", 0.85}};
    const auto [path, o] = load("algo-mlsl-constraints", s);
    CHECK_PROBLEM(path, o, "/algorithm/local", "is required by G_MLSL_LDS");
    CHECK_PROBLEM(path, o, "/algorithm/name", "G_MLSL_LDS takes no inequality constraints");
    CHECK(o.problems.size() == 2);
  }
  SECTION("tolerances, evaluations, starts and seed") {
    const auto [path, o] =
        load("algo-numbers", with("/algorithm", {{"xtol_rel", -1e-6}, {"ftol_rel", -1}, {"max_evaluations", 0}, {"multistart", 0}, {"seed", -1}}));
    CHECK_PROBLEM(path, o, "/algorithm/xtol_rel", "must be >= 0 (got -1e-06)");
    CHECK_PROBLEM(path, o, "/algorithm/ftol_rel", "must be >= 0 (got -1)");
    CHECK_PROBLEM(path, o, "/algorithm/max_evaluations", "must be >= 1 (got 0)");
    CHECK_PROBLEM(path, o, "/algorithm/multistart", "must be >= 1 (got 0)");
    CHECK_PROBLEM(path, o, "/algorithm/seed", "must be >= 0 (got -1)");
  }
  SECTION("multistart of 1e9 and max_evaluations of 1e9 (issue 18: accepted, years of work)") {
    const auto [path, o] = load("algo-work", with("/algorithm", {{"max_evaluations", 1000000000}, {"multistart", 1000000000}}));
    CHECK_PROBLEM(path, o, "/algorithm/max_evaluations",
                  "must be <= 1000000 (got 1000000000) (the run's work is bounded: every start runs up to max_evaluations evaluations)");
    CHECK_PROBLEM(path, o, "/algorithm/multistart", "must be <= 1000 (got 1000000000) (the run's work is bounded");
    const auto [edge, kept] = load("algo-work-edge", with("/algorithm", {{"max_evaluations", 1000000}, {"multistart", 1000}}));
    INFO(problem_list(kept));
    CHECK_FALSE(kept.threw);
  }
}

TEST_CASE("study file: the work of one evaluation is bounded (issue 18: 10 000 elements took 51 s an evaluation)",
          "[io][study_file][limits]") {
  const std::string rule = "at most 1000 in a study (each evaluation solves every element at every operating point)";
  SECTION("a design start's elements") {
    json d = design_block();
    d["elements"] = {{"count", 10000}, {"spacing", "cosine"}};
    const auto [path, o] = load("work-design-elements", with("/start", {{"design", d}}));
    CHECK_PROBLEM(path, o, "/start/design/elements/count", "gives 10000 analysis elements: " + rule);
    CHECK(o.problems.size() == 1);
    d["elements"] = {{"count", 1000}, {"spacing", "cosine"}};
    const auto [edge, kept] = load("work-design-elements-edge", with("/start", {{"design", d}}));
    INFO(problem_list(kept));
    CHECK_FALSE(kept.threw);
  }
  SECTION("a start blade file's elements") {
    const fs::path dir = study_dir("work-blade-elements");
    json b = hydrobem::test::shipped_blade_json("rm1.json");
    b["elements"] = {{"count", 1001}, {"spacing", "uniform"}};
    write_text(dir / "fine.json", b.dump(2));
    const auto [path, o] = load_in(dir, with("/start", "fine.json"));
    CHECK_PROBLEM(path, o, "/start", "the blade file has 1001 analysis elements: " + rule);
  }
  SECTION("a fit table of more than 1000 rows") {
    const fs::path dir = study_dir("work-fit-rows");
    std::string csv = "tsr,cp\n";
    for (int k = 1; k <= 1001; ++k) csv += std::to_string(0.05 * k) + ",0.3\n";
    write_text(dir / "long.csv", csv);
    const auto [path, o] = load_in(dir, with("/objective", {{"fit", {{"target", "long.csv"}}}}));
    CHECK_PROBLEM(path, o, "/objective/fit/target", "'long.csv' has 1001 rows: at most 1000 (each evaluation solves the rotor at every row)");
  }
  SECTION("a power curve of more than 1000 speeds, more than 100 cavitation speeds") {
    json s = with("/objective", {{"max-energy", {{"speeds_mps", "0.01:10.01:0.01"}, {"rated_power_W", 5e5}, {"resource", {{"rayleigh", {{"mean_mps", 1.5}}}}}}}});
    std::vector<double> speeds;
    for (int k = 1; k <= 101; ++k) speeds.push_back(0.01 * k);
    s["constraints"] = {{"cavitation", {{"speeds_mps", speeds}}}};
    const auto [path, o] = load("work-speeds", s);
    CHECK_PROBLEM(path, o, "/objective/max-energy/speeds_mps", "lists 1001 speeds: at most 1000 (each evaluation runs the control law at every speed)");
    CHECK_PROBLEM(path, o, "/constraints/cavitation/speeds_mps", "lists 101 speeds: at most 100");
  }
}

TEST_CASE("study file: the fit table", "[io][study_file]") {
  const fs::path dir = study_dir("fit-bad");
  const auto fit = [&](const std::string& csv, const json& weights = nullptr) {
    write_text(dir / "target.csv", csv);
    json f = {{"target", "target.csv"}};
    if (!weights.is_null()) f["weights"] = weights;
    return load_in(dir, with("/objective", {{"fit", f}}));
  };
  const std::string table = (dir / "target.csv").string();
  SECTION("no tsr column") {
    const auto [path, o] = fit("lambda,cp,ct\n4,0.3,0.6\n6,0.4,0.8\n8,0.4,0.9\n");
    REQUIRE(o.threw);
    CHECK(o.file == path.string());
    CHECK_THAT(o.what, Contains(table + ": line 1: no tsr column"));
  }
  SECTION("no coefficient column") {
    const auto [path, o] = fit("tsr,power_W\n4,1\n6,2\n8,3\n");
    REQUIRE(o.threw);
    CHECK_THAT(o.what, Contains(table + ": line 1: no cp, ct or cq column beside tsr"));
  }
  SECTION("a weight for a column the table lacks, named") {
    const auto [path, o] = fit("tsr,cp,ct\n4,0.3,0.6\n6,0.4,0.8\n8,0.4,0.9\n", {{"cp", 1}, {"cq", 0.5}});
    CHECK_PROBLEM(path, o, "/objective/fit/weights/cq", "is a weight for a column the fit table lacks ('target.csv' has no cq column)");
    CHECK(o.problems.size() == 1);
  }
  SECTION("bad rows, by line") {
    const auto [path, o] = fit("tsr,cp,ct\n4,0.3,0.6\n\n6,x,0.8\n5,0.4,0.9\n7,0.4\n9,0.4,0.9\n");
    REQUIRE(o.threw);
    CHECK(o.file == path.string());
    CHECK_THAT(o.what, Contains(table + ": line 4: cp must be a finite number (got 'x')"));
    CHECK_THAT(o.what, Contains(table + ": line 6: no ct value"));
    CHECK(o.problems.size() == 2);
  }
  SECTION("tsr not increasing, a value out of range") {
    const auto [path, o] = fit("tsr,cp\n4,0.3\n6,0.4\n6,0.45\n8,12\n");
    REQUIRE(o.threw);
    CHECK_THAT(o.what, Contains(table + ": line 4: tsr must be strictly increasing (got 6 after 6)"));
    CHECK_THAT(o.what, Contains(table + ": line 5: cp must lie within [-10, 10] (got 12)"));
  }
  SECTION("fewer than 3 rows") {
    const auto [path, o] = fit("tsr,cp\n4,0.3\n6,0.4\n");
    REQUIRE(o.threw);
    CHECK_THAT(o.what, Contains(table + ": line 2: at least 3 rows are required (got 2)"));
  }
  SECTION("negative weight, all weights 0") {
    auto [path, o] = fit("tsr,cp,ct\n4,0.3,0.6\n6,0.4,0.8\n8,0.4,0.9\n", {{"cp", -1}});
    CHECK_PROBLEM(path, o, "/objective/fit/weights/cp", "must be >= 0 (got -1)");
    std::tie(path, o) = fit("tsr,cp,ct\n4,0.3,0.6\n6,0.4,0.8\n8,0.4,0.9\n", {{"cp", 0}, {"ct", 0}});
    CHECK_PROBLEM(path, o, "/objective/fit/weights", "must give a weight > 0 to at least one of the fit table's columns (cp, ct)");
  }
  SECTION("a weight of 1e308 (issue 18: inf in the history, NaN in best.json), any beyond 1e6") {
    auto [path, o] = fit("tsr,cp,ct\n4,0.3,0.6\n6,0.4,0.8\n8,0.4,0.9\n", {{"cp", 1e308}});
    CHECK_PROBLEM(path, o, "/objective/fit/weights/cp",
                  "must be <= 1000000 (got 1e+308) (weights are relative: within [0, 1e6], at least one > 0, so that the objective stays finite)");
    CHECK(o.problems.size() == 1);
    std::tie(path, o) = fit("tsr,cp,ct\n4,0.3,0.6\n6,0.4,0.8\n8,0.4,0.9\n", {{"cp", 1}, {"ct", 1.000001e6}});
    CHECK_PROBLEM(path, o, "/objective/fit/weights/ct", "must be <= 1000000 (got 1000001)");
    const auto [good, kept] = fit("tsr,cp,ct\n4,0.3,0.6\n6,0.4,0.8\n8,0.4,0.9\n", {{"cp", 1e6}, {"ct", 0}});
    INFO(problem_list(kept));
    CHECK_FALSE(kept.threw);
  }
  SECTION("no such file") {
    const auto [path, o] = load_in(dir, with("/objective", {{"fit", {{"target", "nowhere.csv"}}}}));
    CHECK_PROBLEM(path, o, "/objective/fit/target", "no such fit table");
  }
}

TEST_CASE("study file: the objective's forms", "[io][study_file]") {
  SECTION("an unknown name") {
    const auto [path, o] = load("objective-name", with("/objective", "max-power"));
    CHECK_PROBLEM(path, o, "/objective", R"(must be "max-cp", {"max-energy": {...}} or {"fit": {...}} (got "max-power"))");
  }
  SECTION("two objectives") {
    const auto [path, o] = load("objective-two", with("/objective", {{"fit", {{"target", "a.csv"}}}, {"max-energy", json::object()}}));
    CHECK_PROBLEM(path, o, "/objective", "exactly one of max-energy and fit");
  }
}

TEST_CASE("study file: the max-energy objective's resource", "[io][study_file]") {
  const auto energy = [](const json& resource) {
    return with("/objective", {{"max-energy", {{"speeds_mps", {1, 2, 3}}, {"rated_power_W", 5e5}, {"resource", resource}}}});
  };
  SECTION("a Weibull resource without its scale") {
    const auto [path, o] = load("resource-weibull", energy({{"weibull", {{"k", 2}}}}));
    CHECK_PROBLEM(path, o, "/objective/max-energy/resource/weibull/c", "is required");
  }
  SECTION("Weibull and Rayleigh parameters whose density under- or overflows (issue 18: a NaN energy)") {
    const std::string rule = "/objective/max-energy/resource/";
    auto [path, o] = load("resource-weibull-k", energy({{"weibull", {{"k", 1e308}, {"c", 2}}}}));
    CHECK_PROBLEM(path, o, rule + "weibull/k", "must be <= 20 (got 1e+308)");
    std::tie(path, o) = load("resource-weibull-c", energy({{"weibull", {{"k", 2}, {"c", 1e-300}}}}));
    CHECK_PROBLEM(path, o, rule + "weibull/c", "must be >= 0.01 (got 1e-300)");
    std::tie(path, o) = load("resource-rayleigh-big", energy({{"rayleigh", {{"mean_mps", 1e308}}}}));
    CHECK_PROBLEM(path, o, rule + "rayleigh/mean_mps", "must be <= 100 (got 1e+308)");
    std::tie(path, o) = load("resource-edges", energy({{"weibull", {{"k", 20}, {"c", 0.01}}}}));
    CHECK_FALSE(o.threw);
  }
  SECTION("a negative Rayleigh mean") {
    const auto [path, o] = load("resource-rayleigh", energy({{"rayleigh", {{"mean_mps", -1}}}}));
    CHECK_PROBLEM(path, o, "/objective/max-energy/resource/rayleigh/mean_mps", "must be >= 0.01 (got -1)");
  }
  SECTION("both, a number, a missing histogram") {
    auto [path, o] = load("resource-both", energy({{"weibull", {{"k", 2}, {"c", 1}}}, {"rayleigh", {{"mean_mps", 1}}}}));
    CHECK_PROBLEM(path, o, "/objective/max-energy/resource", "exactly one of weibull and rayleigh");
    std::tie(path, o) = load("resource-number", energy(1.5));
    CHECK_PROBLEM(path, o, "/objective/max-energy/resource", "must be {\"weibull\": {\"k\", \"c\"}}");
    std::tie(path, o) = load("resource-missing", energy("site.csv"));
    CHECK_PROBLEM(path, o, "/objective/max-energy/resource", "no such resource histogram");
  }
  SECTION("a faulty histogram, under its own name") {
    const fs::path dir = study_dir("resource-histogram");
    write_text(dir / "site.csv", "speed_mps,probability\n1,0.5\n2,1.5\n");
    const auto [path, o] = load_in(dir, energy("site.csv"));
    REQUIRE(o.threw);
    CHECK(o.file == path.string());
    CHECK_THAT(o.what, Contains((dir / "site.csv").string() + ": line 3: probability must be <= 1"));
  }
  SECTION("missing") {
    const auto [path, o] = load("resource-absent", with("/objective", {{"max-energy", {{"speeds_mps", {1, 2}}, {"rated_power_W", 5e5}}}}));
    CHECK_PROBLEM(path, o, "/objective/max-energy/resource", "is required");
  }
}

TEST_CASE("study file: the max-energy objective's control settings", "[io][study_file]") {
  const auto energy = [](json settings) {
    settings["resource"] = {{"rayleigh", {{"mean_mps", 1.5}}}};
    if (!settings.contains("speeds_mps")) settings["speeds_mps"] = {1, 2, 3};
    return with("/objective", {{"max-energy", settings}});
  };
  SECTION("fixed speed without its rpm; an unknown law") {
    auto [path, o] = load("control-fixed", energy({{"rated_power_W", 5e5}, {"control", "fixed-speed"}}));
    CHECK_PROBLEM(path, o, "/objective/max-energy/rpm", "is required by fixed-speed control");
    std::tie(path, o) = load("control-law", energy({{"rated_power_W", 5e5}, {"control", "variable-pitch"}}));
    CHECK_PROBLEM(path, o, "/objective/max-energy/control", R"(must be "variable-speed-pitch", "variable-speed-stall" or "fixed-speed")");
  }
  SECTION("an rpm with variable speed, reversed ranges, efficiency above 1, cut-out below cut-in") {
    const auto [path, o] = load("control-ranges", energy({{"rated_power_W", 5e5}, {"rpm", 10}, {"rpm_range", {12, 5}},
                                                           {"pitch_range_deg", {0, 95}}, {"efficiency", 1.5},
                                                           {"cut_in_mps", 2}, {"cut_out_mps", 1}}));
    CHECK_PROBLEM(path, o, "/objective/max-energy/rpm", "applies to fixed-speed control only (use /objective/max-energy/rpm_range");
    CHECK_PROBLEM(path, o, "/objective/max-energy/rpm_range", "must have MIN <= MAX (got 12, 5)");
    CHECK_PROBLEM(path, o, "/objective/max-energy/pitch_range_deg", "must be <= 90 (got 95)");
    CHECK_PROBLEM(path, o, "/objective/max-energy/efficiency", "must be <= 1 (got 1.5)");
    CHECK_PROBLEM(path, o, "/objective/max-energy/cut_out_mps", "must be >= 2 (got 1)");
  }
  SECTION("no rated power, a bad design TSR") {
    const auto [path, o] = load("control-rated", energy({{"tsr_design", "fast"}}));
    CHECK_PROBLEM(path, o, "/objective/max-energy/rated_power_W", "is required");
    CHECK_PROBLEM(path, o, "/objective/max-energy/tsr_design", "must be a number in (0, 100) or \"auto\" (got \"fast\")");
  }
  SECTION("speeds: a bad range, decreasing, negative") {
    auto [path, o] = load("speeds-range", energy({{"rated_power_W", 5e5}, {"speeds_mps", "1:3"}}));
    CHECK_PROBLEM(path, o, "/objective/max-energy/speeds_mps", "a range is start:stop:step (got '1:3')");
    std::tie(path, o) = load("speeds-order", energy({{"rated_power_W", 5e5}, {"speeds_mps", {1, 3, 2}}}));
    CHECK_PROBLEM(path, o, "/objective/max-energy/speeds_mps/2", "must be strictly increasing (got 2 after 3)");
    std::tie(path, o) = load("speeds-negative", energy({{"rated_power_W", 5e5}, {"speeds_mps", {-1, 2}}}));
    CHECK_PROBLEM(path, o, "/objective/max-energy/speeds_mps/0", "must be >= 0 (got -1)");
  }
}

TEST_CASE("study file: cavitation needs a hub depth and cp_min", "[io][study_file]") {
  const json cavitation = {{"cavitation", {{"speeds_mps", {3.0}}}}};
  SECTION("a blade file without a hub depth") {
    const fs::path dir = study_dir("cavitation-depth");
    json blade = hydrobem::test::shipped_blade_json("rm1.json");
    blade["rotor"].erase("hub_depth_m");
    write_text(dir / "blade.json", blade.dump(2));
    const auto [path, o] = load_in(dir, with("/constraints", cavitation));
    CHECK_PROBLEM(path, o, "/constraints/cavitation", "needs the hub depth below the free surface");
    CHECK_THAT(o.what, Contains("/rotor/hub_depth_m in the blade file '" + (dir / "blade.json").string() + "'"));
    CHECK(o.problems.size() == 1);
  }
  SECTION("a design without a hub depth") {
    json s = with("/constraints", cavitation);
    s["start"] = {{"design", design_block()}};
    const auto [path, o] = load("cavitation-design", s);
    CHECK_PROBLEM(path, o, "/constraints/cavitation", "set hub_depth_m in /start/design");
  }
  SECTION("a polar without cp_min") {
    const fs::path dir = study_dir("cavitation-cpmin");
    json polar = json::parse(hydrobem::test::slurp(source("blades/polars/naca44xx/naca4412.json")));
    for (auto& t : polar["tables"]) t.erase("cp_min");
    write_text(dir / "plain.json", polar.dump());
    json d = design_block();
    d["airfoils"][1]["file"] = "plain.json";
    d["hub_depth_m"] = 10;
    json s = with("/constraints", cavitation);
    s["start"] = {{"design", d}};
    const auto [path, o] = load_in(dir, s);
    CHECK_PROBLEM(path, o, "/constraints/cavitation", "needs cp_min in every polar (none in NACA 4412, NACA 4421_NACA 4412_w");
  }
  SECTION("a safety factor below 1, speeds not positive") {
    const auto [path, o] = load("cavitation-values", with("/constraints", {{"cavitation", {{"sf", 0.8}, {"speeds_mps", {0, 3}}}}}));
    CHECK_PROBLEM(path, o, "/constraints/cavitation/sf", "must be >= 1 (got 0.8)");
    CHECK_PROBLEM(path, o, "/constraints/cavitation/speeds_mps/0", "must be > 0 (got 0)");
  }
}

TEST_CASE("study file: the thrust limit", "[io][study_file]") {
  auto [path, o] = load("ct-zero", with("/constraints", {{"ct_max", 0}}));
  CHECK_PROBLEM(path, o, "/constraints/ct_max", "must be > 0 (got 0)");
  std::tie(path, o) = load("ct-negative", with("/constraints", {{"ct_max", -0.5}}));
  CHECK_PROBLEM(path, o, "/constraints/ct_max", "must be > 0 (got -0.5)");
}

TEST_CASE("study file: shape constraints need their variable", "[io][study_file]") {
  SECTION("without the chord and twist variables") {
    const auto [path, o] = load("shape-missing", with("/constraints", {{"chord_nonincreasing_outboard_of_max", true},
                                                                       {"twist_nonincreasing", true},
                                                                       {"min_tip_chord_m", 0.1},
                                                                       {"max_root_chord_m", 1.5}}));
    CHECK_PROBLEM(path, o, "/constraints/chord_nonincreasing_outboard_of_max", "needs the chord variable (/variables/chord)");
    CHECK_PROBLEM(path, o, "/constraints/twist_nonincreasing", "needs the twist variable (/variables/twist)");
    CHECK_PROBLEM(path, o, "/constraints/min_tip_chord_m", "needs the chord variable");
    CHECK_PROBLEM(path, o, "/constraints/max_root_chord_m", "needs the chord variable");
    CHECK(o.problems.size() == 4);
  }
  SECTION("false needs nothing") {
    const auto [path, o] = load("shape-false", with("/constraints", {{"twist_nonincreasing", false}}));
    INFO(problem_list(o));
    CHECK_FALSE(o.threw);
  }
  SECTION("limits beyond the chord bounds, or not positive") {
    json s = example();
    s["constraints"]["min_tip_chord_m"] = 2.5;
    s["constraints"]["max_root_chord_m"] = 0.05;
    auto [path, o] = load("shape-bounds", s);
    CHECK_PROBLEM(path, o, "/constraints/min_tip_chord_m", "cannot be met within /variables/chord/bounds_m [0.1, 2] (got 2.5)");
    CHECK_PROBLEM(path, o, "/constraints/max_root_chord_m", "cannot be met within /variables/chord/bounds_m [0.1, 2] (got 0.05)");
    s["constraints"]["min_tip_chord_m"] = 0;
    s["constraints"]["max_root_chord_m"] = 1.5;
    std::tie(path, o) = load("shape-zero", s);
    CHECK_PROBLEM(path, o, "/constraints/min_tip_chord_m", "must be > 0 (got 0)");
  }
  SECTION("a flag that is not a boolean") {
    const auto [path, o] = load("shape-type", with(example(), "/constraints/twist_nonincreasing", 1));
    CHECK_PROBLEM(path, o, "/constraints/twist_nonincreasing", "must be true or false");
  }
}

TEST_CASE("study file: the transient check", "[io][study_file]") {
  SECTION("steps outside (-0.9, 1)") {
    const auto [path, o] = load("transient-range", with("/check_transients", {{"current_step", 1.0}, {"rpm_step", -0.95}}));
    CHECK_PROBLEM(path, o, "/check_transients/current_step", "must be < 1 (got 1)");
    CHECK_PROBLEM(path, o, "/check_transients/rpm_step", "must be > -0.9 (got -0.95)");
  }
  SECTION("no step") {
    auto [path, o] = load("transient-empty", with("/check_transients", json::object()));
    CHECK_PROBLEM(path, o, "/check_transients", "needs current_step or rpm_step");
    std::tie(path, o) = load("transient-zero", with("/check_transients", {{"rpm_step", 0}}));
    CHECK_PROBLEM(path, o, "/check_transients/rpm_step", "must not be 0");
  }
}

TEST_CASE("study file: the start blade file", "[io][study_file]") {
  SECTION("missing") {
    const auto [path, o] = load("blade-missing", with("/start", "no-such-blade.json"));
    CHECK_PROBLEM(path, o, "/start", "no such blade file");
    CHECK_THAT(o.what, Contains("no-such-blade.json"));
  }
  SECTION("with an error of its own, under its own name beside the study's") {
    const fs::path dir = study_dir("blade-error");
    json blade = hydrobem::test::shipped_blade_json("rm1.json");
    blade["rotor"]["tip_radius_m"] = -10.0;
    write_text(dir / "bad-blade.json", blade.dump(2));
    json s = with("/start", "bad-blade.json");
    s["operating"]["speed_mps"] = -1;
    const auto [path, o] = load_in(dir, s);
    REQUIRE(o.threw);
    CHECK(o.file == path.string());
    const std::string blade_path = (dir / "bad-blade.json").string();
    CHECK_THAT(o.what, Contains(blade_path + ": /rotor/tip_radius_m"));
    bool named = false;
    for (const auto& p : o.problems) named = named || (p.file == blade_path && p.where == "/rotor/tip_radius_m");
    CHECK(named);
    CHECK_PROBLEM(path, o, "/operating/speed_mps", "must be > 0 (got -1)");
  }
}

TEST_CASE("study file: a bad design block names /start/design/...", "[io][study_file]") {
  const auto design = [](json d) { return with("/start", {{"design", std::move(d)}}); };
  SECTION("missing settings") {
    json d = design_block();
    d.erase("tip_radius_m");
    d.erase("airfoils");
    const auto [path, o] = load("design-missing", design(d));
    CHECK_PROBLEM(path, o, "/start/design/tip_radius_m", "is required");
    CHECK_PROBLEM(path, o, "/start/design/airfoils", "is required");
    CHECK(o.problems.size() == 2);
  }
  SECTION("names outside their sets, a missing polar, a bad design angle, depths") {
    json d = design_block();
    d["method"] = "glauert";
    d["fluid"] = "oil";
    d["alpha_design_deg"] = "max";
    d["airfoils"][0]["file"] = "no-polar.json";
    d["hub_depth_m"] = 30;
    d["water_depth_m"] = 20;
    const auto [path, o] = load("design-names", design(d));
    CHECK_PROBLEM(path, o, "/start/design/method", R"(must be "betz" or "schmitz" (got "glauert"))");
    CHECK_PROBLEM(path, o, "/start/design/fluid", R"(must be "seawater" or "freshwater" (got "oil"))");
    CHECK_PROBLEM(path, o, "/start/design/alpha_design_deg", "must be a number (deg) or \"best-ld\"");
    CHECK_PROBLEM(path, o, "/start/design/airfoils/0/file", "no such polar file");
    CHECK_PROBLEM(path, o, "/start/design/water_depth_m", "must be > hub_depth_m");
  }
  SECTION("the design command's rules, by key") {
    json d = design_block();
    d["tsr"] = 0;
    d["hub_radius_m"] = 6.0;
    d["stations"] = 2;
    d["airfoils"][1]["r_over_R"] = 0.1;
    const auto [path, o] = load("design-rules", design(d));
    CHECK_PROBLEM(path, o, "/start/design/tsr", "must lie within (0, 100] (got 0)");
    CHECK_PROBLEM(path, o, "/start/design/hub_radius_m", "must be < the tip radius 5 m (got 6)");
    CHECK_PROBLEM(path, o, "/start/design/stations", "must lie within [3, 1000] (got 2)");
    CHECK_PROBLEM(path, o, "/start/design/airfoils/1", "r/R must be strictly increasing");
  }
  SECTION("a design angle in degrees") {
    json d = design_block();
    d["alpha_design_deg"] = 95;
    const auto [path, o] = load("design-alpha", design(d));
    CHECK_PROBLEM(path, o, "/start/design/alpha_design_deg", "must lie within (-90, 90) deg (got 95)");
  }
  SECTION("a polar file with an error of its own, under its own name") {
    const fs::path dir = study_dir("design-polar");
    json polar = json::parse(hydrobem::test::slurp(source("blades/polars/naca44xx/naca4412.json")));
    polar["tables"][0]["cd"][3] = -1.0;
    write_text(dir / "broken.json", polar.dump());
    json d = design_block();
    d["airfoils"][1]["file"] = "broken.json";
    const auto [path, o] = load_in(dir, design(d));
    REQUIRE(o.threw);
    CHECK(o.file == path.string());
    CHECK_THAT(o.what, Contains((dir / "broken.json").string() + ": /tables/0/cd"));
  }
}

TEST_CASE("study file: every fault of a file is reported at once", "[io][study_file]") {
  json s = example();
  s["schema_version"] = 3;
  s["operating"]["rpm"] = 12;
  s["model"]["high_induction"] = "glauert";
  s["variables"]["chord"]["r_over_R"] = {0.1, 0.3, 0.2};
  s["variables"]["twist"]["bounds_deg"] = {40, -10};
  s["objective"] = "max-power";
  s["constraints"]["ct_max"] = -1;
  s["algorithm"]["name"] = "SQP";
  s["check_transients"]["rpm_step"] = 2;
  s["colour"] = "blue";
  const auto [path, o] = load("many", s);
  CHECK_PROBLEM(path, o, "/schema_version", "must be 1");
  CHECK_PROBLEM(path, o, "/operating", "not both");
  CHECK_PROBLEM(path, o, "/model/high_induction", "\"buhl\"");
  CHECK_PROBLEM(path, o, "/variables/chord/r_over_R/2", "strictly increasing");
  CHECK_PROBLEM(path, o, "/variables/twist/bounds_deg", "lower < upper");
  CHECK_PROBLEM(path, o, "/objective", "\"max-cp\"");
  CHECK_PROBLEM(path, o, "/constraints/ct_max", "must be > 0");
  CHECK_PROBLEM(path, o, "/algorithm/name", "unknown NLopt algorithm");
  CHECK_PROBLEM(path, o, "/check_transients/rpm_step", "must be < 1");
  CHECK_PROBLEM(path, o, "/colour", "unknown key");
  CHECK(o.problems.size() == 10);
}

TEST_CASE("NLopt algorithms: the names come from the linked NLopt", "[optimize][algorithms]") {
  const auto names = hydrobem::nlopt_algorithm_names();
  for (const char* n : {"LD_SLSQP", "LD_MMA", "LN_COBYLA", "LN_BOBYQA", "GN_ISRES", "G_MLSL_LDS", "AUGLAG"}) {
    INFO(n);
    CHECK(std::find(names.begin(), names.end(), n) != names.end());
    CHECK(hydrobem::is_nlopt_algorithm(n));
  }
  CHECK_FALSE(hydrobem::is_nlopt_algorithm("NLOPT_LD_SLSQP"));
  CHECK_FALSE(hydrobem::is_nlopt_algorithm("ld_slsqp"));
  CHECK(hydrobem::nlopt_algorithm_description("UNKNOWN").empty());
  CHECK_THAT(hydrobem::nlopt_algorithm_description("LD_SLSQP"), Contains("Sequential Quadratic Programming"));
  CHECK(hydrobem::is_local_nlopt_algorithm("LN_COBYLA"));
  CHECK_FALSE(hydrobem::is_local_nlopt_algorithm("GN_ISRES"));
  CHECK(hydrobem::local_optimizer_use("G_MLSL_LDS") == hydrobem::LocalOptimizer::required);
  CHECK(hydrobem::local_optimizer_use("AUGLAG_EQ") == hydrobem::LocalOptimizer::required);
  CHECK(hydrobem::local_optimizer_use("GN_MLSL") == hydrobem::LocalOptimizer::optional);
  CHECK(hydrobem::local_optimizer_use("LD_AUGLAG") == hydrobem::LocalOptimizer::optional);
  CHECK(hydrobem::local_optimizer_use("LD_SLSQP") == hydrobem::LocalOptimizer::none);
  for (const char* n : {"LD_SLSQP", "LD_MMA", "LD_CCSAQ", "LN_COBYLA", "GN_ISRES", "AUGLAG"}) {
    INFO(n);
    CHECK(hydrobem::nlopt_takes_inequality_constraints(n));
  }
  for (const char* n : {"LN_BOBYQA", "LD_LBFGS", "G_MLSL_LDS", "GN_DIRECT_L"}) {
    INFO(n);
    CHECK_FALSE(hydrobem::nlopt_takes_inequality_constraints(n));
  }
}

TEST_CASE("study file: a design start may carry a rotational correction - Du-Selig's lambda the design TSR by default", "[io][study]") {
  const auto study = [](const json& correction) {
    json d = design_block();
    d["rotational_correction"] = correction;
    json e = without(example(), "/constraints/cavitation");  // the design block sets no hub depth
    e["start"] = {{"design", d}};
    return e;
  };
  const hydrobem::Study a = read_good(study_dir("design-rc"), study("du-selig"));
  CHECK(a.blade.rotational_correction == hydrobem::RotationalCorrection::du_selig);
  CHECK(a.blade.rotational_tsr == 6.0);
  const hydrobem::Study b = read_good(study_dir("design-rc-object"), study({{"method", "snel"}, {"tsr", 4.5}}));
  CHECK(b.blade.rotational_correction == hydrobem::RotationalCorrection::snel);
  CHECK(b.blade.rotational_tsr == 4.5);
  const auto [path, o] = load("design-rc-bad", study("viterna"));
  CHECK_PROBLEM(path, o, "/start/design/rotational_correction", "must be \"none\", \"snel\" or \"du-selig\" (got \"viterna\")");
}

TEST_CASE("study file: a design start's elements - its stations by default, or a count between them", "[io][study]") {
  const auto study = [](const json* elements) {
    json d = design_block();
    if (elements) d["elements"] = *elements;
    json e = without(example(), "/constraints/cavitation");  // the design block sets no hub depth
    e["start"] = {{"design", d}};
    return e;
  };
  const hydrobem::Study a = read_good(study_dir("design-el-default"), study(nullptr));
  CHECK(a.blade.elements.source == hydrobem::Elements::Source::stations);
  const json spec = {{"count", 45}, {"spacing", "cosine"}};
  const hydrobem::Study b = read_good(study_dir("design-el-spec"), study(&spec));
  REQUIRE(b.blade.elements.interpolated());
  CHECK(b.blade.elements.spec.count == 45);
  CHECK(b.blade.elements.spec.spacing == hydrobem::Spacing::cosine);
  CHECK(b.blade.stations.size() == a.blade.stations.size());
  const json word = "nodes";
  const auto [path, o] = load("design-el-bad", study(&word));
  CHECK_PROBLEM(path, o, "/start/design/elements", "must be \"stations\" or an object {\"count\", \"spacing\"} (got \"nodes\")");
  const json zero = {{"count", 0}};
  const auto [path0, o0] = load("design-el-zero", study(&zero));
  CHECK_PROBLEM(path0, o0, "/start/design/elements/count", "must lie within [1, 10000] (got 0)");
}

TEST_CASE("study file: max_local_solidity is read, needs the chord variable and a positive value", "[io][study]") {
  const hydrobem::Study s = read_good(study_dir("solidity"), with(example(), "/constraints/max_local_solidity", 0.6));
  REQUIRE(s.constraints.max_local_solidity.has_value());
  CHECK(*s.constraints.max_local_solidity == 0.6);
  json e = with(example(), "/constraints/max_local_solidity", 0);
  e["variables"].erase("chord");
  for (const char* k : {"chord_nonincreasing_outboard_of_max", "min_tip_chord_m", "max_root_chord_m"}) e["constraints"].erase(k);
  const auto [path, o] = load("solidity-bad", e);
  CHECK_PROBLEM(path, o, "/constraints/max_local_solidity", "must be > 0 (got 0)");
  CHECK_PROBLEM(path, o, "/constraints/max_local_solidity", "needs the chord variable");
}

TEST_CASE("study file: messages stay short whatever the input echoes (issue 18)", "[io][study_file][errors]") {
  SECTION("a 10^5-row fit table with bad rows: 20 reported, the rest counted (were 99 900 lines, 10.7 MB)") {
    const fs::path dir = study_dir("echo-fit-rows");
    std::string csv = "tsr,cp,ct\n";
    for (int k = 1; k <= 100000; ++k) csv += std::to_string(0.001 * k) + ",x,0.5\n";
    write_text(dir / "big.csv", csv);
    const auto [path, o] = load_in(dir, with("/objective", {{"fit", {{"target", "big.csv"}}}}));
    REQUIRE(o.threw);
    const std::string table = (dir / "big.csv").string();
    CHECK_THAT(o.what, Contains(table + ": line 21: cp must be a finite number (got 'x')\n" + table +
                                ": ... and 99980 more problems (the first 20 are shown)"));
    CHECK(std::count(o.what.begin(), o.what.end(), '\n') == 20);
    CHECK(o.what.size() < 3000);
  }
  SECTION("a 10^5-element bounds array: its first 8 elements and a count (was one 1.08 MB line)") {
    std::vector<int> bounds(100000);
    for (std::size_t k = 0; k < bounds.size(); ++k) bounds[k] = static_cast<int>(k);
    const auto [path, o] = load("echo-bounds", with("/variables/tsr/bounds", bounds));
    CHECK_PROBLEM(path, o, "/variables/tsr/bounds", "must be [lower, upper] (got [0,1,2,3,4,5,6,7, ... (99992 more elements)])");
    CHECK(o.what.size() < 300);
  }
}
