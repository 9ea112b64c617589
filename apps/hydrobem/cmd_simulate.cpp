// hydrobem simulate: the unsteady BEM with Øye's dynamic wake on a body-fixed disc mesh (model.md §7),
// time series streamed as CSV, a JSON summary of statistics and step responses.
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "cli_common.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/output.hpp"
#include "hydrobem/io/simulation_case.hpp"
#include "hydrobem/moored/equilibrium.hpp"
#include "hydrobem/moored/run.hpp"
#include "hydrobem/unsteady/run.hpp"
#include "hydrobem/unsteady/wave_sampling.hpp"

namespace hydrobem::cli {

namespace {

struct SimulateArgs {
  std::string case_file, output = "-";
  std::optional<std::string> summary;
  int threads = 0;
  bool progress = false;
};

// The rotor's channels, then the body's and the lines' (a moored case, model.md §10).
std::string header(const std::vector<std::string>& extra) {
  std::string h;
  for (std::size_t c = 0; c < channel_count; ++c) h += std::string(c ? "," : "") + channel_info(c).name;
  for (const std::string& e : extra) h += "," + e;
  return h + "\n";
}

// The channels whose NaN is a legitimate "unavailable" (model.md §7 item 7; polars without cp_min; the
// coefficients in slack water, where there is no reference speed).
bool may_be_unavailable(std::size_t k, const Outputs& o) {
  const auto c = static_cast<Channel>(k);
  return c == Channel::gyro_tilt || c == Channel::gyro_yaw || c == Channel::min_cavitation_margin ||
         ((c == Channel::cp || c == Channel::ct) && o[Channel::current_speed] == 0.0);
}

// NaN (unavailable or never settled) becomes null.
nlohmann::ordered_json number(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); }

// Values in SI divided by `unit` (the SI size of the reported unit), as the series' columns.
nlohmann::ordered_json response(const Response& r, double unit) {
  return {{"steady", number(r.target / unit)},
          {"before", number(r.before / unit)},
          {"value_after", number(r.value_after / unit)},
          {"settling_time_5pct_s", number(r.settle_5)},
          {"settling_time_1pct_s", number(r.settle_1)},
          {"peak_overshoot", number(r.overshoot / unit)},
          {"peak_overshoot_fraction_of_change", number(r.overshoot_fraction)}};
}

constexpr double rpm = 2.0 * pi / 60.0;  // rad/s per rev/min, the case file's conversion

// Schedule names as the case file spells them, with the SI size of their unit.
std::pair<std::string, double> schedule_key(const std::string& name) {
  if (name == "rotor_speed") return {"rotor_speed_rpm", rpm};
  if (name == "current_speed") return {"current_speed_mps", 1.0};
  return {name + "_deg", deg};
}

nlohmann::ordered_json event(const EventSummary& e, bool free_rotor) {
  nlohmann::ordered_json j;
  j["time_s"] = e.time;
  nlohmann::ordered_json changes = nlohmann::ordered_json::object();
  for (const auto& c : e.changes) {
    const auto [key, unit] = schedule_key(c.schedule);
    changes[key] = {{"before", c.before / unit}, {"after", c.after / unit}};
  }
  if (!e.changes.empty()) j["changes"] = changes;
  j["steady_rpm"] = number(e.steady_omega / rpm);
  j["steady_converged"] = e.steady_converged;
  j["power_W"] = response(e.power, 1.0);
  j["thrust_N"] = response(e.thrust, 1.0);
  if (free_rotor) j["rpm"] = response(e.rpm, rpm);
  return j;
}

std::string summary_json(const SimulationCase& c, const SimulationSummary& s, const std::vector<std::string>& extra_names = {},
                         const std::vector<ChannelStats>& extra = {}) {
  nlohmann::ordered_json j;
  j["steps"] = s.steps;
  j["step_s"] = c.time.step;
  j["duration_s"] = static_cast<double>(s.steps) * c.time.step;
  j["window_s"] = {s.window_t0, s.window_t1};
  nlohmann::ordered_json ch = nlohmann::ordered_json::object();
  for (std::size_t k = 1; k < channel_count; ++k) {  // every channel but time
    const ChannelStats& st = s.channels[k];
    ch[channel_info(k).name] = {{"mean", number(st.mean)}, {"std", number(st.std)}, {"min", number(st.min)},
                                {"max", number(st.max)}};
  }
  for (std::size_t k = 0; k < extra.size(); ++k)
    ch[extra_names[k]] = {{"mean", number(extra[k].mean)}, {"std", number(extra[k].std)}, {"min", number(extra[k].min)},
                          {"max", number(extra[k].max)}};
  j["channels"] = ch;
  if (s.has_start_up) j["start_up"] = event(s.start_up, c.rotor_dof.has_value());
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const auto& e : s.events) events.push_back(event(e, c.rotor_dof.has_value()));
  j["events"] = events;
  j["unconverged_node_solves"] = s.unconverged_solves;
  j["wall_time_s"] = s.wall_time_s;
  j["steps_per_second"] = s.wall_time_s > 0.0 ? static_cast<double>(s.steps) / s.wall_time_s : 0.0;
  return j.dump(2) + "\n";
}

