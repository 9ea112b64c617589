// The actuator disc in a channel (model.md §11; issue 20 §4) against independent references: the open disc
// at B = 0, the conservation laws it is derived from written out here (channel continuity and axial momentum),
// and Garrett & Cummins' maximum C_P = (16/27)(1 − B)⁻², found here by golden-section search.
#include <catch2/catch.hpp>

#include <cmath>

#include "hydrobem/bem/channel_disc.hpp"

using namespace hydrobem;

TEST_CASE("channel disc: at zero blockage it is the open actuator disc", "[channel]") {
  for (double a4 = 0.01; a4 <= 1.0; a4 += 0.01) {
    const ChannelDisc d = channel_disc(a4, 0.0);
    const double a = 1.0 - d.alpha_t;
    CHECK(d.beta_4 == Approx(1.0).epsilon(1e-15));
    CHECK(d.alpha_t == Approx(0.5 * (1.0 + a4)).epsilon(1e-14));
    CHECK(d.ct == Approx(4.0 * a * (1.0 - a)).margin(1e-14));
    CHECK(d.cp == Approx(4.0 * a * (1.0 - a) * (1.0 - a)).margin(1e-14));
  }
}

TEST_CASE("channel disc: continuity and axial momentum of the channel hold for every state", "[channel]") {
  for (const double b : {0.05, 0.1, 0.2, 0.4, 0.7}) {
    for (double a4 = 0.02; a4 < 1.0; a4 += 0.049) {
      const ChannelDisc d = channel_disc(a4, b);
      INFO("B " << b << " alpha_4 " << a4);
      // Per A_c U: the core carries B α_t, the bypass (1 − B α_t/α_4) β_4 (its far-wake area times speed).
      const double core_area = b * d.alpha_t / a4;  // A_4 / A_c
      CHECK(b * d.alpha_t + (1.0 - core_area) * d.beta_4 == Approx(1.0).epsilon(1e-13));
      // Momentum over the channel, per ½ρU²A_c: (p_0 − p_4) A_c − T = ρ [A_4 u_4² + (A_c − A_4) u_4b² − A_c U²],
      // with p_0 − p_4 from Bernoulli in the bypass, ½ρU²(β_4² − 1), and T = ½ρU²A C_T.
      const double lhs = (d.beta_4 * d.beta_4 - 1.0) - b * d.ct;
      const double rhs = 2.0 * (core_area * a4 * a4 + (1.0 - core_area) * d.beta_4 * d.beta_4 - 1.0);
      CHECK(lhs == Approx(rhs).margin(1e-13));
      // Bernoulli in the core: the disc's pressure drop is what the bypass gains over the wake.
      CHECK(d.ct == Approx(d.beta_4 * d.beta_4 - a4 * a4).epsilon(1e-15));
      CHECK(d.alpha_t > a4);  // the stream tube slows through the disc and on into the wake
      CHECK(d.alpha_t < 1.0);
      CHECK(d.beta_4 > 1.0);  // the bypass speeds up
    }
  }
}

TEST_CASE("channel disc: the largest power coefficient is (16/27)(1 - B)^-2", "[channel]") {
  for (const double b : {0.1, 0.2, 0.4}) {
    // Golden-section search on C_P(α_4), unimodal on (0, 1).
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double lo = 1e-6, hi = 1.0 - 1e-9;
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double f1 = channel_disc(x1, b).cp, f2 = channel_disc(x2, b).cp;
    for (int it = 0; it < 200 && hi - lo > 1e-12; ++it) {
      if (f1 < f2) lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = channel_disc(x2, b).cp;
      else hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = channel_disc(x1, b).cp;
    }
    const double best = channel_disc(0.5 * (lo + hi), b).cp, expected = 16.0 / 27.0 / ((1.0 - b) * (1.0 - b));
    INFO("B " << b << ": C_P max " << best << " at alpha_4 " << 0.5 * (lo + hi));
    CHECK(best == Approx(expected).epsilon(1e-10));
  }
}

TEST_CASE("channel disc: the state at a given induction inverts the wake's", "[channel]") {
  for (const double b : {0.0, 0.1, 0.3}) {
    for (double a4 = 0.05; a4 < 1.0; a4 += 0.1) {
      const ChannelDisc d = channel_disc(a4, b);
      const ChannelDisc back = channel_disc_at_induction(1.0 - d.alpha_t, b);
      CHECK(back.alpha_4 == Approx(a4).epsilon(1e-10));
      CHECK(back.ct == Approx(d.ct).epsilon(1e-10));
    }
  }
  CHECK(std::isnan(channel_disc_at_induction(0.6, 0.0).ct));  // beyond the open disc's a = 1/2
  CHECK_FALSE(std::isnan(channel_disc_at_induction(0.6, 0.4).ct));  // a channel reaches further
}
