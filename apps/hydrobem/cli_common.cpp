#include "cli_common.hpp"

#include <cmath>
#include <omp.h>

#include "hydrobem/bem/discretisation.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/file_access.hpp"
#include "hydrobem/io/output.hpp"
#include "hydrobem/io/profile_file.hpp"
#include "hydrobem/io/profile_spec.hpp"
#include "hydrobem/io/text.hpp"
#include "hydrobem/io/value_list.hpp"

namespace hydrobem::cli {

void bad(const std::string& option, const std::string& rule) { throw InputError("command line", option, rule); }

CLI::Validator readable_file(const std::string& what) {
  return CLI::Validator([what](std::string& path) { return io::unreadable(path, what).value_or(""); }, "FILE");
}

std::vector<double> parse_list(const std::string& text, const std::string& option) {
  io::ValueList list = io::parse_value_list(text);
  if (!list.problem.empty()) bad(option, list.problem);
  return std::move(list.values);
}

namespace {

// The group the model switches are listed under in --help, which says where their defaults come from.
const char* const model_group =
    "Model switches (model.md §3; defaults: the blade file's \"model\" block where it has one, else as shown; a flag given overrides it)";

bool is_model_switch(const std::string& name) {
  for (const char* s : {"tip-loss", "hub-loss", "wake-rotation", "drag-in-induction", "high-induction", "reynolds", "skew"})
    if (name == std::string("--") + s || name == std::string("--no-") + s) return true;
  return false;
}

void add_switch(CLI::App& app, const std::string& name, SwitchFlag& s, const std::string& on, const std::string& off) {
  CLI::Option* a = app.add_flag("--" + name, s.on, on);
  CLI::Option* b = app.add_flag("--no-" + name, s.off, off);
  a->excludes(b);
  b->excludes(a);
}

}  // namespace

void ModelFlags::add_to(CLI::App& app) {
  add_switch(app, "tip-loss", tip_loss, "Prandtl's tip loss on (default, unless the blade file's model says otherwise)",
             "Switch off Prandtl's tip loss");
  add_switch(app, "hub-loss", hub_loss, "Prandtl's hub loss on (default)", "Switch off Prandtl's hub loss");
  app.add_option("--high-induction", high_induction, "High-induction correction (model.md §3)")
      ->check(CLI::IsMember({"buhl", "spera", "none"}))
      ->default_str("buhl");
  add_switch(app, "wake-rotation", wake_rotation, "Tangential induction on (default)", "Tangential induction a' = 0");
  add_switch(app, "drag-in-induction", drag_in_induction, "Drag in the induction factors (default)",
             "Leave drag out of the induction factors");
  app.add_option("--reynolds", reynolds,
                 "Speed of the polars' Reynolds number: undisturbed relative speed (CCBlade) or induced W (AeroDyn)")
      ->check(CLI::IsMember({"undisturbed", "induced"}))
      ->default_str("undisturbed");
  for (CLI::Option* o : app.get_options())
    if (o->get_group() == "Options" && is_model_switch(o->get_name())) o->group(model_group);
}

BemOptions ModelFlags::options(const BemOptions& model) const {
  BemOptions o = model;
  o.tip_loss = tip_loss.value().value_or(o.tip_loss);
  o.hub_loss = hub_loss.value().value_or(o.hub_loss);
  o.wake_rotation = wake_rotation.value().value_or(o.wake_rotation);
  o.drag_in_induction = drag_in_induction.value().value_or(o.drag_in_induction);
  if (reynolds) o.reynolds = *reynolds == "induced" ? ReynoldsBasis::induced : ReynoldsBasis::undisturbed;
  if (high_induction)
    o.high_induction = *high_induction == "spera" ? HighInduction::spera
                       : *high_induction == "none" ? HighInduction::none
                                                   : HighInduction::buhl;
  return o;
}

void InflowFlags::add_to(CLI::App& app) {
  app.add_option("--shear", shear, "Current profile: uniform, power:ALPHA (1/ALPHA law), log:Z0 (roughness m), table:FILE.csv (z_m,speed_mps)")
      ->default_str("uniform");
  app.add_option("--hub-depth", hub_depth, "Hub depth below the mean free surface (m); overrides the blade file");
  app.add_option("--water-depth", water_depth, "Water depth (m); overrides the blade file");
  app.add_option("--azimuths", azimuths, "Blade positions averaged in off-axis flow (model.md §6)")->default_str("16");
  app.add_option("--skew", skew, "Skewed-wake correction: pitt-peters (K = 15pi/32), glauert (K = 1, the seed thesis' form), none")
      ->check(CLI::IsMember({"pitt-peters", "glauert", "none"}))
      ->default_str("pitt-peters")
      ->group(model_group);
  app.add_option("--cavitation-sf", cavitation_sf, "Cavitation safety factor SF >= 1 (model.md §5)")->default_str("1");
}

void InflowFlags::apply(BemOptions& o) const {
  if (azimuths < 1 || azimuths > 3600) bad("--azimuths", "must lie within [1, 3600] (got " + std::to_string(azimuths) + ")");
  o.azimuths = azimuths;
  if (skew) o.skew = *skew == "none" ? SkewModel::none : *skew == "glauert" ? SkewModel::glauert : SkewModel::pitt_peters;
  if (cavitation_sf) {
    require_range(*cavitation_sf, "--cavitation-sf", 1.0, 100.0);
    o.cavitation_safety_factor = *cavitation_sf;
  }
}

Environment InflowFlags::environment(const io::BladeFile& file) const {
  Environment env{file.fluid, file.site, {}};
  if (hub_depth) {
    require_range(*hub_depth, "--hub-depth", 0.0, 1e5);
    env.site.hub_depth = hub_depth;
  }
  if (water_depth) {
    require_range(*water_depth, "--water-depth", 0.0, 1e5);
    env.site.water_depth = water_depth;
  }
  const io::ProfileSpec spec = io::parse_profile_spec(shear);
  if (!spec.problem.empty()) bad("--shear", spec.problem);
  env.profile = spec.table.empty() ? spec.profile : io::read_profile_table(spec.table);
  for (const auto& why : profile_problems(env.profile, env.site)) bad("--shear", why);
  return env;
}

void append_cell(std::string& row, double v) {
  if (!std::isnan(v)) io::append_number(row, v);
}

void RotorFlags::add_to(CLI::App& app) {
  command_ = "hydrobem " + app.get_name();
  app.add_option("--elements", elements,
                 "Analysis elements N[:uniform|cosine] (interpolated, uniform by default) or 'stations'; "
                 "overrides the blade file's \"elements\"");
}

std::optional<Elements> RotorFlags::parsed() const {
  if (elements.empty()) return std::nullopt;
  if (elements == "stations") return Elements::stations();
  const auto colon = elements.find(':');
  const std::string count = elements.substr(0, colon), spacing = colon == std::string::npos ? "uniform" : elements.substr(colon + 1);
  const auto n = io::parse_number(count);
  if (!n || *n != std::floor(*n) || count.find_first_of(".eE") != std::string::npos)
    bad("--elements", "expected N[:uniform|cosine] with N a whole number, or stations (got '" + elements + "')");
  if (*n < 1 || *n > 10000) bad("--elements", "N must lie within [1, 10000] (got '" + elements + "')");
  ElementSpec spec{static_cast<int>(*n), Spacing::uniform};
  if (spacing == "cosine") spec.spacing = Spacing::cosine;
  else if (spacing != "uniform") bad("--elements", "spacing must be uniform or cosine (got '" + spacing + "')");
  return Elements(spec);
}

LoadedRotor RotorFlags::load(const std::string& path, const ModelFlags& model, const InflowFlags& inflow, double speed) const {
  const std::optional<Elements> flag = parsed();
  io::BladeFile file = io::read_blade_file(path);
  BemOptions options = model.options(file.model);
  inflow.apply(options);
  if (flag) {
    file.blade.elements = *flag;
    for (const auto& p : validate(file.blade))
      if (p.where.rfind("/elements", 0) == 0) bad("--elements", p.message);
  }
  if (!file.blade.elements.stated() && file.blade.stations.size() >= 2 && speed > 0.0) {
    const DiscretisationEstimate e = estimate_discretisation(file.blade, file.fluid, options, speed);
    if (e.change() > discretisation_tolerance)
      std::fprintf(stderr,
                   "%s: %s: its %zu stations are the analysis elements; Cp at TSR %.1f changes by %.2f %% and Ct by "
                   "%.2f %% with %d cosine-spaced elements: add --elements %d:cosine (or \"elements\" to the file; \"elements\": "
                   "\"stations\" to keep them and silence this)\n",
                   command_.c_str(), path.c_str(), e.stations, e.tsr, 100.0 * std::fabs(e.cp_change()),
                   100.0 * std::fabs(e.ct_change()), e.refined.count, e.refined.count);
  }
  LoadedRotor out{std::move(file), {}, options};
  out.rotor = make_rotor(out.file.blade);
  return out;
}

std::string cavitation_unavailable_reason(const LoadedRotor& lr, const Environment& env) {
  if (!env.site.hub_depth) return "no hub depth (set /rotor/hub_depth_m in the blade file or --hub-depth)";
  std::string names;
  for (const auto& p : lr.file.blade.airfoils)
    if (!p.has_cp_min()) names += (names.empty() ? "" : ", ") + p.name;
  if (!names.empty()) return "no cp_min in the polars of " + names;
  return "cp_min is not tabulated at the angles of attack reached (beyond the polar data)";
}

void set_threads(int threads) {
  if (threads < 0) bad("--threads", "must be >= 0 (got " + std::to_string(threads) + ")");
  if (threads > 0) omp_set_num_threads(threads);
}

std::string duration_text(double seconds) {
  char s[48];
  if (seconds < 120.0) std::snprintf(s, sizeof s, "%.2g s", seconds);
  else if (seconds < 7200.0) std::snprintf(s, sizeof s, "%.0f min", seconds / 60.0);
  else if (seconds < 172800.0) std::snprintf(s, sizeof s, "%.1f h", seconds / 3600.0);
  else std::snprintf(s, sizeof s, "%.3g days", seconds / 86400.0);
  return s;
}

void require_range(double v, const std::string& option, double lo, double hi) {
  if (!(std::isfinite(v) && v >= lo && v <= hi)) {
    std::ostringstream s;
    s << "must lie within [" << lo << ", " << hi << "] (got " << v << ")";
    bad(option, s.str());
  }
}

}  // namespace hydrobem::cli

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace hydrobem::cli {

Progress::Progress(std::string label, std::size_t total, bool forced)
    : label_(std::move(label)), total_(total), forced_(forced), tty_(::isatty(2)), start_(omp_get_wtime()) {}

void Progress::update(std::size_t done) {
  const double elapsed = omp_get_wtime() - start_;
  if (!(forced_ || (tty_ && elapsed > 2.0))) return;
  shown_ = true;
  const double frac = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  const double eta = frac > 0 ? elapsed * (1.0 - frac) / frac : 0.0;
  char line[256];
  const int n = std::snprintf(line, sizeof line, "%s: %5.1f %% (%zu/%zu points, %.1f s, about %.0f s left)",
                              label_.c_str(), 100.0 * frac, done, total_, elapsed, eta);
  const int width = std::clamp(n, 0, static_cast<int>(sizeof line) - 1);
  if (tty_) {
    // Redrawn in place: spaces over whatever a longer earlier line left (the ETA loses digits), which
    // any terminal shows the same, unlike an erase-line escape.
    std::fprintf(stderr, "\r%s%*s", line, std::max(0, drawn_ - width), "");
    drawn_ = std::max(drawn_, width);
  } else {
    std::fprintf(stderr, "%s\n", line);
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (shown_ && tty_) std::fputc('\n', stderr);
}

}  // namespace hydrobem::cli