// The run's work on stderr before it starts, when it could pass a minute: ~150 ns a node-step and ~0.5 ns a
// wave component at each sampled point (RM1 on one thread of the development machine; an order of magnitude).
void estimate_work(const SimulationCase& c) {
  const double nodes = static_cast<double>(c.rotor.elements.size()) * c.azimuths, steps = static_cast<double>(step_count(c.time));
  const double components = c.waves ? static_cast<double>(case_wave_field(c).components.size()) : 0.0;
  const double points = c.waves && c.waves->sampling == WaveSampling::hub ? 1.0 : nodes;
  const double seconds = steps * (nodes * 150e-9 + points * components * 0.5e-9);
  if (seconds < 60.0) return;
  const std::string waves = components > 0.0 ? " with " + message_number(components) + " wave components" : "";
  std::fprintf(stderr, "hydrobem simulate: %s steps of %s nodes%s: about %s on one thread, less on more\n",
               message_number(steps).c_str(), message_number(nodes).c_str(), waves.c_str(), duration_text(seconds).c_str());
}

int run_case(const SimulateArgs& a);

// A physics limit met during the run names the case file and the key to change (exit code 2); the
// outputs are discarded as for any failure.
int run(const SimulateArgs& a) {
  try {
    return run_case(a);
  } catch (const ModelLimit& e) {
    throw InputError(a.case_file, e.where(), e.what());
  }
}

// The moored body's start (model.md §10): as given, or the equilibrium in the current of t = 0.
std::pair<Eigen::Vector3d, Eigen::Quaterniond> start_pose(const MooredCase& mc) {
  if (!mc.body) return {Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()};
  const BodyStart& b = mc.body->start;
  if (b.from == InitialPose::given) return {b.position, b.attitude};
  const Equilibrium e = moored_equilibrium(mc, mc.sim.current_speed.at(0.0), case_speed_rule(mc), b.position, b.attitude);
  if (!e.converged) throw ModelLimit("/body/initial/from", "the equilibrium at the current of t = 0 was not found (" + e.note +
                                                               "): start from \"given\" or from a pose nearer it");
  return {e.position, e.attitude};
}

