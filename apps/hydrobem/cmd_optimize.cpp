// hydrobem optimize: blade design optimisation with NLopt (model.md §9) — best.json (a blade file),
// the history of every evaluation, and a summary with the start, the best and the transient check.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <omp.h>
#include <optional>

#include "cli_common.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/file_access.hpp"
#include "hydrobem/io/output.hpp"
#include "hydrobem/io/polar_write.hpp"
#include "hydrobem/io/study_file.hpp"
#include "hydrobem/optimize/nlopt_adapter.hpp"
#include "hydrobem/optimize/optimize.hpp"
#include "hydrobem/optimize/parametrization.hpp"

namespace hydrobem::cli {

namespace {

namespace fs = std::filesystem;

struct OptimizeArgs {
  std::string study, output = "best.json";
  std::optional<std::string> history, summary;
  int threads = 0;
  bool progress = false;
};

nlohmann::ordered_json number(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); }

nlohmann::ordered_json design(const Evaluation& e) {
  return {{"tsr", e.tsr},
          {"pitch_deg", e.pitch / deg},
          {"cp", number(e.cp)},
          {"ct", number(e.ct)},
          {"energy_MWh", number(e.energy_MWh)},
          {"min_cavitation_margin", number(e.min_cavitation_margin)},
          {"max_violation", e.max_violation()},
          {"unconverged_elements", e.unconverged_elements}};
}

nlohmann::ordered_json response(const Response& r) {
  return {{"steady", number(r.target)},
          {"value_after", number(r.value_after)},
          {"settling_time_5pct_s", number(r.settle_5)},
          {"settling_time_1pct_s", number(r.settle_1)},
          {"peak_overshoot", number(r.overshoot)},
          {"peak_overshoot_fraction_of_change", number(r.overshoot_fraction)}};
}

// Where best.json's polars go: <stem>_airfoils beside it.
fs::path airfoil_folder(const std::string& path) { return fs::path(path).stem().string() + "_airfoils"; }

// best.json (opened as `out`) with its polars written beside it (best_airfoils/NAME.json), so it stands on its own.
void write_best(const std::string& path, io::OutputFile& out, const Study& s, const OptimizeResult& r) {
  io::BladeFile bf;
  bf.name = fs::path(path).stem().string();
  bf.source = "hydrobem optimize " + s.name + " (" + r.algorithm + ", " + std::to_string(r.evaluations) +
              " evaluations, " + r.stop_reason + "); run curve with --pitch " + message_number(r.best.pitch / deg) +
              " --tsr " + message_number(r.best.tsr);
  bf.blade = r.best_blade;
  bf.fluid = s.env.fluid;
  bf.site = s.env.site;
  bf.model = s.model;  // the switches it was optimised under: every command then solves it so
  bf.model_stated = true;
  const fs::path dir = fs::path(path).parent_path(), folder = airfoil_folder(path);
  if (!bf.blade.airfoils.empty()) io::create_output_directory(dir / folder, "-o");
  for (std::size_t k = 0; k < bf.blade.airfoils.size(); ++k) {
    const Polar& p = bf.blade.airfoils[k];
    const std::string name = p.name.empty() ? "airfoil" + std::to_string(k + 1) : p.name;
    const fs::path file = folder / (name + ".json");
    io::OutputFile polar((dir / file).string(), "-o");
    polar.write(io::polar_json(p));
    polar.commit();
    bf.airfoils.push_back({name, file.string(), {}});
  }
  out.write(io::blade_file_json(bf));
  out.commit();
}

// The run's bound on stderr before it starts, when it could pass a minute: max_evaluations x multistart
// evaluations, each a solve of the design and, for a gradient algorithm, 2n more spread over the threads,
// timed on the start design.
void estimate_work(const Study& s, double start_seconds) {
  const AlgorithmSettings& al = s.algorithm;
  const bool gradient = needs_gradient(al.name) || (!al.local.empty() && needs_gradient(al.local));
  const double n = static_cast<double>(variable_layout(s).names.size());
  const double threads = std::max(1, omp_get_max_threads());
  const double each = start_seconds * (gradient ? 1.0 + std::ceil(2.0 * n / threads) : 1.0);
  const double evaluations = static_cast<double>(al.max_evaluations) * std::max(1, al.multistart);
  const double total = each * evaluations;
  if (total < 60.0) return;
  const std::string how = gradient ? " (the design and " + std::to_string(static_cast<int>(2 * n)) + " finite differences on " +
                                         std::to_string(static_cast<int>(threads)) + " threads)"
                                   : "";
  std::fprintf(stderr,
               "hydrobem optimize: up to %s evaluations (max_evaluations %d x multistart %d) of about %s each%s: up to "
               "about %s; it stops sooner once converged\n",
               message_number(evaluations).c_str(), al.max_evaluations, std::max(1, al.multistart), duration_text(each).c_str(),
               how.c_str(), duration_text(total).c_str());
}

int run_study(const OptimizeArgs& a);

// A model limit met during the run names the study file and the key to change (exit code 2); no output is
// committed.
int run(const OptimizeArgs& a) {
  try {
    return run_study(a);
  } catch (const ModelLimit& e) {
    throw InputError(a.study, e.where(), e.what());
  }
}

int run_study(const OptimizeArgs& a) {
  const Study s = io::read_study_file(a.study);  // every problem before any evaluation
  set_threads(a.threads);
  const auto t0 = std::chrono::steady_clock::now();
  // Every output opened before the first evaluation: a path the system refuses fails at once.
  io::OutputFile best(a.output, "-o");
  if (const auto why = io::name_too_long(fs::path(a.output).parent_path() / airfoil_folder(a.output)))
    bad("-o", "cannot create the directory for its polars '" + airfoil_folder(a.output).string() + "': " + *why);
  std::optional<io::OutputFile> history, summary;
  if (a.summary) summary.emplace(*a.summary, "--summary");
  std::string buffer;
  OptimizeHooks hooks;
  if (a.history) {
    history.emplace(*a.history, "--history");
    buffer = "evaluation,objective,max_violation";
  }
  Progress progress("optimize", static_cast<std::size_t>(s.algorithm.max_evaluations * std::max(1, s.algorithm.multistart)),
                    a.progress);
  hooks.history = [&](const HistoryRow& row) {
    if (!history) return;
    std::string line = std::to_string(row.evaluation);
    line += ',';
    append_cell(line, row.objective);
    line += ',';
    append_cell(line, row.max_violation);
    for (double v : row.variables) {
      line += ',';
      append_cell(line, v);
    }
    buffer += line + "\n";
    if (buffer.size() > (1u << 16)) {
      history->write(buffer);
      buffer.clear();
    }
  };
  hooks.progress = [&](long n) { progress.update(static_cast<std::size_t>(n)); };
  hooks.started = [&](double seconds) { estimate_work(s, seconds); };
  if (history) {
    for (const auto& n : variable_layout(s).names) buffer += "," + n;
    buffer += "\n";
  }
  const OptimizeResult r = optimize(s, hooks);
  progress.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!r.feasible)
    std::fprintf(stderr, "hydrobem optimize: warning: no feasible design found; the most violated constraint is %s "
                 "(by %s)\n", r.infeasible_constraint.c_str(), message_number(r.best.max_violation()).c_str());
  write_best(a.output, best, s, r);
  if (history) {
    history->write(buffer);
    history->commit();
  }
  if (a.summary) {
    nlohmann::ordered_json j;
    j["study"] = s.name;
    j["start"] = design(r.start);
    j["best"] = design(r.best);
    j["feasible"] = r.feasible;
    if (!r.feasible) j["infeasible_constraint"] = r.infeasible_constraint;
    j["active_constraints"] = r.active_constraints;
    j["nlopt"] = {{"algorithm", r.algorithm}, {"stop_reason", r.stop_reason}, {"evaluations", r.evaluations},
                  {"solves_with_finite_differences", r.solves}};
    auto transients = nlohmann::ordered_json::array();
    for (const auto& t : r.transients)
      transients.push_back({{"check", t.name}, {"step", t.step}, {"tau1_s", t.tau1}, {"time_s", t.event.time},
                            {"power_W", response(t.event.power)}, {"thrust_N", response(t.event.thrust)}});
    j["check_transients"] = transients;
    j["wall_time_s"] = wall;
    summary->write(j.dump(2) + "\n");
    summary->commit();
  }
  return 0;
}

}  // namespace

