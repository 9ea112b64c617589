#include "hydrobem/io/study_file.hpp"

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/geometry/rotor.hpp"
#include "hydrobem/io/blade_file.hpp"
#include "hydrobem/io/coefficient_table.hpp"
#include "hydrobem/io/control_settings.hpp"
#include "hydrobem/io/json_object.hpp"
#include "hydrobem/io/json_rules.hpp"
#include "hydrobem/io/model_switches.hpp"
#include "hydrobem/io/polar_file.hpp"
#include "hydrobem/io/resource_file.hpp"
#include "hydrobem/io/value_list.hpp"
#include "hydrobem/optimize/algorithms.hpp"
#include "hydrobem/optimize/design.hpp"

namespace hydrobem::io {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr double rpm = 2.0 * pi / 60.0;  // rad/s per rev/min

// Speeds, rpm and pitch within the ranges of curve's --speed, --rpm and --pitch, so that a start or an
// optimum is one curve accepts; tip-speed ratios within (0, 100], as --tsr-design and the design's tsr.
constexpr Range speed_mps_range{0.0, 1e3, true};
constexpr Range tsr_range{0.0, 100.0, true};
constexpr Range rpm_range{0.0, 1e5, true};
constexpr Range pitch_deg_range{-180.0, 180.0};
constexpr Range twist_bound_deg{-90.0, 90.0};
constexpr Range step_range{-0.9, 1.0, true, true};  // relative steps of check_transients
// Work limits: every evaluation solves every element at every operating point (the fit's rows, the power
// curve's speeds, the cavitation speeds), 2n + 1 times with central differences in n variables. A study of
// 10 000 elements took 51 s an evaluation; these keep one within seconds and a run within hours.
constexpr std::size_t max_study_elements = 1000, max_operating_points = 1000, max_cavitation_speeds = 100;
constexpr int max_multistart = 1000, max_evaluations_limit = 1000000;

// Fit weights are relative; bounded so that the weighted squares stay finite (1e308 made the objective inf).
constexpr Range weight_range{0.0, 1e6};
const char* const weight_rule = " (weights are relative: within [0, 1e6], at least one > 0, so that the objective stays finite)";
// A Weibull resource's shape and scale, a Rayleigh mean: beyond these its density under- or overflows (NaN energy).
constexpr Range weibull_shape_range{resource_shape_min, resource_shape_max};
constexpr Range resource_speed_range{resource_speed_min_mps, resource_speed_max_mps};

std::string number_pair(double a, double b) { return "[" + message_number(a) + ", " + message_number(b) + "]"; }

// "bounds": [lo, hi] with each inside `each` and lo < hi, converted by `to_si`.
std::optional<Interval> read_bounds(JsonObject& o, const char* key, const Range& each, double to_si) {
  const json* m = o.member(key, true);
  if (!m) return std::nullopt;
  Problems& p = o.problems();
  const std::string where = o.at(key);
  const auto pair = read_pair(*m, where, "[lower, upper]", p);
  if (!pair) return std::nullopt;
  const bool lo = in_range((*pair)[0], each, where + "/0", p).has_value();
  const bool hi = in_range((*pair)[1], each, where + "/1", p).has_value();
  if (!lo || !hi) return std::nullopt;
  if (!((*pair)[0] < (*pair)[1])) {
    p.add(where, "must have lower < upper (got " + number_pair((*pair)[0], (*pair)[1]) + ")");
    return std::nullopt;
  }
  return Interval{(*pair)[0] * to_si, (*pair)[1] * to_si};
}

// An array of at least `min` numbers, each inside r; `increasing`: strictly. Problems at each element.
std::optional<std::vector<double>> read_numbers(const json& j, const std::string& where, std::size_t min, const Range& r,
                                                bool increasing, const std::string& what, Problems& p) {
  if (!j.is_array() || j.size() < min) {
    p.add(where, "must be an array of at least " + std::to_string(min) + " " + what + " (got " + json_excerpt(j) + ")");
    return std::nullopt;
  }
  std::vector<double> v;
  bool ok = true;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string at = where + "/" + std::to_string(i);
    const auto x = in_range(json_number(j[i], at, p), r, at, p);
    if (!x) {
      ok = false;
      continue;
    }
    if (increasing && !v.empty() && !(*x > v.back())) {
      p.add(at, "must be strictly increasing (got " + message_number(*x) + " after " + message_number(v.back()) + ")");
      ok = false;
    }
    v.push_back(*x);
  }
  return ok ? std::optional(std::move(v)) : std::nullopt;
}

// ---- start ----

