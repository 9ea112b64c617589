// Steady-solver benchmark (not a test): microseconds per axial operating point, single-threaded, for
// the NREL 5-MW stations (17 elements) and a 100-element version; then wall times of `hydrobem curve`
// runs: 10^5 axial points on 1 and 2 threads, 10^6 axial points and 10^5 yawed points (16 azimuths)
// on 2 threads. Run it on an otherwise idle machine.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "hydrobem/bem/solve.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/io/blade_file.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Mean µs per point over a TSR 2–12 sweep, repeated until at least `min_seconds` have passed.
double us_per_point(const hydrobem::Rotor& rotor, const hydrobem::Fluid& fluid, double min_seconds) {
  using namespace hydrobem;
  const BemOptions options;
  const double U = 10.0, R = rotor.disc_radius();
  double checksum = 0.0;
  long points = 0;
  const auto t0 = Clock::now();
  do {
    for (int i = 0; i < 1000; ++i) {
      const double tsr = 2.0 + 10.0 * i / 999.0;
      checksum += solve(rotor, fluid, {U, tsr * U / R, 0.0}, options).cp;
    }
    points += 1000;
  } while (seconds_since(t0) < min_seconds);
  const double us = 1e6 * seconds_since(t0) / static_cast<double>(points);
  if (checksum == 0.123) std::puts("");  // keeps the work observable
  return us;
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const std::string blade = argc > 1 ? argv[1] : HYDROBEM_SOURCE_DIR "/blades/nrel5mw.json";
  const fs::path cli = fs::path(argv[0]).parent_path() / "hydrobem";
  hydrobem::io::BladeFile bf = hydrobem::io::read_blade_file(blade);

  std::printf("hydrobem steady benchmark: %s\n", blade.c_str());
  const hydrobem::Rotor stations = hydrobem::make_rotor(bf.blade);
  std::printf("  %3zu elements (stations):  %8.2f us per operating point (1 thread)\n", stations.elements.size(),
              us_per_point(stations, bf.fluid, 1.0));
  bf.blade.elements = hydrobem::ElementSpec{100, hydrobem::Spacing::uniform};
  const hydrobem::Rotor fine = hydrobem::make_rotor(bf.blade);
  std::printf("  %3zu elements (uniform):   %8.2f us per operating point (1 thread)\n", fine.elements.size(),
              us_per_point(fine, bf.fluid, 1.0));

  if (!fs::exists(cli)) {
    std::printf("  (%s not found: curve timing skipped)\n", cli.c_str());
    return 0;
  }
  // Grids of 1000 TSR values × 100 (or 1000) pitch or yaw values, written to /dev/null.
  const auto timed = [&](const std::string& label, const std::string& grid, int threads) {
    const std::string cmd = cli.string() + " curve " + blade + " --speed 10 --tsr 0.01:10:0.01 " + grid + " --threads " +
                            std::to_string(threads) + " -o /dev/null";
    const auto t0 = Clock::now();
    if (std::system(cmd.c_str()) != 0) {
      std::printf("  curve run failed: %s\n", cmd.c_str());
      std::exit(1);
    }
    const double s = seconds_since(t0);
    std::printf("  curve, %s, %d thread%s: %7.3f s wall\n", label.c_str(), threads, threads > 1 ? "s" : " ", s);
    return s;
  };
  const double one = timed("10^5 axial points", "--pitch -4.95:5:0.1", 1);
  const double two = timed("10^5 axial points", "--pitch -4.95:5:0.1", 2);
  std::printf("  speed-up on 2 threads: %.2fx\n", one / two);
  timed("10^6 axial points", "--pitch -4.995:5:0.01", 2);
  timed("10^5 yawed points (16 azimuths)", "--yaw 0.3:30:0.3", 2);
  return 0;
}
