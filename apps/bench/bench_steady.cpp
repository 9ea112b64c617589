// Steady-solver benchmark (not a test). In-process, single-threaded: microseconds per axial operating
// point of the NREL 5-MW stations (17 elements) and a 100-element version, isolated points (cold) and a
// 2001-point TSR sweep with warm starts. Then wall times of `hydrobem curve` runs: a 100-element 2001-TSR
// sweep on 1 thread, and RM1 grids of 1.05 × 10^6 axial and 10^5 yawed points (16 azimuths) on 2 threads.
// `--reference OLD_HYDROBEM` times the same runs with another build in the same session, for figures
// measured side by side. Run it on an otherwise idle machine (the whole run takes about 3 minutes).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "hydrobem/bem/solve.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/io/blade_file.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Mean µs per point over TSR 2–12 in `n` steps, repeated until at least `min_seconds` have passed; with
// `warm`, each sweep runs from one point to the next as curve's rows do.
double us_per_point(const hydrobem::Rotor& rotor, const hydrobem::Fluid& fluid, int n, bool warm, double min_seconds) {
  using namespace hydrobem;
  const BemOptions options;
  const double U = 10.0, R = rotor.disc_radius();
  double checksum = 0.0;
  long points = 0;
  const auto t0 = Clock::now();
  do {
    WarmStart state;
    for (int i = 0; i < n; ++i) {
      const double tsr = 2.0 + 10.0 * i / (n - 1.0);
      checksum += solve(rotor, fluid, {U, tsr * U / R, 0.0}, options, warm ? &state : nullptr).cp;
    }
    points += n;
  } while (seconds_since(t0) < min_seconds);
  if (checksum == 0.123) std::puts("");  // keeps the work observable
  return 1e6 * seconds_since(t0) / static_cast<double>(points);
}

// A copy of `blade` in the temporary directory, airfoil paths made absolute, with `count` uniform elements
// or (count 0) its stations left unstated: older builds know neither --elements nor "elements": "stations".
std::string portable_copy(const std::string& blade, int count) {
  hydrobem::io::BladeFile bf = hydrobem::io::read_blade_file(blade);
  bf.blade.elements = count > 0 ? hydrobem::Elements(hydrobem::ElementSpec{count, hydrobem::Spacing::uniform}) : hydrobem::Elements{};
  for (auto& a : bf.airfoils) a.file = fs::absolute(fs::path(blade).parent_path() / a.file).string();
  const std::string path =
      (fs::temp_directory_path() / ("hydrobem-bench-" + fs::path(blade).stem().string() + "-" + std::to_string(count) + ".json")).string();
  std::ofstream(path) << hydrobem::io::blade_file_json(bf);
  return path;
}

}  // namespace

int main(int argc, char** argv) {
  std::string reference;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--reference") reference = argv[i + 1];
  const std::string source = HYDROBEM_SOURCE_DIR;
  const std::string nrel = source + "/blades/nrel5mw.json", rm1 = source + "/blades/rm1.json";
  const fs::path cli = fs::path(argv[0]).parent_path() / "hydrobem";

  hydrobem::io::BladeFile bf = hydrobem::io::read_blade_file(nrel);
  std::printf("hydrobem steady benchmark (in-process, 1 thread, NREL 5-MW at 10 m/s, TSR 2-12)\n");
  const hydrobem::Rotor stations = hydrobem::make_rotor(bf.blade);
  bf.blade.elements = hydrobem::ElementSpec{100, hydrobem::Spacing::uniform};
  const hydrobem::Rotor fine = hydrobem::make_rotor(bf.blade);
  for (const auto* r : {&stations, &fine}) {
    std::printf("  %3zu elements: %7.2f us per isolated point, %7.2f us per point of a 2001-point warm sweep\n",
                r->elements.size(), us_per_point(*r, bf.fluid, 1000, false, 1.0), us_per_point(*r, bf.fluid, 2001, true, 1.0));
  }
  if (!fs::exists(cli)) {
    std::printf("  (%s not found: curve timing skipped)\n", cli.c_str());
    return 0;
  }
  const std::string nrel100 = portable_copy(nrel, 100), rm1_copy = portable_copy(rm1, 0);
  struct Run {
    const char* label;
    std::string blade, reference_blade, grid;
    int threads;
    double points;
  };
  const Run runs[] = {
      {"100-element axial TSR sweep, 2001 points", nrel100, nrel100, "--speed 10 --tsr 2:12:0.005", 1, 2001},
      {"RM1 axial grid, 1.05e6 points", rm1, rm1_copy, "--speed 2 --tsr 0.01:10:0.01 --pitch -5:5.49:0.01", 2, 1.05e6},
      {"RM1 yawed grid, 1e5 points (16 azimuths)", rm1, rm1_copy, "--speed 2 --tsr 0.01:10:0.01 --yaw 0.3:30:0.3", 2, 1e5},
  };
  // Best of three runs (of eleven for runs under a second, whose start-up is a large share); the per-point
  // figure leaves out the start-up (a one-point run of the same file).
  const auto wall = [](const std::string& exe, const std::string& blade, const std::string& grid, int threads) {
    const std::string cmd =
        exe + " curve '" + blade + "' " + grid + " --threads " + std::to_string(threads) + " -o /dev/null 2>/dev/null";
    double best = 1e300;
    for (int k = 0; k < (best < 1.0 ? 11 : 3); ++k) {
      const auto t0 = Clock::now();
      if (std::system(cmd.c_str()) != 0) {
        std::printf("  curve run failed: %s\n", cmd.c_str());
        std::exit(1);
      }
      best = std::min(best, seconds_since(t0));
    }
    return best;
  };
  const auto figures = [&](const std::string& exe, const std::string& blade, const Run& r) {
    const double s = wall(exe, blade, r.grid, r.threads);
    const double start = wall(exe, blade, "--speed 2 --tsr 5", 1);
    std::printf(" %7.3f s (%6.2f us/point, start-up %.3f s)", s, 1e6 * (s - start) / r.points, start);
  };
  std::printf("hydrobem curve, wall time, best of 3 or 11 (%s)\n", reference.empty() ? "this build" : "this build | reference");
  for (const Run& r : runs) {
    std::printf("  %-42s %d thread%s:", r.label, r.threads, r.threads > 1 ? "s" : " ");
    figures(cli.string(), r.blade, r);
    if (!reference.empty()) {
      std::printf("  |");
      figures(reference, r.reference_blade, r);
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  fs::remove(nrel100);
  fs::remove(rm1_copy);
  return 0;
}
