#pragma once
// The rotor speed degree of freedom (model.md §7 item 8): I dΩ/dt = Q − Q_gen(Ω).
#include <vector>

#include "hydrobem/core/interp.hpp"

namespace hydrobem {

struct Generator {
  enum class Kind { k_opt, torque_table };
  Kind kind = Kind::k_opt;
  double k_opt = 0.0;          // N m s² (Q_gen = k_opt Ω²)
  std::vector<double> omega;   // rad/s, increasing (torque table)
  std::vector<double> torque;  // N m, clamped beyond the table

  double torque_at(double w) const { return kind == Kind::k_opt ? k_opt * w * w : interp_linear(omega, torque, w); }
};

struct RotorDof {
  double initial_omega = 0.0;  // rad/s
  double inertia = 0.0;        // kg m² about the shaft (> 0)
  Generator generator;
};

}  // namespace hydrobem
