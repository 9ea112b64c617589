#include "hydrobem/io/simulation_case.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <utility>
#include <vector>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/blade_file.hpp"
#include "hydrobem/io/json_object.hpp"
#include "hydrobem/io/json_rules.hpp"
#include "hydrobem/io/model_switches.hpp"
#include "hydrobem/io/moored_blocks.hpp"
#include "hydrobem/io/motion_table.hpp"
#include "hydrobem/io/profile_file.hpp"
#include "hydrobem/io/profile_spec.hpp"
#include "hydrobem/io/spectrum_table.hpp"
#include "hydrobem/unsteady/run.hpp"

namespace hydrobem::io {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr double rpm = 2.0 * pi / 60.0;  // rad/s per rev/min
constexpr double inf = std::numeric_limits<double>::infinity();

// Body motion and generator limits: far beyond any moored or seabed turbine, short of numbers that overflow.
constexpr Range translation_m{-1000.0, 1000.0}, rotation_deg{-90.0, 90.0}, motion_period_s{1e-3, 1e6};
constexpr Range generator_k{0.0, 1e12}, generator_torque_Nm{-1e12, 1e12};

// A table [[x, y], ...]: at least one row, each exactly two finite numbers, x >= 0 and strictly
// increasing. nullopt when any row is faulty (all reported).
std::optional<std::vector<std::array<double, 2>>> read_rows(const json& t, const std::string& where, const std::string& x,
                                                             const std::string& row, Problems& p) {
  if (!t.is_array() || t.empty()) {
    p.add(where, "must be a non-empty array of rows " + row + " (got " + (t.is_array() ? "[]" : std::string(t.type_name())) + ")");
    return std::nullopt;
  }
  std::vector<std::array<double, 2>> rows;
  bool ok = true;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::string at = where + "/" + std::to_string(i);
    const json& r = t[i];
    if (!r.is_array() || r.size() != 2) {
      p.add(at, "must be a row " + row + " of exactly 2 numbers (got " +
                    (r.is_array() ? std::to_string(r.size()) + " elements" : std::string(r.type_name())) + ")");
      ok = false;
      continue;
    }
    const auto a = json_number(r[0], at + "/0", p), b = json_number(r[1], at + "/1", p);
    if (!a || !b) {
      ok = false;
      continue;
    }
    if (!in_range(a, non_negative, at + "/0", p)) ok = false;
    else if (!rows.empty() && !(*a > rows.back()[0])) {
      p.add(at + "/0", x + " must be strictly increasing (got " + message_number(*a) + " after " + message_number(rows.back()[0]) + ")");
      ok = false;
    }
    rows.push_back({*a, *b});
  }
  return ok ? std::optional(std::move(rows)) : std::nullopt;
}

// A quantity prescribed in time: its key, allowed range (in the file's unit) and factor to SI.
struct Channel {
  const char* key;
  Range range;
  double to_si;
};
constexpr Channel rotor_speed_channel{"rotor_speed_rpm", {0.0, 10000.0}, rpm};
constexpr Channel pitch_channel{"pitch_deg", {-180.0, 180.0}, deg};
constexpr Channel current_channel{"current_speed_mps", {0.0, 20.0}, 1.0};  // 0: slack water (issue 19)
constexpr Channel yaw_channel{"yaw_deg", {-89.0, 89.0}, deg};
constexpr Channel tilt_channel{"tilt_deg", {-89.0, 89.0}, deg};

