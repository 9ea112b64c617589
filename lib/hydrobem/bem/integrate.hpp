#pragma once
// Span integration shared by every solver (model.md §3): trapezoidal rule over
// [R_hub, elements…, R_tip] with zero load at R_hub and R_tip.
#include <cstddef>

#include "hydrobem/geometry/rotor.hpp"

namespace hydrobem {

// ∫ f dr along the blade, f given at the elements by value(i).
template <class F>
double span_integral(const Rotor& rotor, F&& value) {
  const auto& e = rotor.elements;
  if (e.empty()) return 0.0;
  double sum = 0.5 * value(0) * (e.front().r - rotor.hub_radius);
  for (std::size_t i = 0; i + 1 < e.size(); ++i) sum += 0.5 * (value(i) + value(i + 1)) * (e[i + 1].r - e[i].r);
  sum += 0.5 * value(e.size() - 1) * (rotor.tip_radius - e.back().r);
  return sum;
}

}  // namespace hydrobem
