#pragma once
// Airfoil polars computed by Mark Drela's XFoil (Debian's xfoil 6.99) run as a subprocess: headless
// under xvfb-run, one temporary working directory and one time limit per XFoil process, marching out
// from 0° in both directions, with retries for the points that do not converge. Points that still fail
// are left out and listed, never invented.
#include <string>
#include <vector>

#include "hydrobem/core/error.hpp"
#include "hydrobem/polar/polar.hpp"

namespace hydrobem::io {

struct XfoilRequest {
  std::string naca;         // four digits ("4415"), or empty when coords_file is given
  std::string coords_file;  // airfoil coordinates (an optional name line, then x y per line)
  double re = 1e6;
  double ncrit = 9.0;
  int panels = 200;
  double mach = 0.0;
  std::vector<double> alpha;  // radians, strictly increasing
  int iterations = 100;       // XFoil's ITER: Newton iterations per point
  double timeout_s = 60.0;    // per XFoil process; the process group is killed when it runs out
};

struct XfoilRun {
  PolarTable table;                 // converged points only; cm and cp_min filled
  std::vector<double> failed_alpha;  // radians: requested points that never converged
  std::string log_tail;             // the end of XFoil's output (last process), for diagnostics
  std::string version;              // as XFoil reports it, e.g. "6.99"
  bool retry_timed_out = false;     // a retry process hit the time limit: its points may be missing
};

// Every rule the request breaks; `where` is the field's name ("naca", "coords", "re", "ncrit",
// "panels", "mach", "alpha", "iterations", "timeout"). The coordinates file itself is not read here.
std::vector<Problem> validate(const XfoilRequest& request);
// The same with the Reynolds numbers of `re` (each in range, none twice) in place of request.re.
std::vector<Problem> validate(const XfoilRequest& request, const std::vector<double>& re);

// One point of an XFoil polar save file (PACC): α in degrees, as XFoil writes it.
struct XfoilRow {
  double alpha, cl, cd, cm, cp_min;
};

// The rows of a polar save file; rows that do not parse (or have cd <= 0) are skipped. std::runtime_error
// ("xfoil: ...") when the header is not XFoil's.
std::vector<XfoilRow> parse_polar_save(const std::string& text);

// A NACA four-digit designation XFoil's NACA command can build ("4415", "0012"; not "4015", "4400").
bool valid_naca4(const std::string& digits);

// x, y of an XFoil coordinates file, checked; InputError names the file and the line.
std::vector<std::pair<double, double>> read_airfoil_coordinates(const std::string& path);

// InputError (naming xfoil and how to install it) when xfoil is not on PATH, or when there is neither
// xvfb-run nor a DISPLAY for XFoil's graphics (Debian's build crashes with graphics switched off).
void require_xfoil();

// One Reynolds number. InputError for a bad request, std::runtime_error when XFoil cannot be run,
// its first pass (the two marches) runs out of time, or it converges at no point at all. A retry
// process that runs out of time is stopped and sets retry_timed_out; its points stay failed.
XfoilRun run_xfoil(const XfoilRequest& request);

// Several Reynolds numbers (request.re is ignored), up to `jobs` XFoil processes at a time; results
// in the order of `re`. The first failure (in `re` order) is rethrown after the running ones end.
std::vector<XfoilRun> xfoil_polar(const XfoilRequest& request, const std::vector<double>& re, int jobs);

}  // namespace hydrobem::io