// A number, or {"table": [[t_s, value], ...], "interpolation": "step" | "linear"}.
std::optional<Schedule> read_schedule(JsonObject& root, const Channel& ch, bool required) {
  const json* m = root.member(ch.key, required);
  if (!m) return std::nullopt;
  Problems& p = root.problems();
  const std::string where = root.at(ch.key);
  if (m->is_number()) {
    const auto v = in_range(json_number(*m, where, p), ch.range, where, p);
    return v ? std::optional(Schedule::constant(*v * ch.to_si)) : std::nullopt;
  }
  if (!m->is_object()) {
    p.add(where, std::string("must be a number or an object {\"table\": [[t_s, value], ...], \"interpolation\": \"step\" | \"linear\"} (got ") +
                     m->type_name() + ")");
    return std::nullopt;
  }
  JsonObject o(*m, where, p);
  Schedule s;
  const auto interpolation = choice<Interpolation>(o, "interpolation", false, {{"step", Interpolation::step}, {"linear", Interpolation::linear}});
  const json* t = o.member("table", true);
  o.reject_unknown();
  const auto rows = t ? read_rows(*t, o.at("table"), "t_s", "[t_s, value]", p) : std::nullopt;
  if (!rows) return std::nullopt;
  s.interpolation = interpolation.value_or(Interpolation::step);
  bool ok = true;
  for (std::size_t i = 0; i < rows->size(); ++i) {
    const auto [t_s, v] = (*rows)[i];
    ok = in_range(v, ch.range, o.at("table") + "/" + std::to_string(i) + "/1", p) && ok;
    s.time.push_back(t_s);
    s.value.push_back(v * ch.to_si);
  }
  return ok ? std::optional(std::move(s)) : std::nullopt;
}

// "rotor": {"initial_rpm", "inertia_kgm2", "generator": {"k_opt"} | {"torque_table"}} (model.md §7 item 8).
RotorDof read_rotor_dof(const json& j, Problems& p) {
  JsonObject o(j, "/rotor", p);
  RotorDof d;
  d.initial_omega = ranged(o, "initial_rpm", true, rotor_speed_channel.range).value_or(0.0) * rpm;
  d.inertia = ranged(o, "inertia_kgm2", true, positive).value_or(1.0);
  if (const json* g = o.member("generator", true)) {
    JsonObject go(*g, o.at("generator"), p);
    const json* k = go.member("k_opt", false);
    const json* table = go.member("torque_table", false);
    if (go.valid() && (k != nullptr) == (table != nullptr))
      p.add(go.pointer(), k ? "must give k_opt or torque_table, not both"
                            : "needs k_opt (N m s^2: Q = k_opt Omega^2, Omega in rad/s) or torque_table ([[rpm, N m], ...])");
    Generator& gen = d.generator;
    if (k) gen.k_opt = ranged(go, "k_opt", false, generator_k).value_or(0.0);
    if (table) {
      gen.kind = Generator::Kind::torque_table;
      if (const auto rows = read_rows(*table, go.at("torque_table"), "rpm", "[rpm, N m]", p))
        for (std::size_t i = 0; const auto [speed, torque] : *rows) {
          in_range(torque, generator_torque_Nm, go.at("torque_table") + "/" + std::to_string(i++) + "/1", p);
          gen.omega.push_back(speed * rpm);
          gen.torque.push_back(torque);
        }
    }
    go.reject_unknown();
  }
  o.reject_unknown();
  return d;
}

constexpr Names<Dof> dof_names = {{"surge", Dof::surge}, {"sway", Dof::sway}, {"heave", Dof::heave},
                                  {"roll", Dof::roll},   {"pitch", Dof::pitch}, {"yaw", Dof::yaw}};

HarmonicMotion read_harmonic(const json& j, const std::string& where, Problems& p) {
  JsonObject o(j, where, p);
  HarmonicMotion h;
  const auto dof = choice(o, "dof", true, dof_names);
  h.dof = dof.value_or(Dof::surge);
  const bool angle = h.dof == Dof::roll || h.dof == Dof::pitch || h.dof == Dof::yaw;
  h.amplitude = ranged(o, "amplitude", true, angle ? rotation_deg : translation_m).value_or(0.0) * (angle ? deg : 1.0);
  h.period = ranged(o, "period_s", true, motion_period_s).value_or(1.0);
  h.phase = o.number("phase_deg", false).value_or(0.0) * deg;
  o.reject_unknown();
  return h;
}

