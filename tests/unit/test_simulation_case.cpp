// The case file of `hydrobem simulate`: a valid case converts to SI with its defaults; every malformed case
// names the case file and the JSON pointer (or the named file and line), and all problems come at once.
// Each case is written, with RM1's blade file beside it, into its own temporary directory.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/input_files.hpp"
#include "../support/json_input.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/profile_spec.hpp"
#include "hydrobem/io/simulation_case.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Catch::Contains;
using hydrobem::test::deg_to_rad;
using hydrobem::test::Outcome;
using hydrobem::test::problem_list;
using hydrobem::test::write_text;

using hydrobem::test::rpm_to_rad_s;

const hydrobem::test::JsonInput input{"simulation-case", "case.json",
                                      [](const std::string& p) { hydrobem::io::read_simulation_case(p); }};
fs::path case_dir(const std::string& name) { return input.dir(name); }

// The smallest valid case: RM1 at a constant 13.369 rpm in 2 m/s for 10 s.
json minimal() {
  return {{"schema_version", 1},
          {"blade", "blade.json"},
          {"time", {{"step_s", 0.01}, {"duration_s", 10}}},
          {"rotor_speed_rpm", 13.369},
          {"current_speed_mps", 2.0}};
}

std::pair<fs::path, Outcome> load_in(const fs::path& dir, const json& c) { return input.load_in(dir, c); }
std::pair<fs::path, Outcome> load(const std::string& name, const json& c) { return input.load(name, c); }

// minimal() with one change.
json with(const std::string& pointer, const json& value) { return hydrobem::test::with(minimal(), pointer, value); }
json without(const std::string& key) { return hydrobem::test::without(minimal(), "/" + key); }

}  // namespace

TEST_CASE("simulation case: the minimal case loads with its defaults", "[io][simulation_case]") {
  const fs::path dir = case_dir("minimal");
  write_text(dir / "case.json", minimal().dump());
  const hydrobem::SimulationCase c = hydrobem::io::read_simulation_case((dir / "case.json").string());
  CHECK(c.rotor.blades == 2);
  CHECK_FALSE(c.rotor.elements.empty());
  CHECK(c.env.fluid.density == 1025.0);
  CHECK(c.env.site.hub_depth == 20.0);
  CHECK(c.env.site.water_depth == 50.0);
  CHECK(c.env.profile.is_uniform());
  CHECK(c.time.step == 0.01);
  CHECK(c.time.duration == 10.0);
  CHECK(c.time.output_every == 1);
  CHECK(c.azimuths == 36);
  CHECK(c.initial_wake == hydrobem::InitialWake::steady);
  CHECK(c.dynamic_wake);
  CHECK(c.options.high_induction == hydrobem::HighInduction::buhl);  // curve's default (model.md §7 item 10)
  CHECK(c.options.skew == hydrobem::SkewModel::pitt_peters);
  CHECK(c.options.tip_loss);
  CHECK(c.options.hub_loss);
  CHECK(c.options.wake_rotation);
  CHECK(c.options.drag_in_induction);
  CHECK(c.options.reynolds == hydrobem::ReynoldsBasis::undisturbed);
  CHECK(c.options.cavitation_safety_factor == 1.0);
  CHECK(c.rotor_speed.is_constant());
  CHECK(c.rotor_speed.at(5.0) == Approx(13.369 * rpm_to_rad_s).epsilon(1e-14));
  CHECK(c.pitch.at(0.0) == 0.0);
  CHECK(c.current_speed.at(0.0) == 2.0);
  CHECK(c.yaw.at(0.0) == 0.0);
  CHECK(c.tilt.at(0.0) == 0.0);
  CHECK_FALSE(c.rotor_dof);
  CHECK_FALSE(c.rotor_inertia);
  CHECK(c.body_motion.kind == hydrobem::BodyMotion::Kind::fixed);
  CHECK_FALSE(c.summary_window);
}

TEST_CASE("simulation case: every key converts to SI, files resolve relative to the case file", "[io][simulation_case]") {
  const fs::path dir = hydrobem::test::fresh_dir("simulation-case", "full");
  fs::create_directories(dir / "blades");
  fs::create_directories(dir / "inputs");
  json blade = hydrobem::test::shipped_blade_json("rm1.json");
  blade["rotor"]["tilt_deg"] = 5.0;
  write_text(dir / "blades" / "blade.json", blade.dump(2));
  write_text(dir / "inputs" / "shear.csv", "z_m,speed_mps\n0,0\n35,2\n60,2.2\n");
  write_text(dir / "inputs" / "motion.csv",
             "time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg\n0,0,0,0,0,0,0\n1,0.5,0,-0.25,2,0,-3\n2,1,0,0,0,4,0\n");
  const json c = json::parse(R"({
    "schema_version": 1, "blade": "blades/blade.json",
    "time": { "step_s": 0.01, "duration_s": 90, "output_every": 10 },
    "mesh": { "azimuths": 48 },
    "initial_wake": "zero", "dynamic_wake": false, "high_induction": "none", "skew": "glauert",
    "tip_loss": false, "hub_loss": false, "wake_rotation": false, "drag_in_induction": false,
    "reynolds": "induced", "cavitation_sf": 1.5,
    "rotor_speed_rpm": { "table": [[0, 13.369], [30, 6.685]], "interpolation": "linear" },
    "pitch_deg": { "table": [[0, 0], [10, -2]] },
    "current_speed_mps": 2.0,
    "yaw_deg": 20,
    "rotor_inertia_kgm2": 1.5e5,
    "hub_depth_m": 25, "water_depth_m": 60,
    "shear": "table:inputs/shear.csv",
    "body_motion": { "table": "inputs/motion.csv" },
    "summary": { "window_s": [60, 90] } })");
  write_text(dir / "case.json", c.dump(2));
  const hydrobem::SimulationCase s = hydrobem::io::read_simulation_case((dir / "case.json").string());

  CHECK(s.time.step == 0.01);
  CHECK(s.time.duration == 90.0);
  CHECK(s.time.output_every == 10);
  CHECK(s.azimuths == 48);
  CHECK(s.initial_wake == hydrobem::InitialWake::zero);
  CHECK_FALSE(s.dynamic_wake);
  CHECK(s.options.high_induction == hydrobem::HighInduction::none);
  CHECK(s.options.skew == hydrobem::SkewModel::glauert);
  CHECK_FALSE(s.options.tip_loss);
  CHECK_FALSE(s.options.hub_loss);
  CHECK_FALSE(s.options.wake_rotation);
  CHECK_FALSE(s.options.drag_in_induction);
  CHECK(s.options.reynolds == hydrobem::ReynoldsBasis::induced);
  CHECK(s.options.cavitation_safety_factor == 1.5);

  // rpm → rad/s, deg → rad; interpolation as written, step by default.
  REQUIRE(s.rotor_speed.time == std::vector<double>{0.0, 30.0});
  CHECK(s.rotor_speed.value[0] == Approx(13.369 * rpm_to_rad_s).epsilon(1e-14));
  CHECK(s.rotor_speed.value[1] == Approx(6.685 * rpm_to_rad_s).epsilon(1e-14));
  CHECK(s.rotor_speed.interpolation == hydrobem::Interpolation::linear);
  CHECK(s.rotor_speed.at(15.0) == Approx(0.5 * (13.369 + 6.685) * rpm_to_rad_s).epsilon(1e-14));
  CHECK(s.pitch.interpolation == hydrobem::Interpolation::step);
  CHECK(s.pitch.at(12.0) == Approx(-2.0 * deg_to_rad).epsilon(1e-14));
  CHECK(s.yaw.at(0.0) == Approx(20.0 * deg_to_rad).epsilon(1e-14));
  CHECK(s.tilt.at(0.0) == Approx(5.0 * deg_to_rad).epsilon(1e-14));  // the blade file's
  CHECK(s.rotor_inertia == 1.5e5);
  CHECK_FALSE(s.rotor_dof);

  // The case's depths override the blade file's; the shear table is read from inputs/.
  CHECK(s.env.site.hub_depth == 25.0);
  CHECK(s.env.site.water_depth == 60.0);
  CHECK(s.env.profile.kind == hydrobem::ProfileKind::table);
  CHECK(s.env.profile.height == std::vector<double>{0.0, 35.0, 60.0});

  REQUIRE(s.body_motion.kind == hydrobem::BodyMotion::Kind::table);
  const auto& m = s.body_motion.table;
  CHECK(m.time == std::vector<double>{0.0, 1.0, 2.0});
  CHECK(m.dof[0][1] == 0.5);
  CHECK(m.dof[2][1] == -0.25);
  CHECK(m.dof[3][1] == Approx(2.0 * deg_to_rad).epsilon(1e-14));
  CHECK(m.dof[4][2] == Approx(4.0 * deg_to_rad).epsilon(1e-14));
  CHECK(m.dof[5][1] == Approx(-3.0 * deg_to_rad).epsilon(1e-14));
  REQUIRE(s.summary_window);
  CHECK((*s.summary_window)[0] == 60.0);
  CHECK((*s.summary_window)[1] == 90.0);
}

