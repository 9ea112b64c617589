#pragma once
// Two airfoils' polars mixed as (1 − w)·a + w·b (model.md §2: polars blended in r between stations).
#include "hydrobem/polar/polar.hpp"

namespace hydrobem {

// One table per Reynolds number (the union of both polars' Re values; a single-table polar is
// Re-independent and adds none), every table on the union of both polars' α grids restricted to the α
// range both cover (within 1e-9 rad), so nothing is extrapolated. cm and cp_min are kept where every table of both has
// them. Values between a polar's own Re tables are linear in Re, clamped outside them.
// std::invalid_argument when a polar has no table or the α ranges do not overlap.
Polar blend(const Polar& a, const Polar& b, double w);

}  // namespace hydrobem
