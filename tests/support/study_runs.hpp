#pragma once
// Shared by the regression tests that rerun a study's simulations: one OpenMP thread per test, and the
// settling times of a response pinned to ±0.05 s (five steps of Δt = 0.01 s: one step more or less at a
// band's edge is a legitimate change of rounding, a shifted response is not).
#include <catch2/catch.hpp>
#include <omp.h>

#include "hydrobem/unsteady/summary.hpp"

namespace hydrobem::test {

// The results are the same for any thread count (issue 7), and ctest runs two tests at once on two cores,
// where OpenMP's spinning threads would slow each run several times over.
struct OneThread {
  int previous = omp_get_max_threads();
  OneThread() { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(previous); }
};

constexpr double settle_margin = 0.05;  // s

inline void check_settling(const Response& r, double t5, double t1) {
  CHECK(r.settle_5 == Approx(t5).margin(settle_margin));
  CHECK(r.settle_1 == Approx(t1).margin(settle_margin));
}

}  // namespace hydrobem::test