TEST_CASE("simulation case: a free rotor and harmonic motion convert to SI", "[io][simulation_case]") {
  json c = without("rotor_speed_rpm");
  c["rotor"] = {{"initial_rpm", 3.0}, {"inertia_kgm2", 2e5}, {"generator", {{"torque_table", {{0, 0}, {10, 5e4}, {15, 1.2e5}}}}}};
  c["body_motion"] = json::parse(R"({"harmonic": [{"dof": "surge", "amplitude": 0.5, "period_s": 8},
                                                   {"dof": "pitch", "amplitude": 3, "period_s": 10, "phase_deg": 90}]})");
  c["tilt_deg"] = -4;
  const fs::path dir = case_dir("free-rotor");
  write_text(dir / "case.json", c.dump());
  const hydrobem::SimulationCase s = hydrobem::io::read_simulation_case((dir / "case.json").string());
  REQUIRE(s.rotor_dof);
  CHECK(s.rotor_dof->initial_omega == Approx(3.0 * rpm_to_rad_s).epsilon(1e-14));
  CHECK(s.rotor_dof->inertia == 2e5);
  CHECK(s.rotor_inertia == 2e5);
  const auto& g = s.rotor_dof->generator;
  CHECK(g.kind == hydrobem::Generator::Kind::torque_table);
  REQUIRE(g.omega.size() == 3);
  CHECK(g.omega[1] == Approx(10.0 * rpm_to_rad_s).epsilon(1e-14));
  CHECK(g.torque_at(12.5 * rpm_to_rad_s) == Approx(8.5e4));
  CHECK(s.tilt.at(0.0) == Approx(-4.0 * deg_to_rad).epsilon(1e-14));
  REQUIRE(s.body_motion.kind == hydrobem::BodyMotion::Kind::harmonic);
  REQUIRE(s.body_motion.harmonics.size() == 2);
  CHECK(s.body_motion.harmonics[0].dof == hydrobem::Dof::surge);
  CHECK(s.body_motion.harmonics[0].amplitude == 0.5);
  CHECK(s.body_motion.harmonics[0].phase == 0.0);
  CHECK(s.body_motion.harmonics[1].dof == hydrobem::Dof::pitch);
  CHECK(s.body_motion.harmonics[1].amplitude == Approx(3.0 * deg_to_rad).epsilon(1e-14));
  CHECK(s.body_motion.harmonics[1].period == 10.0);
  CHECK(s.body_motion.harmonics[1].phase == Approx(0.5 * 3.14159265358979323846).epsilon(1e-14));

  c["rotor"]["generator"] = {{"k_opt", 12.5}};
  write_text(dir / "case.json", c.dump());
  const hydrobem::SimulationCase k = hydrobem::io::read_simulation_case((dir / "case.json").string());
  CHECK(k.rotor_dof->generator.kind == hydrobem::Generator::Kind::k_opt);
  CHECK(k.rotor_dof->generator.torque_at(2.0) == 50.0);
}

TEST_CASE("simulation case: a step dividing the duration up to rounding is accepted", "[io][simulation_case]") {
  const auto [path, o] = load("rounding", with("/time", {{"step_s", 0.1}, {"duration_s", 0.3}}));  // 0.3 / 0.1 = 2.9999999999999996
  INFO(problem_list(o));
  CHECK_FALSE(o.threw);
}

TEST_CASE("simulation case: wrong types", "[io][simulation_case]") {
  SECTION("a string where a number belongs") {
    const auto [path, o] = load("string-step", with("/time/step_s", "0.01"));
    CHECK_PROBLEM(path, o, "/time/step_s", "must be a number (got string)");
    CHECK(o.problems.size() == 1);
  }
  SECTION("a schedule that is neither a number nor a table") {
    const auto [path, o] = load("string-schedule", with("/pitch_deg", "zero"));
    CHECK_PROBLEM(path, o, "/pitch_deg", "must be a number or an object");
  }
  SECTION("a switch that is not a boolean") {
    const auto [path, o] = load("string-bool", with("/tip_loss", "yes"));
    CHECK_PROBLEM(path, o, "/tip_loss", "must be true or false");
  }
  SECTION("time that is not an object") {
    const auto [path, o] = load("time-number", with("/time", 10));
    CHECK_PROBLEM(path, o, "/time", "must be an object");
  }
}

TEST_CASE("simulation case: missing required keys", "[io][simulation_case]") {
  for (const std::string key : {"schema_version", "blade", "time", "current_speed_mps"}) {
    DYNAMIC_SECTION(key) {
      const auto [path, o] = load("missing-" + key, without(key));
      CHECK_PROBLEM(path, o, "/" + key, "is required");
      CHECK(o.problems.size() == 1);
    }
  }
  SECTION("/time/duration_s") {
    json c = minimal();
    c["time"].erase("duration_s");
    const auto [path, o] = load("missing-duration", c);
    CHECK_PROBLEM(path, o, "/time/duration_s", "is required");
  }
}

TEST_CASE("simulation case: unknown keys at every level", "[io][simulation_case]") {
  SECTION("top level") {
    const auto [path, o] = load("unknown-top", with("/rpm", 10));
    CHECK_PROBLEM(path, o, "/rpm", "unknown key");
    CHECK_THAT(o.what, Contains("rotor_speed_rpm"));  // the allowed keys are listed
  }
  SECTION("/time") {
    const auto [path, o] = load("unknown-time", with("/time/stepsize", 0.1));
    CHECK_PROBLEM(path, o, "/time/stepsize", "unknown key");
  }
  SECTION("a schedule table") {
    const auto [path, o] = load("unknown-schedule", with("/pitch_deg", {{"table", {{0, 1}}}, {"interp", "linear"}}));
    CHECK_PROBLEM(path, o, "/pitch_deg/interp", "unknown key");
  }
  SECTION("a harmonic") {
    const auto [path, o] =
        load("unknown-harmonic", with("/body_motion", json::parse(R"({"harmonic": [{"dof": "heave", "amplitude": 1, "period_s": 5, "freq": 1}]})")));
    CHECK_PROBLEM(path, o, "/body_motion/harmonic/0/freq", "unknown key");
  }
  SECTION("the generator") {
    json c = without("rotor_speed_rpm");
    c["rotor"] = {{"initial_rpm", 0}, {"inertia_kgm2", 1e5}, {"generator", {{"k_opt", 1.0}, {"k", 2}}}};
    const auto [path, o] = load("unknown-generator", c);
    CHECK_PROBLEM(path, o, "/rotor/generator/k", "unknown key");
  }
  SECTION("/mesh and /summary") {
    json c = with("/mesh/radii", 10);
    c["summary"] = {{"window", {0, 1}}};
    const auto [path, o] = load("unknown-mesh", c);
    CHECK_PROBLEM(path, o, "/mesh/radii", "unknown key");
    CHECK_PROBLEM(path, o, "/summary/window", "unknown key");
  }
}

TEST_CASE("simulation case: schema_version must be 1", "[io][simulation_case]") {
  const auto [path, o] = load("schema-2", with("/schema_version", 2));
  CHECK_PROBLEM(path, o, "/schema_version", "must be 1 (got 2)");
}

