// Moored-turbine benchmark (not a test; issue 19 acceptance 7): the thesis OCT of tests/moored/cases/oct_catenary.json,
// its 40 elements × 36 azimuths, Δt 0.01 s, on one lumped-mass line of 40 segments (the case's cable, BA for a
// critically damped axial mode about a node: BA = l √(EA μ)), 1.6 m/s, 41.76 rpm, from the equilibrium's pose
// and a steady wake. Prints the run's wall time and speed over real time, then the line's cost per node and RK4
// stage and the body's per rotor step from tight loops over the same kernels:
//   hydrobem-bench-moored --duration 120 --threads 2 [--segments 40] [--catenary]
#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "hydrobem/io/simulation_case.hpp"
#include "hydrobem/moored/equilibrium.hpp"
#include "hydrobem/moored/run.hpp"

int main(int argc, char** argv) {
  using namespace hydrobem;
  using clock = std::chrono::steady_clock;
  double duration = 120.0;
  int threads = 2, segments = 40;
  bool catenary = false;
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--catenary")) catenary = true;
    else if (k + 1 < argc && !std::strcmp(argv[k], "--duration")) duration = std::atof(argv[++k]);
    else if (k + 1 < argc && !std::strcmp(argv[k], "--threads")) threads = std::atoi(argv[++k]);
    else if (k + 1 < argc && !std::strcmp(argv[k], "--segments")) segments = std::atoi(argv[++k]);
  }
  omp_set_num_threads(threads);
  MooredCase mc = io::read_case(std::string(HYDROBEM_SOURCE_DIR) + "/tests/moored/cases/oct_catenary.json");
  LineProperties& line = mc.mooring->lines[0].props;
  line.model = catenary ? LineModel::catenary : LineModel::lumped_mass;
  line.segments = segments;
  line.ba = line.length / segments * std::sqrt(line.ea * line.mass_per_length);
  mc.sim.time.duration = duration;
  mc.sim.time.output_every = 10;
  const Equilibrium e = moored_equilibrium(mc, 1.6, case_speed_rule(mc), mc.body->start.position, mc.body->start.attitude);
  if (!e.converged) {
    std::fprintf(stderr, "equilibrium not found: %s\n", e.note.c_str());
    return 1;
  }
  const MooredSystem sys = make_moored_system(mc);
  double checksum = 0.0;
  MooredHooks hooks;
  hooks.row = [&](const Outputs& o, const std::vector<double>& extra) { checksum += o[Channel::power] + extra[2]; };
  const auto t0 = clock::now();
  const MooredSummary s = simulate_moored(mc, e.position, e.attitude, hooks);
  const double wall = std::chrono::duration<double>(clock::now() - t0).count();
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double nodes = static_cast<double>(mc.sim.rotor.elements.size()) * mc.sim.azimuths, steps = static_cast<double>(s.rotor.steps);
  std::printf("thesis OCT %zu x %d nodes, dt %g s, one %s line%s, %g s simulated, %d thread(s): wall %.3f s, %.0fx real time, "
              "%.1f us per step, peak RSS %.1f MB (checksum %.6g)\n",
              mc.sim.rotor.elements.size(), mc.sim.azimuths, mc.sim.time.step, catenary ? "catenary" : "lumped-mass",
              catenary ? "" : (" of " + std::to_string(segments) + " segments, " + std::to_string(sys.sub_steps) + " sub-steps of " +
                               std::to_string(sys.sub_step * 1e6) + " us").c_str(),
              duration, threads, wall, duration / wall, 1e6 * wall / steps, ru.ru_maxrss / 1024.0, checksum);
  std::printf("  rotor mesh: %.0f nodes; %.1f ns per node per step if it had the whole step\n", nodes, 1e9 * wall / (steps * nodes));
  // The kernels alone, in loops long enough to time: the line's accelerations (one RK4 stage) and the body's
  // rates without lines (four per sub-step).
  MooredState x = initial_moored_state(sys, e.position, e.attitude);
  std::vector<double> d(sys.size);
  HeldLoads held;
  if (!catenary) {
    const LumpedLine& l = sys.lumped[0];
    const std::size_t off = sys.line_offset[0], n3 = 3 * static_cast<std::size_t>(l.free_nodes());
    std::vector<double> water(3 * (l.free_nodes() + 1), 0.0);
    for (std::size_t k = 0; k < water.size(); k += 3) water[k] = 1.6;
    const Eigen::Vector3d rf = e.position + e.attitude * mc.mooring->lines[0].fairlead;
    const int loops = 200000;
    const auto l0 = clock::now();
    double sink = 0.0;
    for (int k = 0; k < loops; ++k) {
      const FairleadLoad f = line_accelerations(l, x.y.data() + off, x.y.data() + off + n3, rf, Eigen::Vector3d::Zero(), water.data(), d.data() + off + n3);
      sink += f.force.x();
    }
    const double per = std::chrono::duration<double>(clock::now() - l0).count() / loops;
    std::printf("  line: %.1f ns per node per RK4 stage (%d free nodes, %.2f us a stage); %d sub-steps x 4 stages: %.1f us per rotor step (%g)\n",
                1e9 * per / l.free_nodes(), l.free_nodes(), 1e6 * per, sys.sub_steps, 1e6 * per * 4 * sys.sub_steps, sink);
  }
  MooredCase bare = mc;
  bare.mooring.reset();
  const MooredSystem body = make_moored_system(bare);
  MooredState xb = initial_moored_state(body, e.position, e.attitude);
  const int loops = 200000;
  const auto b0 = clock::now();
  for (int k = 0; k < loops; ++k) moored_rates(body, 0.0, xb.y.data(), held, d.data());
  const double per = std::chrono::duration<double>(clock::now() - b0).count() / loops;
  std::printf("  body: %.0f ns per rates evaluation (6x6 mass matrix, Cholesky, weight and buoyancy, Coriolis)\n", 1e9 * per);
  return 0;
}
