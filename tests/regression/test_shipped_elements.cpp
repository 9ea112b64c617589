// Every shipped blade file states its elements, and an "elements" block is converged: Cp and Ct at the
// rotor's best TSR within discretisation_tolerance (0.1 %) of a run with 4x as many elements.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "hydrobem/bem/discretisation.hpp"
#include "hydrobem/bem/solve.hpp"
#include "hydrobem/io/blade_file.hpp"

using namespace hydrobem;
namespace fs = std::filesystem;

TEST_CASE("shipped blade files state their elements - and every elements block is converged", "[regression][elements]") {
  std::size_t checked = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(HYDROBEM_SOURCE_DIR) / "blades")) {
    if (entry.path().extension() != ".json") continue;
    INFO(entry.path().string());
    const io::BladeFile bf = io::read_blade_file(entry.path().string());
    const Elements& e = bf.blade.elements;
    REQUIRE(e.stated());  // "stations" (published analysis nodes) or a converged block
    if (!e.interpolated()) continue;
    Blade fine = bf.blade;
    fine.elements = ElementSpec{4 * e.spec.count, e.spec.spacing};
    const Rotor coarse = make_rotor(bf.blade), refined = make_rotor(fine);
    const double U = 2.0, R = coarse.disc_radius();
    const auto at = [&](const Rotor& r, double tsr) {
      return solve(r, bf.fluid, OperatingPoint{U, tsr * U / R, 0.0, 0.0, 0.0}, BemOptions{});
    };
    double tsr = 0.0, best = -1.0;
    for (int i = 1; i <= 60; ++i)
      if (const double cp = at(coarse, 0.25 * i).cp; cp > best) best = cp, tsr = 0.25 * i;
    const RotorPerformance a = at(coarse, tsr), b = at(refined, tsr);
    INFO("best TSR " << tsr << ": Cp " << a.cp << " vs " << b.cp << ", Ct " << a.ct << " vs " << b.ct);
    CHECK(std::fabs(a.cp - b.cp) <= discretisation_tolerance * std::fabs(b.cp));
    CHECK(std::fabs(a.ct - b.ct) <= discretisation_tolerance * std::fabs(b.ct));
    ++checked;
  }
  CHECK(checked >= 1);  // blades/bahaj2007.json at least
}