TEST_CASE("simulation case: the time step", "[io][simulation_case]") {
  SECTION("zero") {
    const auto [path, o] = load("step-zero", with("/time/step_s", 0));
    CHECK_PROBLEM(path, o, "/time/step_s", "must be > 0 (got 0)");
  }
  SECTION("negative") {
    const auto [path, o] = load("step-negative", with("/time/step_s", -0.01));
    CHECK_PROBLEM(path, o, "/time/step_s", "must be > 0 (got -0.01)");
  }
  SECTION("above 10 s") {
    const auto [path, o] = load("step-large", with("/time", {{"step_s", 20}, {"duration_s", 40}}));
    CHECK_PROBLEM(path, o, "/time/step_s", "must be <= 10 (got 20)");
  }
  SECTION("a negative duration") {
    const auto [path, o] = load("duration-negative", with("/time/duration_s", -5));
    CHECK_PROBLEM(path, o, "/time/duration_s", "must be > 0 (got -5)");
  }
  SECTION("not dividing the duration") {
    const auto [path, o] = load("step-divide", with("/time", {{"step_s", 0.03}, {"duration_s", 10}}));
    CHECK_PROBLEM(path, o, "/time/duration_s", "must be a whole number of steps");
    CHECK_THAT(o.what, Contains("333.3333333"));
  }
  SECTION("more than 1e7 steps (issue 18: 1e8 were accepted, days of work)") {
    auto [path, o] = load("step-many", with("/time", {{"step_s", 1e-6}, {"duration_s", 100}}));
    CHECK_PROBLEM(path, o, "/time/duration_s", "must be at most 1e7 steps of step_s (got 100000000 steps): a bound on the run's work");
    std::tie(path, o) = load("step-just-over", with("/time", {{"step_s", 1e-4}, {"duration_s", 1000.0001}}));
    CHECK_PROBLEM(path, o, "/time/duration_s", "(got 10000001 steps)");
  }
  SECTION("more than 1e11 node-steps: RM1's 32 elements x 360 azimuths for 1e7 steps") {
    json c = with("/time", {{"step_s", 1e-4}, {"duration_s", 1000}});
    c["mesh"] = {{"azimuths", 360}};
    auto [path, o] = load("node-steps", c);
    CHECK_PROBLEM(path, o, "/time/duration_s",
                  "the run is 10000000 steps of 11520 nodes (32 elements x 360 mesh.azimuths): at most 1e11 node-steps, hours of work");
    c["mesh"] = {{"azimuths", 36}};  // 1.15e10 node-steps: accepted
    std::tie(path, o) = load("node-steps-within", c);
    INFO(problem_list(o));
    CHECK_FALSE(o.threw);
  }
}

TEST_CASE("simulation case: output_every is a whole number >= 1", "[io][simulation_case]") {
  SECTION("0") {
    const auto [path, o] = load("every-0", with("/time/output_every", 0));
    CHECK_PROBLEM(path, o, "/time/output_every", "must be >= 1 (got 0)");
  }
  SECTION("1.5") {
    const auto [path, o] = load("every-frac", with("/time/output_every", 1.5));
    CHECK_PROBLEM(path, o, "/time/output_every", "must be an integer (got 1.5)");
  }
}

TEST_CASE("simulation case: schedule tables", "[io][simulation_case]") {
  SECTION("non-increasing times") {
    const auto [path, o] = load("schedule-order", with("/rotor_speed_rpm", {{"table", {{0, 13}, {30, 7}, {30, 5}}}}));
    CHECK_PROBLEM(path, o, "/rotor_speed_rpm/table/2/0", "t_s must be strictly increasing (got 30 after 30)");
  }
  SECTION("a negative time") {
    const auto [path, o] = load("schedule-negative", with("/current_speed_mps", {{"table", {{-1, 2.0}}}}));
    CHECK_PROBLEM(path, o, "/current_speed_mps/table/0/0", "must be >= 0 (got -1)");
  }
  SECTION("an unknown interpolation") {
    const auto [path, o] = load("schedule-interp", with("/pitch_deg", {{"table", {{0, 1}, {5, 2}}}, {"interpolation", "cubic"}}));
    CHECK_PROBLEM(path, o, "/pitch_deg/interpolation", R"(must be "step" or "linear" (got "cubic"))");
  }
  SECTION("a row of the wrong length") {
    const auto [path, o] = load("schedule-row", with("/pitch_deg", {{"table", {{0, 1}, {5, 2, 3}}}}));
    CHECK_PROBLEM(path, o, "/pitch_deg/table/1", "exactly 2 numbers (got 3 elements)");
  }
  SECTION("a row that is not an array, a value that is not a number") {
    const auto [path, o] = load("schedule-types", with("/pitch_deg", {{"table", {{0, "one"}, 5}}}));
    CHECK_PROBLEM(path, o, "/pitch_deg/table/0/1", "must be a number (got string)");
    CHECK_PROBLEM(path, o, "/pitch_deg/table/1", "exactly 2 numbers (got number)");
  }
  SECTION("an empty table") {
    const auto [path, o] = load("schedule-empty", with("/yaw_deg", {{"table", json::array()}}));
    CHECK_PROBLEM(path, o, "/yaw_deg/table", "must be a non-empty array");
  }
  SECTION("a value out of its channel's range") {
    const auto [path, o] = load("schedule-range", with("/rotor_speed_rpm", {{"table", {{0, 13}, {30, 20000}}}}));
    CHECK_PROBLEM(path, o, "/rotor_speed_rpm/table/1/1", "must be <= 10000 (got 20000)");
  }
}

TEST_CASE("simulation case: angles and speeds out of range", "[io][simulation_case]") {
  SECTION("yaw") {
    const auto [path, o] = load("yaw-range", with("/yaw_deg", 95));
    CHECK_PROBLEM(path, o, "/yaw_deg", "must be <= 89 (got 95)");
  }
  SECTION("yaw in a table") {
    const auto [path, o] = load("yaw-table-range", with("/yaw_deg", {{"table", {{0, 0}, {10, -90}}}}));
    CHECK_PROBLEM(path, o, "/yaw_deg/table/1/1", "must be >= -89 (got -90)");
  }
  SECTION("tilt, pitch") {
    json c = with("/tilt_deg", 89.5);
    c["pitch_deg"] = -181;
    const auto [path, o] = load("tilt-range", c);
    CHECK_PROBLEM(path, o, "/tilt_deg", "must be <= 89 (got 89.5)");
    CHECK_PROBLEM(path, o, "/pitch_deg", "must be >= -180 (got -181)");
  }
  SECTION("negative current (0, slack water, is valid: issue 19)") {
    const auto [path, o] = load("current-negative", with("/current_speed_mps", -0.5));
    CHECK_PROBLEM(path, o, "/current_speed_mps", "must be >= 0 (got -0.5)");
  }
  SECTION("mesh azimuths") {
    const auto [path, o] = load("mesh-range", with("/mesh/azimuths", 3));
    CHECK_PROBLEM(path, o, "/mesh/azimuths", "must be >= 4 (got 3)");
  }
  SECTION("cavitation safety factor") {
    const auto [path, o] = load("sf-range", with("/cavitation_sf", 0.5));
    CHECK_PROBLEM(path, o, "/cavitation_sf", "must be >= 1 (got 0.5)");
  }
}

TEST_CASE("simulation case: exactly one of rotor_speed_rpm and rotor", "[io][simulation_case]") {
  const json rotor = {{"initial_rpm", 0}, {"inertia_kgm2", 1e5}, {"generator", {{"k_opt", 1.0}}}};
  SECTION("both") {
    const auto [path, o] = load("rotor-both", with("/rotor", rotor));
    CHECK_PROBLEM(path, o, "/rotor", "must not be given with /rotor_speed_rpm");
  }
  SECTION("neither") {
    const auto [path, o] = load("rotor-neither", without("rotor_speed_rpm"));
    CHECK_PROBLEM(path, o, "/rotor_speed_rpm", "is required (or \"rotor\"");
    CHECK(o.problems.size() == 1);
  }
  SECTION("rotor_inertia_kgm2 beside rotor") {
    json c = without("rotor_speed_rpm");
    c["rotor"] = rotor;
    c["rotor_inertia_kgm2"] = 1e5;
    const auto [path, o] = load("rotor-inertia-twice", c);
    CHECK_PROBLEM(path, o, "/rotor_inertia_kgm2", "must not be given with /rotor");
  }
}

