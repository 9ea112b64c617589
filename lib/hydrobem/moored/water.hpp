#pragma once
// The water at the body's members and the lines' nodes, each at its own position (model.md §8, §10): the
// case's current (its speed schedule along earth x, its profile about the reference hub depth) and waves.
#include <Eigen/Core>

#include "hydrobem/inflow/waves.hpp"
#include "hydrobem/unsteady/case.hpp"

namespace hydrobem {

struct WaterField {
  const SimulationCase* sim = nullptr;
  WaveField waves;  // no components without waves
  double hub_depth = 0.0;
};
WaterField make_water_field(const SimulationCase& c);

struct WaterAt {
  Eigen::Vector3d u = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero();  // earth (m/s, m/s²)
};
WaterAt water_at(const WaterField& w, const Eigen::Vector3d& x, double t);

}  // namespace hydrobem
