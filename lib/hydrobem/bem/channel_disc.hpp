#pragma once
// The actuator disc in a channel (model.md §11): Garrett & Cummins (2007), Houlsby, Draper & Oldfield (2008)
// with a rigid lid (Froude number → 0). A disc of area A in a channel of area A_c (blockage B = A/A_c) slows
// its stream tube to α_t U at the disc and α_4 U in the far wake, while the bypass speeds up to β_4 U; the
// wake and bypass pressures equalise far downstream. Continuity in the channel, Bernoulli in core and bypass
// and the channel's axial momentum give, per unit upstream speed U (all closed forms):
//   β_4 = [(1 − α_4) + S] / (1 − B),   S = √(B (1 − α_4)² + α_4² (1 − B)²),
//   α_t = α_4 (1 − α_4²) / [(S + α_4 − B)(β_4 − α_4)],
//   C_T = β_4² − α_4² (thrust over ½ρU²A),   C_P = α_t C_T.
// At B = 0 these are the open disc's: β_4 = 1, α_t = (1 + α_4)/2, C_T = 4a(1 − a), C_P = 4a(1 − a)² with
// a = 1 − α_t; the maximum over α_4 is C_P = (16/27)(1 − B)⁻² (Garrett & Cummins).
namespace hydrobem {

struct ChannelDisc {
  double alpha_t = 1.0;  // disc speed / U (1 − a)
  double alpha_4 = 1.0;  // far-wake core speed / U
  double beta_4 = 1.0;   // far-wake bypass speed / U
  double ct = 0.0, cp = 0.0;
};

// The flow for a far-wake speed ratio α_4 in (0, 1] at blockage B in [0, 1).
ChannelDisc channel_disc(double alpha_4, double blockage);

// The same for the disc's own induction a = 1 − α_t (α_t increases with α_4 from α_t(0⁺) to 1, so the
// inverse is one Brent bracket); a outside what the relation reaches (a ≥ 1 − α_t(0⁺), ½ in open flow)
// has no channel state: alpha_4 is then NaN.
ChannelDisc channel_disc_at_induction(double a, double blockage);

}  // namespace hydrobem
