// hydrobem equilibrium: the moored turbine's pose in a steady current, speed by speed (model.md §10): where it
// flies, the line tensions and the power it makes there. Speeds are solved in parallel in chunks and written in
// order from the case's start pose each, so the output is the same for any thread count.
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/output.hpp"
#include "hydrobem/io/simulation_case.hpp"
#include "hydrobem/moored/equilibrium.hpp"
#include "table_output.hpp"

namespace hydrobem::cli {

namespace {

struct EquilibriumArgs {
  std::string case_file, output = "-", speeds;
  std::optional<double> rpm, tsr;
  OutputFlags output_flags;
  int threads = 0;
  bool strict = false, progress = false;
};

std::vector<Column> columns(const MooredCase& mc) {
  std::vector<Column> c{{"speed_mps", 6}, {"x_m", 6}, {"y_m", 6}, {"z_m", 6}, {"roll_deg", 5}, {"pitch_deg", 5}, {"yaw_deg", 5}};
  if (mc.mooring)
    for (const MooringLine& l : mc.mooring->lines) {
      c.emplace_back("line_" + l.props.name + "_fairlead_tension_N", 6);
      c.emplace_back("line_" + l.props.name + "_anchor_tension_N", 6);
      c.emplace_back("line_" + l.props.name + "_laid_m", 5);
    }
  for (const auto& [name, digits] : std::initializer_list<std::pair<const char*, int>>{
           {"inflow_yaw_deg", 5}, {"inflow_tilt_deg", 5}, {"hub_speed_mps", 6}, {"rpm", 6}, {"power_W", 6}, {"thrust_N", 6},
           {"cp", 5}, {"ct", 5}, {"converged", 0}, {"force_residual_N", 3}, {"moment_residual_Nm", 3}})
    c.emplace_back(name, digits);
  return c;
}

std::vector<double> cells(const MooredCase& mc, double speed, const Equilibrium& e) {
  const Eigen::Vector3d rpy = roll_pitch_yaw(e.attitude) / deg;
  std::vector<double> v{speed, e.position.x(), e.position.y(), e.position.z(), rpy.x(), rpy.y(), rpy.z()};
  const std::size_t lines = mc.mooring ? mc.mooring->lines.size() : 0;
  const auto at = [](const std::vector<double>& x, std::size_t k) { return k < x.size() ? x[k] : std::nan(""); };  // none: not found
  for (std::size_t k = 0; k < lines; ++k) v.insert(v.end(), {at(e.fairlead_tension, k), at(e.anchor_tension, k), at(e.laid, k)});
  const bool loaded = e.hub_speed > 0.0;  // slack water: no coefficients
  v.insert(v.end(), {e.inflow_yaw / deg, e.inflow_tilt / deg, e.hub_speed, e.omega * 60.0 / (2.0 * pi), e.rotor.power, e.rotor.thrust,
                     loaded ? e.rotor.cp : std::nan(""), loaded ? e.rotor.ct : std::nan(""), double(e.converged), e.force_residual,
                     e.moment_residual});
  return v;
}

int run(const EquilibriumArgs& a) {
  const MooredCase mc = io::read_case(a.case_file);
  if (!mc.body) throw InputError(a.case_file, "/body", "is required: the equilibrium is the free body's pose (model.md §10)");
  std::vector<double> speeds = parse_list(a.speeds, "--speeds");
  for (double u : speeds) require_range(u, "--speeds", 0.0, 20.0);
  if (a.rpm) require_range(*a.rpm, "--rpm", 0.0, 1e5);
  if (a.tsr) require_range(*a.tsr, "--tsr", 0.0, 1e3);
  RotorSpeedRule rule = case_speed_rule(mc);
  if (a.rpm) rule = {RotorSpeedRule::Kind::rpm, *a.rpm * 2.0 * pi / 60.0};
  if (a.tsr) rule = {RotorSpeedRule::Kind::tsr, *a.tsr};
  const TableWriter writer(columns(mc), a.output_flags, a.output);
  set_threads(a.threads);
  io::OutputFile out(a.output, "-o");
  out.write(writer.header());
  Progress progress("equilibrium", speeds.size(), a.progress);
  const std::size_t n = speeds.size(), chunk = 64;
  std::size_t unconverged = 0;
  std::vector<std::string> text(std::min(n, chunk)), why(text.size());
  std::vector<char> ok(text.size());
  std::size_t told = 0;  // notes printed (at most max_reported_problems)
  for (std::size_t start = 0; start < n; start += chunk) {
    const std::size_t m = std::min(chunk, n - start);
    std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic, 1)
    for (std::size_t i = 0; i < m; ++i) try {
        const double u = speeds[start + i];
        const Equilibrium e = moored_equilibrium(mc, u, rule, mc.body->start.position, mc.body->start.attitude);
        const std::vector<double> row = cells(mc, u, e);
        for (std::size_t c = 0; c < 7; ++c)
          if (!std::isfinite(row[c])) throw std::runtime_error("internal error: non-finite pose at speed " + std::to_string(u));
        text[i].clear();
        writer.append_row(text[i], row);
        ok[i] = e.converged;
        why[i] = e.note;
      } catch (...) {
#pragma omp critical
        failure = std::current_exception();
      }
    if (failure) std::rethrow_exception(failure);
    for (std::size_t i = 0; i < m; ++i) {
      out.write(text[i]);
      unconverged += ok[i] ? 0 : 1;
      if (!ok[i] && told++ < max_reported_problems)
        std::fprintf(stderr, "hydrobem equilibrium: %s m/s: %s\n", message_number(speeds[start + i]).c_str(), why[i].c_str());
    }
    progress.update(start + m);
  }
  out.commit();
  progress.finish();
  if (unconverged > 0) {
    std::fprintf(stderr, "hydrobem equilibrium: %zu of %zu speeds did not converge (converged = 0; their residuals say by how much)\n",
                 unconverged, n);
    if (a.strict) return 3;
  }
  return 0;
}

// A physics limit met while solving names the case file and the key to change (exit code 2).
int run_checked(const EquilibriumArgs& a) {
  try {
    return run(a);
  } catch (const ModelLimit& e) {
    throw InputError(a.case_file, e.where(), e.what());
  }
}

}  // namespace