TEST_CASE("simulation case: the free rotor's fields", "[io][simulation_case]") {
  json c = without("rotor_speed_rpm");
  SECTION("generator with neither law") {
    c["rotor"] = {{"initial_rpm", 0}, {"inertia_kgm2", 1e5}, {"generator", json::object()}};
    const auto [path, o] = load("generator-neither", c);
    CHECK_PROBLEM(path, o, "/rotor/generator", "needs k_opt");
  }
  SECTION("generator with both laws") {
    c["rotor"] = {{"initial_rpm", 0}, {"inertia_kgm2", 1e5}, {"generator", {{"k_opt", 1.0}, {"torque_table", {{0, 0}}}}}};
    const auto [path, o] = load("generator-both", c);
    CHECK_PROBLEM(path, o, "/rotor/generator", "not both");
  }
  SECTION("negative values, non-increasing torque table") {
    c["rotor"] = {{"initial_rpm", -1}, {"inertia_kgm2", 0}, {"generator", {{"torque_table", {{0, 0}, {10, 1}, {5, 2}}}}}};
    const auto [path, o] = load("rotor-values", c);
    CHECK_PROBLEM(path, o, "/rotor/initial_rpm", "must be >= 0 (got -1)");
    CHECK_PROBLEM(path, o, "/rotor/inertia_kgm2", "must be > 0 (got 0)");
    CHECK_PROBLEM(path, o, "/rotor/generator/torque_table/2/0", "rpm must be strictly increasing (got 5 after 10)");
  }
  SECTION("missing fields") {
    c["rotor"] = json::object();
    const auto [path, o] = load("rotor-missing", c);
    CHECK_PROBLEM(path, o, "/rotor/initial_rpm", "is required");
    CHECK_PROBLEM(path, o, "/rotor/inertia_kgm2", "is required");
    CHECK_PROBLEM(path, o, "/rotor/generator", "is required");
  }
}

TEST_CASE("simulation case: the blade file", "[io][simulation_case]") {
  SECTION("missing") {
    const auto [path, o] = load("blade-missing", with("/blade", "no-such-blade.json"));
    CHECK_PROBLEM(path, o, "/blade", "no such blade file");
    CHECK_THAT(o.what, Contains("no-such-blade.json"));
  }
  SECTION("with an error of its own, reported under its name beside the case's own") {
    const fs::path dir = case_dir("blade-error");
    json blade = hydrobem::test::shipped_blade_json("rm1.json");
    blade["rotor"]["tip_radius_m"] = -10.0;
    write_text(dir / "bad-blade.json", blade.dump(2));
    json c = with("/blade", "bad-blade.json");
    c["yaw_deg"] = 100;
    const auto [path, o] = load_in(dir, c);
    INFO(problem_list(o));
    REQUIRE(o.threw);
    CHECK(o.file == path.string());
    const std::string blade_path = (dir / "bad-blade.json").string();
    CHECK_THAT(o.what, Contains(blade_path + ": /rotor/tip_radius_m"));
    bool named = false;
    for (const auto& p : o.problems) named = named || (p.file == blade_path && p.where == "/rotor/tip_radius_m");
    CHECK(named);
    CHECK_PROBLEM(path, o, "/yaw_deg", "must be <= 89");
  }
  SECTION("invalid JSON in the blade file") {
    const fs::path dir = case_dir("blade-syntax");
    write_text(dir / "broken.json", "{ \"schema_version\": 1,\n  \"name\": }\n");
    const auto [path, o] = load_in(dir, with("/blade", "broken.json"));
    REQUIRE(o.threw);
    CHECK_THAT(o.what, Contains((dir / "broken.json").string() + ": line 2") && Contains("invalid JSON"));
  }
}

// A blade file's "model" block sets the case's defaults; the case's own keys override it (issue 17 part 3).
TEST_CASE("simulation case: the blade file's model block, overridden by the case's keys", "[io][simulation_case][model]") {
  const fs::path dir = case_dir("blade-model");
  json blade = hydrobem::test::shipped_blade_json("rm1.json");
  blade["model"] = {{"hub_loss", false}, {"high_induction", "spera"}, {"skew", "glauert"}};
  write_text(dir / "fitted.json", blade.dump(2));
  write_text(dir / "case.json", with("/blade", "fitted.json").dump(2));
  const auto inherited = hydrobem::io::read_simulation_case((dir / "case.json").string());
  CHECK_FALSE(inherited.options.hub_loss);
  CHECK(inherited.options.tip_loss);
  CHECK(inherited.options.high_induction == hydrobem::HighInduction::spera);
  CHECK(inherited.options.skew == hydrobem::SkewModel::glauert);
  json c = with("/blade", "fitted.json");
  c["hub_loss"] = true;
  c["high_induction"] = "none";
  write_text(dir / "case.json", c.dump(2));
  const auto overridden = hydrobem::io::read_simulation_case((dir / "case.json").string());
  CHECK(overridden.options.hub_loss);
  CHECK(overridden.options.high_induction == hydrobem::HighInduction::none);
  CHECK(overridden.options.skew == hydrobem::SkewModel::glauert);  // still the blade file's
}

TEST_CASE("simulation case: the case's depths override the blade file's within its ranges", "[io][simulation_case]") {
  SECTION("a negative hub depth") {
    const auto [path, o] = load("depth-negative", with("/hub_depth_m", -1));
    CHECK_PROBLEM(path, o, "/hub_depth_m", "must be >= 0 (got -1)");
  }
  SECTION("water shallower than the blade file's hub") {
    const auto [path, o] = load("depth-order", with("/water_depth_m", 15));
    CHECK_PROBLEM(path, o, "/water_depth_m", "must be > the hub depth 20 m (got 15)");
  }
}

TEST_CASE("simulation case: harmonic body motion", "[io][simulation_case]") {
  SECTION("unknown DOF") {
    const auto [path, o] = load("motion-dof", with("/body_motion", json::parse(R"({"harmonic": [{"dof": "twist", "amplitude": 1, "period_s": 5}]})")));
    CHECK_PROBLEM(path, o, "/body_motion/harmonic/0/dof", R"("roll", "pitch" or "yaw" (got "twist"))");
  }
  SECTION("absurd amplitudes") {
    const auto [path, o] = load("motion-amplitude", with("/body_motion", json::parse(R"({"harmonic": [{"dof": "heave", "amplitude": 1e300, "period_s": 5}, {"dof": "yaw", "amplitude": 120, "period_s": 5}]})")));
    CHECK_PROBLEM(path, o, "/body_motion/harmonic/0/amplitude", "must be <= 1000");
    CHECK_PROBLEM(path, o, "/body_motion/harmonic/1/amplitude", "must be <= 90");
  }
  SECTION("negative period") {
    const auto [path, o] = load("motion-period", with("/body_motion", json::parse(R"({"harmonic": [{"dof": "surge", "amplitude": 1, "period_s": -5}]})")));
    CHECK_PROBLEM(path, o, "/body_motion/harmonic/0/period_s", "must be >= 0.001 (got -5)");
  }
  SECTION("missing amplitude, an empty list") {
    json c = with("/body_motion", json::parse(R"({"harmonic": [{"dof": "yaw", "period_s": 5}]})"));
    auto [path, o] = load("motion-amplitude", c);
    CHECK_PROBLEM(path, o, "/body_motion/harmonic/0/amplitude", "is required");
    std::tie(path, o) = load("motion-empty", with("/body_motion", {{"harmonic", json::array()}}));
    CHECK_PROBLEM(path, o, "/body_motion/harmonic", "must be a non-empty array");
  }
  SECTION("an unknown form") {
    auto [path, o] = load("motion-form", with("/body_motion", "floating"));
    CHECK_PROBLEM(path, o, "/body_motion", R"(must be "fixed")");
    std::tie(path, o) = load("motion-both", with("/body_motion", {{"harmonic", json::array()}, {"table", "m.csv"}}));
    CHECK_PROBLEM(path, o, "/body_motion", "exactly one of harmonic and table");
  }
}

