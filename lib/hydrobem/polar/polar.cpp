#include "hydrobem/polar/polar.hpp"

#include <cmath>
#include <sstream>

namespace hydrobem {

bool Polar::has_cp_min() const {
  if (tables.empty()) return false;
  for (const auto& t : tables)
    if (!t.has_cp_min()) return false;
  return true;
}

namespace {
std::string got(double v) {
  std::ostringstream s;
  s << "(got " << v << ")";
  return s.str();
}
bool same(const std::vector<double>& v, std::size_t i) { return v.empty() || v[i] == v[i - 1]; }

}  // namespace

bool duplicate_row(const PolarTable& t, std::size_t i) {
  return i > 0 && t.alpha[i] == t.alpha[i - 1] && same(t.cl, i) && same(t.cd, i) && same(t.cm, i) && same(t.cp_min, i);
}

void drop_duplicate_rows(Polar& polar) {
  for (auto& t : polar.tables) {
    PolarTable kept;
    kept.re = t.re;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (duplicate_row(t, i)) continue;
      kept.alpha.push_back(t.alpha[i]);
      kept.cl.push_back(t.cl[i]);
      kept.cd.push_back(t.cd[i]);
      if (t.has_cm()) kept.cm.push_back(t.cm[i]);
      if (t.has_cp_min()) kept.cp_min.push_back(t.cp_min[i]);
    }
    t = std::move(kept);
  }
}

std::vector<PolarFault> validate(const Polar& polar) {
  std::vector<PolarFault> faults;
  if (polar.tables.empty()) {
    faults.push_back({-1, -1, "tables", "at least one table is required"});
    return faults;
  }
  for (std::size_t ti = 0; ti < polar.tables.size(); ++ti) {
    const auto& t = polar.tables[ti];
    const int it = static_cast<int>(ti);
    if (!std::isfinite(t.re) || t.re < 0.0) faults.push_back({it, -1, "re", "must be a finite number >= 0 " + got(t.re)});
    if (ti > 0 && !(t.re > polar.tables[ti - 1].re))
      faults.push_back({it, -1, "re", "tables must have strictly increasing Reynolds numbers " + got(t.re)});
    if (t.alpha.size() < 2) {
      faults.push_back({it, -1, "alpha_deg", "a table needs at least 2 angles of attack"});
      continue;
    }
    const auto check_len = [&](const std::vector<double>& v, const char* name, bool optional) {
      if (optional && v.empty()) return true;
      if (v.size() != t.alpha.size()) {
        faults.push_back({it, -1, name, "has " + std::to_string(v.size()) + " values but alpha_deg has " +
                                            std::to_string(t.alpha.size())});
        return false;
      }
      return true;
    };
    // Every column checked, so that each mismatch is reported, not only the first.
    const bool cl = check_len(t.cl, "cl", false), cd = check_len(t.cd, "cd", false), cm = check_len(t.cm, "cm", true),
               cp_min = check_len(t.cp_min, "cp_min", true);
    if (!(cl && cd && cm && cp_min)) continue;
    for (std::size_t i = 0; i < t.alpha.size(); ++i) {
      const int row = static_cast<int>(i);
      if (!std::isfinite(t.alpha[i])) faults.push_back({it, row, "alpha_deg", "must be finite"});
      else if (i > 0 && !(t.alpha[i] > t.alpha[i - 1]) && !duplicate_row(t, i))
        faults.push_back({it, row, "alpha_deg", "must be strictly increasing (a repeated angle needs an identical row)"});
      if (!std::isfinite(t.cl[i])) faults.push_back({it, row, "cl", "must be finite"});
      if (!std::isfinite(t.cd[i])) faults.push_back({it, row, "cd", "must be finite"});
      else if (t.cd[i] < 0.0) faults.push_back({it, row, "cd", "must be >= 0 " + got(t.cd[i])});
      if (t.has_cm() && std::isinf(t.cm[i])) faults.push_back({it, row, "cm", "must be finite"});
      if (t.has_cp_min() && std::isinf(t.cp_min[i])) faults.push_back({it, row, "cp_min", "must be finite"});
    }
    if (t.alpha.front() < -M_PI - 1e-9 || t.alpha.back() > M_PI + 1e-9)
      faults.push_back({it, -1, "alpha_deg", "must lie within [-180, 180] degrees"});
  }
  return faults;
}

}  // namespace hydrobem
