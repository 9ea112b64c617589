#pragma once
// The high-induction corrections of model.md §3, in the two forms the solvers need: the steady residual's
// axial induction from the loading parameter k, and the unsteady momentum balance's factor f_g (§7 item 10),
// both from the same thrust relation C_T(a, F), so steady and unsteady models settle on the same state.
#include <cmath>

#include "hydrobem/bem/options.hpp"

namespace hydrobem {

// Axial induction from k (φ > 0) with the chosen branch (model.md §3); inline in Ning's residual.
inline double axial_induction(double k, double F, const BemOptions& o) {
  switch (o.high_induction) {
    case HighInduction::none:
      return k / (1.0 + k);
    case HighInduction::buhl: {  // Buhl (2005)
      if (k <= 2.0 / 3.0) return k / (1.0 + k);
      const double g1 = 2.0 * F * k - (10.0 / 9.0 - F);
      const double g2 = 2.0 * F * k - F * (4.0 / 3.0 - F);
      const double g3 = 2.0 * F * k - (25.0 / 9.0 - 2.0 * F);
      if (std::fabs(g3) < 1e-6) return 1.0 - 1.0 / (2.0 * std::sqrt(g2));
      return (g1 - std::sqrt(g2)) / g3;
    }
    case HighInduction::spera: {  // Spera with a_c (seed thesis eq. 13)
      // k/(1 + k) > a_c exactly when k > a_c/(1 − a_c); below that, and for k < −1 (where k/(1 + k) > 1 but
      // the root below is complex), the momentum branch as Buhl's.
      const double ac = o.spera_ac;
      if (k <= ac / (1.0 - ac)) return k / (1.0 + k);
      const double b = 2.0 * k + 1.0 - 2.0 * ac;
      return (b - std::sqrt(b * b - 4.0 * k * (k - ac * ac))) / (2.0 * k);
    }
  }
  return k / (1.0 + k);
}

// f_g of model.md §7 items 4 and 10: the factor that makes 4Fa(1 − f_g a) the chosen correction's C_T(a, F).
// 1 below the correction's transition and in the unloaded limits (a ≤ 0, F ≤ 0). Buhl's f_g is negative
// where its C_T exceeds 4Fa (small F): the momentum speed U(1 − f_g a) = U C_T/(4Fa) stays positive.
inline double momentum_factor(double a, double F, const BemOptions& o) {
  if (!(a > 0.0) || !(F > 0.0)) return 1.0;
  switch (o.high_induction) {
    case HighInduction::none:
      return 1.0;
    case HighInduction::buhl: {  // C_T = 8/9 + (4F − 40/9)a + (50/9 − 4F)a² for a > 0.4
      if (a <= 0.4) return 1.0;
      const double ct = 8.0 / 9.0 + (4.0 * F - 40.0 / 9.0) * a + (50.0 / 9.0 - 4.0 * F) * a * a;
      return (1.0 - ct / (4.0 * F * a)) / a;
    }
    case HighInduction::spera: {  // C_T = 4F[a_c² + (1 − 2a_c)a] for a > a_c
      const double ac = o.spera_ac;
      if (a <= ac) return 1.0;
      return (ac / a) * (2.0 - ac / a);
    }
  }
  return 1.0;
}

}  // namespace hydrobem