// The design command's field names (validate(DesignSettings)) as the study's keys.
std::string design_pointer(const std::string& base, const std::string& field) {
  static constexpr std::array<std::pair<const char*, const char*>, 3> renamed = {
      {{"tip_radius", "tip_radius_m"}, {"hub_radius", "hub_radius_m"}, {"alpha_design", "alpha_design_deg"}}};
  if (field.empty()) return base;
  for (const auto& [name, key] : renamed)
    if (field == name) return base + "/" + key;
  return base + "/" + field;  // "tsr", "airfoils/2", ...
}

// "start": {"design": {...}}: the design command's settings; the blade designed when they are valid.
void read_design(const json& j, const fs::path& dir, Study& s, Problems& p) {
  const std::string base = "/start/design";
  const std::size_t before = p.list().size();
  JsonObject o(j, base, p);
  DesignSettings d;
  d.tsr = o.number("tsr", true).value_or(d.tsr);
  d.blades = o.integer("blades", true).value_or(d.blades);
  d.tip_radius = o.number("tip_radius_m", true).value_or(d.tip_radius);
  d.hub_radius = o.number("hub_radius_m", true).value_or(d.hub_radius);
  if (const json* a = o.member("airfoils", true)) {
    const std::string where = o.at("airfoils");
    if (!a->is_array() || a->empty()) {
      p.add(where, "must be a non-empty array of {\"r_over_R\", \"file\"} (got " + json_excerpt(*a) + ")");
    } else {
      for (std::size_t i = 0; i < a->size(); ++i) {
        JsonObject ao((*a)[i], where + "/" + std::to_string(i), p);
        const auto r = ao.number("r_over_R", true);
        const auto file = ao.string("file", true);
        ao.reject_unknown();
        if (!r || !file) continue;
        if (const auto polar = referenced(dir / *file, ao.at("file"), "polar file", p, [](const std::string& f) { return read_polar(f); })) {
          d.airfoil_r_over_R.push_back(*r);
          d.airfoils.push_back(*polar);
        }
      }
    }
  }
  if (const auto m = choice<DesignMethod>(o, "method", false, {{"betz", DesignMethod::betz}, {"schmitz", DesignMethod::schmitz}}))
    d.method = *m;
  if (const json* alpha = o.member("alpha_design_deg", false)) {
    if (alpha->is_number()) {
      if (const auto v = json_number(*alpha, o.at("alpha_design_deg"), p)) d.alpha_design = *v * deg;
    } else if (!(alpha->is_string() && alpha->get<std::string>() == "best-ld")) {
      p.add(o.at("alpha_design_deg"), "must be a number (deg) or \"best-ld\" (got " + json_excerpt(*alpha) + ")");
    }
  }
  d.stations = o.integer("stations", false).value_or(d.stations);
  // The block's blade-file keys, read by the blade file's readers: Du–Selig's λ the design TSR unless given
  // (as the design command), the stations as the elements unless given.
  Blade read;
  read.rotational_tsr = d.tsr;
  read.elements = Elements::stations();
  if (const json* rc = o.member("rotational_correction", false)) read_rotational_correction(*rc, o.at("rotational_correction"), read, p);
  if (const json* e = o.member("elements", false)) read_elements(*e, o.at("elements"), read, p);
  d.rotational_correction = read.rotational_correction;
  d.rotational_tsr = read.rotational_tsr;
  if (const auto f = choice<Fluid>(o, "fluid", false, {{"seawater", Fluid{}}, {"freshwater", fresh_water()}})) s.env.fluid = *f;
  const auto depth = [&](const char* key) {
    const auto v = o.number(key, false);
    const auto why = v ? depth_problem(*v) : std::nullopt;
    if (why) p.add(o.at(key), *why);
    return why ? std::nullopt : v;
  };
  s.env.site.hub_depth = depth("hub_depth_m");
  s.env.site.water_depth = depth("water_depth_m");
  if (s.env.site.hub_depth && s.env.site.water_depth && !(*s.env.site.water_depth > *s.env.site.hub_depth))
    p.add(o.at("water_depth_m"), "must be > hub_depth_m (got " + message_number(*s.env.site.water_depth) + " <= " +
                                     message_number(*s.env.site.hub_depth) + ")");
  o.reject_unknown();
  if (p.list().size() != before) return;  // the settings are incomplete: nothing to design

  for (const auto& prob : validate(d)) p.add(design_pointer(base, prob.where), prob.message);
  if (p.list().size() != before) return;
  try {
    s.blade = design_blade(d);
    s.blade.elements = read.elements;
  } catch (const InputError& e) {
    for (const auto& prob : e.problems()) p.add(design_pointer(base, prob.where), prob.message);
    return;
  }
  // The designed blade must be one every command accepts (a low TSR can ask for chords beyond the radius).
  // The elements are the block's own key; any other rule is the design's doing.
  for (const auto& prob : validate(s.blade)) {
    if (prob.where.rfind("/elements", 0) == 0) p.add(base + prob.where, prob.message);
    else p.add(base, "the designed blade breaks a blade-file rule: " + prob.where + ": " + prob.message);
  }
  const ViternaOptions extension = default_extension(s.blade);
  for (std::size_t i = 0; i < d.airfoils.size(); ++i)
    for (std::size_t t = 0; t < d.airfoils[i].tables.size(); ++t)
      if (const auto why = extension_problem(d.airfoils[i].tables[t], extension))
        p.add(base + "/airfoils/" + std::to_string(i) + "/file",
              "table " + std::to_string(t + 1) + " cannot be extended to 360 degrees: " + *why);
}

