// hydrobem waves: the wave kinematics a case's "waves" block makes (model.md §8) — surface elevation, orbital
// velocity and dynamic pressure in time at points of the earth frame, streamed as CSV; the realised Hs and Tp
// of each point's elevation record on stderr, beside the sea state asked for, and the library's note when the
// record cannot hold that sea state (model.md §8).
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/inflow/waves.hpp"
#include "hydrobem/io/output.hpp"
#include "hydrobem/io/simulation_case.hpp"
#include "hydrobem/io/text.hpp"

namespace hydrobem::cli {

namespace {

struct WavesArgs {
  std::string case_file, output = "-";
  std::vector<std::string> points;
  std::optional<double> duration, step;
};

struct Point {
  double x = 0.0, y = 0.0, z = 0.0;
};

constexpr const char* header = "time_s,point,x_m,y_m,z_m,elevation_m,u_mps,v_mps,w_mps,dynamic_pressure_Pa\n";

// "x,y,z": three finite numbers (m); a point below the seabed has no water to move.
Point parse_point(const std::string& text, double water_depth) {
  const auto f = io::fields(text);
  std::optional<double> v[3];
  if (f.size() == 3)
    for (std::size_t i = 0; i < 3; ++i) v[i] = io::parse_number(f[i]);
  if (!v[0] || !v[1] || !v[2]) bad("--point", "must be x,y,z: three finite numbers in m (got '" + text + "')");
  const Point p{*v[0], *v[1], *v[2]};
  if (p.z < -water_depth)
    bad("--point", "z must be >= -" + message_number(water_depth) + ", the seabed (got '" + text + "')");
  return p;
}

std::string coordinates(const Point& p) {
  return "(" + message_number(p.x) + ", " + message_number(p.y) + ", " + message_number(p.z) + ")";
}

std::string three_digits(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// The sea state the settings ask for, as the stderr line quotes it.
std::string target(const WaveSettings& s, std::size_t components) {
  std::string t;
  if (s.spectrum == SpectrumKind::regular) {
    t = "regular wave: H " + three_digits(s.height) + " m, T " + three_digits(s.period) + " s, so Hs = sqrt(2) H = " +
        three_digits(std::sqrt(2.0) * s.height) + " m";
  } else if (s.spectrum == SpectrumKind::table) {
    // The table's own: m0 of the piecewise-linear S (exact trapezoids) and the peak's period.
    double m0 = 0.0;
    std::size_t peak = 0;
    for (std::size_t i = 0; i < s.table_omega.size(); ++i) {
      if (i > 0) m0 += 0.5 * (s.table_density[i] + s.table_density[i - 1]) * (s.table_omega[i] - s.table_omega[i - 1]);
      if (s.table_density[i] > s.table_density[peak]) peak = i;
    }
    t = "spectrum table: Hs = 4 sqrt(m0) " + three_digits(4.0 * std::sqrt(m0)) + " m, Tp " +
        three_digits(2.0 * 3.14159265358979323846 / s.table_omega[peak]) + " s";
  } else {
    t = "sea state: Hs " + three_digits(s.height) + " m, Tp " + three_digits(s.period) + " s";
  }
  return t + "; " + std::to_string(components) + (components == 1 ? " component" : " components");
}

int run(const WavesArgs& a) {
  const SimulationCase c = io::read_simulation_case(a.case_file);
  if (!c.waves) throw InputError(a.case_file, "/waves", "is required: hydrobem waves shows the kinematics of the case's waves block");
  const WaveSettings& s = *c.waves;
  const double inf = std::numeric_limits<double>::infinity();
  const double water_depth = c.env.site.water_depth.value_or(inf);

  std::vector<Point> points;
  for (const auto& text : a.points) points.push_back(parse_point(text, water_depth));
  if (points.empty()) points.push_back({0.0, 0.0, -c.env.site.hub_depth.value_or(0.0)});  // the hub

  const double duration = a.duration.value_or(c.time.duration), step = a.step.value_or(c.time.step);
  if (a.duration && !(std::isfinite(duration) && duration > 0.0)) bad("--duration", "must be > 0 s (got " + message_number(duration) + ")");
  if (a.step && !(std::isfinite(step) && step > 0.0)) bad("--step", "must be > 0 s (got " + message_number(step) + ")");
  const double ratio = duration / step;
  const std::string which = a.step ? "--step" : "--duration";
  if (!(ratio >= 1.0 - 1e-9))
    bad(which, "the step must not exceed the duration (got step " + message_number(step) + " s, duration " + message_number(duration) + " s)");
  // Each point's elevation record is kept for its realised Hs and Tp: 1e7 rows hold 80 MB.
  if (ratio * static_cast<double>(points.size()) > 1e7)
    bad(which, "at most 1e7 rows (got " + message_number(ratio) + " time steps x " + std::to_string(points.size()) +
                   " points): give a longer --step or a shorter --duration");
  const auto steps = static_cast<long>(std::floor(ratio + 1e-9));  // rows at 0, dt, ..., steps dt <= duration

  const WaveField field = make_wave_field(s, water_depth, c.current_speed.at(0.0), c.env.fluid.gravity, c.env.fluid.density);
  io::OutputFile out(a.output, "-o");
  std::string buffer = header;
  std::vector<std::vector<double>> elevation(points.size());
  for (auto& e : elevation) e.reserve(static_cast<std::size_t>(steps) + 1);
  for (long i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) * step;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Point& p = points[k];
      const WaveKinematics w = wave_kinematics(field, p.x, p.y, p.z, t);
      const double cells[] = {t, static_cast<double>(k + 1), p.x, p.y, p.z, w.elevation, w.u, w.v, w.w, w.dynamic_pressure};
      for (std::size_t j = 0; j < std::size(cells); ++j) {
        if (!std::isfinite(cells[j]))
          throw std::runtime_error("internal error: non-finite wave kinematics at t = " + message_number(t) + " s, point " +
                                   std::to_string(k + 1));
        if (j) buffer += ',';
        append_cell(buffer, cells[j]);
      }
      buffer += '\n';
      elevation[k].push_back(w.elevation);
    }
    if (buffer.size() > (1u << 16)) {  // stream: the output's memory stays flat in the record's length
      out.write(buffer);
      buffer.clear();
    }
  }
  out.write(buffer);
  out.commit();

