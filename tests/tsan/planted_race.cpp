// A data race on purpose: run.sh first checks that ThreadSanitizer with libomp's Archer reports it, so
// that a clean run of hydrobem's OpenMP regions means something (without Archer, TSan cannot see libomp's
// barriers and reports false races; with a blind setup, it would report nothing at all).
#include <cstdio>

int main() {
  double sum = 0.0;
#pragma omp parallel for num_threads(2)
  for (int i = 0; i < 1000; ++i) sum += i;  // unsynchronised: the race
  std::printf("%g\n", sum);
}
