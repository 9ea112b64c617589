#pragma once
// Model switches of the steady BEM (model.md §3). One residual serves every combination.

namespace hydrobem {

enum class HighInduction { buhl, spera, none };

struct BemOptions {
  bool tip_loss = true;
  bool hub_loss = true;
  HighInduction high_induction = HighInduction::buhl;
  double spera_ac = 0.2;  // a_c of the Spera correction (the seed thesis' value)
  bool wake_rotation = true;
  bool drag_in_induction = true;
  double phi_tolerance = 1e-12;  // rad, Brent's absolute tolerance on φ
};

}  // namespace hydrobem
