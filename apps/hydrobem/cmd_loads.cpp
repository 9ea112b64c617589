// hydrobem loads: the element states of one operating point at one blade position (model.md §3, §5, §6).
#include <algorithm>
#include <cmath>
#include <memory>

#include "cli_common.hpp"
#include "hydrobem/bem/cavitation.hpp"
#include "hydrobem/bem/off_axis.hpp"
#include "hydrobem/bem/solve.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/io/output.hpp"
#include "table_output.hpp"

namespace hydrobem::cli {

namespace {

struct LoadsArgs {
  std::string blade, output = "-";
  double speed = 2.0, tsr = 0.0, pitch = 0.0, yaw = 0.0, azimuth = 0.0;
  std::optional<double> tilt;
  ModelFlags model;
  InflowFlags inflow;
  RotorFlags rotor_flags;
  OutputFlags output_flags;
  bool strict = false;
};

// Cells left empty at an unloaded element: a, ap, phi_deg, alpha_deg, cl, cd, re, inflow_speed_mps,
// sigma, cp_min, cavitation_margin.
constexpr std::size_t induction_derived[] = {1, 2, 3, 4, 5, 6, 7, 11, 13, 14, 15};

// The columns of a row, in CSV order.
std::vector<Column> columns() {
  return {{"r_m", 5}, {"a", 4}, {"ap", 4}, {"phi_deg", 4}, {"alpha_deg", 4}, {"cl", 4}, {"cd", 4}, {"re", 4},
          {"F", 4}, {"normal_force_Npm", 5}, {"tangential_force_Npm", 5}, {"inflow_speed_mps", 4},
          {"converged", 0}, {"sigma", 4}, {"cp_min", 4}, {"cavitation_margin", 4}};
}

int run(const LoadsArgs& a) {
  const TableWriter writer(columns(), a.output_flags, a.output);
  require_range(a.speed, "--speed", 1e-6, 1e3);
  require_range(a.tsr, "--tsr", 0.0, 1e3);
  require_range(a.pitch, "--pitch", -180.0, 180.0);
  require_range(a.yaw, "--yaw", -89.0, 89.0);
  require_range(a.azimuth, "--azimuth", -360.0, 360.0);
  const LoadedRotor lr = a.rotor_flags.load(a.blade, a.model, a.inflow, a.speed);
  const BemOptions& options = lr.options;
  const double tilt = a.tilt.value_or(lr.file.blade.tilt / deg);
  require_range(tilt, "--tilt", -89.0, 89.0);
  const Environment env = a.inflow.environment(lr.file);
  const Rotor& rotor = lr.rotor;
  const OperatingPoint op{a.speed, a.tsr * a.speed / rotor.disc_radius(), a.pitch * deg, a.yaw * deg, tilt * deg};
  const double psi = a.azimuth * deg;
  // One blade position; in axial uniform flow every position gives these element states (§3 = §6).
  const auto states = solve_elements_at(rotor, env, op, options, psi);
  const FlowAxes axes = flow_axes(op.yaw, op.tilt);

  std::string text = writer.header();
  int unconverged = 0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const ElementState& s = states[i];
    // Cavitation at this position's depth (model.md §5); empty where unavailable.
    double sigma = std::nan(""), cp_min = std::nan("");
    if (env.site.hub_depth && s.inflow_speed > 0.0)
      sigma = cavitation_number(env.fluid, *env.site.hub_depth - element_frame(rotor.elements[i].r, psi, rotor.precone, axes).height,
                                s.inflow_speed);
    if (rotor.elements[i].polar.has_cp_min()) cp_min = rotor.elements[i].polar.lookup(s.alpha, s.re).cp_min;
    double cells[] = {rotor.elements[i].r, s.a, s.ap, s.phi / deg, s.alpha / deg, s.cl, s.cd, s.re, s.F,
                      s.normal_force, s.tangential_force, s.inflow_speed, double(s.converged()),
                      sigma, cp_min, cavitation_margin(sigma, cp_min, options.cavitation_safety_factor)};
    for (std::size_t c = 0; c < 12; ++c)
      if (!std::isfinite(cells[c])) throw std::runtime_error("internal error: non-finite element state at element " + std::to_string(i));
    // F = 0 (model.md §3): no load by definition, and its induction-free state means nothing: left empty.
    if (s.status == ElementStatus::unloaded)
      for (std::size_t c : induction_derived) cells[c] = std::nan("");
    writer.append_row(text, cells);
    unconverged += s.converged() ? 0 : 1;
  }
  io::OutputFile out(a.output, "-o");
  out.write(text);
  out.commit();
  if (a.inflow.cavitation_sf && (!env.site.hub_depth || !std::all_of(rotor.elements.begin(), rotor.elements.end(),
                                                                     [](const Element& e) { return e.polar.has_cp_min(); })))
    std::fprintf(stderr, "hydrobem loads: cavitation margin unavailable: %s\n", cavitation_unavailable_reason(lr, env).c_str());
  if (unconverged > 0) {
    std::fprintf(stderr, "hydrobem loads: %d of %zu elements did not converge (converged = 0)\n", unconverged, states.size());
    if (a.strict) return 3;
  }
  return 0;
}

}  // namespace

Command add_loads(CLI::App& root) {
  auto args = std::make_shared<LoadsArgs>();
  CLI::App* app = root.add_subcommand("loads", "Element states, loads and cavitation along the blade at one operating point");
  app->add_option("blade", args->blade, "Blade file (JSON)")->required();
  app->add_option("--speed", args->speed, "Current speed at the hub (m/s), as curve's default")->default_str("2.0");
  app->add_option("--tsr", args->tsr, "Tip-speed ratio")->required();
  app->add_option("--pitch", args->pitch, "Blade pitch (deg, toward feather > 0)")->default_str("0");
  app->add_option("--yaw", args->yaw, "Yaw (deg)")->default_str("0");
  app->add_option("--tilt", args->tilt, "Tilt (deg), default the blade file's tilt_deg");
  app->add_option("--azimuth", args->azimuth, "Blade position (deg, 0 = blade up, increasing with rotation)")->default_str("0");
  args->model.add_to(*app);
  args->inflow.add_to(*app);
  args->rotor_flags.add_to(*app);
  app->add_flag("--strict", args->strict, "Exit with code 3 when any element did not converge");
  app->add_option("-o,--output", args->output, "Output file (default: standard output)");
  args->output_flags.add_to(*app);
  app->footer("An element with F = 0 (at the tip or hub with that loss on) carries no load: its induction-derived\n"
              "cells (a, ap, phi_deg, alpha_deg, cl, cd, re, inflow_speed_mps, sigma, cp_min, cavitation_margin) are empty.");
  return {app, [args] { return run(*args); }};
}

}  // namespace hydrobem::cli
