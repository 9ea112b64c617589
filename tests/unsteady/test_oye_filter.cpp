// Øye's filter against the analytic response of its two lags (model.md §7 item 5; issue 7 acceptance 2).
#include <catch2/catch.hpp>
#include <cmath>

#include "hydrobem/unsteady/oye_filter.hpp"

using namespace hydrobem;

namespace {

// A unit step of W_qs at t = 0 into W_int + τ1 W_int' = W_qs + k τ1 W_qs', W + τ2 W' = W_int from rest:
// the lead term's impulse puts W_int at k at once, then W_int = 1 − (1 − k) e^(−t/τ1), and W follows.
double analytic_w(double t, double tau1, double tau2) {
  const double c1 = -(1.0 - oye_k) * tau1 / (tau1 - tau2), c2 = -1.0 - c1;
  return 1.0 + c1 * std::exp(-t / tau1) + c2 * std::exp(-t / tau2);
}

// Largest |W − analytic| over [0, 5 τ1] with step dt.
double max_error(double dt, double tau1, double tau2) {
  const OyeStep step(dt, tau1);
  const double decay2 = std::exp(-dt / tau2);
  double w_int = 0.0, w = 0.0, qs_old = 0.0, worst = 0.0;
  const int n = static_cast<int>(std::lround(5.0 * tau1 / dt));
  for (int k = 1; k <= n; ++k) {
    oye_update(step, decay2, 1.0, qs_old, w_int, w);
    qs_old = 1.0;
    worst = std::max(worst, std::fabs(w - analytic_w(k * dt, tau1, tau2)));
  }
  return worst;
}

}  // namespace

TEST_CASE("Oye filter: a step in W_qs follows the analytic two-time-constant response", "[unsteady][oye]") {
  const double tau1 = 9.0, tau2 = 0.3 * tau1;
  const double e1 = max_error(tau1 / 200.0, tau1, tau2), e2 = max_error(tau1 / 400.0, tau1, tau2);
  INFO("max error " << e1 << " at dt = tau1/200, " << e2 << " at tau1/400");
  CHECK(e1 < 5e-3);
  // First order in Δt: the held input and the lead term's one-step impulse.
  CHECK(e1 / e2 == Approx(2.0).margin(0.1));
}

TEST_CASE("Oye filter: the exact-exponential update does not depend on the step for a constant input", "[unsteady][oye]") {
  const double tau1 = 4.0, tau2 = 1.5, c = -0.7, T = 6.0;
  for (const double dt : {0.01, 0.1, 0.5, 2.0}) {
    INFO("dt " << dt);
    const OyeStep step(dt, tau1);
    const double decay2 = std::exp(-dt / tau2);
    // First lag from rest with the input held at c: W_int = c (1 − e^(−t/τ1)) at every step, exactly.
    double w_int = 0.0, w = 0.0;
    // Second lag alone: W_int held at c from the start, W relaxes as c + (W0 − c) e^(−t/τ2).
    double w_int_b = c, w_b = 0.25;
    const int n = static_cast<int>(std::lround(T / dt));
    for (int k = 0; k < n; ++k) {
      oye_update(step, decay2, c, c, w_int, w);
      oye_update(step, decay2, c, c, w_int_b, w_b);
    }
    CHECK(w_int == Approx(c * (1.0 - std::exp(-T / tau1))).epsilon(1e-13));
    CHECK(w_b == Approx(c + (0.25 - c) * std::exp(-T / tau2)).epsilon(1e-13));
    CHECK(w_int_b == c);
  }
}

TEST_CASE("Oye time constants follow model.md 7 item 5", "[unsteady][oye]") {
  CHECK(oye_tau1(10.0, 0.0, 2.0) == Approx(5.5));
  CHECK(oye_tau1(10.0, 0.3, 2.0) == Approx(5.5 / (1.0 - 0.39)));
  CHECK(oye_tau1(10.0, 0.8, 2.0) == Approx(5.5 / (1.0 - 0.65)));  // ā capped at 0.5
  CHECK(oye_tau2_ratio(0.0) == Approx(0.39));
  CHECK(oye_tau2_ratio(1.0) == Approx(0.13));
}
