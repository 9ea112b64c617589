#pragma once
// The transient check of an optimised design (model.md §7, §9): a step in the current and one in the rotor
// speed, from the steady wake, with the unsteady BEM; settling times and overshoots from its summary.
#include <vector>

#include "hydrobem/optimize/optimize.hpp"
#include "hydrobem/optimize/parametrization.hpp"

namespace hydrobem {

// Each step at 0.5 τ1 (Øye's τ1 at the design point), run to 8.5 τ1 with Δt = τ1/200 on 8 azimuths
// (axial uniform flow: every azimuth alike), with the study's model switches (model.md §7 item 10).
std::vector<TransientReport> check_transients(const Study& s, const DesignPoint& d, const TransientCheck& t);

}  // namespace hydrobem
