#include "hydrobem/optimize/transients.hpp"

#include <omp.h>

#include <cmath>

#include "hydrobem/bem/solve.hpp"
#include "hydrobem/unsteady/oye_filter.hpp"
#include "hydrobem/unsteady/run.hpp"

namespace hydrobem {

std::vector<TransientReport> check_transients(const Study& s, const DesignPoint& d, const TransientCheck& t) {
  SimulationCase base;
  base.rotor = d.rotor;
  base.env = s.env;
  base.options = s.model;
  base.azimuths = 8;
  base.initial_wake = InitialWake::steady;
  const double U = s.operating.speed, R = d.rotor.disc_radius(), omega = d.tsr * U / R;
  base.pitch = Schedule::constant(d.pitch);
  base.current_speed = Schedule::constant(U);
  base.rotor_speed = Schedule::constant(omega);
  // τ1 at the design's mean axial induction, from its steady solution's thrust: Ct = 4ā(1 − ā) (ā ≤ 0.4).
  const double ct = solve(d.rotor, s.env, OperatingPoint{U, omega, d.pitch}, base.options).ct;
  const double abar = 0.5 * (1.0 - std::sqrt(std::max(0.0, 1.0 - std::min(ct, 0.96))));
  const double tau1 = oye_tau1(d.rotor.tip_radius, abar, U);
  const double dt = tau1 / 200.0, t_step = 100 * dt, steps = 1700;
  base.time = {dt, steps * dt, 10};
  std::vector<TransientReport> out;
  const auto run = [&](const char* name, double step, bool current) {
    SimulationCase c = base;
    Schedule& sch = current ? c.current_speed : c.rotor_speed;
    const double v = current ? U : omega;
    sch = Schedule{{0.0, t_step}, {v, v * (1.0 + step)}, Interpolation::step};
    const SimulationSummary sum = simulate(c);
    TransientReport r;
    r.name = name;
    r.step = step;
    r.tau1 = tau1;
    if (!sum.events.empty()) r.event = sum.events.front();
    out.push_back(r);
  };
  // On one thread: these runs are short, and the unsteady model's per-step synchronisation costs more than
  // it saves on a busy machine (the results are the same for any thread count).
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  if (t.current_step) run("current_step", *t.current_step, true);
  if (t.rpm_step) run("rpm_step", *t.rpm_step, false);
  omp_set_num_threads(threads);
  return out;
}

}  // namespace hydrobem