// "fixed" | {"harmonic": [...]} | {"table": "motion.csv"} (model.md §7 item 1).
BodyMotion read_body_motion(const json& j, const fs::path& dir, Problems& p) {
  const std::string where = "/body_motion", forms = "\"fixed\", {\"harmonic\": [...]} or {\"table\": \"FILE.csv\"}";
  BodyMotion m;
  if (j.is_string()) {
    if (j.get<std::string>() != "fixed") p.add(where, "must be " + forms + " (got \"" + j.get<std::string>() + "\")");
    return m;
  }
  if (!j.is_object()) {
    p.add(where, "must be " + forms + " (got " + j.type_name() + ")");
    return m;
  }
  JsonObject o(j, where, p);
  const json* harmonic = o.member("harmonic", false);
  const json* table = o.member("table", false);
  if ((harmonic != nullptr) == (table != nullptr)) p.add(where, "must be " + forms + ": exactly one of harmonic and table");
  if (harmonic) {
    m.kind = BodyMotion::Kind::harmonic;
    if (!harmonic->is_array() || harmonic->empty())
      p.add(o.at("harmonic"), "must be a non-empty array of {\"dof\", \"amplitude\", \"period_s\", \"phase_deg\"}");
    else
      for (std::size_t i = 0; i < harmonic->size(); ++i)
        m.harmonics.push_back(read_harmonic((*harmonic)[i], o.at("harmonic") + "/" + std::to_string(i), p));
  }
  if (const auto file = table ? o.string("table", false) : std::nullopt) {
    m.kind = BodyMotion::Kind::table;
    if (const auto t = referenced(dir / *file, o.at("table"), "motion table", p, read_motion_table)) m.table = *t;
  }
  o.reject_unknown();
  return m;
}

// The model switches shared with the steady solver (model.md §3, §6).
void read_options(JsonObject& root, BemOptions& o) {
  // Every §3 correction, Buhl's by default as `curve` (model.md §7 item 10); unstated switches are the
  // blade file's "model" block's.
  read_model_switches(root, o);
  // The range of --cavitation-sf.
  if (const auto v = ranged(root, "cavitation_sf", false, {1.0, 100.0})) o.cavitation_safety_factor = *v;
}

constexpr double max_steps = 1e7, max_node_steps = 1e11;  // a run of hours at ~150 ns a node-step; the messages say them

// "time": {"step_s", "duration_s", "output_every"}; true when step and duration are valid.
bool read_time(const json& j, TimeSettings& t, Problems& p) {
  JsonObject o(j, "/time", p);
  const auto step = ranged(o, "step_s", true, {0.0, 10.0, true});
  const auto duration = ranged(o, "duration_s", true, positive);
  t.output_every = ranged_integer(o, "output_every", {1.0, inf}).value_or(1);
  o.reject_unknown();
  if (!step || !duration) return false;
  const double n = *duration / *step;
  // 1e7 steps of RM1's 1152 nodes take ~30 min on one thread; 1e8 were accepted silently (issue 18).
  if (n > max_steps)
    p.add(o.at("duration_s"), "must be at most 1e7 steps of step_s (got " + message_number(n) + " steps): a bound on the run's work");
  else if (std::fabs(n - std::round(n)) > 1e-9 * n)
    p.add(o.at("duration_s"), "must be a whole number of steps of step_s (got " + message_number(*duration) + " / " +
                                  message_number(*step) + " = " + message_number(n) + ")");
  else {
    t.step = *step;
    t.duration = *duration;
    return true;
  }
  return false;
}

// "summary": {"window_s": [t0, t1]} with 0 <= t0 < t1 <= duration (checked when the duration is known).
void read_summary(const json& j, std::optional<double> duration, SimulationCase& c, Problems& p) {
  JsonObject o(j, "/summary", p);
  if (const json* w = o.member("window_s", false)) {
    const std::string where = o.at("window_s");
    if (const auto window = read_pair(*w, where, "[t0_s, t1_s]", p)) {
      const auto [t0, t1] = *window;
      const std::string got = " (got [" + message_number(t0) + ", " + message_number(t1) + "])";
      if (!(t0 >= 0.0)) p.add(where + "/0", "must be >= 0" + got);
      else if (!(t0 < t1)) p.add(where, "must have t0 < t1" + got);
      else if (duration && !(t1 <= *duration)) p.add(where + "/1", "must be <= /time/duration_s = " + message_number(*duration) + got);
      else c.summary_window = *window;
    }
  }
  o.reject_unknown();
}

