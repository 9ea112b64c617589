#pragma once
// The rotor speed degree of freedom (model.md §7 item 8): I dΩ/dt = Q − Q_gen(Ω).
#include <cmath>
#include <vector>

#include "hydrobem/core/brent.hpp"
#include "hydrobem/core/interp.hpp"

namespace hydrobem {

struct Generator {
  enum class Kind { k_opt, torque_table };
  Kind kind = Kind::k_opt;
  double k_opt = 0.0;          // N m s² (Q_gen = k_opt Ω²)
  std::vector<double> omega;   // rad/s, increasing (torque table)
  std::vector<double> torque;  // N m, clamped beyond the table

  double torque_at(double w) const { return kind == Kind::k_opt ? k_opt * w * w : interp_linear(omega, torque, w); }
  // dQ_gen/dΩ (the table's segment slope; 0 where it is held beyond its ends).
  double slope_at(double w) const {
    if (kind == Kind::k_opt) return 2.0 * k_opt * w;
    if (omega.size() < 2 || w <= omega.front() || w >= omega.back()) return 0.0;
    const Segment s = locate(omega, w);
    return (torque[s.i + 1] - torque[s.i]) / (omega[s.i + 1] - omega[s.i]);
  }
};

struct RotorDof {
  double initial_omega = 0.0;  // rad/s
  double inertia = 0.0;        // kg m² about the shaft (> 0)
  Generator generator;
};

// A free rotor's steady speed (model.md §7 item 8): the first Ω, counted up from standstill in steps of
// λ 0.25 up to λ 20, at which the net torque f(Ω) = Q(Ω) − Q_gen(Ω) falls through zero, refined by Brent's method
// to rel_tol·Ω; NaN when there is none. per_tsr: Ω per unit λ (U/R).
template <class NetTorque>
double first_torque_balance(NetTorque&& f, double per_tsr, double rel_tol) {
  double lo = 0.25 * per_tsr, flo = f(lo);
  for (double tsr = 0.5; tsr <= 20.0; tsr += 0.25) {
    const double hi = tsr * per_tsr, fhi = f(hi);
    if (flo > 0.0 && fhi <= 0.0) return brent(f, lo, hi, flo, fhi, rel_tol * hi).x;
    lo = hi, flo = fhi;
  }
  return std::nan("");
}

}  // namespace hydrobem
