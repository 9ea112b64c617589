// `hydrobem optimize` as a user runs it (issue 8, acceptance 2–6): the issue's RM1 max-cp study re-checked
// with `curve` and `loads`; a fit back to RM1's Cp/Ct curves from a perturbed blade; byte-identical outputs
// for 1 and 2 threads; bad study files exit 2 naming the file and the JSON pointer (or the table and its line)
// before any evaluation and without writing an output; a max-energy study on a 30-speed power curve.
// Timings on this (loaded) 2-core machine with OMP_WAIT_POLICY=passive, as ctest runs them: the RM1 study ~0.5-1 s
// with its transient check, the fit ~2 s, the max-energy study (30 evaluations) ~7 s of CPU.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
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
using hydrobem::test::Table;
using hydrobem::test::table;
using hydrobem::test::run_cli;
using hydrobem::test::slurp;
using hydrobem::test::source_path;
using hydrobem::test::temp_dir;
using hydrobem::test::write_text;

using hydrobem::test::q;

// Full precision, so that curve sees the summary's doubles exactly.
std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// The issue's example study (studies/rm1-optimize/study.json), its start RM1 by absolute path.
json rm1_study() {
  json s = json::parse(slurp(source_path("studies/rm1-optimize/study.json")));
  s["start"] = source_path("blades/rm1.json");
  return s;
}

Table cli_table(const std::string& args, const std::string& cwd = "") {
  const auto r = run_cli(args, cwd);
  INFO("hydrobem " << args << "\n" << r.err);
  REQUIRE(r.exit_code == 0);
  return table(r.out);
}

struct Run {
  std::string dir;
  double wall_s = 0;
};

// The study written to <temp>/<name>/study.json and run there with relative output names (so that best.json's
// source and the summary's study name the same path whatever the directory).
Run run_study(const std::string& name, const json& study, const std::string& extra = "") {
  Run run{temp_dir(name)};
  write_text(fs::path(run.dir) / "study.json", study.dump(2));
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = run_cli("optimize study.json -o best.json --history history.csv --summary summary.json " + extra, run.dir);
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  for (const char* f : {"best.json", "history.csv", "summary.json"}) REQUIRE(fs::exists(fs::path(run.dir) / f));
  return run;
}

// The RM1 study on `threads` threads, run once per process.
const Run& rm1_run(int threads) {
  static std::map<int, Run> runs;
  auto it = runs.find(threads);
  if (it == runs.end()) it = runs.emplace(threads, run_study("optimize-rm1-t" + std::to_string(threads), rm1_study(), "--threads " + std::to_string(threads))).first;
  return it->second;
}

json summary_of(const Run& run) { return json::parse(slurp(fs::path(run.dir) / "summary.json")); }

double rms(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s / static_cast<double>(a.size()));
}

