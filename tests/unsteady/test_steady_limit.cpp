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

const char* induction_name(HighInduction h) {
  return h == HighInduction::buhl ? "buhl" : h == HighInduction::spera ? "spera" : "none";
}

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

// Each §3 correction's f_g (model.md §7 item 10): the unsteady model settles where `curve` with the same
// switches is, from a zero and from the steady wake.
TEST_CASE("constant axial flow converges to the steady solution of each high-induction correction",
          "[unsteady][steady-limit]") {
  struct Point {
    const char* blade;
    double speed, tsr;
  };
  for (const HighInduction h : {HighInduction::buhl, HighInduction::spera, HighInduction::none}) {
    for (const Point pt : {Point{"rm1", 2.0, 4.0}, Point{"rm1", 2.0, 7.0}, Point{"rm1", 2.0, 10.0}, Point{"nrel5mw", 11.4, 7.5}}) {
      for (const InitialWake start : {InitialWake::zero, InitialWake::steady}) {
        SimulationCase c = test::constant_case(pt.blade, pt.speed, pt.tsr, 0.05, 150.0, 8, h);
        c.initial_wake = start;
        const RotorPerformance ref = steady_at(c, 0.0, c.rotor_speed.at(0.0));
        REQUIRE(ref.converged());
        const Last l = run(c);
        INFO(pt.blade << " TSR " << pt.tsr << " " << induction_name(h)
                      << (start == InitialWake::zero ? ", zero wake" : ", steady wake") << ": Cp " << l.last[Channel::cp]
                      << " vs " << ref.cp << ", Ct " << l.last[Channel::ct] << " vs " << ref.ct << "; first Cp "
                      << l.first[Channel::cp]);
        CHECK(rel(l.last[Channel::cp], ref.cp) < 0.005);
        CHECK(rel(l.last[Channel::ct], ref.ct) < 0.005);
      }
    }
  }
}

// The corrections differ where RM1 at TSR 7 loads its elements above a_c = 0.2: Spera's settles some 7 %
// above Buhl's (model.md §7 item 10: 621 against 580 kW), so the case's choice really reaches the mesh.
TEST_CASE("the unsteady steady state follows the chosen correction", "[unsteady][steady-limit]") {
  SimulationCase buhl = test::constant_case("rm1", 2.0, 7.0, 0.05, 150.0, 8, HighInduction::buhl);
  SimulationCase spera = test::constant_case("rm1", 2.0, 7.0, 0.05, 150.0, 8, HighInduction::spera);
  const double pb = run(buhl).last[Channel::power], ps = run(spera).last[Channel::power];
  INFO("Buhl " << pb << " W, Spera " << ps << " W");
  CHECK(ps > 1.05 * pb);
}