Command add_optimize(CLI::App& root) {
  CLI::App* app = root.add_subcommand("optimize", "Optimise chord, twist, pitch and TSR with NLopt under thrust, cavitation and shape limits");
  auto args = std::make_shared<OptimizeArgs>();
  app->add_option("study", args->study, "Study file (JSON, schema_version 1)")->required();
  app->add_option("-o,--output", args->output, "The best blade, a blade file (default best.json); its polars go to <stem>_airfoils/");
  app->add_option("--history", args->history, "Every evaluation: evaluation,objective,max_violation,<variables> (CSV)");
  app->add_option("--summary", args->summary, "Summary JSON: start and best designs, active constraints, NLopt's stop, transients");
  app->add_option("--threads", args->threads, "Threads for the finite differences (default: all cores); results are the same for any count")
      ->check(CLI::Range(0, 1024));
  app->add_flag("--progress", args->progress, "Progress on stderr (shown on a terminal anyway after 2 s)");
  app->footer(
      "Variables are scaled to [0, 1] within their bounds; chord and twist are PCHIP between control points in r/R, at\n"
      "the blade's stations. Gradient-based algorithms (LD_*) get central differences (step 1e-4 of each bound's\n"
      "width) computed in parallel. Each design is evaluated as the blade it writes (the start's airfoils; a 3-D\n"
      "correction and the 360-degree extension follow its chord); best.json keeps twist without the pitch (summary\n"
      "best.pitch_deg is what curve --pitch takes).");
  return {app, [args] { return run(*args); }};
}

}  // namespace hydrobem::cli
