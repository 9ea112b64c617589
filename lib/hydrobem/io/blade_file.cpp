#include "hydrobem/io/blade_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/geometry/rotor.hpp"
#include "hydrobem/io/file_access.hpp"
#include "hydrobem/io/json_object.hpp"
#include "hydrobem/io/model_switches.hpp"
#include "hydrobem/io/output.hpp"

namespace hydrobem::io {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// Physical ranges, generous (README, "Ranges"): any liquid or gas a rotor runs in, from thin air
// (0.1 kg/m3, about 15 km up) to dense brines and muds (3000 kg/m3); viscosity from warm water to oils.
void read_fluid(JsonObject& f, Fluid& fluid, Problems& p) {
  const auto ranged = [&](const char* key, double& field, bool open_low, double lo, double hi) {
    if (const auto v = f.number(key, false)) {
      if (!((open_low ? *v > lo : *v >= lo) && *v <= hi))
        p.add(f.at(key), std::string("must lie within ") + (open_low ? "(" : "[") + message_number(lo) + ", " + message_number(hi) + "] (got " + message_number(*v) + ")");
      field = *v;
    }
  };
  ranged("density_kgpm3", fluid.density, false, 0.1, 3000.0);
  ranged("kinematic_viscosity_m2ps", fluid.kinematic_viscosity, false, 1e-8, 1e-2);
  ranged("vapor_pressure_Pa", fluid.vapor_pressure, false, 0.0, 1e6);
  ranged("atmospheric_pressure_Pa", fluid.atmospheric_pressure, false, 0.0, 1e7);
  ranged("gravity_mps2", fluid.gravity, true, 0.0, 100.0);
  f.reject_unknown();
}

PolarColumns read_columns(JsonObject& c) {
  PolarColumns cols{0, 0, 0, 0, 0};
  const auto col = [&](const char* key, int& field, bool required) {
    if (const auto v = c.integer(key, required)) {
      if (*v < (required ? 1 : 0) || *v > 100) c.problems().add(c.at(key), "must be a column number in [1, 100] (0: absent)");
      field = *v;
    }
  };
  col("alpha", cols.alpha, true);
  col("cl", cols.cl, true);
  col("cd", cols.cd, true);
  col("cm", cols.cm, false);
  col("cp_min", cols.cp_min, false);
  c.reject_unknown();
  return cols;
}

}  // namespace

// Depths within the deepest ocean, 11000 m.
std::optional<std::string> depth_problem(double d) {
  if (!(d >= 0.0)) return "must be >= 0 (got " + message_number(d) + ")";
  if (!(d <= 11000.0)) return "must be <= 11000 m, the deepest ocean (got " + message_number(d) + ")";
  return std::nullopt;
}

void read_elements(const json& e, const std::string& where, Blade& b, Problems& p) {
  // "stations" | {"count": N, "spacing": "uniform" | "cosine"} (model.md §2).
  if (e.is_string()) {
    if (e.get<std::string>() == "stations") b.elements = Elements::stations();
    else p.add(where, "must be \"stations\" or an object {\"count\", \"spacing\"} (got \"" + e.get<std::string>() + "\")");
  } else if (e.is_object()) {
    JsonObject eo(e, where, p);
    ElementSpec spec;
    spec.count = eo.integer("count", true).value_or(1);
    if (const auto sp = eo.string("spacing", false)) {
      if (*sp == "uniform") spec.spacing = Spacing::uniform;
      else if (*sp == "cosine") spec.spacing = Spacing::cosine;
      else p.add(where + "/spacing", "must be \"uniform\" or \"cosine\" (got \"" + *sp + "\")");
    }
    eo.reject_unknown();
    b.elements = spec;
  } else {
    p.add(where, "must be \"stations\" or an object {\"count\", \"spacing\"} (got " + json_excerpt(e) + ")");
  }
}

void read_rotational_correction(const json& rc, const std::string& where, Blade& b, Problems& p) {
  const auto method = [&](const std::string& m, const std::string& at) {
    if (m == "none") b.rotational_correction = RotationalCorrection::none;
    else if (m == "snel") b.rotational_correction = RotationalCorrection::snel;
    else if (m == "du-selig") b.rotational_correction = RotationalCorrection::du_selig;
    else p.add(at, "must be \"none\", \"snel\" or \"du-selig\" (got \"" + m + "\")");
  };
  if (rc.is_string()) method(rc.get<std::string>(), where);
  else if (rc.is_object()) {
    JsonObject ro(rc, where, p);
    if (const auto m = ro.string("method", true)) method(*m, where + "/method");
    if (const auto t = ro.number("tsr", false)) b.rotational_tsr = *t;
    ro.reject_unknown();
  } else {
    p.add(where, "must be a string or an object {\"method\", \"tsr\"}");
  }
}