// "start": a blade file or {"design": {...}}; true when the starting blade is known.
bool read_start(const json& j, const fs::path& dir, Study& s, Problems& p) {
  if (j.is_string()) {
    const fs::path file = dir / j.get<std::string>();
    const auto bf = referenced(file, "/start", "blade file", p, read_blade_file);
    if (!bf) return false;
    s.blade = bf->blade;
    s.env.fluid = bf->fluid;
    s.env.site = bf->site;
    s.model = bf->model;
    return true;
  }
  if (!j.is_object()) {
    p.add("/start", "must be a blade file (a path) or {\"design\": {...}} (got " + std::string(j.type_name()) + ")");
    return false;
  }
  JsonObject o(j, "/start", p);
  const json* d = o.member("design", true);
  o.reject_unknown();
  if (!d) return false;
  const std::size_t before = p.list().size();
  read_design(*d, dir, s, p);
  return p.list().size() == before;
}

// ---- operating point, model, variables ----

void read_operating(const json& j, Operating& op, Problems& p) {
  JsonObject o(j, "/operating", p);
  op.speed = ranged(o, "speed_mps", true, speed_mps_range).value_or(op.speed);
  const json* tsr = o.member("tsr", false);
  const json* omega = o.member("rpm", false);
  if (o.valid() && (tsr != nullptr) == (omega != nullptr))
    p.add(o.pointer(), tsr ? "must give tsr or rpm, not both" : "needs tsr or rpm (the rotor speed at the start)");
  if (tsr) op.tsr = ranged(o, "tsr", false, tsr_range);
  if (omega)
    if (const auto v = ranged(o, "rpm", false, rpm_range)) op.omega = *v * rpm;
  op.pitch = ranged(o, "pitch_deg", false, pitch_deg_range).value_or(0.0) * deg;
  o.reject_unknown();
}

// The steady solver's switches (model.md §3): the start blade file's "model" block, else BemOptions'.
void read_model(const json& j, BemOptions& m, Problems& p) {
  JsonObject o(j, "/model", p);
  read_model_switches(o, m);
  o.reject_unknown();
}

// Which variables the file names, whether or not their contents are valid (for the rules that need them).
struct Named {
  bool chord = false, twist = false, pitch = false, tsr = false, rpm = false;
};

std::optional<ControlPoints> read_control_points(const json& j, const std::string& where, const char* bounds_key,
                                                 const Range& each, double to_si, Problems& p) {
  JsonObject o(j, where, p);
  std::optional<std::vector<double>> r;
  if (const json* m = o.member("r_over_R", true))
    r = read_numbers(*m, o.at("r_over_R"), 2, {0.0, 1.0, true}, true, "control points r/R in (0, 1]", p);
  const auto bounds = read_bounds(o, bounds_key, each, to_si);
  o.reject_unknown();
  if (!r || !bounds) return std::nullopt;
  return ControlPoints{std::move(*r), bounds->lower, bounds->upper};
}

std::optional<Interval> read_interval_variable(const json& j, const std::string& where, const Range& each, double to_si, Problems& p) {
  JsonObject o(j, where, p);
  const auto b = read_bounds(o, "bounds", each, to_si);
  o.reject_unknown();
  return b;
}