int run_case(const SimulateArgs& a) {
  const MooredCase mc = io::read_case(a.case_file);  // every problem before any step
  const SimulationCase& c = mc.sim;
  const bool moored = mc.body || mc.mooring;
  if (c.waves)  // a record too short for its components to hold its sea state (model.md §8)
    if (const std::string note = record_note(case_wave_field(c), c.time.duration); !note.empty())
      std::fprintf(stderr, "hydrobem simulate: warning: %s\n", note.c_str());
  estimate_work(c);
  // Slack water (issue 19): valid, but the wake's advection time τ1 is floored at a hub speed of 1e-3 m/s
  // (model.md §7 item 5), about 10^3 s, so the induced velocities hardly change while the current is still.
  for (std::size_t k = 0; k < c.current_speed.value.size(); ++k)
    if (c.current_speed.value[k] == 0.0) {
      std::fprintf(stderr, "hydrobem simulate: warning: slack water from t = %s s: the wake's time constant is floored at a hub speed of "
                           "1e-3 m/s (about %s s here), so the induced velocities stay near their values before; cp and ct are empty there\n",
                   message_number(c.current_speed.time.empty() ? 0.0 : c.current_speed.time[k]).c_str(),
                   message_number(1.1 * c.rotor.tip_radius / 1e-3).c_str());
      break;
    }
  set_threads(a.threads);
  const auto [position, attitude] = start_pose(mc);
  io::OutputFile series(a.output, "-o");
  std::optional<io::OutputFile> summary;
  if (a.summary) summary.emplace(*a.summary, "--summary");
  const std::vector<std::string> extra_names = moored ? moored_channel_names(mc) : std::vector<std::string>{};
  std::string buffer = header(extra_names);
  Progress progress("simulate", static_cast<std::size_t>(step_count(c.time)), a.progress);
  const auto write_row = [&](const Outputs& o, const std::vector<double>& extra) {
    for (std::size_t k = 0; k < channel_count; ++k) {
      // Empty cells mean "unavailable" (no cp_min, no rotor inertia); any other non-finite value is a
      // failed run, never a silently empty power or rpm cell (as curve, loads and power-curve).
      if (!std::isfinite(o.value[k]) && !(std::isnan(o.value[k]) && may_be_unavailable(k, o)))
        throw std::runtime_error(std::string("internal error: non-finite ") + channel_info(k).name + " at t = " +
                                 message_number(o[Channel::time]) + " s");
      if (k) buffer += ',';
      append_cell(buffer, o.value[k] / channel_info(k).unit);
    }
    for (std::size_t k = 0; k < extra.size(); ++k) {
      if (!std::isfinite(extra[k]))
        throw std::runtime_error("internal error: non-finite " + extra_names[k] + " at t = " + message_number(o[Channel::time]) + " s");
      buffer += ',';
      append_cell(buffer, extra[k]);
    }
    buffer += '\n';
    if (buffer.size() > (1u << 16)) {  // stream: memory stays flat in the run's length
      series.write(buffer);
      buffer.clear();
    }
  };
  const auto on_progress = [&](long done, long) { progress.update(static_cast<std::size_t>(done)); };
  SimulationSummary s;
  std::vector<ChannelStats> extra_stats;
  if (moored) {
    MooredHooks hooks;
    hooks.row = write_row;
    hooks.progress = on_progress;
    MooredSummary ms = simulate_moored(mc, position, attitude, hooks);
    s = std::move(ms.rotor);
    extra_stats = std::move(ms.extra);
  } else {
    RunHooks hooks;
    hooks.row = [&](const Outputs& o) { write_row(o, {}); };
    hooks.progress = on_progress;
    s = simulate(c, hooks);
  }
  progress.finish();
  series.write(buffer);
  if (s.unconverged_solves > 0)
    std::fprintf(stderr, "hydrobem simulate: warning: %ld node solves did not converge (their nodes kept their last W)\n",
                 s.unconverged_solves);
  if (summary) summary->write(summary_json(c, s, extra_names, extra_stats));
  series.commit();
  if (summary) summary->commit();
  return 0;
}

}  // namespace

Command add_simulate(CLI::App& root) {
  CLI::App* app = root.add_subcommand("simulate", "Unsteady BEM with Øye's dynamic wake: time series of power, loads and induction");
  auto args = std::make_shared<SimulateArgs>();
  app->add_option("case", args->case_file, "Case file (JSON, schema_version 1)")->required();
  app->add_option("-o,--output", args->output, "Time series CSV (default: standard output)");
  app->add_option("--summary", args->summary, "Summary JSON: channel statistics over the window, step responses");
  app->add_option("--threads", args->threads, "Threads (default: all cores); outputs are the same for any count")
      ->check(CLI::Range(0, 1024));
  app->add_flag("--progress", args->progress, "Progress on stderr (shown on a terminal anyway after 2 s)");
  app->footer(
      "Model (model.md §7): induced velocities on a mesh of the rotor's analysis elements x mesh.azimuths nodes fixed to\n"
      "the turbine, driven by the blade-element/momentum balance (item 4) through Øye's filter (item 5); blade elements\n"
      "read them by linear interpolation in azimuth, with the skewed-wake factor (item 6). Rows every time.output_every\n"
      "steps; SI units, angles in degrees; empty cells are unavailable values (no cp_min, no rotor inertia).");
  return {app, [args] { return run(*args); }};
}

}  // namespace hydrobem::cli