TEST_CASE("simulation case: body motion tables", "[io][simulation_case]") {
  const std::string header = "time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg\n";
  const json c = with("/body_motion", {{"table", "motion.csv"}});
  SECTION("missing file") {
    const auto [path, o] = load("table-missing", c);
    CHECK_PROBLEM(path, o, "/body_motion/table", "no such motion table");
  }
  SECTION("bad header") {
    const fs::path dir = case_dir("table-header");
    write_text(dir / "motion.csv", "time_s,surge_m,sway_m,heave_m,roll_rad,pitch_deg,yaw_deg\n0,0,0,0,0,0,0\n1,0,0,0,0,0,0\n");
    const auto [path, o] = load_in(dir, c);
    REQUIRE(o.threw);
    CHECK(o.file == path.string());
    CHECK_THAT(o.what, Contains((dir / "motion.csv").string() + ": line 1: the header must be " + header.substr(0, header.size() - 1)));
  }
  SECTION("non-increasing time, a short row and a bad number, each by line") {
    const fs::path dir = case_dir("table-rows");
    write_text(dir / "motion.csv", header + "0,0,0,0,0,0,0\n1,0,0,0,0,0,0\n1,0,0,0,0,0,0\n\n2,0,0\n3,0,x,0,0,0,0\n4,0,0,0,0,0,1e999\n");
    const auto [path, o] = load_in(dir, c);
    REQUIRE(o.threw);
    const std::string m = (dir / "motion.csv").string();
    CHECK_THAT(o.what, Contains(m + ": line 4: time_s must be strictly increasing (got 1 after 1)"));
    CHECK_THAT(o.what, Contains(m + ": line 6: expected 7 comma-separated numbers (got 3)"));
    CHECK_THAT(o.what, Contains(m + ": line 7: sway_m must be a finite number (got 'x')"));
    CHECK_THAT(o.what, Contains(m + ": line 8: yaw_deg must be a finite number"));
  }
  SECTION("one row") {
    const fs::path dir = case_dir("table-short");
    write_text(dir / "motion.csv", header + "0,0,0,0,0,0,0\n");
    const auto [path, o] = load_in(dir, c);
    REQUIRE(o.threw);
    CHECK_THAT(o.what, Contains((dir / "motion.csv").string() + ": line 2: at least 2 rows are required"));
  }
}

TEST_CASE("simulation case: shear specs", "[io][simulation_case]") {
  SECTION("unknown kind") {
    const auto [path, o] = load("shear-kind", with("/shear", "cubic:3"));
    CHECK_PROBLEM(path, o, "/shear", "expected uniform, power:ALPHA, log:Z0 or table:FILE.csv (got 'cubic:3')");
  }
  SECTION("not a number") {
    const auto [path, o] = load("shear-number", with("/shear", "power:seven"));
    CHECK_PROBLEM(path, o, "/shear", "expected a number after 'power:'");
  }
  SECTION("a roughness length above the hub") {
    const auto [path, o] = load("shear-site", with("/shear", "log:40"));  // RM1's hub is 30 m above the seabed
    CHECK_PROBLEM(path, o, "/shear", "roughness length");
  }
  SECTION("missing table") {
    const auto [path, o] = load("shear-missing", with("/shear", "table:none.csv"));
    CHECK_PROBLEM(path, o, "/shear", "no such profile table");
  }
  SECTION("a faulty table, named with its line") {
    const fs::path dir = case_dir("shear-table");
    write_text(dir / "shear.csv", "z_m,speed_mps\n0,0\n-5,1\n");
    const auto [path, o] = load_in(dir, with("/shear", "table:shear.csv"));
    REQUIRE(o.threw);
    CHECK_THAT(o.what, Contains((dir / "shear.csv").string() + ": line 3: z_m must be strictly increasing"));
  }
}

TEST_CASE("simulation case: the summary window", "[io][simulation_case]") {
  SECTION("reversed") {
    const auto [path, o] = load("window-order", with("/summary", {{"window_s", {8, 4}}}));
    CHECK_PROBLEM(path, o, "/summary/window_s", "must have t0 < t1 (got [8, 4])");
  }
  SECTION("before the start") {
    const auto [path, o] = load("window-negative", with("/summary", {{"window_s", {-1, 4}}}));
    CHECK_PROBLEM(path, o, "/summary/window_s/0", "must be >= 0");
  }
  SECTION("beyond the end") {
    const auto [path, o] = load("window-end", with("/summary", {{"window_s", {5, 20}}}));
    CHECK_PROBLEM(path, o, "/summary/window_s/1", "must be <= /time/duration_s = 10");
  }
  SECTION("not a pair") {
    const auto [path, o] = load("window-shape", with("/summary", {{"window_s", {5}}}));
    CHECK_PROBLEM(path, o, "/summary/window_s", "must be [t0_s, t1_s]");
  }
}

TEST_CASE("simulation case: names outside their sets", "[io][simulation_case]") {
  SECTION("initial_wake") {
    const auto [path, o] = load("enum-wake", with("/initial_wake", "cold"));
    CHECK_PROBLEM(path, o, "/initial_wake", R"(must be "zero" or "steady" (got "cold"))");
  }
  SECTION("skew") {
    const auto [path, o] = load("enum-skew", with("/skew", "coleman"));
    CHECK_PROBLEM(path, o, "/skew", R"(must be "pitt-peters", "glauert" or "none" (got "coleman"))");
  }
  SECTION("high_induction") {
    const auto [path, o] = load("enum-induction", with("/high_induction", "glauert"));
    CHECK_PROBLEM(path, o, "/high_induction", R"(must be "buhl", "spera" or "none" (got "glauert"))");
  }
  SECTION("reynolds") {
    const auto [path, o] = load("enum-reynolds", with("/reynolds", "local"));
    CHECK_PROBLEM(path, o, "/reynolds", R"(must be "undisturbed" or "induced")");
  }
}

TEST_CASE("simulation case: every fault of a file is reported at once", "[io][simulation_case]") {
  json c = minimal();
  c["schema_version"] = 3;
  c["time"] = {{"step_s", 0}, {"duration_s", 10}, {"output_every", 0}};
  c["rotor_speed_rpm"] = {{"table", {{0, 13}, {0, 7}}}, {"interpolation", "smooth"}};
  c["yaw_deg"] = 120;
  c["skew"] = "none!";
  c["shear"] = "power";
  c["body_motion"] = json::parse(R"({"harmonic": [{"dof": "spin", "amplitude": 1, "period_s": 0}]})");
  c["colour"] = "blue";
  const auto [path, o] = load("many", c);
  CHECK_PROBLEM(path, o, "/schema_version", "must be 1");
  CHECK_PROBLEM(path, o, "/time/step_s", "must be > 0");
  CHECK_PROBLEM(path, o, "/time/output_every", "must be >= 1");
  CHECK_PROBLEM(path, o, "/rotor_speed_rpm/table/1/0", "strictly increasing");
  CHECK_PROBLEM(path, o, "/rotor_speed_rpm/interpolation", "\"step\" or \"linear\"");
  CHECK_PROBLEM(path, o, "/yaw_deg", "must be <= 89");
  CHECK_PROBLEM(path, o, "/skew", "\"pitt-peters\"");
  CHECK_PROBLEM(path, o, "/shear", "expected a number after 'power:'");
  CHECK_PROBLEM(path, o, "/body_motion/harmonic/0/dof", "\"surge\"");
  CHECK_PROBLEM(path, o, "/body_motion/harmonic/0/period_s", "must be >= 0.001");
  CHECK_PROBLEM(path, o, "/colour", "unknown key");
  CHECK(o.problems.size() == 11);
}

