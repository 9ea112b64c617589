// The unsteady model's steady limits (model.md §7 "Consistency", issue 7 acceptance 1).
#include <catch2/catch.hpp>
#include <cmath>

#include "hydrobem/bem/solve.hpp"
#include "hydrobem/unsteady/run.hpp"
#include "hydrobem/unsteady/simulation.hpp"
#include "unsteady_cases.hpp"

using namespace hydrobem;

namespace {

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

struct Last {
  Outputs first, last;
  long rows = 0;
};

Last run(const SimulationCase& c) {
  Last l;
  RunHooks h;
  h.row = [&](const Outputs& o) {
    if (l.rows++ == 0) l.first = o;
    l.last = o;
  };
  simulate(c, h);
  return l;
}

}  // namespace

TEST_CASE("constant axial flow converges to the steady spera solution", "[unsteady][steady-limit]") {
  struct Point {
    const char* blade;
    double speed, tsr;
  };
  for (const Point pt : {Point{"rm1", 2.0, 4.0}, Point{"rm1", 2.0, 7.0}, Point{"rm1", 2.0, 10.0}, Point{"nrel5mw", 11.4, 7.5}}) {
    for (const InitialWake start : {InitialWake::zero, InitialWake::steady}) {
      SimulationCase c = test::constant_case(pt.blade, pt.speed, pt.tsr, 0.05, 150.0);
      c.initial_wake = start;
      const RotorPerformance ref = steady_at(c, 0.0, c.rotor_speed.at(0.0));
      REQUIRE(ref.converged());
      const Last l = run(c);
      INFO(pt.blade << " TSR " << pt.tsr << (start == InitialWake::zero ? " zero wake" : " steady wake") << ": Cp "
                    << l.last[Channel::cp] << " vs " << ref.cp << ", Ct " << l.last[Channel::ct] << " vs " << ref.ct
                    << "; first Cp " << l.first[Channel::cp]);
      CHECK(rel(l.last[Channel::cp], ref.cp) < 0.005);
      CHECK(rel(l.last[Channel::ct], ref.ct) < 0.005);
    }
  }
}