Named read_variables(const json& j, Variables& v, Problems& p) {
  JsonObject o(j, "/variables", p);
  Named n;
  if (const json* c = o.member("chord", false)) {
    n.chord = true;
    v.chord = read_control_points(*c, o.at("chord"), "bounds_m", positive, 1.0, p);
  }
  if (const json* t = o.member("twist", false)) {
    n.twist = true;
    v.twist = read_control_points(*t, o.at("twist"), "bounds_deg", twist_bound_deg, deg, p);
  }
  if (const json* b = o.member("pitch_deg", false)) {
    n.pitch = true;
    v.pitch = read_interval_variable(*b, o.at("pitch_deg"), pitch_deg_range, deg, p);
  }
  if (const json* t = o.member("tsr", false)) {
    n.tsr = true;
    v.tsr = read_interval_variable(*t, o.at("tsr"), tsr_range, 1.0, p);
  }
  if (const json* r = o.member("rpm", false)) {
    n.rpm = true;
    if (n.tsr) p.add(o.at("rpm"), "must not be given with /variables/tsr: the rotor speed is free as a TSR or as an rpm, not both");
    else v.omega = read_interval_variable(*r, o.at("rpm"), rpm_range, rpm, p);
  }
  o.reject_unknown();
  if (o.valid() && !(n.chord || n.twist || n.pitch || n.tsr || n.rpm))
    p.add("/variables", "at least one variable is required (chord, twist, pitch_deg, tsr or rpm)");
  return n;
}

// A free variable starts from the operating point, which must lie inside its bounds. A free TSR may start
// from an rpm and a free rpm from a TSR (converted with the start blade's disc radius, when it is known).
void check_starts(const json* operating, const Study& s, std::optional<double> disc_radius, Problems& p) {
  if (!operating || !operating->is_object()) return;
  const Operating& op = s.operating;
  const Variables& v = s.variables;
  const auto check = [&](const std::string& where, const std::string& bounds, double x, const Interval& b, double unit,
                         const std::string& note) {
    if (x >= b.lower && x <= b.upper) return;
    p.add(where, "must lie within " + bounds + " " + number_pair(b.lower / unit, b.upper / unit) +
                     ", where the free variable starts (got " + message_number(x / unit) + note + ")");
  };
  const double U = op.speed;
  if (v.tsr && op.tsr) check("/operating/tsr", "/variables/tsr/bounds", *op.tsr, *v.tsr, 1.0, "");
  if (v.tsr && op.omega && disc_radius)
    check("/operating/rpm", "/variables/tsr/bounds", *op.omega * *disc_radius / U, *v.tsr, 1.0, " as a TSR");
  if (v.omega && op.omega) check("/operating/rpm", "/variables/rpm/bounds", *op.omega, *v.omega, rpm, "");
  if (v.omega && op.tsr && disc_radius)
    check("/operating/tsr", "/variables/rpm/bounds", *op.tsr * U / *disc_radius, *v.omega, rpm, " rpm");
  if (v.pitch)
    check("/operating/pitch_deg", "/variables/pitch_deg/bounds", op.pitch, *v.pitch, deg,
          operating->contains("pitch_deg") ? "" : ", the default");
}

// ---- objective ----

// "resource": {"weibull": {"k", "c"}} | {"rayleigh": {"mean_mps"}} | "histogram.csv" (power-curve's --resource).
std::optional<Resource> read_resource(const json& j, const std::string& where, const fs::path& dir, Problems& p) {
  const std::string forms = "{\"weibull\": {\"k\", \"c\"}}, {\"rayleigh\": {\"mean_mps\"}} or a histogram file (speed_mps,probability|hours)";
  if (j.is_string()) return referenced(dir / j.get<std::string>(), where, "resource histogram", p, read_resource_histogram);
  if (!j.is_object()) {
    p.add(where, "must be " + forms + " (got " + json_excerpt(j) + ")");
    return std::nullopt;
  }
  JsonObject o(j, where, p);
  const json* w = o.member("weibull", false);
  const json* r = o.member("rayleigh", false);
  o.reject_unknown();
  if ((w != nullptr) == (r != nullptr)) {
    p.add(where, "must be " + forms + ": exactly one of weibull and rayleigh");
    return std::nullopt;
  }
  if (w) {
    JsonObject wo(*w, o.at("weibull"), p);
    const auto k = ranged(wo, "k", true, weibull_shape_range), c = ranged(wo, "c", true, resource_speed_range);
    wo.reject_unknown();
    return k && c ? std::optional(Resource::weibull(*k, *c)) : std::nullopt;
  }
  JsonObject ro(*r, o.at("rayleigh"), p);
  const auto mean = ranged(ro, "mean_mps", true, resource_speed_range);
  ro.reject_unknown();
  return mean ? std::optional(Resource::rayleigh(*mean)) : std::nullopt;
}

