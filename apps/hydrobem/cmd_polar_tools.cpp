// hydrobem polar extend | correct3d | convert | info: read a polar file, transform it, write it
// (model.md §2). The output format follows the output's extension.
#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/output.hpp"
#include "hydrobem/io/polar_file.hpp"
#include "hydrobem/io/polar_write.hpp"
#include "hydrobem/io/text.hpp"
#include "hydrobem/polar/polar_info.hpp"
#include "hydrobem/polar/rotational.hpp"
#include "hydrobem/polar/viterna.hpp"

namespace hydrobem::cli {

namespace fs = std::filesystem;

void write_polar_file(const std::string& path, const Polar& polar, const std::string& step) {
  // The provenance chain: what made the input, then this step.
  const std::string source = polar.source.empty() ? step : polar.source + "; then " + step;
  const std::string ext = io::lower(fs::path(path).extension().string());
  std::string text;
  if (ext == ".json") text = io::polar_json(polar, {{"source", source}});
  else if (ext == ".csv") text = io::polar_csv(polar);
  else if (ext == ".dat") {
    std::vector<std::string> dropped;
    text = io::polar_aerodyn(polar, source, dropped);
    for (const auto& c : dropped)
      std::fprintf(stderr, "hydrobem polar: %s: column %s left out: AeroDyn files cannot mark values as unavailable "
                   "(write .json or .csv to keep it)\n", path.c_str(), c.c_str());
  } else {
    throw InputError("command line", "-o", "the output must end in .json, .csv or .dat (AeroDyn), got '" + path + "'");
  }
  io::OutputFile out(path, "-o");
  out.write(text);
  out.commit();
}

namespace {

std::string quoted_command(const std::string& tool, const std::string& in, const std::string& args) {
  return "hydrobem polar " + tool + " " + fs::path(in).filename().string() + args;
}

std::string num(double v) {
  std::string s;
  io::append_number(s, v);
  return s;
}

struct ExtendArgs {
  std::string in, out;
  std::optional<double> cd_max, aspect_ratio, alpha_stall;
};

int run_extend(const ExtendArgs& a) {
  ViternaOptions o;
  std::string args;
  if (a.cd_max) require_range(*a.cd_max, "--cd-max", 0.01, 10.0), o.cd_max = *a.cd_max, args += " --cd-max " + num(*a.cd_max);
  if (a.aspect_ratio) require_range(*a.aspect_ratio, "--aspect-ratio", 0.1, 1e4), o.aspect_ratio = *a.aspect_ratio,
                      args += " --aspect-ratio " + num(*a.aspect_ratio);
  if (a.alpha_stall) require_range(*a.alpha_stall, "--alpha-stall", 0.1, 89.9), o.alpha_stall = *a.alpha_stall * deg,
                     args += " --alpha-stall " + num(*a.alpha_stall);
  Polar p = io::read_polar(a.in);
  Problems problems;
  for (std::size_t t = 0; t < p.tables.size(); ++t) {
    if (const auto why = extension_problem(p.tables[t], o)) problems.add("table " + std::to_string(t + 1), *why);
    else p.tables[t] = extend_360(p.tables[t], o);
  }
  problems.throw_if_any(a.in);
  write_polar_file(a.out, p, quoted_command("extend", a.in, args));
  return 0;
}

struct Correct3dArgs {
  std::string in, out, method;
  double r_over_R = 0.0, c_over_r = 0.0, tsr = 7.0;
};

int run_correct3d(const Correct3dArgs& a) {
  require_range(a.r_over_R, "--r-over-R", 1e-3, 1.0);
  require_range(a.c_over_r, "--c-over-r", 0.0, 10.0);
  require_range(a.tsr, "--tsr", 1e-3, 100.0);
  const auto m = a.method == "snel" ? RotationalCorrection::snel : RotationalCorrection::du_selig;
  Polar p = io::read_polar(a.in);
  Problems problems;
  for (std::size_t t = 0; t < p.tables.size(); ++t) {
    if (!linear_lift(p.tables[t])) problems.add("table " + std::to_string(t + 1), "has no zero-lift crossing with attached-flow rows around it: no cl_lin to correct toward");
    else p.tables[t] = correct_3d(p.tables[t], m, a.r_over_R, a.c_over_r, a.tsr);
  }
  problems.throw_if_any(a.in);
  write_polar_file(a.out, p, quoted_command("correct3d", a.in, " --method " + a.method + " --r-over-R " + num(a.r_over_R) +
                                                                   " --c-over-r " + num(a.c_over_r) + " --tsr " + num(a.tsr)));
  return 0;
}

struct ConvertArgs {
  std::string in, out;
};

int run_convert(const ConvertArgs& a) {
  const Polar p = io::read_polar(a.in);
  write_polar_file(a.out, p, "converted from " + fs::path(a.in).filename().string() + " by hydrobem polar convert");
  return 0;
}

struct InfoArgs {
  std::string in;
};

int run_info(const InfoArgs& a) {
  const Polar p = io::read_polar(a.in);
  std::string out = "re,alpha_min_deg,alpha_max_deg,alpha_zero_lift_deg,lift_slope_per_deg,cl_max,alpha_cl_max_deg,"
                    "ld_max,alpha_ld_max_deg,cp_min_at_ld_max\n";
  for (const auto& t : p.tables) {
    const PolarSummary s = summarize(t);
    const double cells[] = {t.re, s.alpha_min / deg, s.alpha_max / deg, s.alpha_zero_lift / deg, s.lift_slope * deg,
                            s.cl_max, s.alpha_cl_max / deg, s.ld_max, s.alpha_ld_max / deg, s.cp_min_at_ld_max};
    for (std::size_t i = 0; i < std::size(cells); ++i) {
      if (i) out += ',';
      append_cell(out, cells[i]);
    }
    out += '\n';
  }
  io::OutputFile f("-");
  f.write(out);
  f.commit();
  return 0;
}

}  // namespace

Command add_polar_extend(CLI::App& pol) {
  auto a = std::make_shared<ExtendArgs>();
  CLI::App* app = pol.add_subcommand("extend", "Viterna 360° extension of every table that does not span ±180° (model.md §2)");
  app->add_option("input", a->in, "Polar file (JSON, CSV, AeroDyn)")->required()->check(readable_file("polar file"));
  auto* cdmax = app->add_option("--cd-max", a->cd_max, "Flat-plate drag CDmax (raised to the data's largest cd)");
  auto* ar = app->add_option("--aspect-ratio", a->aspect_ratio, "Blade aspect ratio: CDmax = 1.11 + 0.018 AR (default 10)");
  cdmax->excludes(ar);
  app->add_option("--alpha-stall", a->alpha_stall, "Matching angle α_s (deg); default: the cl_max point");
  app->add_option("-o,--output", a->out, "Output polar (.json, .csv or .dat)")->required();
  app->footer("cm and cp_min beyond the data are marked unavailable (null in JSON, empty in CSV), never guessed.");
  return {app, [a] { return run_extend(*a); }};
}

Command add_polar_correct3d(CLI::App& pol) {
  auto a = std::make_shared<Correct3dArgs>();
  CLI::App* app = pol.add_subcommand("correct3d", "3-D rotational augmentation (Du–Selig or Snel) at one blade station");
  app->add_option("input", a->in, "Polar file (JSON, CSV, AeroDyn)")->required()->check(readable_file("polar file"));
  app->add_option("--r-over-R", a->r_over_R, "Station radius over tip radius")->required();
  app->add_option("--c-over-r", a->c_over_r, "Chord over station radius")->required();
  app->add_option("--tsr", a->tsr, "Tip-speed ratio (Du–Selig)")->default_str("7");
  app->add_option("--method", a->method, "Correction")->check(CLI::IsMember({"du-selig", "snel"}))->required();
  app->add_option("-o,--output", a->out, "Output polar (.json, .csv or .dat)")->required();
  app->footer("Apply before the 360° extension. In a blade file, \"rotational_correction\" applies it per element.");
  return {app, [a] { return run_correct3d(*a); }};
}

Command add_polar_convert(CLI::App& pol) {
  auto a = std::make_shared<ConvertArgs>();
  CLI::App* app = pol.add_subcommand("convert", "Convert between JSON, CSV and AeroDyn AirfoilInfo (.dat) polars, all tables");
  app->add_option("input", a->in, "Polar file (JSON, CSV, AeroDyn v1.01 or v13)")->required()->check(readable_file("polar file"));
  app->add_option("-o,--output", a->out, "Output polar (.json, .csv or .dat)")->required();
  return {app, [a] { return run_convert(*a); }};
}

Command add_polar_info(CLI::App& pol) {
  auto a = std::make_shared<InfoArgs>();
  CLI::App* app = pol.add_subcommand("info", "α range, zero-lift angle, lift slope, cl_max, best cl/cd and cp_min there, per table (CSV)");
  app->add_option("input", a->in, "Polar file")->required()->check(readable_file("polar file"));
  return {app, [a] { return run_info(*a); }};
}

}  // namespace hydrobem::cli