std::vector<double> column(const Table& t, const std::string& name) {
  std::vector<double> v;
  for (std::size_t i = 0; i < t.rows.size(); ++i) v.push_back(t.number(i, name));
  return v;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Acceptance 2

TEST_CASE("optimize: the RM1 max-cp study's best.json meets every constraint when re-checked with curve and loads",
          "[cli][optimize]") {
  const Run& run = rm1_run(2);
  const json s = summary_of(run);
  const std::string best = q((fs::path(run.dir) / "best.json").string());
  const double tsr = s["best"]["tsr"].get<double>(), pitch = s["best"]["pitch_deg"].get<double>();
  const double cp = s["best"]["cp"].get<double>();
  INFO("best: TSR " << tsr << ", pitch " << pitch << " deg, Cp " << cp << "; " << s["nlopt"].dump() << "; wall "
                    << run.wall_s << " s");
  CHECK(s["feasible"] == true);

  // Thrust and power at the operating speed, as curve computes them from best.json.
  const Table at2 = cli_table("curve " + best + " --speed 2 --tsr " + num(tsr) + " --pitch " + num(pitch) + " --format csv");
  REQUIRE(at2.rows.size() == 1);
  CHECK(at2.number(0, "ct") <= 0.85 + 1e-6);
  CHECK(at2.number(0, "cp") == Approx(cp).epsilon(1e-9));
  CHECK(at2.number(0, "converged") == 1);

  // Cavitation-free at 3 m/s: curve's minimum margin and every element of loads with the blade up (azimuth 0,
  // nearest the surface).
  const Table at3 = cli_table("curve " + best + " --speed 3 --tsr " + num(tsr) + " --pitch " + num(pitch) +
                              " --columns min_cavitation_margin --format csv");
  REQUIRE(at3.rows.size() == 1);
  CHECK(at3.number(0, "min_cavitation_margin") >= -1e-6);
  const Table loads = cli_table("loads " + best + " --speed 3 --tsr " + num(tsr) + " --pitch " + num(pitch) + " --azimuth 0 --format csv");
  int elements_with_margin = 0;
  double min_margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < loads.rows.size(); ++i) {
    if (loads.empty_cell(i, "cavitation_margin")) continue;  // the hub station, zero-length
    ++elements_with_margin;
    min_margin = std::min(min_margin, loads.number(i, "cavitation_margin"));
  }
  CHECK(elements_with_margin > 10);
  CHECK(min_margin >= -1e-6);

  // The summary's parts.
  CHECK(s["active_constraints"].is_array());
  CHECK_FALSE(s["nlopt"]["stop_reason"].get<std::string>().empty());
  CHECK(s["nlopt"]["evaluations"].get<long>() > 0);
  REQUIRE(s["check_transients"].size() == 2);
  CHECK(s["check_transients"][0]["check"] == "current_step");
  CHECK(s["check_transients"][1]["check"] == "rpm_step");
  for (const auto& t : s["check_transients"])
    for (const char* q : {"power_W", "thrust_N"})
      for (const char* k : {"settling_time_5pct_s", "settling_time_1pct_s"}) {
        INFO(t["check"] << " " << q << " " << k);
        REQUIRE(t[q][k].is_number());
        CHECK(std::isfinite(t[q][k].get<double>()));
      }

  // RM1 itself at its design TSR 7 cavitates at 3 m/s (start.min_cavitation_margin < 0), so the reference is
  // RM1's best cavitation-free operating point at pitch 0: among the TSRs 3:12:0.05 whose min_cavitation_margin
  // at 3 m/s is >= 0, the largest Cp at 2 m/s (TSR 5.7, Cp 0.4340). The optimum must beat it.
  CHECK(s["start"]["min_cavitation_margin"].get<double>() < 0);
  const std::string rm1 = q(source_path("blades/rm1.json"));
  const Table cav = cli_table("curve " + rm1 + " --speed 3 --tsr 3:12:0.05 --columns tsr,min_cavitation_margin --format csv");
  const Table power = cli_table("curve " + rm1 + " --speed 2 --tsr 3:12:0.05 --columns tsr,cp --format csv");
  REQUIRE(cav.rows.size() == power.rows.size());
  double rm1_cp = -1, rm1_tsr = 0;
  for (std::size_t i = 0; i < cav.rows.size(); ++i) {
    REQUIRE(cav.number(i, "tsr") == power.number(i, "tsr"));
    if (cav.number(i, "min_cavitation_margin") >= 0 && power.number(i, "cp") > rm1_cp) {
      rm1_cp = power.number(i, "cp");
      rm1_tsr = power.number(i, "tsr");
    }
  }
  INFO("RM1 cavitation-free at 3 m/s: best Cp " << rm1_cp << " at TSR " << rm1_tsr);
  REQUIRE(rm1_cp > 0);
  CHECK(cp > rm1_cp);
}

// ---------------------------------------------------------------------------------------------
// Acceptance 3

