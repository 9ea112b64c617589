// hydrobem curve: performance table over speed × (TSR | rpm) × pitch (model.md §3), computed in
// parallel chunk by chunk and streamed in grid order, so the output is the same for any thread count.
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <omp.h>

#include "cli_common.hpp"
#include "hydrobem/bem/solve.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/output.hpp"

namespace hydrobem::cli {

namespace {

struct CurveArgs {
  std::string blade, output = "-";
  std::string speed = "2.0", tsr = "0.5:12:0.5", pitch = "0";
  std::optional<std::string> rpm;  // given instead of --tsr
  ModelFlags model;
  int threads = 0;
  bool strict = false, progress = false;
};

constexpr const char* header =
    "speed_mps,tsr,rpm,pitch_deg,cp,ct,cq,power_W,thrust_N,torque_Nm,converged,unconverged_elements\n";

int run(const CurveArgs& a) {
  const auto speeds = parse_list(a.speed, "--speed");
  for (double u : speeds) require_range(u, "--speed", 1e-6, 1e3);
  const bool by_rpm = a.rpm.has_value();
  const auto xs = by_rpm ? parse_list(*a.rpm, "--rpm") : parse_list(a.tsr, "--tsr");
  for (double x : xs) require_range(x, by_rpm ? "--rpm" : "--tsr", 0.0, by_rpm ? 1e5 : 1e3);
  const auto pitches = parse_list(a.pitch, "--pitch");
  for (double p : pitches) require_range(p, "--pitch", -180.0, 180.0);
  set_threads(a.threads);
  const BemOptions options = a.model.options();
  const LoadedRotor lr = load_rotor(a.blade);
  const Rotor& rotor = lr.rotor;
  const Fluid& fluid = lr.file.fluid;
  const double R = rotor.disc_radius();

  const std::size_t n_x = xs.size(), n_p = pitches.size(), total = speeds.size() * n_x * n_p;
  const auto point = [&](std::size_t k) {
    const double u = speeds[k / (n_x * n_p)], x = xs[(k / n_p) % n_x], p = pitches[k % n_p];
    const double omega = by_rpm ? x * 2.0 * pi / 60.0 : x * u / R;
    return OperatingPoint{u, omega, p * deg};
  };

  io::OutputFile out(a.output);
  out.write(header);
  Progress progress("curve", total, a.progress);
  // Rows are solved and formatted in parallel, then written in grid order: constant memory,
  // and the same bytes for any thread count.
  constexpr std::size_t chunk = 4096;
  std::vector<std::string> rows(std::min(chunk, total));
  std::vector<char> row_converged(rows.size());
  std::string text;
  std::size_t unconverged = 0;
  for (std::size_t start = 0; start < total; start += chunk) {
    const std::size_t n = std::min(chunk, total - start);
    std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic, 8)
    for (std::size_t i = 0; i < n; ++i) {
      try {
        const std::size_t k = start + i;
        const OperatingPoint op = point(k);
        const RotorPerformance r = solve(rotor, fluid, op, options);
        const double x = xs[(k / n_p) % n_x];  // the grid values are echoed exactly
        const double fields[] = {op.speed, by_rpm ? r.tsr : x, by_rpm ? x : op.omega * 60.0 / (2.0 * pi),
                                 pitches[k % n_p], r.cp, r.ct, r.cq, r.power, r.thrust, r.torque};
        std::string& row = rows[i];
        row.clear();
        for (double f : fields) {
          if (!std::isfinite(f)) throw std::runtime_error("internal error: non-finite result at grid point " + std::to_string(k));
          io::append_number(row, f);
          row += ',';
        }
        row += r.converged() ? "1," : "0,";
        row += std::to_string(r.unconverged_elements);
        row += '\n';
        row_converged[i] = r.converged();
      } catch (...) {
#pragma omp critical
        failure = std::current_exception();
      }
    }
    if (failure) std::rethrow_exception(failure);
    text.clear();
    for (std::size_t i = 0; i < n; ++i) {
      text += rows[i];
      unconverged += row_converged[i] ? 0 : 1;
    }
    out.write(text);
    progress.update(start + n);
  }
  out.commit();
  progress.finish();
  if (unconverged > 0) {
    std::fprintf(stderr, "hydrobem curve: %zu of %zu points have unconverged elements (converged = 0)\n", unconverged, total);
    if (a.strict) return 3;
  }
  return 0;
}

}  // namespace

Command add_curve(CLI::App& root) {
  auto args = std::make_shared<CurveArgs>();
  CLI::App* app = root.add_subcommand("curve", "Cp, Ct, Cq table over current speed, TSR or rpm, and pitch");
  app->add_option("blade", args->blade, "Blade file (JSON)")->required();
  app->add_option("--speed", args->speed, "Current speed LIST (m/s)")->default_str("2.0");
  auto* tsr = app->add_option("--tsr", args->tsr, "Tip-speed ratio LIST")->default_str("0.5:12:0.5");
  auto* rpm = app->add_option("--rpm", args->rpm, "Rotor speed LIST (rpm), instead of --tsr");
  tsr->excludes(rpm);
  app->add_option("--pitch", args->pitch, "Blade pitch LIST (deg, toward feather > 0)")->default_str("0");
  args->model.add_to(*app);
  app->add_option("--threads", args->threads, "Worker threads (0: all cores)")->default_str("0");
  app->add_flag("--strict", args->strict, "Exit with code 3 when any point has unconverged elements");
  app->add_flag("--progress", args->progress, "Show progress on stderr even when it is not a terminal");
  app->add_option("-o,--output", args->output, "Output CSV (default: standard output)");
  app->footer("LIST is start:stop:step (inclusive), a,b,c or one value. Rows run over speed, then TSR/rpm, then pitch.");
  return {app, [args] { return run(*args); }};
}

}  // namespace hydrobem::cli