BladeFile read_blade_file(const std::string& path) {
  const json j = parse_json_file(path);
  Problems p;
  BladeFile bf;
  Blade& b = bf.blade;
  JsonObject root(j, "", p);
  if (const auto v = root.integer("schema_version", true); v && *v != 1)
    p.add("/schema_version", "must be 1 (got " + std::to_string(*v) + ")");
  bf.name = root.string("name", true).value_or("");
  bf.source = root.string("source", false).value_or("");

  if (const json* f = root.member("fluid", false)) {
    JsonObject fo(*f, "/fluid", p);
    read_fluid(fo, bf.fluid, p);
  }
  if (const json* r = root.member("rotor", true)) {
    JsonObject ro(*r, "/rotor", p);
    b.blades = ro.integer("blades", true).value_or(1);
    b.tip_radius = ro.number("tip_radius_m", true).value_or(NAN);
    b.hub_radius = ro.number("hub_radius_m", true).value_or(NAN);
    b.precone = ro.number("precone_deg", false).value_or(0.0) * deg;
    b.tilt = ro.number("tilt_deg", false).value_or(0.0) * deg;
    bf.site.hub_depth = ro.number("hub_depth_m", false);
    bf.site.water_depth = ro.number("water_depth_m", false);
    ro.reject_unknown();
    const auto depth = [&](const std::optional<double>& d, const char* key) {
      const auto why = d ? depth_problem(*d) : std::nullopt;
      if (why) p.add(ro.at(key), *why);
      return !why;
    };
    const bool hub_ok = depth(bf.site.hub_depth, "hub_depth_m");  // not compared when out of range
    if (depth(bf.site.water_depth, "water_depth_m") && hub_ok && bf.site.water_depth && bf.site.hub_depth &&
        !(*bf.site.water_depth > *bf.site.hub_depth))
      p.add("/rotor/water_depth_m", "must be > hub_depth_m");
  }

  // Airfoils first, so that stations can refer to them by name.
  std::map<std::string, std::size_t> airfoil_index;
  if (const json* a = root.member("airfoils", true)) {
    JsonObject ao(*a, "/airfoils", p);
    if (ao.valid()) {
      if (a->empty()) p.add("/airfoils", "at least one airfoil is required");
      for (auto it = a->begin(); it != a->end(); ++it) {
        JsonObject entry(it.value(), ao.at(it.key()), p);
        ao.member(it.key(), false);
        AirfoilRef ref;
        ref.name = it.key();
        ref.file = entry.string("file", true).value_or("");
        if (const json* c = entry.member("columns", false)) {
          JsonObject co(*c, entry.at("columns"), p);
          ref.read.columns = read_columns(co);
        }
        entry.reject_unknown();
        airfoil_index[ref.name] = bf.airfoils.size();
        bf.airfoils.push_back(std::move(ref));
      }
    }
  }

  if (const json* s = root.member("stations", true)) {
    if (!s->is_array()) p.add("/stations", "must be an array of stations");
    else
      for (std::size_t i = 0; i < s->size(); ++i) {
        JsonObject so((*s)[i], "/stations/" + std::to_string(i), p);
        Station st;
        st.r = so.number("r_m", true).value_or(NAN);
        st.chord = so.number("chord_m", true).value_or(NAN);
        st.twist = so.number("twist_deg", true).value_or(0.0) * deg;
        const auto name = so.string("airfoil", true);
        st.airfoil = 0;  // an unknown name is reported here, once
        if (name) {
          const auto it = airfoil_index.find(*name);
          if (it != airfoil_index.end()) st.airfoil = it->second;
          else {
            std::string known;
            for (const auto& [k, v] : airfoil_index) known += (known.empty() ? "" : ", ") + k;
            p.add(so.at("airfoil"), "unknown airfoil '" + *name + "' (defined: " + known + ")");
          }
        }
        so.reject_unknown();
        b.stations.push_back(st);
      }
  }

  if (const json* rc = root.member("rotational_correction", false)) read_rotational_correction(*rc, "/rotational_correction", b, p);

  if (const json* e = root.member("elements", false)) read_elements(*e, "/elements", b, p);
  if (const json* m = root.member("model", false)) {
    JsonObject mo(*m, "/model", p);
    read_model_switches(mo, bf.model);
    mo.reject_unknown();
    bf.model_stated = true;
  }
  root.reject_unknown();

  // Rules on the assembled blade (airfoils stand in by name until their polars are read). Fields the
  // schema pass already reported (missing, mistyped) are not reported again.
  for (const auto& ref : bf.airfoils) b.airfoils.push_back(Polar{ref.name, {}});
  const std::vector<Problem> schema = p.list();
  for (const auto& prob : validate(b)) {
    const bool seen = std::any_of(schema.begin(), schema.end(), [&](const Problem& q) { return q.where == prob.where; });
    if (!seen) p.add(prob.where, prob.message);
  }
  p.throw_if_any(path);

  // Polars, resolved relative to the blade file; every unreadable one is reported.
  const fs::path dir = fs::path(path).parent_path();
  const ViternaOptions extension = default_extension(b);
  for (std::size_t i = 0; i < bf.airfoils.size(); ++i) {
    const auto& ref = bf.airfoils[i];
    const fs::path file = dir / ref.file;
    const std::string where = pointer_join("/airfoils", ref.name) + "/file";
    if (const auto why = unreadable(file, "polar file")) {
      p.add(where, *why);
      continue;
    }
    try {
      b.airfoils[i] = read_polar(file.string(), ref.read);
      b.airfoils[i].name = ref.name;
      for (std::size_t t = 0; t < b.airfoils[i].tables.size(); ++t)
        if (const auto why = extension_problem(b.airfoils[i].tables[t], extension))
          p.add(where, "'" + ref.file + "' table " + std::to_string(t + 1) + " cannot be extended to 360 degrees: " + *why);
    } catch (const InputError& e) {
      p.append(e);
    }
  }
  p.throw_if_any(path);
  return bf;
}

