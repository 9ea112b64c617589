#pragma once
// Model switches of the steady BEM (model.md §3). One residual serves every combination.

namespace hydrobem {

enum class HighInduction { buhl, spera, none };
// Skewed-wake correction (model.md §6, §7 item 6): Pitt–Peters K = 15π/32, or K = 1 (Glauert, the seed
// thesis' form), or none.
enum class SkewModel { pitt_peters, glauert, none };

// K of the skewed-wake correction a(r, ψ) = a_0 [1 + K (r/R) tan(χ/2) cos(ψ − ψ_w)]; 0 for none.
double skew_factor(SkewModel skew);
// Speed the Reynolds number of a polar lookup is based on (model.md §3): the undisturbed relative speed
// √(Vx² + Vy²) (CCBlade's default), or the induced W (AeroDyn's), found as a fixed point.
enum class ReynoldsBasis { undisturbed, induced };

struct BemOptions {
  bool tip_loss = true;
  bool hub_loss = true;
  HighInduction high_induction = HighInduction::buhl;
  double spera_ac = 0.2;  // a_c of the Spera correction (the seed thesis' value)
  bool wake_rotation = true;
  bool drag_in_induction = true;
  ReynoldsBasis reynolds = ReynoldsBasis::undisturbed;
  double phi_tolerance = 1e-12;  // rad, Brent's absolute tolerance on φ
  // Off-axis flow (model.md §6): blade positions averaged and the skewed-wake correction.
  int azimuths = 16;
  SkewModel skew = SkewModel::pitt_peters;
  double cavitation_safety_factor = 1.0;  // SF of model.md §5
};

}  // namespace hydrobem
