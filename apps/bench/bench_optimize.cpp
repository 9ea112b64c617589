// Optimiser benchmark (not a test): the studies of studies/rm1-optimize/ — RM1 max-cp under thrust,
// cavitation and shape limits with its transient check (study.json), and max-energy over a 30-speed power
// curve (energy.json) — each timed once: wall, NLopt evaluations, solves with the finite differences.
//   hydrobem-bench-optimize --threads 2
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "hydrobem/io/study_file.hpp"
#include "hydrobem/optimize/optimize.hpp"

int main(int argc, char** argv) {
  using namespace hydrobem;
  int threads = 2;
  for (int k = 1; k + 1 < argc; k += 2)
    if (!std::strcmp(argv[k], "--threads")) threads = std::atoi(argv[k + 1]);
  omp_set_num_threads(threads);
  for (const char* name : {"study.json", "energy.json"}) {
    const Study s = io::read_study_file(std::string(HYDROBEM_SOURCE_DIR) + "/studies/rm1-optimize/" + name);
    const auto t0 = std::chrono::steady_clock::now();
    const OptimizeResult r = optimize(s);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s, %s, %d thread(s): wall %.3f s, %d evaluations (%.2f ms each), %ld solves (%.1f us each per thread), "
                "objective %.6g -> %.6g, %s\n",
                name, r.algorithm.c_str(), threads, wall, r.evaluations, 1e3 * wall / r.evaluations, r.solves,
                1e6 * wall * threads / static_cast<double>(r.solves), stated_objective(s, r.start),
                stated_objective(s, r.best), r.stop_reason.c_str());
  }
  return 0;
}
