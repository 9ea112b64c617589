#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "hydrobem/core/interp.hpp"

using namespace hydrobem;

TEST_CASE("linear interpolation is exact at knots - linear between and clamped outside", "[interp]") {
  const std::vector<double> x{0.0, 1.0, 3.0}, y{1.0, 3.0, -1.0};
  CHECK(interp_linear(x, y, 0.0) == 1.0);
  CHECK(interp_linear(x, y, 1.0) == 3.0);
  CHECK(interp_linear(x, y, 2.0) == Approx(1.0).margin(1e-15));
  CHECK(interp_linear(x, y, 0.25) == Approx(1.5).margin(1e-15));
  CHECK(interp_linear(x, y, -5.0) == 1.0);
  CHECK(interp_linear(x, y, 7.0) == -1.0);
}

TEST_CASE("locate with a hint returns exactly what the plain search returns", "[interp]") {
  std::vector<double> x;
  for (int i = 0; i < 50; ++i) x.push_back(i * i * 0.01 - 3.0);
  std::mt19937 gen(42);
  std::uniform_real_distribution<double> d(-4.0, 25.0);
  std::size_t hint = 0;
  for (int k = 0; k < 20000; ++k) {
    const double v = k % 7 == 0 ? x[k % x.size()] : d(gen);  // knots included
    const Segment a = locate(x, v), b = locate(x, v, hint);
    REQUIRE(a.i == b.i);
    REQUIRE(a.t == b.t);
  }
}