std::string blade_file_json(const BladeFile& bf) {
  const Blade& b = bf.blade;
  nlohmann::ordered_json j;
  j["schema_version"] = 1;
  j["name"] = bf.name;
  if (!bf.source.empty()) j["source"] = bf.source;
  j["fluid"] = {{"density_kgpm3", bf.fluid.density},
                {"kinematic_viscosity_m2ps", bf.fluid.kinematic_viscosity},
                {"vapor_pressure_Pa", bf.fluid.vapor_pressure},
                {"atmospheric_pressure_Pa", bf.fluid.atmospheric_pressure},
                {"gravity_mps2", bf.fluid.gravity}};
  nlohmann::ordered_json rotor = {{"blades", b.blades},
                {"tip_radius_m", b.tip_radius},
                {"hub_radius_m", b.hub_radius},
                {"precone_deg", degrees_reading_back(b.precone)},
                {"tilt_deg", degrees_reading_back(b.tilt)}};
  if (bf.site.hub_depth) rotor["hub_depth_m"] = *bf.site.hub_depth;
  if (bf.site.water_depth) rotor["water_depth_m"] = *bf.site.water_depth;
  j["rotor"] = rotor;
  auto stations = nlohmann::ordered_json::array();
  for (const auto& s : b.stations)
    stations.push_back({{"r_m", s.r}, {"chord_m", s.chord}, {"twist_deg", degrees_reading_back(s.twist)}, {"airfoil", bf.airfoils[s.airfoil].name}});
  j["stations"] = stations;
  auto airfoils = nlohmann::ordered_json::object();
  for (const auto& a : bf.airfoils) {
    nlohmann::ordered_json entry = {{"file", a.file}};
    if (a.read.columns) {
      const auto& c = *a.read.columns;
      entry["columns"] = {{"alpha", c.alpha}, {"cl", c.cl}, {"cd", c.cd}, {"cm", c.cm}, {"cp_min", c.cp_min}};
    }
    airfoils[a.name] = entry;
  }
  j["airfoils"] = airfoils;
  if (b.rotational_correction != RotationalCorrection::none)
    j["rotational_correction"] = {{"method", b.rotational_correction == RotationalCorrection::snel ? "snel" : "du-selig"},
                                  {"tsr", b.rotational_tsr}};
  if (b.elements.interpolated())
    j["elements"] = {{"count", b.elements.spec.count}, {"spacing", b.elements.spec.spacing == Spacing::uniform ? "uniform" : "cosine"}};
  else if (b.elements.source == Elements::Source::stations)
    j["elements"] = "stations";
  if (bf.model_stated) j["model"] = model_switches_json(bf.model);
  return j.dump(2) + "\n";
}

}  // namespace hydrobem::io
