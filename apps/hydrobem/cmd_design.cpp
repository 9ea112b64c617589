// hydrobem design: the classical optimum rotor (model.md §9) at a design TSR, written as a blade file.
#include <filesystem>
#include <deque>
#include <map>
#include <memory>

#include "cli_common.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/blade_file.hpp"
#include "hydrobem/io/file_access.hpp"
#include "hydrobem/io/output.hpp"
#include "hydrobem/io/polar_file.hpp"
#include "hydrobem/io/polar_write.hpp"
#include "hydrobem/io/text.hpp"
#include "hydrobem/optimize/design.hpp"
#include "hydrobem/polar/viterna.hpp"

namespace hydrobem::cli {

namespace fs = std::filesystem;

namespace {

struct DesignArgs {
  double tsr = 0.0, tip_radius = 0.0, hub_radius = 0.0;
  int blades = 0, elements = 20;
  std::string airfoils, method = "schmitz", alpha_design = "best-ld", fluid = "seawater", name, output;
  std::string rotational = "none";
  double rotational_tsr = 0.0;  // 0: the design TSR
};

std::string num(double v) {
  std::string s;
  io::append_number(s, v);
  return s;
}

struct SpecEntry {
  double r_over_R = 0.0;
  std::string file;
};

// "x:file,x:file,...": r/R and a polar file (any format read_polar reads), paths as given.
std::vector<SpecEntry> parse_spec(const std::string& spec) {
  std::vector<SpecEntry> out;
  for (const auto item : io::tokens(spec, ",")) {
    const auto colon = item.find(':');
    const auto x = colon == std::string_view::npos ? std::nullopt : io::parse_number(item.substr(0, colon));
    if (!x || colon + 1 >= item.size())
      bad("--airfoils", "expected r/R:polar-file[,r/R:polar-file...] (got '" + std::string(item) + "' in '" + spec + "')");
    out.push_back({*x, std::string(item.substr(colon + 1))});
  }
  if (out.empty() || spec.back() == ',' || spec.front() == ',' || spec.find(",,") != std::string::npos)
    bad("--airfoils", "expected r/R:polar-file[,r/R:polar-file...] (got '" + spec + "')");
  return out;
}

// The design's field names (optimize/design.hpp) as this command's options.
std::string option_of(const std::string& field) {
  static const std::map<std::string, std::string> options = {
      {"tsr", "--tsr"}, {"blades", "--blades"}, {"tip_radius", "--tip-radius"}, {"hub_radius", "--hub-radius"},
      {"stations", "--elements"}, {"alpha_design", "--alpha-design"}};
  const auto it = options.find(field);
  return it != options.end() ? it->second : "--airfoils";
}

int run(const DesignArgs& a) {
  DesignSettings s;
  s.tsr = a.tsr;
  s.blades = a.blades;
  s.tip_radius = a.tip_radius;
  s.hub_radius = a.hub_radius;
  s.stations = a.elements;
  {  // the blade file's words, read as the blade file reads them (CLI11 has checked the word)
    Blade read;
    Problems unused;
    io::read_rotational_correction(nlohmann::json(a.rotational), "--rotational-correction", read, unused);
    s.rotational_correction = read.rotational_correction;
  }
  s.rotational_tsr = a.rotational_tsr > 0.0 ? a.rotational_tsr : a.tsr;
  s.method = a.method == "betz" ? DesignMethod::betz : DesignMethod::schmitz;
  if (a.alpha_design != "best-ld") {
    const auto v = io::parse_number(a.alpha_design);
    if (!v) bad("--alpha-design", "must be best-ld or an angle in degrees (got '" + a.alpha_design + "')");
    s.alpha_design = *v * deg;
  }
  const auto spec = parse_spec(a.airfoils);
  for (std::size_t i = 0; i < spec.size(); ++i) {
    const SpecEntry& e = spec[i];
    if (const auto why = io::unreadable(e.file, "polar file")) bad("--airfoils", *why);
    s.airfoil_r_over_R.push_back(e.r_over_R);
    s.airfoils.push_back(io::read_polar(e.file));  // names the file and line on error
    // Named by the file's stem, made unique: the blade file's names, and those of the blends made from them.
    std::string name = fs::path(e.file).stem().string();
    for (std::size_t k = 0; k < i; ++k)
      if (s.airfoils[k].name == name) name += "_" + std::to_string(i + 1);
    s.airfoils.back().name = name;
  }
  Problems problems;
  for (const auto& p : validate(s)) {
    const auto slash = p.where.find('/');
    const std::string which = slash == std::string::npos ? "" : " (" + spec[std::stoul(p.where.substr(slash + 1))].file + ")";
    problems.add(option_of(p.where), p.message + which);
  }
  problems.throw_if_any("command line");

  io::BladeFile bf;
  bf.blade = design_blade(s);
  // The loader extends every table to 360° (Viterna, AR from the designed chord); say now if one cannot be.
  const ViternaOptions extension = default_extension(bf.blade);
  for (std::size_t i = 0; i < bf.blade.airfoils.size(); ++i)
    for (std::size_t t = 0; t < bf.blade.airfoils[i].tables.size(); ++t)
      if (const auto why = extension_problem(bf.blade.airfoils[i].tables[t], extension))
        problems.add("--airfoils", "'" + (i < spec.size() ? spec[i].file : bf.blade.airfoils[i].name) + "' table " +
                                       std::to_string(t + 1) + " cannot be extended to 360 degrees: " + *why);
  const bool blends = bf.blade.airfoils.size() > spec.size();
  if (blends && a.output == "-")
    problems.add("--output", "this design blends airfoils between stations and writes the blends beside the blade "
                             "file: give a file, not '-'");
  problems.throw_if_any("command line");

  bf.name = a.name.empty() ? (a.output == "-" ? std::string("design") : fs::path(a.output).stem().string()) : a.name;
  bf.source = "hydrobem design --tsr " + num(a.tsr) + " --blades " + std::to_string(a.blades) + " --tip-radius " +
              num(a.tip_radius) + " --hub-radius " + num(a.hub_radius) + " --airfoils " + a.airfoils + " --method " +
              a.method + " --alpha-design " + a.alpha_design + " --elements " + std::to_string(a.elements) + " --fluid " + a.fluid +
              (a.rotational == "none" ? std::string() : " --rotational-correction " + a.rotational + " --rotational-tsr " + num(s.rotational_tsr));
  if (a.fluid == "freshwater") bf.fluid = {998.0, 1.0e-6, 2339.0, 101325.0, 9.81};  // 20 °C
  // Airfoil paths relative to the output's directory; the blends go to <stem>_airfoils/ beside the blade
  // file, so that it stands on its own.
  const fs::path out_dir = a.output == "-" ? fs::current_path() : fs::absolute(fs::path(a.output)).parent_path();
  const fs::path folder = fs::path(a.output).stem().string() + "_airfoils";
  io::OutputFile out(a.output, "-o");  // a path the system refuses fails before any blend is written
  std::deque<io::OutputFile> blend_files;  // committed with the blade file, after it is complete
  for (std::size_t i = 0; i < bf.blade.airfoils.size(); ++i) {
    const Polar& p = bf.blade.airfoils[i];
    io::AirfoilRef ref;
    ref.name = p.name;
    if (i < spec.size()) {
      ref.file = fs::relative(fs::absolute(spec[i].file), out_dir).generic_string();
    } else {
      ref.file = (folder / (ref.name + ".json")).generic_string();
      if (blend_files.empty()) io::create_output_directory(out_dir / folder, "-o");
      blend_files.emplace_back((out_dir / ref.file).string(), "-o");
      blend_files.back().write(io::polar_json(p));
    }
    bf.airfoils.push_back(ref);
  }
  out.write(io::blade_file_json(bf));
  for (auto& f : blend_files) f.commit();
  out.commit();
  return 0;
}

}  // namespace

Command add_design(CLI::App& root) {
  auto a = std::make_shared<DesignArgs>();
  CLI::App* app = root.add_subcommand("design", "The classical optimum rotor (Betz or Glauert/Schmitz chord and twist) as a blade file");
  app->add_option("--tsr", a->tsr, "Design tip-speed ratio λ")->required();
  app->add_option("--blades", a->blades, "Number of blades")->required();
  app->add_option("--tip-radius", a->tip_radius, "Tip radius R (m)")->required();
  app->add_option("--hub-radius", a->hub_radius, "Hub radius (m): the first station")->required();
  app->add_option("--airfoils", a->airfoils, "r/R:polar-file,... along the span (JSON, CSV or AeroDyn polars), blended "
                                             "linearly in r/R between them; blends are written to <stem>_airfoils/")->required();
  app->add_option("--method", a->method, "schmitz (with wake rotation) or betz (a = 1/3, none)")
      ->check(CLI::IsMember({"schmitz", "betz"}))->default_str("schmitz");
  app->add_option("--alpha-design", a->alpha_design, "Design angle of attack: best-ld (each polar's best cl/cd in its "
                                                     "first table) or degrees")->default_str("best-ld");
  app->add_option("--elements", a->elements, "Stations, cosine-spaced from hub to tip; they are the elements")->default_str("20");
  app->add_option("--rotational-correction", a->rotational, "none, du-selig or snel: written to the blade, applied per "
                                                           "element by every analysis (the design angles are the 2-D polars')")
      ->check(CLI::IsMember({"none", "du-selig", "snel"}))->default_str("none");
  app->add_option("--rotational-tsr", a->rotational_tsr, "Du-Selig's λ (default the design TSR)");
  app->add_option("--fluid", a->fluid, "seawater (1025 kg/m3) or freshwater (998 kg/m3)")
      ->check(CLI::IsMember({"seawater", "freshwater"}))->default_str("seawater");
  app->add_option("--name", a->name, "Rotor name (default: the output's stem)");
  app->add_option("-o,--output", a->output, "Output blade file (JSON)")->required();
  app->footer("Twist θ = φ − α_d at pitch 0, φ and chord from momentum theory without tip loss (model.md §9); "
              "the analysis (curve, loads, ...) adds the losses.");
  return {app, [a] { return run(*a); }};
}

}  // namespace hydrobem::cli