TEST_CASE("profile spec: the --shear forms", "[io][profile_spec]") {
  using hydrobem::io::parse_profile_spec;
  CHECK(parse_profile_spec("uniform").profile.is_uniform());
  CHECK(parse_profile_spec("power:7").profile.kind == hydrobem::ProfileKind::power_law);
  CHECK(parse_profile_spec("power:7").profile.exponent == 7.0);
  CHECK(parse_profile_spec("log:0.05").profile.roughness_length == 0.05);
  const auto t = parse_profile_spec("table:dir/u.csv");
  CHECK(t.profile.kind == hydrobem::ProfileKind::table);
  CHECK(t.table == "dir/u.csv");
  CHECK(t.problem.empty());
  CHECK_THAT(parse_profile_spec("uniform:1").problem, Contains("expected uniform, power:ALPHA"));
  CHECK_THAT(parse_profile_spec("table:").problem, Contains("expected uniform, power:ALPHA"));
  CHECK_THAT(parse_profile_spec("log:").problem, Contains("expected a number after 'log:' (got 'log:')"));
}

// ---------------------------------------------------------------------------------------------
// The waves block (issue 9; model.md §8)

namespace {

// minimal() with a waves block.
json with_waves(const json& waves) { return with("/waves", waves); }

const json jonswap_block = {{"spectrum", "jonswap"}, {"hs_m", 2.0}, {"tp_s", 7.0}};

// Reads a case that must load and returns its waves (which must be there).
hydrobem::WaveSettings waves_of(const std::string& name, const json& c, const fs::path& dir = {}) {
  const fs::path d = dir.empty() ? case_dir(name) : dir;
  write_text(d / "case.json", c.dump(2));
  const hydrobem::SimulationCase s = hydrobem::io::read_simulation_case((d / "case.json").string());
  REQUIRE(s.waves);
  return *s.waves;
}

}  // namespace

TEST_CASE("simulation case: a case without waves has none", "[io][simulation_case][waves]") {
  const fs::path dir = case_dir("waves-none");
  write_text(dir / "case.json", minimal().dump());
  CHECK_FALSE(hydrobem::io::read_simulation_case((dir / "case.json").string()).waves);
}

TEST_CASE("simulation case: a JONSWAP block takes WaveSettings' defaults", "[io][simulation_case][waves]") {
  const hydrobem::WaveSettings s = waves_of("waves-defaults", with_waves(jonswap_block));
  const hydrobem::WaveSettings d;
  CHECK(s.spectrum == hydrobem::SpectrumKind::jonswap);
  CHECK(s.height == 2.0);
  CHECK(s.period == 7.0);
  CHECK(s.gamma == d.gamma);
  CHECK(s.direction == 0.0);
  CHECK(s.directions == 1);
  CHECK(s.spreading_exponent == d.spreading_exponent);
  CHECK(s.frequencies == d.frequencies);
  CHECK_FALSE(s.frequency_range);
  CHECK(s.spacing == hydrobem::FrequencySpacing::uniform);
  CHECK(s.frequency_jitter == d.frequency_jitter);
  CHECK(s.seed == d.seed);
  CHECK_FALSE(s.doppler);
  CHECK(s.sampling == hydrobem::WaveSampling::distributed);
  CHECK(s.table_omega.empty());
}

TEST_CASE("simulation case: every waves key maps to WaveSettings, degrees to radians", "[io][simulation_case][waves]") {
  const json w = json::parse(R"({"spectrum": "jonswap", "hs_m": 2.5, "tp_s": 9, "gamma": 2.0, "direction_deg": 30,
    "directions": 10, "spreading_exponent": 24, "frequencies": 120, "frequency_range_rad_s": [0.3, 3.5],
    "discretisation": "equal-energy", "frequency_jitter": false, "seed": 42, "doppler": true, "sampling": "hub"})");
  const hydrobem::WaveSettings s = waves_of("waves-full", with_waves(w));
  CHECK(s.spectrum == hydrobem::SpectrumKind::jonswap);
  CHECK(s.height == 2.5);
  CHECK(s.period == 9.0);
  CHECK(s.gamma == 2.0);
  CHECK(s.direction == Approx(30.0 * deg_to_rad).epsilon(1e-14));
  CHECK(s.directions == 10);
  CHECK(s.spreading_exponent == 24.0);
  CHECK(s.frequencies == 120);
  REQUIRE(s.frequency_range);
  CHECK((*s.frequency_range)[0] == 0.3);
  CHECK((*s.frequency_range)[1] == 3.5);
  CHECK(s.spacing == hydrobem::FrequencySpacing::equal_energy);
  CHECK_FALSE(s.frequency_jitter);
  CHECK(s.seed == 42u);
  CHECK(s.doppler);
  CHECK(s.sampling == hydrobem::WaveSampling::hub);
}

TEST_CASE("simulation case: regular and Pierson-Moskowitz waves", "[io][simulation_case][waves]") {
  SECTION("regular: height_m and period_s are H and T, one component, sampled at the hub or distributed") {
    const hydrobem::WaveSettings s =
        waves_of("waves-regular", with_waves({{"spectrum", "regular"}, {"height_m", 1.5}, {"period_s", 8}, {"direction_deg", -45},
                                              {"directions", 1}, {"sampling", "distributed"}}));
    CHECK(s.spectrum == hydrobem::SpectrumKind::regular);
    CHECK(s.height == 1.5);
    CHECK(s.period == 8.0);
    CHECK(s.frequencies == 1);
    CHECK(s.directions == 1);
    CHECK(s.direction == Approx(-45.0 * deg_to_rad).epsilon(1e-14));
    CHECK(s.sampling == hydrobem::WaveSampling::distributed);
  }
  SECTION("pierson-moskowitz: JONSWAP with gamma 1") {
    const hydrobem::WaveSettings s = waves_of("waves-pm", with_waves({{"spectrum", "pierson-moskowitz"}, {"hs_m", 3}, {"tp_s", 10}}));
    CHECK(s.spectrum == hydrobem::SpectrumKind::pierson_moskowitz);
    CHECK(s.height == 3.0);
    CHECK(s.period == 10.0);
    CHECK(s.gamma == 1.0);
  }
  SECTION("a spread sea") {
    const hydrobem::WaveSettings s =
        waves_of("waves-spread", with_waves({{"spectrum", "jonswap"}, {"hs_m", 2}, {"tp_s", 7}, {"directions", 5}, {"spreading_exponent", 8}}));
    CHECK(s.directions == 5);
    CHECK(s.spreading_exponent == 8.0);
  }
}

TEST_CASE("simulation case: a spectrum table is read relative to the case file", "[io][simulation_case][waves]") {
  const fs::path dir = case_dir("waves-table");
  fs::create_directories(dir / "sea");
  write_text(dir / "sea" / "S.csv", "Omega_rad_s,Density_M2S\n0.4,0\n0.9,1.25\n1.2,0.5\r\n\n2.0,0\n");
  const hydrobem::WaveSettings s = waves_of("", with_waves({{"spectrum", {{"table", "sea/S.csv"}}}, {"frequencies", 60}}), dir);
  CHECK(s.spectrum == hydrobem::SpectrumKind::table);
  CHECK(s.table_omega == std::vector<double>{0.4, 0.9, 1.2, 2.0});
  CHECK(s.table_density == std::vector<double>{0.0, 1.25, 0.5, 0.0});
  CHECK(s.frequencies == 60);
}

// A problem of the named table (not of the case file) at `where` whose message contains `part`, as printed.
#define CHECK_TABLE_PROBLEM(table, o, at, part)                                                                   \
  do {                                                                                                            \
    INFO("problems:\n" << problem_list(o));                                                                       \
    REQUIRE((o).threw);                                                                                           \
    CHECK_THAT((o).what, Contains((table).string() + ": " + (at) + ": " + (part)));                               \
    bool found_ = false;                                                                                          \
    for (const auto& p_ : (o).problems)                                                                            \
      found_ = found_ || (p_.file == (table).string() && p_.where == (at) && p_.message.find(part) != std::string::npos); \
    CHECK(found_);                                                                                                \
  } while (0)