// Overrides of the blade file's depths, with its ranges; the pair compared where the case changed it.
void read_site(JsonObject& root, Site& site, bool blade_read) {
  Problems& p = root.problems();
  const auto depth = [&](const char* key) {
    const auto v = root.number(key, false);
    const auto why = v ? depth_problem(*v) : std::nullopt;
    if (why) p.add(root.at(key), *why);
    return why ? std::nullopt : v;
  };
  const auto hub = depth("hub_depth_m"), water = depth("water_depth_m");
  if (hub) site.hub_depth = hub;
  if (water) site.water_depth = water;
  if (!blade_read || !(hub || water) || !site.hub_depth || !site.water_depth || *site.water_depth > *site.hub_depth) return;
  if (water) p.add("/water_depth_m", "must be > the hub depth " + message_number(*site.hub_depth) + " m (got " + message_number(*water) + ")");
  else p.add("/hub_depth_m", "must be < the water depth " + message_number(*site.water_depth) + " m (got " + message_number(*hub) + ")");
}

// "shear": the --shear spec; a table resolves relative to the case file; checked against the site.
void read_shear(const std::string& spec_text, const fs::path& dir, const std::optional<Site>& site, CurrentProfile& profile,
                Problems& p) {
  const ProfileSpec spec = parse_profile_spec(spec_text);
  if (!spec.problem.empty()) {
    p.add("/shear", spec.problem);
    return;
  }
  profile = spec.profile;
  if (!spec.table.empty()) {
    const auto table = referenced(dir / spec.table, "/shear", "profile table", p, read_profile_table);
    if (!table) return;
    profile = *table;
  }
  if (site)
    for (const auto& why : profile_problems(profile, *site)) p.add("/shear", why);
}

// "waves" (model.md §8): the settings, and whether the block is structurally sound (types, keys that belong
// together, required keys, the table read), so that wave_problems() may judge its values.
struct WavesBlock {
  WaveSettings settings;
  bool sound = false;
};

constexpr const char* spectrum_forms = R"("jonswap", "pierson-moskowitz", "regular" or {"table": "FILE.csv"})";

