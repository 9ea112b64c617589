#pragma once
// The blade file (JSON, schema_version 1): rotor, stations, airfoils, optional elements, model switches,
// fluid and site.
#include <optional>
#include <string>
#include <vector>

#include "hydrobem/bem/options.hpp"
#include "hydrobem/geometry/blade.hpp"
#include "hydrobem/inflow/fluid.hpp"
#include "hydrobem/io/polar_file.hpp"
#include <nlohmann/json.hpp>

namespace hydrobem::io {

struct AirfoilRef {
  std::string name;
  std::string file;  // as written in the blade file (relative to it)
  PolarReadOptions read;
};

struct BladeFile {
  std::string name, source;
  Blade blade;
  Fluid fluid;
  Site site;
  std::vector<AirfoilRef> airfoils;  // parallel to blade.airfoils
  // The "model" block: the steady switches the rotor was made or fitted with, the defaults of every
  // command that solves it (flags and case/study files override them). Unstated keys keep BemOptions'.
  BemOptions model;
  bool model_stated = false;  // the file has a "model" block (written back only then)
};

// Why a hub or water depth (m) is out of the blade file's range, or nullopt (the case file's overrides too).
std::optional<std::string> depth_problem(double depth);

// A "rotational_correction" value at `where` (model.md §2): "none" | "snel" | "du-selig" | {"method": ..., "tsr": λ},
// into the blade's method and λ (unchanged where absent); problems added, naming `where`.
void read_rotational_correction(const nlohmann::json& value, const std::string& where, Blade& b, Problems& p);
// An "elements" value at `where` (model.md §2): "stations" | {"count": N, "spacing": "uniform" | "cosine"},
// into the blade's elements; problems added, naming `where` (the count's range is validate()'s).
void read_elements(const nlohmann::json& value, const std::string& where, Blade& b, Problems& p);

// Parses, validates (every problem collected) and loads the polars it names.
BladeFile read_blade_file(const std::string& path);

// Writes a blade file whose airfoil paths are `airfoils[i].file` (relative to the output).
std::string blade_file_json(const BladeFile& bf);

}  // namespace hydrobem::io
