#include "hydrobem/polar/element_polar.hpp"

#include <algorithm>
#include <stdexcept>

#include "hydrobem/polar/viterna.hpp"

namespace hydrobem {

namespace {

std::vector<double> sorted_union(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// One polar's value of a column at (alpha, re), interpolating between its own Re tables.
double polar_value(const Polar& p, std::vector<double> PolarTable::*column, double alpha, double re) {
  const auto& ts = p.tables;
  const auto at = [&](const PolarTable& t) { return interp_linear(t.alpha, t.*column, alpha); };
  if (ts.size() == 1 || re <= ts.front().re) return at(ts.front());
  if (re >= ts.back().re) return at(ts.back());
  std::size_t j = 1;
  while (ts[j].re < re) ++j;
  const double w = (re - ts[j - 1].re) / (ts[j].re - ts[j - 1].re);
  return (1.0 - w) * at(ts[j - 1]) + w * at(ts[j]);
}

}  // namespace

ElementPolar ElementPolar::blend(const Polar& a, const Polar& b, double w) {
  for (const Polar* p : {&a, &b}) {
    if (p->tables.empty()) throw std::invalid_argument("ElementPolar: polar '" + p->name + "' has no table");
    for (const auto& t : p->tables)
      if (!covers_360(t)) throw std::invalid_argument("ElementPolar: polar '" + p->name + "' does not span ±180°");
  }
  ElementPolar e;
  std::vector<double> alphas, res;
  for (const Polar* p : {&a, &b})
    for (const auto& t : p->tables) {
      alphas.insert(alphas.end(), t.alpha.begin(), t.alpha.end());
      res.push_back(t.re);
    }
  e.alpha_ = sorted_union(std::move(alphas));
  // A single-table polar is Re-independent: it contributes no Re breakpoint of its own.
  if (a.tables.size() == 1 && b.tables.size() == 1) res = {a.tables.front().re};
  else {
    res.clear();
    for (const Polar* p : {&a, &b})
      if (p->tables.size() > 1)
        for (const auto& t : p->tables) res.push_back(t.re);
    res = sorted_union(std::move(res));
  }
  e.re_ = res;

  const bool with_cm = std::all_of(a.tables.begin(), a.tables.end(), [](auto& t) { return t.has_cm(); }) &&
                       std::all_of(b.tables.begin(), b.tables.end(), [](auto& t) { return t.has_cm(); });
  const bool with_cp = a.has_cp_min() && b.has_cp_min();
  const std::size_t n = e.alpha_.size() * e.re_.size();
  e.cl_.resize(n);
  e.cd_.resize(n);
  if (with_cm) e.cm_.resize(n);
  if (with_cp) e.cp_min_.resize(n);
  for (std::size_t ir = 0; ir < e.re_.size(); ++ir)
    for (std::size_t ia = 0; ia < e.alpha_.size(); ++ia) {
      const std::size_t k = ir * e.alpha_.size() + ia;
      const double al = e.alpha_[ia], re = e.re_[ir];
      const auto mix = [&](std::vector<double> PolarTable::*col) {
        const double va = polar_value(a, col, al, re);
        return w == 0.0 ? va : (1.0 - w) * va + w * polar_value(b, col, al, re);
      };
      e.cl_[k] = mix(&PolarTable::cl);
      e.cd_[k] = mix(&PolarTable::cd);
      if (with_cm) e.cm_[k] = mix(&PolarTable::cm);
      if (with_cp) e.cp_min_[k] = mix(&PolarTable::cp_min);
    }
  return e;
}

}  // namespace hydrobem