WavesBlock read_waves(const json& j, const fs::path& dir, Problems& p) {
  WavesBlock b;
  WaveSettings& s = b.settings;
  const std::size_t before = p.list().size();
  JsonObject o(j, "/waves", p);
  if (!o.valid()) return b;
  const auto has = [&](const char* key) { return j.contains(key); };

  std::optional<SpectrumKind> kind;
  if (const json* m = o.member("spectrum", true)) {
    const std::string where = o.at("spectrum");
    if (m->is_string()) {
      const std::string name = m->get<std::string>();
      if (name == "jonswap") kind = SpectrumKind::jonswap;
      else if (name == "pierson-moskowitz") kind = SpectrumKind::pierson_moskowitz;
      else if (name == "regular") kind = SpectrumKind::regular;
      else p.add(where, std::string("must be ") + spectrum_forms + " (got \"" + name + "\")");
    } else if (m->is_object()) {
      JsonObject t(*m, where, p);
      const auto file = t.string("table", true);
      t.reject_unknown();
      if (file) {
        kind = SpectrumKind::table;  // a faulty table is reported by referenced(), and the block is not sound
        if (const auto table = referenced(dir / *file, t.at("table"), "spectrum table", p, read_spectrum_table)) {
          s.table_omega = table->omega;
          s.table_density = table->density;
        }
      }
    } else {
      p.add(where, std::string("must be ") + spectrum_forms + " (got " + m->type_name() + ")");
    }
  }
  const auto hs = o.number("hs_m", false), height = o.number("height_m", false);
  const auto tp = o.number("tp_s", false), period = o.number("period_s", false);
  const auto gamma = o.number("gamma", false);
  const auto direction = ranged(o, "direction_deg", false, {-360.0, 360.0});
  const auto directions = o.integer("directions", false);
  const auto spreading_n = o.number("spreading_exponent", false);
  const auto frequencies = o.integer("frequencies", false);
  std::optional<std::array<double, 2>> range;
  if (const json* r = o.member("frequency_range_rad_s", false)) range = read_pair(*r, o.at("frequency_range_rad_s"), "[lo, hi] in rad/s", p);
  const auto spacing = choice<FrequencySpacing>(o, "discretisation", false,
                                                {{"uniform", FrequencySpacing::uniform}, {"equal-energy", FrequencySpacing::equal_energy}});
  const auto jitter = o.boolean("frequency_jitter", false);
  const auto seed = ranged_integer(o, "seed", non_negative);
  const auto doppler = o.boolean("doppler", false);
  const auto sampling = choice<WaveSampling>(o, "sampling", false, {{"distributed", WaveSampling::distributed}, {"hub", WaveSampling::hub}});
  o.reject_unknown();

  // Keys that do not belong with the spectrum, and the ones it needs.
  const auto refuse = [&](const char* key, const std::string& why) {
    if (has(key)) p.add(o.at(key), why);
  };
  const auto need = [&](const char* key, const std::string& what) {
    if (!has(key)) p.add(o.at(key), "is required " + what);
  };
  if (kind == SpectrumKind::regular) {
    refuse("hs_m", "is a spectrum's significant height: a regular wave takes height_m (H, crest to trough)");
    refuse("tp_s", "is a spectrum's peak period: a regular wave takes period_s (T)");
    need("height_m", "for a regular wave (H, crest to trough, m)");
    need("period_s", "for a regular wave (T, s)");
    refuse("gamma", "is JONSWAP's peak enhancement: not for a regular wave");
    for (const char* key : {"frequencies", "frequency_range_rad_s", "discretisation", "frequency_jitter"})
      refuse(key, "must not be given with a regular wave (one component, at period_s)");
    refuse("spreading_exponent", "must not be given with a regular wave (long-crested: one direction)");
    if (directions && *directions > 1)
      p.add(o.at("directions"), "must be 1 for a regular wave (long-crested; got " + std::to_string(*directions) + ")");
  } else if (kind == SpectrumKind::jonswap || kind == SpectrumKind::pierson_moskowitz) {
    const std::string name = kind == SpectrumKind::jonswap ? "a JONSWAP spectrum" : "a Pierson-Moskowitz spectrum";
    refuse("height_m", "is a regular wave's height: a spectrum takes hs_m (the significant height 4 sqrt(m0))");
    refuse("period_s", "is a regular wave's period: a spectrum takes tp_s (the peak period)");
    need("hs_m", "for " + name + " (the significant height Hs, m)");
    need("tp_s", "for " + name + " (the peak period Tp, s)");
    if (kind == SpectrumKind::pierson_moskowitz)
      refuse("gamma", "is JONSWAP's peak enhancement: not for \"pierson-moskowitz\" (JONSWAP with gamma 1)");
  } else if (kind == SpectrumKind::table) {
    for (const char* key : {"hs_m", "tp_s", "height_m", "period_s", "gamma"})
      refuse(key, "must not be given with a spectrum table (the table is used as given: its own Hs and Tp)");
  }
  if (kind && kind != SpectrumKind::regular && has("spreading_exponent") && directions.value_or(1) == 1)
    p.add(o.at("spreading_exponent"), "has no effect with directions 1 (long-crested waves): give directions > 1 for a spread sea");

  b.sound = kind.has_value() && p.list().size() == before;
  if (kind) s.spectrum = *kind;
  if (s.spectrum == SpectrumKind::regular) {
    s.height = height.value_or(0.0);
    s.period = period.value_or(0.0);
    s.frequencies = 1;
  } else if (s.spectrum != SpectrumKind::table) {
    s.height = hs.value_or(0.0);
    s.period = tp.value_or(0.0);
  }
  if (s.spectrum == SpectrumKind::jonswap && gamma) s.gamma = *gamma;
  if (s.spectrum == SpectrumKind::pierson_moskowitz) s.gamma = 1.0;
  s.direction = direction.value_or(0.0) * deg;
  if (directions) s.directions = *directions;
  if (spreading_n) s.spreading_exponent = *spreading_n;
  if (frequencies) s.frequencies = *frequencies;
  s.frequency_range = range;
  if (spacing) s.spacing = *spacing;
  if (jitter) s.frequency_jitter = *jitter;
  if (seed) s.seed = static_cast<unsigned>(*seed);
  if (doppler) s.doppler = *doppler;
  if (sampling) s.sampling = *sampling;
  return b;
}

