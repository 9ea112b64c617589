#include "hydrobem/moored/water.hpp"

#include "hydrobem/inflow/current.hpp"
#include "hydrobem/unsteady/wave_sampling.hpp"

namespace hydrobem {

WaterField make_water_field(const SimulationCase& c) {
  WaterField w;
  w.sim = &c;
  w.waves = case_wave_field(c);
  w.hub_depth = c.env.site.hub_depth.value_or(0.0);
  return w;
}

WaterAt water_at(const WaterField& w, const Eigen::Vector3d& x, double t) {
  const SimulationCase& c = *w.sim;
  WaterAt out;
  out.u.x() = c.current_speed.at(t) * speed_ratio(c.env.profile, c.env.site, x.z() + w.hub_depth);
  if (!w.waves.components.empty()) {
    const WaveFlow f = wave_flow(w.waves, x.x(), x.y(), x.z(), t);
    out.u += Eigen::Vector3d(f.u[0], f.u[1], f.u[2]);
    out.a = Eigen::Vector3d(f.a[0], f.a[1], f.a[2]);
  }
  return out;
}

}  // namespace hydrobem