// Fitted under a model other than the defaults (no hub loss, Spera's correction, as the thesis rotor's fit):
// best.json carries it, so curve reproduces the target from best.json without flags (issue 17 part 3).
TEST_CASE("optimize: a fit from a perturbed RM1 (chord x1.3, twist +3 deg) recovers RM1's Cp and Ct curves",
          "[cli][optimize]") {
  const std::string dir = temp_dir("optimize-fit");
  json perturbed = hydrobem::test::shipped_blade_json("rm1.json");  // polar paths absolute
  for (auto& st : perturbed["stations"]) {
    st["chord_m"] = st["chord_m"].get<double>() * 1.3;
    st["twist_deg"] = st["twist_deg"].get<double>() + 3.0;
  }
  write_text(fs::path(dir) / "perturbed.json", perturbed.dump(2));
  const std::string tsrs = " --speed 2 --tsr 1:9:0.5 --format csv", model = " --no-hub-loss --high-induction spera";
  const auto target = run_cli("curve " + q(source_path("blades/rm1.json")) + tsrs + model + " -o target.csv", dir);
  INFO(target.err);
  REQUIRE(target.exit_code == 0);

  const json study = json::parse(R"({ "schema_version": 1, "start": "perturbed.json",
    "operating": { "speed_mps": 2.0, "tsr": 7.0 },
    "model": { "hub_loss": false, "high_induction": "spera" },
    "variables": {
      "chord": { "r_over_R": [0.1, 0.3, 0.5, 0.7, 0.9, 1.0], "bounds_m": [0.05, 3.0] },
      "twist": { "r_over_R": [0.1, 0.3, 0.5, 0.7, 0.9, 1.0], "bounds_deg": [-10, 40] } },
    "objective": { "fit": { "target": "target.csv", "weights": { "cp": 1, "ct": 0.5 } } },
    "algorithm": { "name": "LD_SLSQP", "xtol_rel": 1e-8, "max_evaluations": 2000 } })");
  write_text(fs::path(dir) / "study.json", study.dump(2));
  const auto r = run_cli("optimize study.json -o best.json --summary summary.json", dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);

  const json best = json::parse(slurp(fs::path(dir) / "best.json"));
  REQUIRE(best.contains("model"));
  CHECK(best["model"]["hub_loss"] == false);
  CHECK(best["model"]["high_induction"] == "spera");
  CHECK(best["model"]["tip_loss"] == true);
  const Table want = table(slurp(fs::path(dir) / "target.csv"));
  const Table got = cli_table("curve best.json" + tsrs, dir);  // no model flags: best.json's model
  const Table start = cli_table("curve perturbed.json" + tsrs + model, dir);
  REQUIRE(want.rows.size() == 17);
  CHECK(column(got, "tsr") == column(want, "tsr"));
  const double rms_cp = rms(column(got, "cp"), column(want, "cp")), rms_ct = rms(column(got, "ct"), column(want, "ct"));
  INFO("RMS error: Cp " << rms_cp << ", Ct " << rms_ct << " (start: Cp " << rms(column(start, "cp"), column(want, "cp"))
                        << ", Ct " << rms(column(start, "ct"), column(want, "ct")) << "); "
                        << json::parse(slurp(fs::path(dir) / "summary.json"))["nlopt"].dump());
  CHECK(rms(column(start, "cp"), column(want, "cp")) > 0.01);  // the perturbation matters
  CHECK(rms_cp < 0.002);
  CHECK(rms_ct < 0.005);
}

// ---------------------------------------------------------------------------------------------
// Acceptance 4

TEST_CASE("optimize: the RM1 study gives byte-identical best.json and history with 1 and 2 threads", "[cli][optimize]") {
  const Run& one = rm1_run(1);
  const Run& two = rm1_run(2);
  INFO("wall: 1 thread " << one.wall_s << " s, 2 threads " << two.wall_s << " s");
  CHECK(slurp(fs::path(one.dir) / "best.json") == slurp(fs::path(two.dir) / "best.json"));
  CHECK(slurp(fs::path(one.dir) / "history.csv") == slurp(fs::path(two.dir) / "history.csv"));
  // The polars written beside best.json.
  for (const auto& e : fs::directory_iterator(fs::path(two.dir) / "best_airfoils")) {
    INFO(e.path().filename());
    CHECK(slurp(e.path()) == slurp(fs::path(one.dir) / "best_airfoils" / e.path().filename()));
  }
  json s1 = summary_of(one), s2 = summary_of(two);
  REQUIRE(s1.contains("wall_time_s"));
  s1.erase("wall_time_s");
  s2.erase("wall_time_s");
  CHECK(s1 == s2);
}

