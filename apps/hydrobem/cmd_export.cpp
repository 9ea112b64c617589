// hydrobem export aerodyn: a blade file → an AeroDyn v15 blade file, one AirfoilInfo file per airfoil and a
// note of what AeroDyn keeps in other files; the inverse of `import aerodyn`.
#include <filesystem>
#include <memory>
#include <cctype>
#include <set>

#include "cli_common.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/aerodyn_blade.hpp"
#include "hydrobem/io/file_access.hpp"
#include "hydrobem/io/output.hpp"
#include "hydrobem/io/polar_write.hpp"

namespace hydrobem::cli {

namespace fs = std::filesystem;

namespace {

struct ExportArgs {
  std::string blade, dir;
};

std::string num(double v) {
  std::string s;
  io::append_number(s, v);
  return s;
}

// A file name's stem from a name: letters, digits, '-', '_' and '.' kept, anything else '_'.
std::string file_stem(const std::string& name) {
  std::string s = name.empty() ? std::string("airfoil") : name;
  for (auto& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  return s;
}

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// AeroDyn's first node sits at the blade root (it requires BlSpn(1) = 0) and its last at the tip (the tip
// radius is hub radius + BlSpn(N)), so stations that stop short of either end gain an end node with the
// end station's chord, twist and airfoil. With tip and hub loss on, F = 0 there and the node carries no
// load (model.md §3): the span integral, and so `curve`, is unchanged.
std::vector<io::AeroDynNode> nodes_of(const Blade& b, bool& added_hub, bool& added_tip) {
  const auto node = [&](double r, const Station& s) {
    io::AeroDynNode n;
    n.span = io::span_reading_back(b.hub_radius, r);
    n.twist = s.twist;
    n.chord = s.chord;
    n.airfoil_id = static_cast<int>(s.airfoil) + 1;
    return n;
  };
  std::vector<io::AeroDynNode> nodes;
  added_hub = b.stations.front().r > b.hub_radius;
  added_tip = b.stations.back().r < b.tip_radius;
  if (added_hub) nodes.push_back(node(b.hub_radius, b.stations.front()));
  for (const auto& s : b.stations) nodes.push_back(node(s.r, s));
  if (added_tip) nodes.push_back(node(b.tip_radius, b.stations.back()));
  return nodes;
}

int run_aerodyn(const ExportArgs& a) {
  const io::BladeFile bf = io::read_blade_file(a.blade);
  const Blade& b = bf.blade;
  const std::string name = file_stem(fs::path(a.blade).stem().string());
  const std::string blade_dat = name + "_AeroDyn_Blade.dat";
  const std::string from = fs::path(a.blade).filename().string();

  // What neither AeroDyn's blade and airfoil files nor `import aerodyn` can carry.
  std::vector<std::string> lost;
  if (b.rotational_correction != RotationalCorrection::none)
    lost.push_back("the rotational correction (apply it to the polars first: hydrobem polar correct3d)");
  if (b.elements.interpolated())
    lost.push_back("the interpolated analysis elements (" + std::to_string(b.elements.spec.count) +
                   "): AeroDyn's nodes are its elements, and the stations become them");
  if (b.tilt != 0.0) lost.push_back("the tilt " + num(io::degrees_reading_back(b.tilt)) + " deg (ElastoDyn ShftTilt)");
  const Fluid water;
  if (bf.fluid.vapor_pressure != water.vapor_pressure || bf.fluid.atmospheric_pressure != water.atmospheric_pressure ||
      bf.fluid.gravity != water.gravity)
    lost.push_back("the vapour pressure, atmospheric pressure and gravity (import aerodyn uses the defaults)");

  bool added_hub = false, added_tip = false;
  const auto nodes = nodes_of(b, added_hub, added_tip);

  // One AirfoilInfo file per airfoil, in BlAFID order, named after the airfoil (unique).
  std::vector<std::string> af_files;
  std::set<std::string> taken{blade_dat};
  for (std::size_t i = 0; i < bf.airfoils.size(); ++i) {
    std::string stem = file_stem(bf.airfoils[i].name);
    if (taken.count(stem + ".dat")) stem += "_" + std::to_string(i + 1);
    taken.insert(stem + ".dat");
    af_files.push_back(stem + ".dat");
  }
  std::vector<std::string> texts;
  for (std::size_t i = 0; i < bf.airfoils.size(); ++i) {
    std::vector<std::string> dropped;
    // The tables as the blade file's polar holds them; the loader extends them to 360° again on import.
    texts.push_back(io::polar_aerodyn(b.airfoils[i], "airfoil '" + bf.airfoils[i].name + "' of " + from +
                                                          " (" + bf.airfoils[i].file + "), by hydrobem export aerodyn",
                                      dropped));
    for (const auto& c : dropped)
      lost.push_back("column " + c + " of airfoil '" + bf.airfoils[i].name + "' (AeroDyn files cannot mark values as unavailable)");
  }

  std::string note = "# " + name + ": AeroDyn v15 export of " + from + "\n\n";
  note += "`hydrobem export aerodyn` wrote " + blade_dat + " (" + std::to_string(nodes.size()) +
          " nodes, BlSpn = r - hub radius) and one AirfoilInfo v1.01 file per airfoil, from \"" + bf.name + "\".\n";
  note += "AeroDyn keeps the rest of the rotor in other files:\n\n";
  note += "- blades: " + std::to_string(b.blades) + " (ElastoDyn NumBl)\n";
  note += "- hub radius: " + num(b.hub_radius) + " m (ElastoDyn HubRad); tip radius " + num(b.tip_radius) + " m\n";
  note += "- precone: " + num(io::degrees_reading_back(b.precone)) + " deg (ElastoDyn PreCone)\n";
  note += "- tilt: " + num(io::degrees_reading_back(b.tilt)) + " deg (ElastoDyn ShftTilt)\n";
  note += "- fluid: density " + num(bf.fluid.density) + " kg/m3, kinematic viscosity " + num(bf.fluid.kinematic_viscosity) +
          " m2/s, vapour pressure " + num(bf.fluid.vapor_pressure) + " Pa, atmospheric pressure " +
          num(bf.fluid.atmospheric_pressure) + " Pa (AeroDyn AirDens, KinVisc, Pvap, Patm)\n";
  if (bf.site.hub_depth) note += "- hub depth: " + num(*bf.site.hub_depth) + " m\n";
  if (bf.site.water_depth) note += "- water depth: " + num(*bf.site.water_depth) + " m (AeroDyn FluidDepth)\n";
  note += "- airfoils in BlAFID order (AeroDyn AFNames):";
  for (const auto& f : af_files) note += " " + f;
  note += "\n";
  if (added_hub || added_tip)
    note += std::string("- nodes added at the ") + (added_hub && added_tip ? "hub and the tip" : added_hub ? "hub" : "tip") +
            " (AeroDyn needs BlSpn(1) = 0 and ends the blade at its last node); with tip and hub loss on they carry no load\n";
  for (const auto& l : lost) note += "- not carried over: " + l + "\n";
  note += "\nBack to a hydrobem blade file (its `curve` output is the original's):\n\n```sh\nhydrobem import aerodyn " + blade_dat +
          " --airfoils";
  for (const auto& f : af_files) note += " " + f;
  note += " \\\n  --blades " + std::to_string(b.blades) + " --hub-radius " + num(b.hub_radius);
  if (b.precone != 0.0) note += " --precone " + num(io::degrees_reading_back(b.precone));
  note += " --density " + num(bf.fluid.density) + " --viscosity " + num(bf.fluid.kinematic_viscosity);
  if (bf.site.hub_depth) note += " --hub-depth " + num(*bf.site.hub_depth);
  if (bf.site.water_depth) note += " --water-depth " + num(*bf.site.water_depth);
  note += " \\\n  --name " + shell_quoted(bf.name) + " -o " + name + ".json\n```\n";
  note += "\nAdd `\"elements\": \"stations\"` to that file to keep the nodes as the analysis elements without curve's "
          "discretisation notice.\n";

  std::error_code ec;
  if (fs::exists(a.dir, ec) && !fs::is_directory(a.dir, ec)) bad("-o", "'" + a.dir + "' exists and is not a directory");
  fs::create_directories(a.dir, ec);
  if (ec) bad("-o", "cannot create the directory '" + a.dir + "': " + io::refusal(a.dir, ec));
  // Every file written whole, and none committed unless all could be written.
  std::vector<std::unique_ptr<io::OutputFile>> out;
  const auto add = [&](const std::string& file, const std::string& text) {
    out.push_back(std::make_unique<io::OutputFile>((fs::path(a.dir) / file).string(), "-o"));
    out.back()->write(text);
  };
  add(blade_dat, io::aerodyn_blade_text(nodes, "\"" + bf.name + "\" from " + from + ", by hydrobem export aerodyn"));
  for (std::size_t i = 0; i < af_files.size(); ++i) add(af_files[i], texts[i]);
  add(name + "_README.md", note);
  for (auto& f : out) f->commit();
  for (const auto& l : lost) std::fprintf(stderr, "hydrobem export: %s: not carried over: %s\n", a.blade.c_str(), l.c_str());
  return 0;
}

}  // namespace

Command add_export(CLI::App& root) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* exp = root.add_subcommand("export", "Write hydrobem blade files in other codes' formats");
  exp->require_subcommand(1);
  CLI::App* app = exp->add_subcommand("aerodyn", "Blade JSON → AeroDyn v15 blade file, AirfoilInfo files and a note (the inverse of import aerodyn)");
  app->add_option("blade", args->blade, "Blade file (JSON)")->required()->check(readable_file("blade file"));
  app->add_option("-o,--output", args->dir, "Output directory (created if missing)")->required();
  app->footer("Writes DIR/<stem>_AeroDyn_Blade.dat, DIR/<airfoil>.dat per airfoil and DIR/<stem>_README.md with the "
              "hub radius, blades, precone and fluid (kept in other AeroDyn/ElastoDyn files) and the import command back.");
  return {exp, [args] { return run_aerodyn(*args); }};
}

}  // namespace hydrobem::cli
