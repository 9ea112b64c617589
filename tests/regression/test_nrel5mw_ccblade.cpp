// Regression: NREL 5-MW against CCBlade with linear polar lookup (see nrel5mw_ccblade/PROVENANCE.md).
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "hydrobem/bem/solve.hpp"
#include "hydrobem/io/blade_file.hpp"

using namespace hydrobem;

TEST_CASE("NREL 5-MW - U = 10 m/s - TSR 2-12: Cp and Ct within 2e-4 of CCBlade", "[regression][nrel5mw]") {
  const std::string dir = std::string(HYDROBEM_SOURCE_DIR) + "/tests/regression/nrel5mw_ccblade/";
  const auto bf = io::read_blade_file(std::string(HYDROBEM_SOURCE_DIR) + "/blades/nrel5mw.json");
  const Rotor rotor = make_rotor(bf.blade);
  std::ifstream in(dir + "ccblade_axial_linear.csv");
  REQUIRE(in);
  std::string line;
  std::getline(in, line);
  REQUIRE(line == "tsr,cp,ct,cq,power_W,thrust_N,torque_Nm");
  constexpr double tol = 2e-4;  // the case's tolerance (PROVENANCE.md)
  int rows = 0;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    double v[7];
    char comma;
    s >> v[0];
    for (int i = 1; i < 7; ++i) s >> comma >> v[i];
    const double tsr = v[0], U = 10.0;
    if (tsr < 2.0 || tsr > 12.0) continue;
    const auto p = solve(rotor, bf.fluid, {U, tsr * U / 63.0, 0.0}, BemOptions{});
    INFO("tsr " << tsr);
    REQUIRE(p.converged());
    CHECK(std::fabs(p.cp - v[1]) <= tol);
    CHECK(std::fabs(p.ct - v[2]) <= tol);
    CHECK(std::fabs(p.cq - v[3]) <= tol / tsr);
    CHECK(p.power == Approx(v[4]).epsilon(1e-3));
    CHECK(p.thrust == Approx(v[5]).epsilon(1e-3));
    ++rows;
  }
  CHECK(rows == 41);  // every reference row from TSR 2 to 12 in steps of 0.25
}
