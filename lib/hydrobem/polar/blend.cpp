#include "hydrobem/polar/blend.hpp"

#include <algorithm>
#include <stdexcept>

#include "hydrobem/core/interp.hpp"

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

Polar blend(const Polar& a, const Polar& b, double w) {
  double lo = -1e300, hi = 1e300;
  std::vector<double> alphas, res;
  for (const Polar* p : {&a, &b}) {
    if (p->tables.empty()) throw std::invalid_argument("polar '" + p->name + "' has no table");
    for (const auto& t : p->tables) {
      lo = std::max(lo, t.alpha.front());
      hi = std::min(hi, t.alpha.back());
      alphas.insert(alphas.end(), t.alpha.begin(), t.alpha.end());
      if (p->tables.size() > 1) res.push_back(t.re);
    }
  }
  if (!(lo < hi))
    throw std::invalid_argument("polars '" + a.name + "' and '" + b.name + "' share no angle-of-attack range");
  // 1e-9 rad of slack: tables that both end at ±180° as rounded from degrees keep every point.
  alphas = sorted_union(std::move(alphas));
  alphas.erase(std::remove_if(alphas.begin(), alphas.end(), [&](double x) { return x < lo - 1e-9 || x > hi + 1e-9; }), alphas.end());
  res = res.empty() ? std::vector<double>{a.tables.front().re} : sorted_union(std::move(res));

  const auto all_cm = [](const Polar& p) {
    return std::all_of(p.tables.begin(), p.tables.end(), [](const PolarTable& t) { return t.has_cm(); });
  };
  const bool with_cm = all_cm(a) && all_cm(b), with_cp = a.has_cp_min() && b.has_cp_min();
  Polar out;
  out.name = a.name == b.name || w == 0.0 ? a.name : w == 1.0 ? b.name : a.name + "+" + b.name;
  for (double re : res) {
    PolarTable t;
    t.re = re;
    t.alpha = alphas;
    const auto mix = [&](std::vector<double> PolarTable::*col, std::vector<double>& into) {
      into.reserve(alphas.size());
      for (double al : alphas) {
        const double va = polar_value(a, col, al, re);
        into.push_back(w == 0.0 ? va : (1.0 - w) * va + w * polar_value(b, col, al, re));
      }
    };
    mix(&PolarTable::cl, t.cl);
    mix(&PolarTable::cd, t.cd);
    if (with_cm) mix(&PolarTable::cm, t.cm);
    if (with_cp) mix(&PolarTable::cp_min, t.cp_min);
    out.tables.push_back(std::move(t));
  }
  return out;
}

}  // namespace hydrobem
