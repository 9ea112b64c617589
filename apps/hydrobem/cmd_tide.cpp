// hydrobem tide: the current a tidal constituents file makes at the hub (model.md §11), streamed as CSV, with
// the flood and ebb it holds on stderr: their shares of time, peak speeds and the spring–neap range of the
// half-cycles' peaks.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "cli_common.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/inflow/resource.hpp"
#include "hydrobem/inflow/tide.hpp"
#include "hydrobem/io/constituent_file.hpp"
#include "hydrobem/io/output.hpp"

namespace hydrobem::cli {

namespace {

struct TideArgs {
  std::string constituents, output = "-";
  double duration = hours_per_year * 3600.0, step = 600.0;
  std::optional<double> axis_deg;
};

constexpr double max_rows = 1e7;

// One direction's half-cycles: the runs of rows in it, each run's peak speed; the first and the last run
// may be cut by the record's ends, so the spring–neap range is over the runs between them.
struct Direction {
  long rows = 0;
  double peak = 0.0;
  double run_peak = 0.0;
  int runs = 0;  // complete runs seen
  double smallest = std::numeric_limits<double>::infinity(), largest = 0.0;
};

std::string two_decimals(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

int run(const TideArgs& a) {
  require_range(a.duration, "--duration", 0.0, 1e10);
  if (!(a.step > 0.0 && std::isfinite(a.step))) bad("--step", "must be > 0 s (got " + message_number(a.step) + ")");
  if (a.axis_deg) require_range(*a.axis_deg, "--axis", -360.0, 360.0);
  const double ratio = a.duration / a.step;
  if (ratio > max_rows)
    bad("--step", "at most 1e7 rows (got " + message_number(ratio) + "): give a longer --step or a shorter --duration");
  const auto steps = static_cast<long>(std::floor(ratio + 1e-9));  // rows at 0, step, …, steps·step <= duration
  const TidalCurrent tide = io::read_constituents(a.constituents);
  const double axis = a.axis_deg ? *a.axis_deg * deg : principal_axis(tide);

  io::OutputFile out(a.output, "-o");
  std::string buffer = "time_s,u_mps,v_mps,speed_mps,direction_deg,phase\n";
  Direction flood, ebb;
  int last = -1;  // 0 flood, 1 ebb, -1 before the first row
  bool first_run = true;
  for (long i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) * a.step;
    const std::complex<double> w = tidal_velocity(tide, t);
    const double speed = std::abs(w);
    const int phase = is_flood(w, axis) ? 0 : 1;
    Direction& d = phase == 0 ? flood : ebb;
    if (phase != last) {  // a run ends: the other direction's half-cycle
      if (last >= 0) {
        Direction& o = last == 0 ? flood : ebb;
        if (!first_run) o.smallest = std::min(o.smallest, o.run_peak), o.largest = std::max(o.largest, o.run_peak), ++o.runs;
        first_run = false;
      }
      d.run_peak = 0.0;
      last = phase;
    }
    ++d.rows;
    d.peak = std::max(d.peak, speed);
    d.run_peak = std::max(d.run_peak, speed);
    append_cell(buffer, t);
    for (double v : {w.real(), w.imag(), speed}) buffer += ',', append_cell(buffer, v);
    buffer += ',';
    if (speed > 0.0) {
      double direction = std::atan2(w.imag(), w.real()) / deg;
      if (direction < 0.0) direction += 360.0;
      append_cell(buffer, direction);
    }
    buffer += phase == 0 ? ",flood\n" : ",ebb\n";
    if (buffer.size() > (1u << 16)) {  // stream: memory stays flat in the record's length
      out.write(buffer);
      buffer.clear();
    }
  }
  out.write(buffer);
  out.commit();

  const double rows = static_cast<double>(steps + 1);
  const auto report = [&](const char* name, const Direction& d) {
    std::string s = std::string(name) + " " + two_decimals(100.0 * static_cast<double>(d.rows) / rows) + " % of the time";
    if (d.rows == 0) return s;
    s += ", peak " + two_decimals(d.peak) + " m/s";
    if (d.runs > 0)
      s += ", half-cycle peaks " + two_decimals(d.smallest) + " (neaps) to " + two_decimals(d.largest) + " m/s (springs) over " +
           std::to_string(d.runs) + " half-cycles";
    return s;
  };
  std::fprintf(stderr, "hydrobem tide: principal axis %s deg (counter-clockwise from east; %s)\n", two_decimals(axis / deg).c_str(),
               a.axis_deg ? "--axis" : "the largest constituent's major axis");
  std::fprintf(stderr, "hydrobem tide: %s\nhydrobem tide: %s\n", report("flood", flood).c_str(), report("ebb", ebb).c_str());
  if (flood.runs == 0 && ebb.runs == 0)
    std::fprintf(stderr, "hydrobem tide: the record holds no complete half-cycle, so no spring-neap range\n");
  return 0;
}

}  // namespace

Command add_tide(CLI::App& root) {
  CLI::App* app = root.add_subcommand("tide", "The current of tidal constituents at the hub: velocity series, flood and ebb");
  auto args = std::make_shared<TideArgs>();
  app->add_option("constituents", args->constituents,
                  "Constituents CSV: name,speed_deg_per_h,major_mps,minor_mps,inclination_deg,phase_deg")
      ->required()
      ->check(readable_file("constituents file"));
  app->add_option("-o,--output", args->output, "Series CSV (default: standard output)");
  app->add_option("--duration", args->duration, "Record length (s; default one year, 8766 h)");
  app->add_option("--step", args->step, "Time step (s; default 600)");
  app->add_option("--axis", args->axis_deg, "Principal axis (deg counter-clockwise from east; default the largest constituent's major axis)");
  app->footer(
      "Velocity u + i v = sum over constituents of 1/2(a+b) e^{i(theta-g)} e^{i w t} + 1/2(a-b) e^{i(theta+g)} e^{-i w t},\n"
      "plus the residual row's mean current (model.md §11); t from 0, the phases relative to it (no astronomical\n"
      "arguments, no nodal corrections). Rows at t = 0, step, ... up to the duration: time_s,u_mps (east),v_mps (north),\n"
      "speed_mps,direction_deg (where the water flows to, counter-clockwise from east as the inclinations; empty in\n"
      "slack water),phase (flood: u cos(axis) + v sin(axis) >= 0, else ebb). stderr: each direction's share of the\n"
      "time, peak speed, and the smallest and largest peaks of its complete half-cycles (neaps and springs).\n"
      "Speeds may be left empty for M2 S2 N2 K2 K1 O1 P1 Q1 M4 MS4 2N2 MU2 NU2 L2 T2 J1 OO1 M3 MN4 M6 2MS6 MSf Mm Ssa.");
  return {app, [args] { return run(*args); }};
}

}  // namespace hydrobem::cli