Command add_equilibrium(CLI::App& root) {
  auto args = std::make_shared<EquilibriumArgs>();
  CLI::App* app = root.add_subcommand("equilibrium", "The moored turbine's pose, line tensions and power in a steady current, per speed");
  app->add_option("case", args->case_file, "Case file with a body and mooring block (JSON, schema_version 1)")->required();
  app->add_option("--speed,--speeds", args->speeds, "Current speed LIST (m/s) at the body's starting depth")->required();
  auto* rpm = app->add_option("--rpm", args->rpm, "Rotor speed (rpm), instead of the case's");
  auto* tsr = app->add_option("--tsr", args->tsr, "Tip-speed ratio at the rotor's depth, instead of the case's rotor speed");
  rpm->excludes(tsr);
  args->output_flags.add_to(*app);
  app->add_option("--threads", args->threads, "Worker threads (0: all cores); outputs are the same for any count")->default_str("0");
  app->add_flag("--strict", args->strict, "Exit with code 3 when any speed did not converge");
  app->add_flag("--progress", args->progress, "Show progress on stderr even when it is not a terminal");
  app->add_option("-o,--output", args->output, "Output file (default: standard output)");
  app->footer(
      "Model (model.md §10): Newton on the free pose variables (body.free_dof) until weight, buoyancy, the members' drag,\n"
      "the rotor's steady loads at the pose's inflow yaw and tilt (model.md §6) and the lines (catenary, or lumped-mass at\n"
      "rest) balance, from body.initial's pose at each speed. The rotor turns at the case's rotor_speed_rpm, at --rpm or\n"
      "--tsr, or (a free rotor) where its torque meets the generator's. Columns: SI units, angles in degrees; laid: the\n"
      "length on the seabed; residuals: the largest free force and moment left.");
  return {app, [args] { return run_checked(*args); }};
}

}  // namespace hydrobem::cli
