// Warm starts (solve.hpp WarmStart): a point solved from the previous grid point's states gives the
// cold solve's result, including where R(φ) has several roots (the neighbour's first bracket decides).
#include <catch2/catch.hpp>
#include <cmath>

#include "hydrobem/bem/solve.hpp"
#include "../support/rotors.hpp"

using namespace hydrobem;
using test::shipped;

namespace {

struct Worst {
  double cp = 0.0, ct = 0.0;
  void add(const RotorPerformance& warm, const RotorPerformance& cold) {
    cp = std::max(cp, std::fabs(warm.cp - cold.cp));
    ct = std::max(ct, std::fabs(warm.ct - cold.ct));
  }
};

}  // namespace

TEST_CASE("a warm-started sweep equals cold solves over TSR 0-20 x pitch -10..40", "[solve][warm]") {
  // Rows along pitch, as curve solves them (the warm start restarts at each row). Both solves stop within
  // ~5e-13 rad of the root; where a heavily loaded element has dCt/dφ ~ 10^3 (TSR > 12, pitch < 0) that
  // alone allows ~1e-9 in Ct, so the bounds are 1e-10 up to TSR 12 and 1e-9 (Cp) / 5e-9 (Ct) beyond.
  for (const char* name : {"rm1", "nrel5mw"}) {
    const auto bf = shipped(name);
    const Rotor rotor = make_rotor(bf.blade);
    const double U = 2.0, R = rotor.disc_radius();
    const BemOptions o;
    Worst low, high;
    int points = 0;
    for (int t = 0; t <= 200; ++t) {
      WarmStart warm;
      for (int p = -10; p <= 40; ++p) {
        const OperatingPoint op{U, 0.1 * t * U / R, p * deg};
        const auto w = solve(rotor, bf.fluid, op, o, &warm);
        const auto c = solve(rotor, bf.fluid, op, o);
        REQUIRE(w.unconverged_elements == c.unconverged_elements);
        (t <= 120 ? low : high).add(w, c);
        ++points;
      }
    }
    INFO(name << ": worst |dCp| " << low.cp << " / " << high.cp << ", |dCt| " << low.ct << " / " << high.ct);
    CHECK(points == 201 * 51);
    CHECK(low.cp < 1e-10);
    CHECK(low.ct < 1e-10);
    CHECK(high.cp < 1e-9);
    CHECK(high.ct < 5e-9);
  }
}

TEST_CASE("a warm start from another branch of a multi-root element returns the cold root", "[solve][warm]") {
  // NREL 5-MW at TSR 6.7, pitch -8 deg: element 6 (r = 24.05 m) has roots near φ = 0.2317, 0.2411 and 0.2663;
  // the neighbour's guess brackets the first. Continued from pitch -9 the warm search reaches the third.
  const auto bf = shipped("nrel5mw");
  const Rotor rotor = make_rotor(bf.blade);
  const double U = 2.0, R = rotor.disc_radius();
  const BemOptions o;
  for (const auto& [tsr, from, to] : {std::tuple{6.7, -9.0, -8.0}, std::tuple{7.1, -10.0, -9.0}, std::tuple{7.0, 40.0, -10.0}}) {
    const OperatingPoint previous{U, tsr * U / R, from * deg}, op{U, tsr * U / R, to * deg};
    WarmSlot warm;
    solve_elements(rotor, bf.fluid, previous, o, &warm);
    const auto w = solve_elements(rotor, bf.fluid, op, o, &warm);
    const auto c = solve_elements(rotor, bf.fluid, op, o);
    for (std::size_t i = 0; i < c.size(); ++i) {
      INFO("TSR " << tsr << " pitch " << from << " -> " << to << ", element " << i);
      CHECK(w[i].phi == Approx(c[i].phi).margin(1e-11));
    }
  }
}

TEST_CASE("warm starts in yawed and sheared flow equal cold solves", "[solve][warm][off-axis]") {
  const auto bf = shipped("rm1");
  const Rotor rotor = make_rotor(bf.blade);
  Environment env{bf.fluid, bf.site, {}};
  env.profile.kind = ProfileKind::power_law;
  env.profile.exponent = 7.0;
  const double U = 2.0, R = rotor.disc_radius();
  const BemOptions o;
  Worst worst;
  for (double tsr : {2.0, 5.0, 8.0, 11.0}) {
    WarmStart warm;
    for (double yaw = 0.0; yaw <= 40.0; yaw += 2.5) {
      const OperatingPoint op{U, tsr * U / R, 0.0, yaw * deg, 0.0};
      const auto w = solve(rotor, env, op, o, &warm);
      const auto c = solve(rotor, env, op, o);
      REQUIRE(w.unconverged_elements == c.unconverged_elements);
      worst.add(w, c);
      CHECK(w.yaw_moment == Approx(c.yaw_moment).epsilon(1e-9).margin(1e-3));
    }
  }
  CHECK(worst.cp < 1e-10);
  CHECK(worst.ct < 1e-10);
}