// The case file's pointer of a wave_problems() field: the table under /waves/spectrum, the height and period
// under the keys their spectrum takes.
std::string wave_pointer(const std::string& field, const WaveSettings& s) {
  if (field.empty() || field == "waves" || field == "/waves") return "/waves";
  if (field.rfind("/waves/", 0) == 0) return field;
  std::string f = field.front() == '/' ? field.substr(1) : field;
  if (f.rfind("table", 0) == 0) return "/waves/spectrum/" + f;
  const bool regular = s.spectrum == SpectrumKind::regular;
  if (f == "hs_m" || f == "height_m") f = regular ? "height_m" : "hs_m";
  else if (f == "tp_s" || f == "period_s") f = regular ? "period_s" : "tp_s";
  return "/waves/" + f;
}

}  // namespace

SimulationCase read_simulation_case(const std::string& path) { return read_case(path).sim; }

MooredCase read_case(const std::string& path) {
  const json j = parse_json_file(path);
  const fs::path dir = fs::path(path).parent_path();
  Problems p;
  MooredCase mc;
  SimulationCase& c = mc.sim;
  JsonObject root(j, "", p);
  if (const auto v = root.integer("schema_version", true); v && *v != 1)
    p.add("/schema_version", "must be 1 (got " + std::to_string(*v) + ")");

  std::optional<BladeFile> blade;
  if (const auto file = root.string("blade", true)) blade = referenced(dir / *file, "/blade", "blade file", p, read_blade_file);
  if (blade) {
    c.env = {blade->fluid, blade->site, {}};
    c.options = blade->model;
  }
  read_site(root, c.env.site, blade.has_value());
  std::optional<WavesBlock> waves;
  if (const json* w = root.member("waves", false)) {
    waves = read_waves(*w, dir, p);
    if (blade && !c.env.site.hub_depth && !j.contains("hub_depth_m"))
      p.add("/waves", "needs the hub depth below the mean free surface (hub_depth_m in the case or the blade file)");
  }
  if (const auto s = root.string("shear", false))
    read_shear(*s, dir, blade ? std::optional(c.env.site) : std::nullopt, c.env.profile, p);

  std::optional<double> duration;
  if (const json* t = root.member("time", true); t && read_time(*t, c.time, p)) duration = c.time.duration;
  if (const json* m = root.member("mesh", false)) {
    JsonObject mo(*m, "/mesh", p);
    c.azimuths = ranged_integer(mo, "azimuths", {4.0, 720.0}).value_or(c.azimuths);
    mo.reject_unknown();
  }
  if (const auto v = choice<InitialWake>(root, "initial_wake", false, {{"zero", InitialWake::zero}, {"steady", InitialWake::steady}}))
    c.initial_wake = *v;
  c.dynamic_wake = root.boolean("dynamic_wake", false).value_or(true);
  if (const auto v = choice<MomentumSpeed>(root, "momentum", false,
                                           {{"normal", MomentumSpeed::normal}, {"total", MomentumSpeed::total}}))
    c.momentum = *v;
  read_options(root, c.options);

  // The rotor speed is scheduled or free: exactly one of the two keys.
  const json* rpm_schedule = root.member(rotor_speed_channel.key, false);
  const json* free_rotor = root.member("rotor", false);
  if (rpm_schedule && free_rotor) p.add("/rotor", "must not be given with /rotor_speed_rpm: the rotor speed is either scheduled or free");
  else if (!rpm_schedule && !free_rotor && root.valid())
    p.add("/rotor_speed_rpm", "is required (or \"rotor\", for a free rotor speed)");
  if (const auto s = read_schedule(root, rotor_speed_channel, false)) c.rotor_speed = *s;
  if (free_rotor) {
    c.rotor_dof = read_rotor_dof(*free_rotor, p);
    c.rotor_inertia = c.rotor_dof->inertia;
  }
  if (const auto inertia = ranged(root, "rotor_inertia_kgm2", false, positive)) {
    if (free_rotor) p.add("/rotor_inertia_kgm2", "must not be given with /rotor (its inertia_kgm2 is the rotor's inertia)");
    else c.rotor_inertia = inertia;
  }

  if (const auto s = read_schedule(root, pitch_channel, false)) c.pitch = *s;
  const auto current = read_schedule(root, current_channel, true);
  if (current) c.current_speed = *current;
  if (const auto s = read_schedule(root, yaw_channel, false)) c.yaw = *s;
  if (blade) c.tilt = Schedule::constant(blade->blade.tilt);
  if (const auto s = read_schedule(root, tilt_channel, false)) c.tilt = *s;
  // The blade file's shaft tilt (within 90°) is the default of the case's, whose rule (|tilt| <= 89°: flow
  // through the disc, model.md §6) it must keep too.
  else if (blade && !(std::fabs(blade->blade.tilt) <= 89.0 * deg * (1.0 + 1e-15)))
    p.add("/tilt_deg", "is required when the blade file's tilt_deg (" + message_number(blade->blade.tilt / deg) +
                           ") lies beyond the case's limit of 89 degrees: give tilt_deg within [-89, 89]");

  const json* body_motion = root.member("body_motion", false);
  if (body_motion) c.body_motion = read_body_motion(*body_motion, dir, p);
  // The moored turbine (model.md §10): a free body instead of body_motion, and lines.
  bool moored_sound = true;
  if (const json* b = root.member("body", false)) {
    mc.body.emplace();
    moored_sound = read_body_block(*b, *mc.body, p) && moored_sound;
  }
  if (const json* m = root.member("mooring", false)) {
    mc.mooring.emplace();
    moored_sound = read_mooring_block(*m, *mc.mooring, p) && moored_sound;
  }
  if (mc.body) {
    if (blade && blade->blade.tilt != 0.0)
      p.add("/blade", "has a shaft tilt_deg of " + message_number(blade->blade.tilt / deg) +
                          ": with /body the body's attitude tilts the rotor (body.initial.attitude_deg.pitch), a blade file's tilt is not used");
    // The body's start is the reference of the shear profile and of the waves' mean rotor position.
    if (j.contains("hub_depth_m") && c.env.site.hub_depth && std::fabs(*c.env.site.hub_depth + mc.body->start.position.z()) > 1e-9)
      p.add("/hub_depth_m", "is " + message_number(*c.env.site.hub_depth) + " m, but /body/initial/position_m starts the rotor at a depth of " +
                                message_number(-mc.body->start.position.z()) + " m: give one (the body's start sets the hub depth)");
    c.env.site.hub_depth = -mc.body->start.position.z();
    c.body_motion.kind = BodyMotion::Kind::external;
    c.tilt = Schedule::constant(0.0);
  }
  if (const json* s = root.member("summary", false)) read_summary(*s, duration, c, p);
  if (waves) {
    c.waves = waves->settings;
    // The values, once the block is sound: against the site's water depth (else deep water) and the current
    // at t = 0 (for Doppler; unknown when its schedule is faulty, then Doppler's check waits for the fix).
    if (waves->sound) {
      WaveSettings s = waves->settings;
      if (!current) s.doppler = false;
      for (const Problem& w : wave_problems(s, c.env.site.water_depth.value_or(inf), current ? current->at(0.0) : 0.0))
        p.add(wave_pointer(w.where, s), w.message);
    }
  }
  if (blade && duration) {  // the mesh's nodes: the rotor's analysis elements x mesh.azimuths
    const double elements = static_cast<double>(blade->blade.analysis_element_count());
    const double nodes = elements * c.azimuths, steps = static_cast<double>(step_count(c.time));
    if (nodes * steps > max_node_steps)
      p.add("/time/duration_s", "the run is " + message_number(steps) + " steps of " + message_number(nodes) + " nodes (" +
                                    message_number(elements) + " elements x " + std::to_string(c.azimuths) + " mesh.azimuths): at most " +
                                    "1e11 node-steps, hours of work (fewer steps, fewer azimuths or elements)");
  }
  root.reject_unknown();
  p.throw_if_any(path);

  c.rotor = make_rotor(blade->blade);
  if ((mc.body || mc.mooring) && moored_sound) {
    const char* attitude = j.contains(yaw_channel.key) ? yaw_channel.key : j.contains(tilt_channel.key) ? tilt_channel.key : nullptr;
    check_moored_case(mc, body_motion != nullptr, attitude, p);
    p.throw_if_any(path);
  }
  return mc;
}

}  // namespace hydrobem::io
