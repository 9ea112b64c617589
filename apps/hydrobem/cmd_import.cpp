// hydrobem import aerodyn: an AeroDyn v15 blade file and its airfoil files → a hydrobem blade file.
#include <filesystem>
#include <memory>

#include "cli_common.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/aerodyn_blade.hpp"
#include "hydrobem/io/output.hpp"

namespace hydrobem::cli {

namespace fs = std::filesystem;

namespace {

struct ImportArgs {
  std::string blade_dat, output;
  std::vector<std::string> airfoils;
  std::string name;
  int blades = 0;
  double hub_radius = -1.0, precone = 0.0, density = 1025.0, viscosity = 1.06e-6;
  std::optional<double> hub_depth, water_depth;
};

int run(const ImportArgs& a) {
  if (a.blades < 1) throw InputError("command line", "--blades", "must be >= 1 (got " + std::to_string(a.blades) + ")");
  require_range(a.hub_radius, "--hub-radius", 0.0, 1e4);
  require_range(a.density, "--density", 1e-6, 1e5);
  require_range(a.viscosity, "--viscosity", 1e-12, 1.0);
  const auto nodes = io::read_aerodyn_blade(a.blade_dat);

  io::BladeFile bf;
  bf.name = a.name.empty() ? fs::path(a.blade_dat).stem().string() : a.name;
  bf.source = "imported from AeroDyn blade file " + fs::path(a.blade_dat).filename().string();
  bf.fluid.density = a.density;
  bf.fluid.kinematic_viscosity = a.viscosity;
  bf.site.hub_depth = a.hub_depth;
  bf.site.water_depth = a.water_depth;
  Blade& b = bf.blade;
  b.blades = a.blades;
  b.hub_radius = a.hub_radius;
  b.precone = a.precone * deg;  // as the blade-file reader converts, so precones round-trip through export
  b.tip_radius = a.hub_radius + nodes.back().span;

  io::OutputFile out(a.output, "-o");  // before the airfoil paths are made relative to its directory
  const fs::path out_dir = fs::absolute(fs::path(a.output)).parent_path();
  for (const auto& file : a.airfoils) {
    Polar p = io::read_polar(file);  // validates; names the airfoil file and line on error
    io::AirfoilRef ref;
    ref.name = fs::path(file).stem().string();
    ref.file = fs::relative(fs::absolute(file), out_dir).generic_string();
    bf.airfoils.push_back(ref);
    b.airfoils.push_back(std::move(p));
  }
  Problems problems;
  for (const auto& n : nodes) {
    if (n.airfoil_id > static_cast<int>(a.airfoils.size()))
      problems.add("line " + std::to_string(n.line),
                   "BlAFID = " + std::to_string(n.airfoil_id) + " but only " + std::to_string(a.airfoils.size()) + " --airfoils were given");
    b.stations.push_back({a.hub_radius + n.span, n.chord, n.twist, static_cast<std::size_t>(std::max(0, n.airfoil_id - 1))});
  }
  problems.throw_if_any(a.blade_dat);
  // Rules of the blade file; report them against the AeroDyn file's lines.
  for (const auto& p : validate(b)) {
    const auto pos = p.where.find("/stations/");
    if (pos != std::string::npos) {
      const std::size_t i = std::stoul(p.where.substr(pos + 10));
      problems.add("line " + std::to_string(nodes[i].line), p.where + " " + p.message);
    } else {
      problems.add(p.where, p.message);
    }
  }
  problems.throw_if_any(a.blade_dat);

  out.write(io::blade_file_json(bf));
  out.commit();
  return 0;
}

}  // namespace

Command add_import(CLI::App& root) {
  auto args = std::make_shared<ImportArgs>();
  CLI::App* imp = root.add_subcommand("import", "Convert other codes' rotor files to hydrobem blade files");
  imp->require_subcommand(1);
  CLI::App* app = imp->add_subcommand("aerodyn", "AeroDyn v15 blade file (BlSpn, BlTwist, BlChord, BlAFID) → blade JSON");
  app->add_option("blade", args->blade_dat, "AeroDyn blade file")->required()->check(readable_file("AeroDyn blade file"));
  app->add_option("--airfoils", args->airfoils, "Airfoil files in BlAFID order (AeroDyn, JSON or CSV polars)")->required();
  app->add_option("--blades", args->blades, "Number of blades")->required();
  app->add_option("--hub-radius", args->hub_radius, "Hub radius (m); r = hub radius + BlSpn")->required();
  app->add_option("--precone", args->precone, "Precone (deg)")->default_str("0");
  app->add_option("--density", args->density, "Fluid density (kg/m3)")->default_str("1025");
  app->add_option("--viscosity", args->viscosity, "Kinematic viscosity (m2/s)")->default_str("1.06e-6");
  app->add_option("--hub-depth", args->hub_depth, "Hub depth below the mean free surface (m)");
  app->add_option("--water-depth", args->water_depth, "Water depth (m)");
  app->add_option("--name", args->name, "Rotor name (default: the file's stem)");
  app->add_option("-o,--output", args->output, "Output blade file (JSON)")->required();
  // The command runs when `import aerodyn` was given; `import` alone is a usage error.
  return {imp, [args] { return run(*args); }};
}

}  // namespace hydrobem::cli