// "speeds_mps": [u, ...] or "start:stop:step": power-curve's --speeds, strictly increasing.
std::optional<std::vector<double>> read_speeds(const json& j, const std::string& where, Problems& p) {
  if (!j.is_string()) return read_numbers(j, where, 1, {0.0, 1e3}, true, "speeds (m/s) or a \"start:stop:step\" string", p);
  ValueList list = parse_value_list(j.get<std::string>());
  if (!list.problem.empty()) {
    p.add(where, list.problem);
    return std::nullopt;
  }
  for (std::size_t i = 0; i < list.values.size(); ++i) {
    if (const auto why = range_problem(list.values[i], {0.0, 1e3})) {
      p.add(where, "speed " + std::to_string(i + 1) + " " + *why);
      return std::nullopt;
    }
    if (i > 0 && !(list.values[i] > list.values[i - 1])) {
      p.add(where, "must list strictly increasing speeds (got " + message_number(list.values[i]) + " after " +
                       message_number(list.values[i - 1]) + ")");
      return std::nullopt;
    }
  }
  return std::move(list.values);
}

// {"max-energy": {...}}: power-curve's settings (its options as keys) and a resource.
void read_energy(const json& j, const fs::path& dir, EnergyTarget& e, Problems& p) {
  JsonObject o(j, "/objective/max-energy", p);
  if (const json* s = o.member("speeds_mps", true))
    if (auto v = read_speeds(*s, o.at("speeds_mps"), p)) {
      if (v->size() > max_operating_points)
        p.add(o.at("speeds_mps"), "lists " + std::to_string(v->size()) + " speeds: at most " + std::to_string(max_operating_points) +
                                      " (each evaluation runs the control law at every speed)");
      e.speeds = std::move(*v);
    }
  ControlInput in;
  in.law = o.string("control", false).value_or(in.law);
  in.rated_power_W = o.number("rated_power_W", true);
  in.efficiency = o.number("efficiency", false).value_or(in.efficiency);
  in.cut_in_mps = o.number("cut_in_mps", false).value_or(in.cut_in_mps);
  in.cut_out_mps = o.number("cut_out_mps", false).value_or(in.cut_out_mps);
  if (const json* r = o.member("rpm_range", false)) in.rpm_range = read_pair(*r, o.at("rpm_range"), "[min_rpm, max_rpm]", p);
  if (const json* r = o.member("pitch_range_deg", false))
    in.pitch_range_deg = read_pair(*r, o.at("pitch_range_deg"), "[fine_deg, feather_deg]", p);
  in.rpm = o.number("rpm", false);
  if (const json* t = o.member("tsr_design", false)) {
    if (t->is_number()) in.tsr_design = json_number(*t, o.at("tsr_design"), p);
    else if (!(t->is_string() && t->get<std::string>() == "auto"))
      p.add(o.at("tsr_design"), "must be a number in (0, 100) or \"auto\" (got " + json_excerpt(*t) + ")");
  }
  const ControlNames names = {o.at("control"), o.at("rated_power_W"), o.at("efficiency"), o.at("cut_in_mps"), o.at("cut_out_mps"),
                              o.at("rpm_range"), o.at("rpm"), o.at("pitch_range_deg"), o.at("tsr_design")};
  if (o.valid()) e.control = control_settings(in, names, p);
  if (const json* r = o.member("resource", true))
    if (const auto res = read_resource(*r, o.at("resource"), dir, p)) e.resource = *res;
  o.reject_unknown();
}

// {"fit": {"target": "table.csv", "weights": {"cp", "ct", "cq"}}}: without weights, 1 for each column of
// the table; with them, 0 for those not given.
void read_fit(const json& j, const fs::path& dir, FitTarget& f, Problems& p) {
  JsonObject o(j, "/objective/fit", p);
  std::optional<FitTarget> table;
  if (const auto target = o.string("target", true)) {
    table = referenced(dir / *target, o.at("target"), "fit table", p, read_coefficient_table);
    if (table && table->tsr.size() > max_operating_points) {
      p.add(o.at("target"), "'" + *target + "' has " + std::to_string(table->tsr.size()) + " rows: at most " +
                                std::to_string(max_operating_points) + " (each evaluation solves the rotor at every row)");
      table.reset();
    }
    if (table) {
      f = *table;
      f.file = *target;
    }
  }
  const json* w = o.member("weights", false);
  o.reject_unknown();
  if (!w) {
    f.weight_cp = f.cp.empty() ? 0.0 : 1.0;
    f.weight_ct = f.ct.empty() ? 0.0 : 1.0;
    f.weight_cq = f.cq.empty() ? 0.0 : 1.0;
    return;
  }
  JsonObject wo(*w, o.at("weights"), p);
  const std::array<std::pair<const char*, double*>, 3> weights = {{{"cp", &f.weight_cp}, {"ct", &f.weight_ct}, {"cq", &f.weight_cq}}};
  const std::array<const std::vector<double>*, 3> columns = {&f.cp, &f.ct, &f.cq};
  bool any = false, ok = true;
  for (std::size_t k = 0; k < weights.size(); ++k) {
    const auto& [key, weight] = weights[k];
    auto v = wo.number(key, false);
    if (const auto why = v ? range_problem(*v, weight_range) : std::nullopt) {
      wo.problems().add(wo.at(key), *why + weight_rule);
      v.reset();
    }
    ok = ok && (v || !wo.member(key, false));
    *weight = v.value_or(0.0);
    if (!table || *weight == 0.0) continue;
    if (columns[k]->empty())
      p.add(wo.at(key), std::string("is a weight for a column the fit table lacks ('") + f.file + "' has no " + key + " column)");
    else any = true;
  }
  wo.reject_unknown();
  if (table && ok && wo.valid() && !any) {
    std::string present;
    for (std::size_t k = 0; k < weights.size(); ++k)
      if (!columns[k]->empty()) present += std::string(present.empty() ? "" : ", ") + weights[k].first;
    p.add(wo.pointer(), "must give a weight > 0 to at least one of the fit table's columns (" + present + ")");
  }
}

