#include <catch2/catch.hpp>
#include <cmath>

#include "hydrobem/core/brent.hpp"

using hydrobem::brent;

TEST_CASE("brent finds the root of cos x = x to the tolerance", "[brent]") {
  int calls = 0;
  const auto f = [&](double x) { ++calls; return std::cos(x) - x; };
  const auto r = brent(f, 0.0, 1.0, f(0.0), f(1.0), 1e-14);
  REQUIRE(r.converged);
  CHECK(std::fabs(r.x - 0.7390851332151607) < 1e-13);  // the Dottie number
  CHECK(calls < 15);
}

TEST_CASE("brent handles roots at the bracket ends and refuses brackets without a sign change", "[brent]") {
  const auto f = [](double x) { return x * x - 4.0; };
  CHECK(brent(f, 2.0, 5.0, f(2.0), f(5.0)).x == 2.0);
  CHECK(brent(f, -1.0, 2.0, f(-1.0), f(2.0)).x == 2.0);
  CHECK_FALSE(brent(f, 3.0, 5.0, f(3.0), f(5.0)).converged);
}

TEST_CASE("brent converges on a function with a kink and a flat stretch", "[brent]") {
  const auto f = [](double x) { return x < 0.3 ? -1.0 : (x - 0.3) * 1e-3 + (x > 0.31 ? 0.5 : 0.0); };
  const auto r = brent(f, 0.0, 1.0, f(0.0), f(1.0), 1e-12);
  REQUIRE(r.converged);
  CHECK(std::fabs(r.x - 0.3) < 1e-9);  // f is −1 below 0.3 and ≥ 0 from there
}