// ---------------------------------------------------------------------------------------------
// Acceptance 6

namespace {

// One class of bad study: how rm1_study() is spoiled, the files beside it, and what stderr must say: `file`
// (the study unless given) followed by ": " + where, and `part`.
struct BadStudy {
  std::string name;
  std::function<void(json&)> spoil;
  std::string where, part;
  std::map<std::string, std::string> extra_files = {};
  std::string file = "study.json";
};

std::vector<BadStudy> bad_studies() {
  return {
      {"unknown key", [](json& s) { s["colour"] = "red"; }, "/colour", "unknown key"},
      {"unknown key in a variable", [](json& s) { s["variables"]["chord"]["bound"] = 1; }, "/variables/chord/bound", "unknown key"},
      {"unknown algorithm", [](json& s) { s["algorithm"]["name"] = "LD_FOO"; }, "/algorithm/name",
       "unknown NLopt algorithm \"LD_FOO\" (valid: "},
      {"reversed bounds", [](json& s) { s["variables"]["tsr"]["bounds"] = {12, 3}; }, "/variables/tsr/bounds",
       "must have lower < upper (got [12, 3])"},
      {"missing start blade", [](json& s) { s["start"] = "nope.json"; }, "/start", "no such blade file"},
      {"schema_version 2", [](json& s) { s["schema_version"] = 2; }, "/schema_version", "must be 1 (got 2)"},
      {"operating TSR outside its bounds", [](json& s) { s["operating"]["tsr"] = 13; }, "/operating/tsr",
       "must lie within /variables/tsr/bounds"},
      {"chord bound beyond the tip radius", [](json& s) { s["variables"]["chord"]["bounds_m"] = {0.1, 12}; },
       "/variables/chord/bounds_m/1", "must be <= the tip radius"},
      {"negative ct_max", [](json& s) { s["constraints"]["ct_max"] = -1; }, "/constraints/ct_max", "must be > 0"},
      {"constraints with an unconstrained algorithm", [](json& s) { s["algorithm"]["name"] = "LN_BOBYQA"; }, "/algorithm/name",
       "takes no inequality constraints"},
      {"bad fit table line",
       [](json& s) {
         s["objective"] = {{"fit", {{"target", "table.csv"}, {"weights", {{"cp", 1}}}}}};
         s.erase("constraints");
       },
       "line 3", "cp must be a finite number (got 'abc')", {{"table.csv", "tsr,cp\n1,0.1\n2,abc\n"}}, "table.csv"},
      {"unknown objective", [](json& s) { s["objective"] = "min-cp"; }, "/objective", "must be \"max-cp\""},
      {"control points not increasing", [](json& s) { s["variables"]["twist"]["r_over_R"] = {0.1, 0.5, 0.3, 1.0}; },
       "/variables/twist/r_over_R/2", "must be strictly increasing (got 0.3 after 0.5)"},
      {"cavitation safety factor below 1", [](json& s) { s["constraints"]["cavitation"]["sf"] = 0.8; },
       "/constraints/cavitation/sf", "must be >= 1 (got 0.8)"},
      {"operating tsr and rpm", [](json& s) { s["operating"]["rpm"] = 12; }, "/operating", "must give tsr or rpm, not both"},
      {"a zero rpm step", [](json& s) { s["check_transients"]["rpm_step"] = 0; }, "/check_transients/rpm_step",
       "must not be 0 (no step)"},
      {"fit weights of 1e308 (issue 18)",
       [](json& s) {
         s["objective"] = {{"fit", {{"target", "table.csv"}, {"weights", {{"cp", 1e308}}}}}};
         s.erase("constraints");
       },
       "/objective/fit/weights/cp", "must be <= 1000000 (got 1e+308) (weights are relative: within [0, 1e6], at least one > 0",
       {{"table.csv", "tsr,cp\n4,0.3\n6,0.4\n8,0.4\n"}}},
      {"a Weibull shape of 1e308",
       [](json& s) {
         s["objective"] = {{"max-energy", {{"speeds_mps", "0.5:3:0.5"}, {"rated_power_W", 5e5}, {"resource", {{"weibull", {{"k", 1e308}, {"c", 2}}}}}}}};
       },
       "/objective/max-energy/resource/weibull/k", "must be <= 20 (got 1e+308)"},
      {"multistart of 1e9 (issue 18)", [](json& s) { s["algorithm"]["multistart"] = 1000000000; }, "/algorithm/multistart",
       "must be <= 1000 (got 1000000000) (the run's work is bounded"},
      {"a design start of 10 000 elements (issue 18: 51 s an evaluation)",
       [](json& s) {
         s["start"] = {{"design", {{"tsr", 6.0}, {"blades", 3}, {"tip_radius_m", 5.0}, {"hub_radius_m", 0.5},
                                   {"airfoils", {{{"r_over_R", 0.2}, {"file", source_path("blades/polars/naca44xx/naca4412.json")}}}},
                                   {"elements", {{"count", 10000}, {"spacing", "cosine"}}}}}};
         s.erase("constraints");
       },
       "/start/design/elements/count", "gives 10000 analysis elements: at most 1000 in a study"},
      {"multistart algorithm without its local one", [](json& s) { s["algorithm"]["name"] = "G_MLSL_LDS"; }, "/algorithm/local",
       "is required by G_MLSL_LDS"},
  };
}

}  // namespace