// "objective": "max-cp" | {"max-energy": {...}} | {"fit": {...}}.
void read_objective(const json& j, const fs::path& dir, Objective& obj, Problems& p) {
  const std::string forms = "\"max-cp\", {\"max-energy\": {...}} or {\"fit\": {...}}";
  if (j.is_string()) {
    if (j.get<std::string>() == "max-cp") obj.kind = Objective::Kind::max_cp;
    else p.add("/objective", "must be " + forms + " (got " + json_excerpt(j) + ")");
    return;
  }
  if (!j.is_object()) {
    p.add("/objective", "must be " + forms + " (got " + json_excerpt(j) + ")");
    return;
  }
  JsonObject o(j, "/objective", p);
  const json* energy = o.member("max-energy", false);
  const json* fit = o.member("fit", false);
  o.reject_unknown();
  if ((energy != nullptr) == (fit != nullptr)) {
    p.add("/objective", "must be " + forms + ": exactly one of max-energy and fit");
    return;
  }
  if (energy) {
    obj.kind = Objective::Kind::max_energy;
    read_energy(*energy, dir, obj.energy, p);
  } else {
    obj.kind = Objective::Kind::fit;
    read_fit(*fit, dir, obj.fit, p);
  }
}

// ---- constraints, algorithm, transients ----

// `start` names where the blade came from, for the hub-depth advice; nullopt when the start is faulty.
void read_constraints(const json& j, Study& s, const Named& n, const std::optional<std::string>& start, Problems& p) {
  JsonObject o(j, "/constraints", p);
  Constraints& c = s.constraints;
  c.ct_max = ranged(o, "ct_max", false, positive);
  if (const json* cav = o.member("cavitation", false)) {
    JsonObject co(*cav, o.at("cavitation"), p);
    CavitationLimit limit;
    const auto sf = ranged(co, "sf", false, {1.0, 100.0});  // the range of --cavitation-sf
    limit.safety_factor = sf.value_or(limit.safety_factor);
    std::optional<std::vector<double>> speeds;
    if (const json* v = co.member("speeds_mps", true)) speeds = read_numbers(*v, co.at("speeds_mps"), 1, {0.0, 1e3, true}, false, "speeds (m/s)", p);
    co.reject_unknown();
    if (speeds && speeds->size() > max_cavitation_speeds) {
      p.add(co.at("speeds_mps"), "lists " + std::to_string(speeds->size()) + " speeds: at most " + std::to_string(max_cavitation_speeds) +
                                     " (each adds a constraint per element and a solve per evaluation)");
      speeds.reset();
    }
    if (speeds) limit.speeds = std::move(*speeds);
    if (start && !s.env.site.hub_depth)
      p.add(o.at("cavitation"), "needs the hub depth below the free surface (model.md §5): set " + *start);
    if (start) {
      std::string missing;
      int count = 0;
      for (const auto& a : s.blade.airfoils)
        if (!a.has_cp_min() && ++count <= 3) missing += (missing.empty() ? "" : ", ") + a.name;
      if (count > 3) missing += " and " + std::to_string(count - 3) + " more";  // a design's blends
      if (count > 0) p.add(o.at("cavitation"), "needs cp_min in every polar (none in " + missing + ")");
    }
    if (co.valid() && speeds) c.cavitation = limit;
  }
  const auto needs = [&](const char* key, bool named, const char* variable) {
    if (!named) p.add(o.at(key), std::string("needs the ") + variable + " variable (/variables/" + variable + ")");
  };
  c.chord_nonincreasing_outboard_of_max = o.boolean("chord_nonincreasing_outboard_of_max", false).value_or(false);
  if (c.chord_nonincreasing_outboard_of_max) needs("chord_nonincreasing_outboard_of_max", n.chord, "chord");
  c.twist_nonincreasing = o.boolean("twist_nonincreasing", false).value_or(false);
  if (c.twist_nonincreasing) needs("twist_nonincreasing", n.twist, "twist");
  const auto& chord = s.variables.chord;
  c.min_tip_chord = ranged(o, "min_tip_chord_m", false, positive);
  if (o.member("min_tip_chord_m", false)) needs("min_tip_chord_m", n.chord, "chord");
  if (c.min_tip_chord && chord && *c.min_tip_chord > chord->upper)
    p.add(o.at("min_tip_chord_m"), "cannot be met within /variables/chord/bounds_m " + number_pair(chord->lower, chord->upper) + " (got " +
                                       message_number(*c.min_tip_chord) + ")");
  c.max_root_chord = ranged(o, "max_root_chord_m", false, positive);
  if (o.member("max_root_chord_m", false)) needs("max_root_chord_m", n.chord, "chord");
  if (c.max_root_chord && chord && *c.max_root_chord < chord->lower)
    p.add(o.at("max_root_chord_m"), "cannot be met within /variables/chord/bounds_m " + number_pair(chord->lower, chord->upper) + " (got " +
                                        message_number(*c.max_root_chord) + ")");
  c.max_local_solidity = ranged(o, "max_local_solidity", false, {0.0, 10.0, true});
  if (o.member("max_local_solidity", false)) needs("max_local_solidity", n.chord, "chord");
  o.reject_unknown();
}