TEST_CASE("simulation case: spectrum table faults name the table and the line", "[io][simulation_case][waves]") {
  const auto load_table = [](const std::string& name, const std::string& text) {
    const fs::path dir = case_dir(name);
    write_text(dir / "S.csv", text);
    const auto [path, o] = load_in(dir, with_waves({{"spectrum", {{"table", "S.csv"}}}}));
    return std::pair{dir / "S.csv", o};
  };
  SECTION("a wrong header") {
    const auto [table, o] = load_table("table-header", "omega,S\n0.5,1\n1,2\n");
    CHECK_TABLE_PROBLEM(table, o, "line 1", "the header must be omega_rad_s,density_m2s");
  }
  SECTION("an extra column") {
    const auto [table, o] = load_table("table-columns", "omega_rad_s,density_m2s,phase\n0.5,1,0\n1,2,0\n");
    CHECK_TABLE_PROBLEM(table, o, "line 1", "the header must be omega_rad_s,density_m2s");
  }
  SECTION("an empty file") {
    const auto [table, o] = load_table("table-empty", "\n\n");
    CHECK_TABLE_PROBLEM(table, o, "line 1", "empty file");
  }
  SECTION("one row") {
    const auto [table, o] = load_table("table-one-row", "omega_rad_s,density_m2s\n0.5,1\n");
    CHECK_TABLE_PROBLEM(table, o, "line 2", "at least 2 rows");
  }
  SECTION("every row fault at once, each at its line") {
    const auto [table, o] =
        load_table("table-rows", "omega_rad_s,density_m2s\n0.5,1\n0.5,2\n0.8,-1\nx,1\n0,1\n1.0\n1.5,inf\n200,1\n2,2e6\n");
    CHECK_TABLE_PROBLEM(table, o, "line 3", "omega_rad_s must be strictly increasing (got 0.5 after 0.5)");
    CHECK_TABLE_PROBLEM(table, o, "line 4", "density_m2s must be >= 0 (got -1)");
    CHECK_TABLE_PROBLEM(table, o, "line 5", "omega_rad_s must be a finite number (got 'x')");
    CHECK_TABLE_PROBLEM(table, o, "line 6", "omega_rad_s must be > 0 (got 0)");
    CHECK_TABLE_PROBLEM(table, o, "line 7", "expected two comma-separated numbers");
    CHECK_TABLE_PROBLEM(table, o, "line 8", "density_m2s must be a finite number (got 'inf')");
    CHECK_TABLE_PROBLEM(table, o, "line 9", "omega_rad_s must be <= 100 (got 200)");
    CHECK_TABLE_PROBLEM(table, o, "line 10", "density_m2s must be <= 1000000 (got 2000000)");
    CHECK(o.problems.size() == 8);
  }
  SECTION("a missing table") {
    const auto [path, o] = load("table-missing", with_waves({{"spectrum", {{"table", "no-such.csv"}}}}));
    CHECK_PROBLEM(path, o, "/waves/spectrum/table", "no such spectrum table");
  }
  SECTION("a faulty table with keys that do not belong: both reported") {
    const fs::path dir = case_dir("table-faulty-hs");
    write_text(dir / "S.csv", "omega,S\n");
    const auto [path, o] = load_in(dir, with_waves({{"spectrum", {{"table", "S.csv"}}}, {"hs_m", 2}}));
    CHECK_TABLE_PROBLEM(dir / "S.csv", o, "line 1", "the header must be");
    CHECK_PROBLEM(path, o, "/waves/hs_m", "must not be given with a spectrum table");
  }
  SECTION("a table object without its file, or with another key") {
    const auto [path, o] = load("table-keys", with_waves({{"spectrum", {{"file", "S.csv"}}}}));
    CHECK_PROBLEM(path, o, "/waves/spectrum/table", "is required");
    CHECK_PROBLEM(path, o, "/waves/spectrum/file", "unknown key");
  }
}

TEST_CASE("simulation case: waves keys that do not belong together, or are missing", "[io][simulation_case][waves]") {
  struct Bad {
    const char* name;
    json block;
    const char* where;
    const char* part;
  };
  const json table = {{"table", "S.csv"}};
  const std::vector<Bad> bad = {
      {"no spectrum", {{"hs_m", 2}, {"tp_s", 7}}, "/waves/spectrum", "is required"},
      {"unknown spectrum", {{"spectrum", "bretschneider"}, {"hs_m", 2}, {"tp_s", 7}}, "/waves/spectrum",
       R"(must be "jonswap", "pierson-moskowitz", "regular" or {"table": "FILE.csv"} (got "bretschneider"))"},
      {"spectrum a number", {{"spectrum", 3}}, "/waves/spectrum", "(got number)"},
      {"hs_m with regular", {{"spectrum", "regular"}, {"hs_m", 1}, {"height_m", 1}, {"period_s", 8}}, "/waves/hs_m",
       "a regular wave takes height_m"},
      {"tp_s with regular", {{"spectrum", "regular"}, {"height_m", 1}, {"tp_s", 8}, {"period_s", 8}}, "/waves/tp_s",
       "a regular wave takes period_s"},
      {"regular without height", {{"spectrum", "regular"}, {"period_s", 8}}, "/waves/height_m", "is required for a regular wave"},
      {"regular without period", {{"spectrum", "regular"}, {"height_m", 1}}, "/waves/period_s", "is required for a regular wave"},
      {"height_m with jonswap", {{"spectrum", "jonswap"}, {"height_m", 2}, {"hs_m", 2}, {"tp_s", 7}}, "/waves/height_m",
       "a spectrum takes hs_m"},
      {"period_s with pierson-moskowitz", {{"spectrum", "pierson-moskowitz"}, {"hs_m", 2}, {"tp_s", 7}, {"period_s", 7}},
       "/waves/period_s", "a spectrum takes tp_s"},
      {"jonswap without hs_m", {{"spectrum", "jonswap"}, {"tp_s", 7}}, "/waves/hs_m", "is required for a JONSWAP spectrum"},
      {"pierson-moskowitz without tp_s", {{"spectrum", "pierson-moskowitz"}, {"hs_m", 2}}, "/waves/tp_s",
       "is required for a Pierson-Moskowitz spectrum"},
      {"gamma with pierson-moskowitz", {{"spectrum", "pierson-moskowitz"}, {"hs_m", 2}, {"tp_s", 7}, {"gamma", 3.3}}, "/waves/gamma",
       "JONSWAP with gamma 1"},
      {"gamma with regular", {{"spectrum", "regular"}, {"height_m", 1}, {"period_s", 8}, {"gamma", 3.3}}, "/waves/gamma",
       "not for a regular wave"},
      {"hs_m with a table", {{"spectrum", table}, {"hs_m", 2}}, "/waves/hs_m", "must not be given with a spectrum table"},
      {"period_s with a table", {{"spectrum", table}, {"period_s", 7}}, "/waves/period_s", "must not be given with a spectrum table"},
      {"gamma with a table", {{"spectrum", table}, {"gamma", 2}}, "/waves/gamma", "must not be given with a spectrum table"},
      {"spreading without directions", {{"spectrum", "jonswap"}, {"hs_m", 2}, {"tp_s", 7}, {"spreading_exponent", 24}},
       "/waves/spreading_exponent", "has no effect with directions 1 (long-crested"},
      {"spreading with directions 1", {{"spectrum", table}, {"directions", 1}, {"spreading_exponent", 24}},
       "/waves/spreading_exponent", "long-crested"},
      {"frequencies with regular", {{"spectrum", "regular"}, {"height_m", 1}, {"period_s", 8}, {"frequencies", 10}},
       "/waves/frequencies", "must not be given with a regular wave"},
      {"frequency range with regular",
       {{"spectrum", "regular"}, {"height_m", 1}, {"period_s", 8}, {"frequency_range_rad_s", {0.5, 2}}},
       "/waves/frequency_range_rad_s", "must not be given with a regular wave"},
      {"discretisation with regular", {{"spectrum", "regular"}, {"height_m", 1}, {"period_s", 8}, {"discretisation", "uniform"}},
       "/waves/discretisation", "must not be given with a regular wave"},
      {"jitter with regular", {{"spectrum", "regular"}, {"height_m", 1}, {"period_s", 8}, {"frequency_jitter", false}},
       "/waves/frequency_jitter", "must not be given with a regular wave"},
      {"directions with regular", {{"spectrum", "regular"}, {"height_m", 1}, {"period_s", 8}, {"directions", 4}},
       "/waves/directions", "must be 1 for a regular wave (long-crested; got 4)"},
      {"spreading with regular",
       {{"spectrum", "regular"}, {"height_m", 1}, {"period_s", 8}, {"spreading_exponent", 2}}, "/waves/spreading_exponent",
       "must not be given with a regular wave"},
      {"unknown key", {{"spectrum", "jonswap"}, {"hs_m", 2}, {"tp_s", 7}, {"hs", 2}}, "/waves/hs", "unknown key"},
      {"a string height", {{"spectrum", "jonswap"}, {"hs_m", "2"}, {"tp_s", 7}}, "/waves/hs_m", "must be a number (got string)"},
      {"fractional directions", {{"spectrum", "jonswap"}, {"hs_m", 2}, {"tp_s", 7}, {"directions", 2.5}}, "/waves/directions",
       "must be an integer"},
      {"a frequency range of three", {{"spectrum", "jonswap"}, {"hs_m", 2}, {"tp_s", 7}, {"frequency_range_rad_s", {0.5, 1, 2}}},
       "/waves/frequency_range_rad_s", "must be [lo, hi] in rad/s"},
      {"a frequency range with a string", {{"spectrum", "jonswap"}, {"hs_m", 2}, {"tp_s", 7}, {"frequency_range_rad_s", {0.5, "2"}}},
       "/waves/frequency_range_rad_s/1", "must be a number"},
      {"unknown discretisation", {{"spectrum", "jonswap"}, {"hs_m", 2}, {"tp_s", 7}, {"discretisation", "cosine"}},
       "/waves/discretisation", R"(must be "uniform" or "equal-energy" (got "cosine"))"},
      {"unknown sampling", {{"spectrum", "jonswap"}, {"hs_m", 2}, {"tp_s", 7}, {"sampling", "rotor"}}, "/waves/sampling",
       R"(must be "distributed" or "hub" (got "rotor"))"},
      {"doppler as a string", {{"spectrum", "jonswap"}, {"hs_m", 2}, {"tp_s", 7}, {"doppler", "yes"}}, "/waves/doppler",
       "must be true or false"},
      {"a negative seed", {{"spectrum", "jonswap"}, {"hs_m", 2}, {"tp_s", 7}, {"seed", -1}}, "/waves/seed", "must be >= 0 (got -1)"},
      {"a direction beyond a turn", {{"spectrum", "jonswap"}, {"hs_m", 2}, {"tp_s", 7}, {"direction_deg", 400}}, "/waves/direction_deg",
       "must be <= 360 (got 400)"},
      {"waves not an object", "jonswap", "/waves", "must be an object"},
  };
  for (const auto& b : bad) {
    DYNAMIC_SECTION(b.name) {
      const fs::path dir = case_dir(std::string("waves-bad-") + b.name);
      write_text(dir / "S.csv", "omega_rad_s,density_m2s\n0.5,0\n0.9,2\n2,0\n");
      const auto [path, o] = load_in(dir, with_waves(b.block));
      CHECK_PROBLEM(path, o, b.where, b.part);
    }
  }
}

