// hydrobem curve: performance table over speed × (TSR | rpm) × pitch × yaw × tilt (model.md §3, §6),
// computed in parallel chunk by chunk and streamed in grid order, so the output is the same for any
// thread count and memory stays constant.
#include <cmath>
#include <exception>
#include <memory>
#include <optional>

#include "cli_common.hpp"
#include "hydrobem/inflow/current.hpp"
#include "hydrobem/bem/solve.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/io/output.hpp"
#include "table_output.hpp"

namespace hydrobem::cli {

namespace {

struct CurveArgs {
  std::string blade, output = "-";
  std::string speed = "2.0", tsr = "0.5:12:0.5", pitch = "0", yaw = "0";
  std::optional<std::string> rpm, tilt;  // rpm instead of --tsr; tilt defaults to the blade file's
  ModelFlags model;
  InflowFlags inflow;
  RotorFlags rotor_flags;
  OutputFlags output_flags;
  int threads = 0;
  bool strict = false, progress = false;
};

// The columns of a row, in CSV order; the first 16 are always finite.
std::vector<Column> columns() {
  return {{"speed_mps", 4}, {"tsr", 4}, {"rpm", 5}, {"pitch_deg", 4}, {"yaw_deg", 4}, {"cp", 4}, {"ct", 4},
          {"cq", 4}, {"power_W", 5}, {"thrust_N", 5}, {"torque_Nm", 5}, {"fy_N", 4}, {"fz_N", 4},
          {"tilt_moment_Nm", 4}, {"yaw_moment_Nm", 4}, {"root_flap_moment_range_Nm", 4},
          {"min_cavitation_margin", 4}, {"cavitating", 0}, {"converged", 0}, {"unconverged_elements", 0},
          {"tilt_deg", 4}, {"u_pwa_mps", 4}};
}

// The grid, fastest index last: speed, TSR/rpm, pitch, yaw, tilt.
struct Grid {
  std::vector<double> speed, x, pitch, yaw, tilt;
  std::size_t size() const { return speed.size() * x.size() * pitch.size() * yaw.size() * tilt.size(); }
  struct Index { std::size_t s, x, p, y, t; };
  Index at(std::size_t k) const {
    Index i{};
    i.t = k % tilt.size(), k /= tilt.size();
    i.y = k % yaw.size(), k /= yaw.size();
    i.p = k % pitch.size(), k /= pitch.size();
    i.x = k % x.size(), k /= x.size();
    i.s = k;
    return i;
  }
  // True when point k is the next value along the innermost dimension that varies (not the first of a row):
  // only then is point k − 1 a neighbour whose solution is a good start.
  bool follows_previous(std::size_t k) const {
    for (std::size_t n : {tilt.size(), yaw.size(), pitch.size(), x.size(), speed.size()})
      if (n > 1) return k % n != 0;
    return false;
  }
};

int run(const CurveArgs& a) {
  const TableWriter writer(columns(), a.output_flags, a.output);
  Grid g;
  const bool by_rpm = a.rpm.has_value();
  g.speed = parse_list(a.speed, "--speed");
  for (double u : g.speed) require_range(u, "--speed", 1e-6, 1e3);
  g.x = by_rpm ? parse_list(*a.rpm, "--rpm") : parse_list(a.tsr, "--tsr");
  for (double x : g.x) require_range(x, by_rpm ? "--rpm" : "--tsr", 0.0, by_rpm ? 1e5 : 1e3);
  g.pitch = parse_list(a.pitch, "--pitch");
  for (double p : g.pitch) require_range(p, "--pitch", -180.0, 180.0);
  g.yaw = parse_list(a.yaw, "--yaw");
  for (double y : g.yaw) require_range(y, "--yaw", -89.0, 89.0);
  set_threads(a.threads);
  const LoadedRotor lr = a.rotor_flags.load(a.blade, a.model, a.inflow, g.speed.front());
  const BemOptions& options = lr.options;
  g.tilt = a.tilt ? parse_list(*a.tilt, "--tilt") : std::vector<double>{lr.file.blade.tilt / deg};
  for (double t : g.tilt) require_range(t, "--tilt", -89.0, 89.0);
  const Environment env = a.inflow.environment(lr.file);
  const Rotor& rotor = lr.rotor;
  const double R = rotor.disc_radius();
  // IEC TS 62600-200's power-weighted speed over the swept disc for the profile, per unit hub speed (§11).
  const double pwa_ratio = power_weighted_ratio(env.profile, env.site, R);
  const std::size_t total = g.size();
  if (total > 1'000'000'000) throw InputError("command line", "", "the grid has more than 10^9 points");

  const auto point = [&](const Grid::Index& i) {
    const double u = g.speed[i.s], x = g.x[i.x];
    const double omega = by_rpm ? x * 2.0 * pi / 60.0 : x * u / R;
    return OperatingPoint{u, omega, g.pitch[i.p] * deg, g.yaw[i.y] * deg, g.tilt[i.t] * deg};
  };

  io::OutputFile out(a.output, "-o");
  out.write(writer.header());
  Progress progress("curve", total, a.progress);
  // Rows are solved and formatted in parallel chunk by chunk, and written in grid order: one thread writes
  // the previous chunk while the others start on the next (two row buffers).
  constexpr std::size_t chunk = 8192, warm_block = 64;  // chunks are whole blocks
  struct Rows {
    std::vector<std::string> text;
    std::vector<char> converged, margin;
    std::size_t start = 0, n = 0;
  };
  Rows buffers[2];
  for (auto& b : buffers) {
    b.text.resize(std::min(chunk, total));
    b.converged.resize(b.text.size());
    b.margin.resize(b.text.size());
  }
  std::size_t unconverged = 0, no_margin = 0;
  const auto write_rows = [&](const Rows& done) {
    for (std::size_t i = 0; i < done.n; ++i) {
      out.write(done.text[i]);
      unconverged += done.converged[i] ? 0 : 1;
      no_margin += done.margin[i] ? 0 : 1;
    }
    progress.update(done.start + done.n);
  };
  for (std::size_t start = 0, k = 0; start < total; start += chunk, k ^= 1) {
    Rows& rows = buffers[k];
    const Rows& previous = buffers[k ^ 1];
    rows.start = start;
    rows.n = std::min(chunk, total - start);
    std::exception_ptr failure;
    // Each point's solve starts from the previous point's (the next TSR, pitch or yaw is a close guess),
    // but only inside fixed blocks of the grid and along one row: a result depends on its place in the
    // grid alone, never on the threads.
    const std::size_t blocks = (rows.n + warm_block - 1) / warm_block;
#pragma omp parallel
    {
#pragma omp single nowait
      try {
        if (start > 0) write_rows(previous);
      } catch (...) {
#pragma omp critical
        failure = std::current_exception();
      }
#pragma omp for schedule(dynamic, 1)
      for (std::size_t b = 0; b < blocks; ++b) {
        WarmStart warm;
        for (std::size_t i = b * warm_block; i < std::min(rows.n, (b + 1) * warm_block); ++i) try {
          const Grid::Index idx = g.at(start + i);
          if (!g.follows_previous(start + i)) warm.positions.clear();
          const OperatingPoint op = point(idx);
          const RotorPerformance r = solve(rotor, env, op, options, &warm);
          const double x = g.x[idx.x];  // the grid values are echoed exactly
          const bool has_margin = !std::isnan(r.min_cavitation_margin);
          const double cells[] = {op.speed, by_rpm ? r.tsr : x, by_rpm ? x : op.omega * 60.0 / (2.0 * pi),
                                  g.pitch[idx.p], g.yaw[idx.y], r.cp, r.ct, r.cq, r.power, r.thrust, r.torque, r.fy, r.fz,
                                  r.tilt_moment, r.yaw_moment, r.root_flap_moment_range,
                                  r.min_cavitation_margin, has_margin ? double(r.min_cavitation_margin < 0.0) : std::nan(""),
                                  double(r.converged()), double(r.unconverged_elements), g.tilt[idx.t], pwa_ratio * op.speed};
          for (std::size_t c = 0; c < 16; ++c)
            if (!std::isfinite(cells[c])) throw std::runtime_error("internal error: non-finite result at grid point " + std::to_string(start + i));
          std::string& row = rows.text[i];
          row.clear();
          writer.append_row(row, cells);
          rows.converged[i] = r.converged();
          rows.margin[i] = has_margin;
        } catch (...) {
#pragma omp critical
          failure = std::current_exception();
        }
      }
    }
    if (failure) std::rethrow_exception(failure);
    if (start + rows.n >= total) write_rows(rows);
  }
  out.commit();
  progress.finish();
  if (a.inflow.cavitation_sf && no_margin > 0)
    std::fprintf(stderr, "hydrobem curve: cavitation margin unavailable at %zu of %zu points: %s\n", no_margin, total,
                 cavitation_unavailable_reason(lr, env).c_str());
  if (unconverged > 0) {
    std::fprintf(stderr, "hydrobem curve: %zu of %zu points have unconverged elements (converged = 0)\n", unconverged, total);
    if (a.strict) return 3;
  }
  return 0;
}

}  // namespace

Command add_curve(CLI::App& root) {
  auto args = std::make_shared<CurveArgs>();
  CLI::App* app = root.add_subcommand("curve", "Cp, Ct, Cq and hub loads over speed, TSR or rpm, pitch, yaw and tilt");
  app->add_option("blade", args->blade, "Blade file (JSON)")->required();
  app->add_option("--speed,--speeds", args->speed, "Current speed at the hub LIST (m/s)")->default_str("2.0");
  auto* tsr = app->add_option("--tsr", args->tsr, "Tip-speed ratio LIST")->default_str("0.5:12:0.5");
  auto* rpm = app->add_option("--rpm", args->rpm, "Rotor speed LIST (rpm), instead of --tsr");
  tsr->excludes(rpm);
  app->add_option("--pitch", args->pitch, "Blade pitch LIST (deg, toward feather > 0)")->default_str("0");
  app->add_option("--yaw", args->yaw, "Yaw LIST (deg): current U (cos, sin, 0) in the rotor frame")->default_str("0");
  app->add_option("--tilt", args->tilt, "Tilt LIST (deg), default the blade file's tilt_deg");
  args->model.add_to(*app);
  args->inflow.add_to(*app);
  args->rotor_flags.add_to(*app);
  app->add_option("--threads", args->threads, "Worker threads (0: all cores)")->default_str("0");
  app->add_flag("--strict", args->strict, "Exit with code 3 when any point has unconverged elements");
  app->add_flag("--progress", args->progress, "Show progress on stderr even when it is not a terminal");
  app->add_option("-o,--output", args->output, "Output file (default: standard output)");
  args->output_flags.add_to(*app);
  app->footer(
      "LIST is start:stop:step (inclusive), a,b,c or one value. Rows run over speed, then TSR/rpm, pitch, yaw and\n"
      "tilt (fastest). Axial uniform points use the axial solver; others average --azimuths blade positions.\n"
      "min_cavitation_margin is empty where a polar has no cp_min or the site has no hub depth.");
  return {app, [args] { return run(*args); }};
}

}  // namespace hydrobem::cli
