// Unsteady-model benchmark (not a test): RM1 with its 32 stations as radial nodes × 36 azimuths, Δt 0.01 s,
// dynamic wake, constant rpm at TSR 7 and 2 m/s, from the steady wake. Prints wall time, the speed-up over
// real time, nanoseconds per mesh node per step, and the process's peak resident memory. Run it once per
// `--duration` to see that memory does not grow with the run's length:
//   hydrobem-bench-unsteady --duration 600 --threads 2
// `--waves 0|90` adds issue 9's study sea state (JONSWAP Hs 2 m, Tp 7 s, 40 frequencies × 10 directions,
// spreading exponent 24, towards 0° or 90°) with distributed sampling; `--sampling hub` samples the hub.
// `--high-induction buhl|spera|none` picks the §7 item 10 correction (default buhl, as case files).
#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/io/blade_file.hpp"
#include "hydrobem/unsteady/run.hpp"

int main(int argc, char** argv) {
  using namespace hydrobem;
  double duration = 600.0;
  int threads = 2, azimuths = 36;
  double step = 0.01;
  double waves = -1.0;  // direction (deg); negative: no waves
  bool hub = false;
  HighInduction correction = HighInduction::buhl;  // the case files' default (model.md §7 item 10)
  for (int k = 1; k + 1 < argc; k += 2) {
    if (!std::strcmp(argv[k], "--duration")) duration = std::atof(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--threads")) threads = std::atoi(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--azimuths")) azimuths = std::atoi(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--step")) step = std::atof(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--waves")) waves = std::atof(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--sampling")) hub = !std::strcmp(argv[k + 1], "hub");
    else if (!std::strcmp(argv[k], "--high-induction"))
      correction = !std::strcmp(argv[k + 1], "spera") ? HighInduction::spera
                   : !std::strcmp(argv[k + 1], "none") ? HighInduction::none
                                                       : HighInduction::buhl;
  }
  omp_set_num_threads(threads);
  const io::BladeFile bf = io::read_blade_file(std::string(HYDROBEM_SOURCE_DIR) + "/blades/rm1.json");
  SimulationCase c;
  c.rotor = make_rotor(bf.blade);
  c.env.fluid = bf.fluid;
  c.env.site = bf.site;
  c.options.high_induction = correction;
  c.time = {step, duration, 10};
  c.azimuths = azimuths;
  c.current_speed = Schedule::constant(2.0);
  c.rotor_speed = Schedule::constant(7.0 * 2.0 / c.rotor.disc_radius());
  if (waves >= 0.0) {
    WaveSettings w;
    w.height = 2.0, w.period = 7.0, w.frequencies = 40, w.directions = 10, w.spreading_exponent = 24.0;
    w.direction = waves * deg;
    w.sampling = hub ? WaveSampling::hub : WaveSampling::distributed;
    c.waves = w;
  }
  double checksum = 0.0;
  RunHooks hooks;
  hooks.row = [&](const Outputs& o) { checksum += o[Channel::power]; };
  const auto t0 = std::chrono::steady_clock::now();
  const SimulationSummary s = simulate(c, hooks);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double nodes = static_cast<double>(c.rotor.elements.size()) * azimuths;
  std::printf("RM1 %zu x %d nodes%s, dt %g s, %g s simulated, %d thread(s): wall %.3f s, %.0fx real time, "
              "%.1f ns per node per step, peak RSS %.1f MB (mean power %.6g W)\n",
              c.rotor.elements.size(), azimuths, waves < 0.0 ? "" : hub ? ", waves (hub)" : ", waves (distributed)", step, duration, threads, wall, duration / wall,
              1e9 * wall / (static_cast<double>(s.steps) * nodes), ru.ru_maxrss / 1024.0, checksum / (s.steps / 10 + 1));
  return 0;
}
