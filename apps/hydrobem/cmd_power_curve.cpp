// hydrobem power-curve: the control law's operating point at each current speed, and the annual energy
// over a resource (model.md §4).
#include <array>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "hydrobem/control/power_curve.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/inflow/current.hpp"
#include "hydrobem/inflow/resource.hpp"
#include "hydrobem/inflow/tide.hpp"
#include "hydrobem/io/constituent_file.hpp"
#include "hydrobem/io/control_settings.hpp"
#include "hydrobem/io/output.hpp"
#include "hydrobem/io/resource_file.hpp"
#include "hydrobem/io/text.hpp"
#include "table_output.hpp"

namespace hydrobem::cli {

namespace {

struct PowerCurveArgs {
  std::string blade, output = "-", speeds, control = "variable-speed-pitch", tsr_design = "auto", reference = "hub";
  double rated_power = 0.0, efficiency = 1.0, cut_in = 0.0, cut_out = 1e3;
  std::optional<std::string> rpm_range, pitch_range, resource, summary;
  std::optional<double> rpm, ebb_speed_factor;
  ModelFlags model;
  InflowFlags inflow;
  RotorFlags rotor_flags;
  OutputFlags output_flags;
};

// "MIN:MAX" (the order is checked with the other control settings).
std::array<double, 2> range(const std::string& text, const std::string& option) {
  const auto parts = io::tokens(text, ":");
  const auto lo = parts.size() == 2 ? io::parse_number(parts[0]) : std::nullopt;
  const auto hi = parts.size() == 2 ? io::parse_number(parts[1]) : std::nullopt;
  if (!lo || !hi) bad(option, "expected MIN:MAX with MIN <= MAX (got '" + text + "')");
  return {*lo, *hi};
}

const io::ControlNames option_names = {"--control", "--rated-power", "--efficiency", "--cut-in", "--cut-out",
                                       "--rpm-range", "--rpm", "--pitch-range", "--tsr-design"};


// The columns of a row, in CSV order; the first 9 are always finite. Against the power-weighted speed, the
// first is U_PWA and the hub's speed comes last.
std::vector<Column> columns(bool pwa) {
  std::vector<Column> c{{pwa ? "u_pwa_mps" : "speed_mps", 4}, {"rpm", 5}, {"tsr", 4}, {"pitch_deg", 4}, {"power_W", 5}, {"thrust_N", 5},
                        {"torque_Nm", 5}, {"cp", 4}, {"ct", 4}, {"min_cavitation_margin", 4}, {"region", 0},
                        {"limits_held", 0}, {"shaft_power_W", 5}, {"converged", 0}};
  if (pwa) c.push_back({"hub_speed_mps", 4});
  return c;
}

int run(const PowerCurveArgs& a) {
  const bool pwa = a.reference == "pwa";
  const TableWriter writer(columns(pwa), a.output_flags, a.output);
  const auto speeds = parse_list(a.speeds, "--speeds");
  for (double u : speeds) require_range(u, "--speeds", 0.0, 1e3);
  io::ControlInput in;
  in.law = a.control;
  in.rated_power_W = a.rated_power;
  in.efficiency = a.efficiency;
  in.cut_in_mps = a.cut_in;
  in.cut_out_mps = a.cut_out;
  if (a.rpm_range) in.rpm_range = range(*a.rpm_range, "--rpm-range");
  if (a.pitch_range) in.pitch_range_deg = range(*a.pitch_range, "--pitch-range");
  in.rpm = a.rpm;
  if (a.tsr_design != "auto") {
    const auto x = io::parse_number(a.tsr_design);
    if (!x) bad("--tsr-design", "expected a number in (0, 100) or auto (got '" + a.tsr_design + "')");
    in.tsr_design = *x;
  }
  Problems problems;
  const ControlSettings s = io::control_settings(in, option_names, problems);
  problems.throw_if_any("command line");
  const double rpm = 2.0 * pi / 60.0;
  std::optional<Resource> resource;
  std::optional<io::TideSpec> tide_spec;
  if (a.resource) tide_spec = io::parse_tide_spec(*a.resource, "--resource");
  if (a.resource && !tide_spec) resource = io::parse_resource_spec(*a.resource, "--resource");
  if (a.ebb_speed_factor && !tide_spec) bad("--ebb-speed-factor", "applies to --resource tide:FILE only");
  if (a.ebb_speed_factor) require_range(*a.ebb_speed_factor, "--ebb-speed-factor", 1e-3, 10.0);
  // A tide: a year's record at its step, flood and ebb about the principal axis (model.md §11).
  std::optional<TideRecord> tide;
  if (tide_spec) {
    const TidalCurrent c = io::read_constituents(tide_spec->file);
    tide = tide_record(c, hours_per_year * 3600.0, tide_spec->step, principal_axis(c));
  }
  const LoadedRotor lr = a.rotor_flags.load(a.blade, a.model, a.inflow, *std::max_element(speeds.begin(), speeds.end()));
  const BemOptions& options = lr.options;
  const Environment env = a.inflow.environment(lr.file);
  const Rotor& rotor = lr.rotor;

  // The power-weighted speed over the disc (IEC TS 62600-200, model.md §11) per unit hub speed. Against it
  // (--reference pwa) the listed speeds and the cut speeds are U_PWA: the rotor runs at U_PWA over the ratio.
  const double ratio = power_weighted_ratio(env.profile, env.site, rotor.disc_radius());
  if (pwa && !(ratio > 0.0)) bad("--reference", "pwa needs a current over the disc: the profile gives none");
  std::vector<double> hub_speeds = speeds;
  ControlSettings settings = s;
  if (pwa) {
    for (double& u : hub_speeds) u /= ratio;
    settings.cut_in /= ratio, settings.cut_out /= ratio;
  }
  const PowerCurve pc = power_curve(rotor, env, hub_speeds, settings, options);
  const auto& points = pc.points;
  const double axis = pwa ? ratio : 1.0;  // the table's speed per hub speed
  PowerCurveSamples samples = pc.samples();
  for (double& u : samples.speed) u *= axis;
  samples.cut_in *= axis, samples.cut_out *= axis;

  std::string text = writer.header();
  int not_held = 0, unconverged = 0;
  for (const auto& p : points) {
    const double cells[] = {axis * p.speed, p.omega / rpm, p.rotor.tsr, p.pitch / deg, p.power, p.rotor.thrust, p.rotor.torque,
                            p.rotor.cp, p.rotor.ct, p.rotor.min_cavitation_margin, double(static_cast<int>(p.region)),
                            double(p.limits_held), p.rotor.power, double(p.rotor.converged()), p.speed};
    for (std::size_t c = 0; c < 9; ++c)
      if (!std::isfinite(cells[c])) throw std::runtime_error("internal error: non-finite power-curve value at " + std::to_string(p.speed) + " m/s");
    writer.append_row(text, std::span<const double>(cells, writer.size()));
    not_held += p.limits_held ? 0 : 1;
    unconverged += p.rotor.converged() ? 0 : 1;
  }
  std::optional<EnergySummary> energy;
  if (resource) energy = annual_energy(samples, *resource, s.rated_power);
  // Each direction's record as a histogram of equal shares (so the energy is the record's own time average),
  // its share of the year applied after.
  EnergySummary flood, ebb;
  double flood_share = 0.0, ebb_share = 0.0;
  if (tide) {
    const auto energy_of = [&](const std::vector<double>& speeds, double factor) {
      if (speeds.empty()) return EnergySummary{};
      Resource h;
      h.kind = Resource::Kind::histogram;
      for (double u : speeds) h.speed.push_back(axis * factor * u);  // the record is the hub's
      h.probability.assign(speeds.size(), 1.0 / static_cast<double>(speeds.size()));
      return annual_energy(samples, h, s.rated_power);
    };
    flood = energy_of(tide->flood, 1.0);
    ebb = energy_of(tide->ebb, a.ebb_speed_factor.value_or(1.0));
    const double n = static_cast<double>(tide->samples());
    flood_share = static_cast<double>(tide->flood.size()) / n, ebb_share = static_cast<double>(tide->ebb.size()) / n;
    EnergySummary e;
    e.annual_energy_Wh = flood_share * flood.annual_energy_Wh + ebb_share * ebb.annual_energy_Wh;
    e.mean_power_W = flood_share * flood.mean_power_W + ebb_share * ebb.mean_power_W;
    e.capacity_factor = s.rated_power > 0.0 ? e.mean_power_W / s.rated_power : 0.0;
    e.hours_at_rated = flood_share * flood.hours_at_rated + ebb_share * ebb.hours_at_rated;
    e.probability_outside = flood_share * flood.probability_outside + ebb_share * ebb.probability_outside;
    energy = e;
  }
  std::optional<io::OutputFile> summary;
  std::string summary_text;
  if (energy) {
    nlohmann::ordered_json j = {{"annual_energy_MWh", energy->annual_energy_Wh / 1e6},
                                {"mean_power_W", energy->mean_power_W},
                                {"capacity_factor", energy->capacity_factor},
                                {"hours_at_rated", energy->hours_at_rated},
                                {"rated_power_W", s.rated_power},
                                {"tsr_design", pc.settings.tsr_design},
                                {"resource", *a.resource},
                                {"reference", a.reference},
                                {"u_pwa_over_hub", ratio},
                                {"probability_outside_speeds", energy->probability_outside}};
    if (s.law == ControlLaw::variable_speed_pitch) j["rated_rpm"] = pc.omega_rated / rpm;
    if (tide) {
      // Each direction's power-weighted speed: the cube-root of the record's mean U_PWA³, the speed whose
      // kinetic power flux through the disc is the direction's mean.
      const auto power_weighted = [&](const std::vector<double>& speeds, double factor) {
        double cubes = 0.0;
        for (double u : speeds) cubes += std::pow(ratio * factor * u, 3);
        return speeds.empty() ? 0.0 : std::cbrt(cubes / static_cast<double>(speeds.size()));
      };
      j["flood_u_pwa_mps"] = power_weighted(tide->flood, 1.0);
      j["ebb_u_pwa_mps"] = power_weighted(tide->ebb, a.ebb_speed_factor.value_or(1.0));
      j["flood_energy_MWh"] = flood_share * flood.annual_energy_Wh / 1e6;
      j["ebb_energy_MWh"] = ebb_share * ebb.annual_energy_Wh / 1e6;
      j["flood_share"] = flood_share;
      j["ebb_share"] = ebb_share;
      j["ebb_speed_factor"] = a.ebb_speed_factor.value_or(1.0);
      j["record_samples"] = tide->samples();
    }
    summary_text = j.dump(2) + "\n";
    if (a.summary) summary.emplace(*a.summary, "--summary");
  }
  io::OutputFile out(a.output, "-o");
  out.write(text);
  if (summary) summary->write(summary_text);
  out.commit();
  if (summary) summary->commit();
  if (energy && !a.summary) {
    char split[160] = "";
    if (tide)
      std::snprintf(split, sizeof split, " (flood %.6g MWh in %.2f %% of the time, ebb %.6g MWh)", flood_share * flood.annual_energy_Wh / 1e6,
                    100.0 * flood_share, ebb_share * ebb.annual_energy_Wh / 1e6);
    std::fprintf(stderr,
                 "hydrobem power-curve: annual energy %.6g MWh%s, mean power %.6g W, capacity factor %.4f, %.1f h/yr at rated\n",
                 energy->annual_energy_Wh / 1e6, split, energy->mean_power_W, energy->capacity_factor, energy->hours_at_rated);
  }
  if (energy && energy->probability_outside > 1e-3)
    std::fprintf(stderr, "hydrobem power-curve: %.2f %% of the resource lies outside --speeds and counts as zero power\n",
                 100.0 * energy->probability_outside);
  if (not_held > 0)
    std::fprintf(stderr, "hydrobem power-curve: rated power cannot be held within the limits at %d speeds (limits_held = 0)\n", not_held);
  if (unconverged > 0) std::fprintf(stderr, "hydrobem power-curve: %d speeds have unconverged elements\n", unconverged);
  return 0;
}

}  // namespace

Command add_power_curve(CLI::App& root) {
  auto args = std::make_shared<PowerCurveArgs>();
  CLI::App* app = root.add_subcommand("power-curve", "Power curve under a control law, and annual energy over a resource");
  app->add_option("blade", args->blade, "Blade file (JSON)")->required();
  app->add_option("--speeds", args->speeds, "Current speed LIST (m/s)")->required();
  app->add_option("--rated-power", args->rated_power, "Rated electrical power (W)")->required();
  app->add_option("--control", args->control, "Control law")
      ->check(CLI::IsMember({"variable-speed-pitch", "variable-speed-stall", "fixed-speed"}))
      ->default_str("variable-speed-pitch");
  app->add_option("--rpm-range", args->rpm_range, "Rotor speed limits MIN:MAX (rpm); MAX is the rated speed");
  app->add_option("--rpm", args->rpm, "Rotor speed of fixed-speed control (rpm)");
  app->add_option("--tsr-design", args->tsr_design, "Tip-speed ratio tracked below rated, or auto (maximum Cp)")->default_str("auto");
  app->add_option("--pitch-range", args->pitch_range,
                  "Pitch MIN:MAX (deg): MIN below rated, MAX the feathering limit (default 0:45 for variable-speed-pitch, else 0:0)");
  app->add_option("--efficiency", args->efficiency, "Electrical efficiency (power_W = efficiency x shaft power)")->default_str("1");
  app->add_option("--cut-in", args->cut_in, "Cut-in speed (m/s)")->default_str("0");
  app->add_option("--cut-out", args->cut_out, "Cut-out speed (m/s)")->default_str("1000");
  app->add_option("--resource", args->resource,
                  "weibull:K,C | rayleigh:MEAN | FILE.csv (speed_mps,probability or speed_mps,hours) | tide:CONSTITUENTS.csv[,step=S]");
  app->add_option("--ebb-speed-factor", args->ebb_speed_factor,
                  "With a tide: the ebb's hub speed over the record's (a site whose ebb profile differs; default 1)");
  app->add_option("--summary", args->summary, "Energy summary JSON (default: a line on stderr)");
  app->add_option("--reference", args->reference,
                  "The curve's speed: hub, or pwa (IEC TS 62600-200's power-weighted speed over the disc for the profile; "
                  "--speeds, --cut-in, --cut-out and a Weibull or histogram resource then are U_PWA)")
      ->check(CLI::IsMember({"hub", "pwa"}))
      ->default_str("hub");
  args->model.add_to(*app);
  args->inflow.add_to(*app);
  args->rotor_flags.add_to(*app);
  app->add_option("-o,--output", args->output, "Output file (default: standard output)");
  args->output_flags.add_to(*app);
  app->footer(
      "region: 1 below cut-in, 2 below rated, 3 rated power held, 4 above cut-out (parked).\n"
      "tide:FILE: a year (8766 h) of the constituents' current at step S (600 s), flood and ebb about the principal axis;\n"
      "the energy is the record's time average of the curve's power, per direction (the rotor yaws to the ebb).");
  return {app, [args] { return run(*args); }};
}

}  // namespace hydrobem::cli