  for (std::size_t k = 0; k < points.size(); ++k) {
    std::string line = "hydrobem waves: point " + std::to_string(k + 1) + " " + coordinates(points[k]) + ": ";
    if (field.components.empty()) {
      line += "no waves (zero height)";
    } else {
      const RealisedSeaState r = realised_sea_state(elevation[k], step);
      line += "realised Hs " + three_digits(r.hs) + " m, Tp " + three_digits(r.tp) + " s (" + target(s, field.components.size()) + ")";
    }
    if (points[k].z > 0.0) line += "; above the mean surface: the values at z = 0";
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  if (const std::string note = record_note(field, duration); !note.empty()) std::fprintf(stderr, "hydrobem waves: warning: %s\n", note.c_str());
  return 0;
}

}  // namespace

Command add_waves(CLI::App& root) {
  CLI::App* app = root.add_subcommand("waves", "Wave kinematics of a case's waves block: elevation, orbital velocity, dynamic pressure");
  auto args = std::make_shared<WavesArgs>();
  app->add_option("case", args->case_file, "Case file (JSON, schema_version 1) with a waves block")->required();
  app->add_option("-o,--output", args->output, "Kinematics CSV (default: standard output)");
  app->add_option("--point", args->points, "A point x,y,z (m; repeatable, in this order); default the hub, 0,0,-hub_depth")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->allow_extra_args(false);
  app->add_option("--duration", args->duration, "Record length (s; default the case's time.duration_s)");
  app->add_option("--step", args->step, "Time step (s; default the case's time.step_s)");
  app->footer(
      "Earth frame (model.md §8): x downstream along the current, y to port, z up from the mean free surface, the\n"
      "origin above the hub (at z = -hub_depth). Rows at t = 0, step, 2 step, ... up to the duration, by time then\n"
      "point (point = the --point's place, from 1): time_s,point,x_m,y_m,z_m,elevation_m,u_mps,v_mps,w_mps,\n"
      "dynamic_pressure_Pa (the pressure beyond the hydrostatic; above the mean surface the values at z = 0).\n"
      "stderr: each point's realised Hs (4 std of the elevation) and Tp (the periodogram's peak) beside the case's,\n"
      "and a warning when the record is too short for its components to hold the sea state at a point.");
  return {app, [args] { return run(*args); }};
}

}  // namespace hydrobem::cli
