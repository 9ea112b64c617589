// hydrobem loads: the element states of one operating point (model.md §3).
#include <cmath>
#include <memory>

#include "cli_common.hpp"
#include "hydrobem/bem/solve.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/io/output.hpp"

namespace hydrobem::cli {

namespace {

struct LoadsArgs {
  std::string blade, output = "-";
  double speed = 2.0, tsr = 0.0, pitch = 0.0;
  ModelFlags model;
  bool strict = false;
};

int run(const LoadsArgs& a) {
  require_range(a.speed, "--speed", 1e-6, 1e3);
  require_range(a.tsr, "--tsr", 0.0, 1e3);
  require_range(a.pitch, "--pitch", -180.0, 180.0);
  const LoadedRotor lr = load_rotor(a.blade);
  const OperatingPoint op{a.speed, a.tsr * a.speed / lr.rotor.disc_radius(), a.pitch * deg};
  const auto states = solve_elements(lr.rotor, lr.file.fluid, op, a.model.options());

  std::string text = "r_m,a,ap,phi_deg,alpha_deg,cl,cd,re,F,normal_force_Npm,tangential_force_Npm,inflow_speed_mps,converged\n";
  int unconverged = 0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const ElementState& s = states[i];
    const double fields[] = {lr.rotor.elements[i].r, s.a, s.ap, s.phi / deg, s.alpha / deg, s.cl, s.cd, s.re, s.F,
                             s.normal_force, s.tangential_force, s.inflow_speed};
    for (double f : fields) {
      if (!std::isfinite(f)) throw std::runtime_error("internal error: non-finite element state at element " + std::to_string(i));
      io::append_number(text, f);
      text += ',';
    }
    text += s.converged() ? "1\n" : "0\n";
    unconverged += s.converged() ? 0 : 1;
  }
  io::OutputFile out(a.output);
  out.write(text);
  out.commit();
  if (unconverged > 0) {
    std::fprintf(stderr, "hydrobem loads: %d of %zu elements did not converge (converged = 0)\n", unconverged, states.size());
    if (a.strict) return 3;
  }
  return 0;
}

}  // namespace

Command add_loads(CLI::App& root) {
  auto args = std::make_shared<LoadsArgs>();
  CLI::App* app = root.add_subcommand("loads", "Element states and loads along the blade at one operating point");
  app->add_option("blade", args->blade, "Blade file (JSON)")->required();
  app->add_option("--speed", args->speed, "Current speed (m/s)")->required();
  app->add_option("--tsr", args->tsr, "Tip-speed ratio")->required();
  app->add_option("--pitch", args->pitch, "Blade pitch (deg, toward feather > 0)")->default_str("0");
  args->model.add_to(*app);
  app->add_flag("--strict", args->strict, "Exit with code 3 when any element did not converge");
  app->add_option("-o,--output", args->output, "Output CSV (default: standard output)");
  return {app, [args] { return run(*args); }};
}

}  // namespace hydrobem::cli