TEST_CASE("optimize: bad study files exit 2 naming the file and the pointer, before any evaluation and output",
          "[cli][optimize][errors]") {
  CHECK(bad_studies().size() >= 15);  // classes of fault tested here (the reader's unit tests add more)
  for (const auto& b : bad_studies()) {
    DYNAMIC_SECTION(b.name) {
      const std::string dir = temp_dir("optimize-bad");
      json study = rm1_study();
      b.spoil(study);
      const fs::path path = fs::path(dir) / "study.json";
      write_text(path, study.dump(2));
      for (const auto& [name, text] : b.extra_files) write_text(fs::path(dir) / name, text);
      // The study by absolute path (its messages then name absolute files); outputs in the same directory.
      const auto r = run_cli("optimize " + q(path.string()) + " -o best.json --history history.csv --summary summary.json --threads 1", dir);
      INFO("stderr:\n" << r.err);
      CHECK(r.exit_code == 2);
      CHECK_THAT(r.err, Contains((fs::path(dir) / b.file).string() + ": " + b.where) && Contains(b.part));
      if (b.name == "unknown algorithm") CHECK_THAT(r.err, Contains("LD_SLSQP") && Contains("LN_COBYLA") && Contains("GN_ISRES"));
      for (const char* f : {"best.json", "history.csv", "summary.json", "best_airfoils"}) {
        INFO(f);
        CHECK_FALSE(fs::exists(fs::path(dir) / f));
      }
    }
  }
}

TEST_CASE("optimize: the thesis fit with weights of 1e308 exits 2 naming the weight and its range, writing nothing (issue 18)",
          "[cli][optimize][errors]") {
  // It wrote inf into history.csv and a best.json telling the user to run `curve --pitch nan --tsr nan`, exit 0.
  const std::string dir = temp_dir("optimize-fit-weights");
  const std::string root = source_path("studies/thesis-reproduction") + "/";
  json s = json::parse(slurp(root + "fit.json"));
  for (auto& a : s["start"]["design"]["airfoils"]) a["file"] = root + a["file"].get<std::string>();
  s["objective"]["fit"]["target"] = root + s["objective"]["fit"]["target"].get<std::string>();
  s["objective"]["fit"]["weights"]["cp"] = 1e308;
  write_text(fs::path(dir) / "fit.json", s.dump(2));
  const auto r = run_cli("optimize fit.json -o best.json --history history.csv --summary summary.json", dir);
  INFO(r.err);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("fit.json: /objective/fit/weights/cp: must be <= 1000000 (got 1e+308) (weights are relative: "
                             "within [0, 1e6], at least one > 0, so that the objective stays finite)"));
  CHECK(hydrobem::test::dir_listing(dir) == std::vector<std::string>{"fit.json"});
}