TEST_CASE("simulation case: waves need the hub depth", "[io][simulation_case][waves]") {
  const fs::path dir = case_dir("waves-no-hub");
  json blade = hydrobem::test::shipped_blade_json("rm1.json");
  blade["rotor"].erase("hub_depth_m");
  write_text(dir / "deep-blade.json", blade.dump(2));
  json c = with_waves(jonswap_block);
  c["blade"] = "deep-blade.json";
  SECTION("neither the blade file nor the case gives it") {
    const auto [path, o] = load_in(dir, c);
    CHECK_PROBLEM(path, o, "/waves", "needs the hub depth below the mean free surface (hub_depth_m in the case or the blade file)");
    CHECK(o.problems.size() == 1);
  }
  SECTION("the case gives it") {
    c["hub_depth_m"] = 18;
    const auto [path, o] = load_in(dir, c);
    INFO(problem_list(o));
    CHECK_FALSE(o.threw);
  }
  SECTION("no waves, no need") {
    c.erase("waves");
    const auto [path, o] = load_in(dir, c);
    CHECK_FALSE(o.threw);
  }
}

// wave_problems() judges the values of a sound block; its fields are reported at the case's pointers.
TEST_CASE("simulation case: the values of a sound waves block, at their pointers", "[io][simulation_case][waves]") {
  SECTION("hs_m beyond its range") {
    const auto [path, o] = load("waves-hs-range", with_waves({{"spectrum", "jonswap"}, {"hs_m", 40}, {"tp_s", 7}}));
    CHECK_PROBLEM(path, o, "/waves/hs_m", "(got 40)");
    CHECK(o.problems.size() == 1);
  }
  SECTION("a regular wave's period of 0") {
    const auto [path, o] = load("waves-period-zero", with_waves({{"spectrum", "regular"}, {"height_m", 1}, {"period_s", 0}}));
    CHECK_PROBLEM(path, o, "/waves/period_s", "(got 0)");
  }
  SECTION("a peak period of 5e-324 s (issue 18: was an internal error at the first step)") {
    const auto [path, o] = load("waves-tp-tiny", with_waves({{"spectrum", "jonswap"}, {"hs_m", 2}, {"tp_s", 5e-324}}));
    CHECK_PROBLEM(path, o, "/waves/tp_s", "must lie within [0.1, 100] (got 4.940656458e-324)");
  }
  SECTION("gamma below 1") {
    const auto [path, o] = load("waves-gamma", with_waves({{"spectrum", "jonswap"}, {"hs_m", 2}, {"tp_s", 7}, {"gamma", 0.5}}));
    CHECK_PROBLEM(path, o, "/waves/gamma", "(got 0.5)");
  }
  SECTION("no directions") {
    const auto [path, o] = load("waves-directions", with_waves({{"spectrum", "jonswap"}, {"hs_m", 2}, {"tp_s", 7}, {"directions", 0}}));
    CHECK_PROBLEM(path, o, "/waves/directions", "(got 0)");
  }
  SECTION("a reversed frequency range") {
    const auto [path, o] =
        load("waves-range", with_waves({{"spectrum", "jonswap"}, {"hs_m", 2}, {"tp_s", 7}, {"frequency_range_rad_s", {3, 1}}}));
    CHECK_PROBLEM(path, o, "/waves/frequency_range_rad_s", "(got [3, 1])");
  }
  SECTION("a table holding no energy") {
    const fs::path dir = case_dir("waves-table-zero");
    write_text(dir / "S.csv", "omega_rad_s,density_m2s\n0.5,0\n1,0\n");
    const auto [path, o] = load_in(dir, with_waves({{"spectrum", {{"table", "S.csv"}}}}));
    CHECK_PROBLEM(path, o, "/waves/spectrum/table", "zero");
  }
  SECTION("waves the current blocks, with Doppler on") {
    const json w = {{"spectrum", "regular"}, {"height_m", 0.2}, {"period_s", 3}, {"direction_deg", 180}, {"doppler", true}};
    const auto [path, o] = load("waves-blocked", with_waves(w));
    CHECK_PROBLEM(path, o, "/waves/doppler", "blocks");
    json off = w;
    off["doppler"] = false;
    const auto [path_off, o_off] = load("waves-not-blocked", with_waves(off));
    INFO(problem_list(o_off));
    CHECK_FALSE(o_off.threw);
  }
  SECTION("values wait until the block is sound") {
    const auto [path, o] =
        load("waves-unsound", with_waves({{"spectrum", "pierson-moskowitz"}, {"hs_m", 40}, {"tp_s", 7}, {"gamma", 2}}));
    CHECK_PROBLEM(path, o, "/waves/gamma", "JONSWAP with gamma 1");
    CHECK(o.problems.size() == 1);
  }
  SECTION("waves problems come with the case's others") {
    json c = with_waves({{"spectrum", "jonswap"}, {"hs_m", 40}, {"tp_s", 7}});
    c["yaw_deg"] = 95;
    const auto [path, o] = load("waves-with-others", c);
    CHECK_PROBLEM(path, o, "/waves/hs_m", "(got 40)");
    CHECK_PROBLEM(path, o, "/yaw_deg", "must be <= 89");
  }
}
