#include "hydrobem/bem/channel_disc.hpp"

#include <cmath>

#include "hydrobem/core/brent.hpp"

namespace hydrobem {

ChannelDisc channel_disc(double a4, double b) {
  ChannelDisc d;
  const double s = std::sqrt(b * (1.0 - a4) * (1.0 - a4) + a4 * a4 * (1.0 - b) * (1.0 - b));
  d.alpha_4 = a4;
  d.beta_4 = ((1.0 - a4) + s) / (1.0 - b);
  // β_4 − 1 = B (1 − α_4²) / (S + α_4 − B): the form without cancellation as B → 0.
  d.alpha_t = a4 * (1.0 - a4 * a4) / ((s + a4 - b) * (d.beta_4 - a4));
  if (!(a4 < 1.0)) d.alpha_t = 1.0;  // no wake, no thrust
  d.ct = d.beta_4 * d.beta_4 - a4 * a4;
  d.cp = d.alpha_t * d.ct;
  return d;
}

ChannelDisc channel_disc_at_induction(double a, double blockage) {
  const double target = 1.0 - a;
  const auto f = [&](double a4) { return channel_disc(a4, blockage).alpha_t - target; };
  const double lo = 1e-12, hi = 1.0;
  const RootResult r = brent(f, lo, hi, f(lo), f(hi), 1e-15, 200);
  if (!r.converged) {
    ChannelDisc none;
    none.alpha_4 = none.beta_4 = none.ct = none.cp = std::nan("");
    none.alpha_t = target;
    return none;
  }
  return channel_disc(r.x, blockage);
}

}  // namespace hydrobem
