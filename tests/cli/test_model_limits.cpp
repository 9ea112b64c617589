// Issue 18's physics-limit findings, each from the one-key change that broke the promise "a result or exit 2
// naming the file": valid cases near 90° yaw, near zero current, at an extreme rpm and with a very light free
// rotor either run to a finite result or stop with exit 2 naming the case file and the key to change, leaving
// no output (and no temporary file) behind. Runs are shortened (duration, summary window) to keep the suite
// fast; each still passes the point where the original run failed.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/input_files.hpp"
#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace hydrobem::test;

// A shipped case with its blade by absolute path, shortened to `duration` s (summary window dropped).
json shipped_case(const std::string& relative, double duration) {
  std::ifstream in(source_path(relative));
  REQUIRE(in);
  json c = json::parse(in);
  const std::string blade = c["blade"].get<std::string>();
  c["blade"] = source_path("blades/" + blade.substr(blade.find("blades/") + 7));
  c["time"]["duration_s"] = duration;
  c.erase("summary");
  return c;
}

struct Run {
  CliResult r;
  std::string dir;
};

Run simulate(const std::string& name, const json& c) {
  Run run{{}, temp_dir("model-limits-" + name)};
  write_text(fs::path(run.dir) / "case.json", c.dump(2));
  run.r = run_cli("simulate case.json -o series.csv --summary summary.json --threads 1", run.dir);
  return run;
}

// Exit 0 and every number of the series finite.
void check_finite_run(const Run& run) {
  INFO(run.r.err);
  REQUIRE(run.r.exit_code == 0);
  const auto rows = parse_csv(slurp(fs::path(run.dir) / "series.csv"));
  REQUIRE(rows.size() > 2);
  for (std::size_t i = 1; i < rows.size(); ++i)
    for (const auto& cell : rows[i])
      if (!cell.empty()) CHECK(std::isfinite(std::stod(cell)));
}

// Exit 2 naming the case file and `pointer`, and nothing written beside the case.
void check_refusal(const Run& run, const std::string& pointer, const std::string& part) {
  INFO(run.r.err);
  CHECK(run.r.exit_code == 2);
  CHECK(run.r.err.find("case.json: " + pointer) != std::string::npos);
  CHECK(run.r.err.find(part) != std::string::npos);
  CHECK(dir_listing(run.dir) == std::vector<std::string>{"case.json"});
}

}  // namespace

TEST_CASE("model limits: a free rotor at 80 degrees of yaw runs (was SIGSEGV in free_rotor_equilibrium)", "[cli][limits]") {
  json c = shipped_case("studies/transients-rm1/results/e_free_rotor.case.json", 1.0);
  c["yaw_deg"] = 80;
  c["mesh"]["azimuths"] = 12;
  check_finite_run(simulate("yaw80", c));
}

TEST_CASE("model limits: a blade file's tilt of 89.999999 degrees keeps the case's 89-degree rule (was SIGSEGV)",
          "[cli][limits]") {
  const std::string dir = temp_dir("model-limits-tilt-blade");
  json blade = shipped_blade_json("rm1.json");
  blade["rotor"]["tilt_deg"] = 89.999999;
  write_text(fs::path(dir) / "tilted.json", blade.dump(2));
  json c = shipped_case("studies/transients-rm1/results/e_free_rotor.case.json", 1.0);
  c["blade"] = dir + "/tilted.json";
  c["mesh"]["azimuths"] = 12;
  check_refusal(simulate("tilt", c), "/tilt_deg", "lies beyond the case's limit of 89 degrees");
  // The case's own tilt overrides the blade file's: at 89 degrees the run is finite.
  c["tilt_deg"] = 89;
  c["high_induction"] = "buhl";
  check_finite_run(simulate("tilt-89", c));
}

TEST_CASE("model limits: the thesis' yaw case at 78 degrees runs (was an internal error)", "[cli][limits]") {
  json c = shipped_case("studies/thesis-reproduction/cases/yaw.json", 2.0);
  c["yaw_deg"] = 78;
  check_finite_run(simulate("thesis-yaw78", c));
}

TEST_CASE("model limits: a free rotor of 0.5 kg m^2 is refused at the step it cannot resolve", "[cli][limits]") {
  json c = shipped_case("studies/transients-rm1/results/e_free_rotor.case.json", 1.0);
  c["rotor"]["inertia_kgm2"] = 0.5;
  c["mesh"]["azimuths"] = 12;
  check_refusal(simulate("inertia", c), "/rotor/inertia_kgm2", "too light for time/step_s");
  // The same case with the shipped inertia runs: the rule is the inertia's, not the case's.
  c["rotor"]["inertia_kgm2"] = 4.84e5;
  check_finite_run(simulate("inertia-shipped", c));
}

TEST_CASE("model limits: the current falling to 1e-4 m/s - Spera's correction refused, Buhl's and none run", "[cli][limits]") {
  json c = shipped_case("studies/thesis-reproduction/cases/current_step.json", 3.0);
  c["current_speed_mps"]["table"][1] = {1.0, 1e-4};
  check_refusal(simulate("slack-spera", c), "/high_induction", "no still-water limit");
  for (const char* h : {"buhl", "none"}) {
    c["high_induction"] = h;
    INFO(h);
    check_finite_run(simulate(std::string("slack-") + h, c));
  }
}

TEST_CASE("model limits: 1000 rpm on the thesis rotor - a finite result with Buhl's correction, a refusal with Spera's",
          "[cli][limits]") {
  json c = shipped_case("studies/thesis-reproduction/cases/current_step.json", 1.0);
  c["rotor_speed_rpm"] = 1000;
  check_refusal(simulate("rpm1000-spera", c), "/high_induction", "no still-water limit");
  c["high_induction"] = "buhl";
  check_finite_run(simulate("rpm1000-buhl", c));
}