TEST_CASE("optimize: a run that could take hours says so on stderr before it starts (issue 18)", "[cli][optimize][limits]") {
  // 10^6 evaluations of RM1 at ~7 ms each: hours at most; a loose xtol_rel ends the run in a few evaluations.
  const std::string dir = temp_dir("optimize-estimate");
  json s = rm1_study();
  s.erase("check_transients");
  s["algorithm"]["max_evaluations"] = 1000000;
  s["algorithm"]["xtol_rel"] = 0.1;
  write_text(fs::path(dir) / "study.json", s.dump(2));
  const auto r = run_cli("optimize study.json -o best.json --threads 1", dir);
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.err, Contains("hydrobem optimize: up to 1000000 evaluations (max_evaluations 1000000 x multistart 1) of about ") &&
                        Contains(" each (the design and 28 finite differences on 1 threads): up to about ") &&
                        Contains("; it stops sooner once converged\n"));
}

TEST_CASE("optimize: a 10^5-row fit table with bad rows reports 20 of them and counts the rest (issue 18)", "[cli][optimize][errors]") {
  const std::string dir = temp_dir("optimize-echo");
  std::string csv = "tsr,cp,ct\n";
  for (int k = 1; k <= 100000; ++k) csv += std::to_string(0.001 * k) + ",x,0.5\n";
  write_text(fs::path(dir) / "big.csv", csv);
  json s = rm1_study();
  s["objective"] = {{"fit", {{"target", "big.csv"}}}};
  s.erase("constraints");
  s["variables"]["tsr"]["bounds"] = std::vector<int>(100000, 3);
  write_text(fs::path(dir) / "study.json", s.dump(2));
  const auto r = run_cli("optimize study.json -o best.json", dir);
  INFO(r.err.substr(0, 4000));
  CHECK(r.exit_code == 2);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 22);  // 20 rows, their count, the bounds
  CHECK_THAT(r.err, Contains("big.csv: ... and 99980 more problems (the first 20 are shown)\n"));
  CHECK_THAT(r.err, Contains("study.json: /variables/tsr/bounds: must be [lower, upper] (got [3,3,3,3,3,3,3,3, ... (99992 more elements)])\n"));
  CHECK(r.err.size() < 3000);
}

// ---------------------------------------------------------------------------------------------
// Acceptance 5 (the max-energy half; no timing fails here). Each evaluation solves the 30-speed power curve 25
// times (the objective and central differences in 12 variables), ~9 ms a curve per thread: converged
// (xtol_rel, 82 evaluations, +0.29 % energy) the study takes ~18 s of CPU, so the test stops at 30 evaluations
// (+0.26 %, ~7 s of CPU).

TEST_CASE("optimize: a max-energy study on RM1 with a 30-speed power curve improves the energy", "[cli][optimize][energy]") {
  json study = json::parse(R"({ "schema_version": 1,
    "operating": { "speed_mps": 2.0, "tsr": 7.0 },
    "variables": {
      "chord": { "r_over_R": [0.1, 0.3, 0.5, 0.7, 0.9, 1.0], "bounds_m": [0.1, 2.0] },
      "twist": { "r_over_R": [0.1, 0.3, 0.5, 0.7, 0.9, 1.0], "bounds_deg": [-10, 40] } },
    "objective": { "max-energy": { "speeds_mps": "0.1:3.0:0.1", "control": "variable-speed-pitch", "rated_power_W": 500e3,
                                   "rpm_range": [0, 11.5], "cut_in_mps": 0.5, "cut_out_mps": 3.0,
                                   "resource": { "rayleigh": { "mean_mps": 1.5 } } } },
    "algorithm": { "name": "LD_SLSQP", "xtol_rel": 1e-6, "max_evaluations": 30 } })");
  study["start"] = source_path("blades/rm1.json");
  const Run run = run_study("optimize-energy", study, "--threads 2");
  const json s = summary_of(run);
  const double e0 = s["start"]["energy_MWh"].get<double>(), e1 = s["best"]["energy_MWh"].get<double>();
  INFO("max-energy: " << e0 << " -> " << e1 << " MWh/year; " << s["nlopt"].dump() << "; wall " << run.wall_s
                      << " s (summary " << s["wall_time_s"] << " s)");
  CHECK(s["feasible"] == true);
  CHECK(e1 > e0);
  CHECK(s["nlopt"]["evaluations"].get<long>() <= 30);
  // The history: one row per evaluation.
  const Table h = table(slurp(fs::path(run.dir) / "history.csv"));
  CHECK(static_cast<long>(h.rows.size()) == s["nlopt"]["evaluations"].get<long>());
  WARN("max-energy study: " << s["nlopt"]["evaluations"] << " evaluations, " << s["wall_time_s"] << " s wall on 2 threads");
}