std::string algorithm_list() {
  std::string s;
  for (const auto& name : nlopt_algorithm_names()) s += (s.empty() ? "" : ", ") + name;
  return s;
}

// True when the algorithm is one NLopt runs (named or the default).
bool read_algorithm(const json& j, AlgorithmSettings& a, Problems& p) {
  JsonObject o(j, "/algorithm", p);
  bool known = !o.member("name", false);  // the default, LD_SLSQP
  if (const auto name = o.string("name", false)) {
    known = is_nlopt_algorithm(*name);
    if (known) a.name = *name;
    else if (!nlopt_algorithm_description(*name).empty())
      p.add(o.at("name"), "\"" + *name + "\" is not compiled into the linked NLopt (valid: " + algorithm_list() + ")");
    else
      p.add(o.at("name"), "unknown NLopt algorithm \"" + *name + "\" (valid: " + algorithm_list() + ")");
  }
  const auto local = o.string("local", false);
  if (known) {
    const LocalOptimizer use = local_optimizer_use(a.name);
    if (use == LocalOptimizer::required && !local && !o.member("local", false))
      p.add(o.at("local"), "is required by " + a.name + " (a local NLopt algorithm, LN_* or LD_*, e.g. LD_SLSQP or LN_COBYLA)");
    if (use == LocalOptimizer::none && local)
      p.add(o.at("local"), "must not be given: " + a.name + " runs no local algorithm (local ones serve AUGLAG*, *_AUGLAG*, G_MLSL* and *_MLSL*)");
  }
  if (local) {
    if (is_local_nlopt_algorithm(*local)) a.local = *local;
    else {
      std::string locals;
      for (const auto& n : nlopt_algorithm_names())
        if (is_local_nlopt_algorithm(n)) locals += (locals.empty() ? "" : ", ") + n;
      p.add(o.at("local"), "must be a local NLopt algorithm (got \"" + *local + "\"; valid: " + locals + ")");
    }
  }
  a.xtol_rel = ranged(o, "xtol_rel", false, non_negative).value_or(a.xtol_rel);
  a.ftol_rel = ranged(o, "ftol_rel", false, non_negative).value_or(a.ftol_rel);
  // Bounded so that a typo cannot ask for years (the messages give the bound; the run also prints its estimate).
  const std::string work = " (the run's work is bounded: every start runs up to max_evaluations evaluations)";
  a.max_evaluations = ranged_integer(o, "max_evaluations", {1.0, max_evaluations_limit}, false, work).value_or(a.max_evaluations);
  a.multistart = ranged_integer(o, "multistart", {1.0, max_multistart}, false, work).value_or(a.multistart);
  a.seed = static_cast<unsigned>(ranged_integer(o, "seed", non_negative).value_or(static_cast<int>(a.seed)));
  o.reject_unknown();
  return known;
}

std::optional<TransientCheck> read_transients(const json& j, Problems& p) {
  JsonObject o(j, "/check_transients", p);
  TransientCheck t;
  const auto step = [&](const char* key) {
    const auto v = ranged(o, key, false, step_range);
    if (v && *v == 0.0) {
      p.add(o.at(key), "must not be 0 (no step)");
      return std::optional<double>();
    }
    return v;
  };
  t.current_step = step("current_step");
  t.rpm_step = step("rpm_step");
  const bool named = o.member("current_step", false) || o.member("rpm_step", false);
  o.reject_unknown();
  if (o.valid() && !named) p.add("/check_transients", "needs current_step or rpm_step (relative steps, e.g. -0.1)");
  return o.valid() ? std::optional(t) : std::nullopt;
}

