// hydrobem polar xfoil: airfoil polars from XFoil (a subprocess per Reynolds number) → a JSON polar.
#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/output.hpp"
#include "hydrobem/io/polar_write.hpp"
#include "hydrobem/io/xfoil.hpp"

namespace hydrobem::cli {

namespace {

struct XfoilArgs {
  std::string naca, coords, re, alpha = "-10:25:0.5", name, output;
  double ncrit = 9.0, mach = 0.0, timeout = 60.0;
  int panels = 200, jobs = 2;
};

std::string shortest(double v) {
  std::string s;
  io::append_number(s, v);
  return s;
}

// The command that reproduces the file (jobs, time limit and output name do not change it).
std::string source(const XfoilArgs& a, const std::string& version) {
  std::string s = "hydrobem polar xfoil ";
  s += a.naca.empty() ? "--coords " + a.coords : "--naca " + a.naca;
  s += " --re " + a.re + " --alpha " + a.alpha + " --ncrit " + shortest(a.ncrit) + " --panels " +
       std::to_string(a.panels) + " --mach " + shortest(a.mach);
  return s + " (XFoil " + (version.empty() ? "?" : version) + ")";
}

int run(const XfoilArgs& a) {
  if (a.naca.empty() == a.coords.empty())
    throw InputError("command line", "--naca", "give exactly one of --naca DIGITS and --coords FILE");
  io::XfoilRequest rq;
  rq.naca = a.naca;
  rq.coords_file = a.coords;
  rq.ncrit = a.ncrit;
  rq.panels = a.panels;
  rq.mach = a.mach;
  rq.timeout_s = a.timeout;
  for (double d : parse_list(a.alpha, "--alpha")) rq.alpha.push_back(d * deg);
  std::vector<double> re = parse_list(a.re, "--re");
  std::sort(re.begin(), re.end());
  if (a.jobs < 1) throw InputError("command line", "--jobs", "must be >= 1 (got " + std::to_string(a.jobs) + ")");
  // The library names its fields; on the command line they are the options of the same name.
  Problems problems;
  for (const auto& p : io::validate(rq, re)) problems.add("--" + p.where, p.message);
  problems.throw_if_any("command line");

  io::OutputFile out(a.output, "-o");  // fails before the XFoil runs if the file cannot be created
  const auto runs = io::xfoil_polar(rq, re, a.jobs);

  Polar polar;
  polar.name = !a.name.empty() ? a.name : a.naca.empty() ? std::filesystem::path(a.coords).stem().string() : "NACA " + a.naca;
  nlohmann::ordered_json meta = {{"program", "XFoil " + runs.front().version},
                                 {"ncrit", a.ncrit},
                                 {"panels", a.panels},
                                 {"mach", a.mach},
                                 {"iterations", rq.iterations}};
  auto tables = nlohmann::ordered_json::array();
  for (const auto& r : runs) {
    polar.tables.push_back(r.table);
    auto failed = nlohmann::ordered_json::array();
    for (double f : r.failed_alpha) failed.push_back(std::round(f / deg * 1e9) / 1e9 + 0.0);
    tables.push_back({{"re", r.table.re}, {"failed_alpha_deg", failed}});
  }
  meta["tables"] = tables;
  for (const auto& r : runs) {
    const std::string re_text = shortest(r.table.re);
    if (!r.failed_alpha.empty()) {
      std::string list;
      for (double f : r.failed_alpha) list += (list.empty() ? "" : ", ") + shortest(std::round(f / deg * 1e9) / 1e9);
      std::fprintf(stderr, "hydrobem polar xfoil: Re %s: %zu of %zu angles did not converge and are left out "
                   "(listed in xfoil.tables[].failed_alpha_deg): %s\n", re_text.c_str(), r.failed_alpha.size(),
                   rq.alpha.size(), list.c_str());
    }
    if (r.retry_timed_out)
      std::fprintf(stderr, "hydrobem polar xfoil: Re %s: a retry run reached the --timeout limit and was stopped\n",
                   re_text.c_str());
  }
  out.write(io::polar_json(polar, {{"source", source(a, runs.front().version)}, {"xfoil", meta}}));
  out.commit();
  return 0;
}

}  // namespace

Command add_polar_xfoil(CLI::App& pol) {
  auto a = std::make_shared<XfoilArgs>();
  CLI::App* app = pol.add_subcommand(
      "xfoil", "XFoil 6.99 (apt-get install xfoil xvfb), one process per Re, marching from 0° both ways → JSON polar");
  app->add_option("--naca", a->naca, "NACA four-digit designation, e.g. 4415");
  app->add_option("--coords", a->coords, "Airfoil coordinates file (XFoil format: optional name line, then x y)")
      ->check(readable_file("coordinates file"));
  app->add_option("--re", a->re, "Reynolds numbers: start:stop:step, a,b,c or one value")->required();
  app->add_option("--alpha", a->alpha, "Angles of attack (deg)")->default_str("-10:25:0.5");
  app->add_option("--ncrit", a->ncrit, "e^N transition criterion Ncrit")->default_str("9");
  app->add_option("--panels", a->panels, "Panel nodes (PPAR N)")->default_str("200");
  app->add_option("--mach", a->mach, "Mach number")->default_str("0");
  app->add_option("--jobs", a->jobs, "XFoil processes at a time (one per Re)")->default_str("2");
  app->add_option("--timeout", a->timeout, "Time limit per XFoil process (s)")->default_str("60");
  app->add_option("--name", a->name, "Polar name (default: NACA DIGITS or the coordinates file's stem)");
  app->add_option("-o,--output", a->output, "Output polar file (JSON)")->required();
  return {app, [a] { return run(*a); }};
}

}  // namespace hydrobem::cli