// ---------------------------------------------------------------------------------------------
// The progress line on a terminal (issue 17): redrawn in place with '\r', so a shorter line must not leave the
// tail of a longer one.

namespace {

// Replays a terminal's bytes as the terminal shows them ('\r' to column 0, '\n' to a new line, characters
// overwriting) and checks after each redraw that what is visible is that redraw's text and nothing else.
// Returns how many redraws were shorter than an earlier one on their line.
std::size_t check_redraws(const std::string& terminal, std::size_t& redraws) {
  const auto trimmed = [](std::string s) {
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
  };
  std::string shown, drawn;
  std::size_t column = 0, widest = 0, shorter = 0;
  const auto end_redraw = [&] {
    if (drawn.empty()) return;
    const std::string text = trimmed(drawn);
    INFO("redraw \"" << text << "\" after a line of " << widest << " characters");
    CHECK(trimmed(shown) == text);
    ++redraws;
    shorter += text.size() < widest ? 1 : 0;
    widest = std::max(widest, text.size());
    drawn.clear();
  };
  for (const char c : terminal) {
    if (c == '\r' || c == '\n') {
      end_redraw();
      column = 0;
      if (c == '\n') shown.clear(), widest = 0;
      continue;
    }
    if (column < shown.size()) shown[column] = c;
    else shown.push_back(c);
    ++column;
    drawn.push_back(c);
  }
  end_redraw();
  return shorter;
}

}  // namespace

TEST_CASE("optimize --progress on a terminal: every redraw leaves only its own text, also when the line shortens",
          "[cli][optimize][progress]") {
  // The line shortens when its time left loses a digit. That estimate scales with max_evaluations (the study
  // converges in ~150 evaluations whatever the cap) and falls by a factor of ~3.5 over a run (the first
  // evaluation carries the set-up), so caps doubling over 1000-16000 cover a decade of estimates: one of these
  // runs crosses 10 or 100 s on any machine.
  std::size_t shorter = 0;
  for (const int cap : {1000, 2000, 4000, 8000, 16000}) {
    json study = rm1_study();
    study.erase("check_transients");
    study["algorithm"]["max_evaluations"] = cap;
    const std::string dir = temp_dir("optimize-progress-" + std::to_string(cap));
    write_text(fs::path(dir) / "study.json", study.dump(2));
    const auto r = hydrobem::test::run_cli_on_terminal("optimize " + q(dir + "/study.json") + " -o " + q(dir + "/best.json") +
                                                       " --threads 1 --progress");
    INFO("max_evaluations " << cap);
    {
      INFO(r.err);
      REQUIRE(r.exit_code == 0);
    }
    // A run whose bound could pass a minute first says so, on a line of its own before any redraw.
    std::string err = r.err;
    if (err.rfind("hydrobem optimize: up to ", 0) == 0) err.erase(0, err.find('\n') + 1);
    REQUIRE(err.size() > 1);
    CHECK(err.front() == '\r');
    CHECK(err.back() == '\n');  // the finished line is left standing
    std::size_t redraws = 0;
    shorter += check_redraws(err, redraws);
    CHECK(redraws >= 10);
  }
  CHECK(shorter > 0);
}
