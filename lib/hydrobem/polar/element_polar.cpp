#include "hydrobem/polar/element_polar.hpp"

#include <stdexcept>

#include "hydrobem/polar/blend.hpp"
#include "hydrobem/polar/viterna.hpp"

namespace hydrobem {

ElementPolar ElementPolar::blend(const Polar& a, const Polar& b, double w) {
  for (const Polar* p : {&a, &b}) {
    if (p->tables.empty()) throw std::invalid_argument("ElementPolar: polar '" + p->name + "' has no table");
    for (const auto& t : p->tables)
      if (!covers_360(t)) throw std::invalid_argument("ElementPolar: polar '" + p->name + "' does not span ±180°");
  }
  // Both span ±180°, so the blend's tables share one α grid (the union) over the whole circle.
  const Polar m = hydrobem::blend(a, b, w);
  ElementPolar e;
  e.alpha_ = m.tables.front().alpha;
  for (const auto& t : m.tables) {
    e.re_.push_back(t.re);
    e.cl_.insert(e.cl_.end(), t.cl.begin(), t.cl.end());
    e.cd_.insert(e.cd_.end(), t.cd.begin(), t.cd.end());
    e.cm_.insert(e.cm_.end(), t.cm.begin(), t.cm.end());
    e.cp_min_.insert(e.cp_min_.end(), t.cp_min.begin(), t.cp_min.end());
  }
  return e;
}

}  // namespace hydrobem