// NLopt takes inequality constraints with some algorithms only; a study with constraints needs one of them.
void check_algorithm_takes_constraints(const Study& s, bool algorithm_known, Problems& p) {
  const Constraints& c = s.constraints;
  std::string named;
  const auto add = [&](bool on, const char* key) {
    if (on) named += (named.empty() ? "" : ", ") + std::string(key);
  };
  add(c.ct_max.has_value(), "ct_max");
  add(c.cavitation.has_value(), "cavitation");
  add(c.chord_nonincreasing_outboard_of_max, "chord_nonincreasing_outboard_of_max");
  add(c.twist_nonincreasing, "twist_nonincreasing");
  add(c.min_tip_chord.has_value(), "min_tip_chord_m");
  add(c.max_root_chord.has_value(), "max_root_chord_m");
  add(c.max_local_solidity.has_value(), "max_local_solidity");
  if (!algorithm_known || named.empty() || nlopt_takes_inequality_constraints(s.algorithm.name)) return;
  std::string valid;
  for (const auto& n : nlopt_algorithm_names())
    if (nlopt_takes_inequality_constraints(n)) valid += (valid.empty() ? "" : ", ") + n;
  const std::string wrap = is_local_nlopt_algorithm(s.algorithm.name) ? "; or AUGLAG with local " + s.algorithm.name : "";
  p.add("/algorithm/name", s.algorithm.name + " takes no inequality constraints and the study has " + named + " (use one of " + valid + wrap + ")");
}

}  // namespace

Study read_study_file(const std::string& path) {
  const json j = parse_json_file(path);
  const fs::path dir = fs::path(path).parent_path();
  Problems p;
  Study s;
  s.name = path;
  JsonObject root(j, "", p);
  if (const auto v = root.integer("schema_version", true); v && *v != 1)
    p.add("/schema_version", "must be 1 (got " + std::to_string(*v) + ")");

  // Where the hub depth comes from, for the cavitation constraint's advice (only when the start is good).
  std::optional<std::string> start;
  if (const json* st = root.member("start", true)) {
    if (read_start(*st, dir, s, p))
      start = st->is_string() ? "/rotor/hub_depth_m in the blade file '" + (dir / st->get<std::string>()).string() + "'"
                              : std::string("hub_depth_m in /start/design");
  }
  if (start) {
    const Elements& e = s.blade.elements;
    const std::size_t n = s.blade.analysis_element_count();
    const bool design = !root.member("start", true)->is_string();
    if (n > max_study_elements)
      p.add(design ? (e.interpolated() ? "/start/design/elements/count" : "/start/design/stations") : "/start",
            (design ? "gives " : "the blade file has ") + std::to_string(n) + " analysis elements: at most " +
                std::to_string(max_study_elements) + " in a study (each evaluation solves every element at every operating point)");
  }
  const json* operating = root.member("operating", true);
  if (operating) read_operating(*operating, s.operating, p);
  if (const json* m = root.member("model", false)) read_model(*m, s.model, p);
  Named named;
  if (const json* v = root.member("variables", true)) named = read_variables(*v, s.variables, p);
  std::optional<double> disc_radius;
  if (start) {
    Rotor r;
    r.tip_radius = s.blade.tip_radius;
    r.precone = s.blade.precone;
    disc_radius = r.disc_radius();
  }
  check_starts(operating, s, disc_radius, p);
  if (start && s.variables.chord && s.variables.chord->upper > s.blade.tip_radius)
    p.add("/variables/chord/bounds_m/1", "must be <= the tip radius " + message_number(s.blade.tip_radius) + " m, a blade file's largest chord (got " +
                                             message_number(s.variables.chord->upper) + ")");
  if (const json* o = root.member("objective", true)) read_objective(*o, dir, s.objective, p);
  if (const json* c = root.member("constraints", false)) read_constraints(*c, s, named, start, p);
  bool algorithm_known = true;  // the default
  if (const json* a = root.member("algorithm", false)) algorithm_known = read_algorithm(*a, s.algorithm, p);
  check_algorithm_takes_constraints(s, algorithm_known, p);
  if (const json* t = root.member("check_transients", false)) s.check_transients = read_transients(*t, p);
  root.reject_unknown();
  p.throw_if_any(path);
  return s;
}

}  // namespace hydrobem::io
