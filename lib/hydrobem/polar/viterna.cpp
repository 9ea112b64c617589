#include "hydrobem/polar/viterna.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/interp.hpp"

namespace hydrobem {

bool covers_360(const PolarTable& t) {
  return !t.alpha.empty() && t.alpha.front() <= -pi + 1e-9 && t.alpha.back() >= pi - 1e-9;
}

namespace {

struct ViternaFit {
  double cd_max, A, B;
  // Flat-plate form on (0, π/2], model.md §2.
  double cl(double a) const {
    a = std::max(a, 1e-4);
    return 0.5 * cd_max * std::sin(2.0 * a) + A * std::cos(a) * std::cos(a) / std::sin(a);
  }
  double cd(double a) const { return cd_max * std::sin(a) * std::sin(a) + B * std::cos(a); }
};

// n+1 evenly spaced points from a to b, the first left out (it is already in the output).
void append_span(std::vector<double>& out, double a, double b, double max_step) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a) / max_step - 1e-9)));
  for (int i = 1; i <= n; ++i) out.push_back(a + (b - a) * i / n);
}

}  // namespace

namespace {

// Index of the matching point α_s: the user's choice, or the cl_max point of the data (model.md §2).
std::size_t matching_index(const PolarTable& t, const ViternaOptions& o) {
  std::size_t is = 0;
  if (o.alpha_stall) {
    is = locate(t.alpha, *o.alpha_stall).i;
    if (*o.alpha_stall >= t.alpha.back()) is = t.size() - 1;
    else if (t.alpha[is + 1] - *o.alpha_stall < *o.alpha_stall - t.alpha[is]) ++is;
  } else {
    is = static_cast<std::size_t>(std::max_element(t.cl.begin(), t.cl.end()) - t.cl.begin());
  }
  return is;
}

}  // namespace

std::optional<std::string> extension_problem(const PolarTable& t, const ViternaOptions& o) {
  if (covers_360(t)) return std::nullopt;
  if (t.size() < 2) return "a table needs at least 2 points";
  const double as = t.alpha[matching_index(t, o)];
  if (!(as > 0.0 && as < 0.5 * pi))
    return "the matching angle (the cl_max point unless chosen) must lie within (0, 90) degrees (got " +
           std::to_string(as * 180.0 / pi) + ")";
  if (t.alpha.front() >= as) return "the data must start below the matching angle";
  if (t.alpha.front() <= -0.5 * pi) return "the data must start above -90 degrees";
  return std::nullopt;
}

PolarTable extend_360(const PolarTable& t, const ViternaOptions& o) {
  if (covers_360(t)) return t;
  if (const auto why = extension_problem(t, o)) throw std::invalid_argument("extend_360: " + *why);
  const std::size_t is = matching_index(t, o);
  const double as = t.alpha[is], cls = t.cl[is], cds = t.cd[is];
  const double alow = t.alpha.front();

  double cd_max = o.cd_max.value_or(1.11 + 0.018 * o.aspect_ratio);
  cd_max = std::max(cd_max, *std::max_element(t.cd.begin(), t.cd.end()));
  const double sa = std::sin(as), ca = std::cos(as);
  const ViternaFit fit{cd_max, (cls - cd_max * sa * ca) * sa / (ca * ca), (cds - cd_max * sa * sa) / ca};
  constexpr double k_mirror = 0.7;  // AirfoilPrep's factor for the reversed-flow side
  const double nan = std::numeric_limits<double>::quiet_NaN();

  // Negative side: mirror the positive fit about −α_s (AirfoilPrep) when the data stops above −α_s,
  // otherwise match the data's own lowest point so that the junction stays continuous.
  const bool mirror = alow > -as;
  const double an = mirror ? as : -alow;
  const ViternaFit fit_n =
      mirror ? fit
             : ViternaFit{cd_max, (-t.cl.front() - cd_max * std::sin(an) * std::cos(an)) * std::sin(an) /
                                      (std::cos(an) * std::cos(an)),
                          (t.cd.front() - cd_max * std::sin(an) * std::sin(an)) / std::cos(an)};
  const double f5 = mirror ? k_mirror : 1.0;
  const double cl_neg = -k_mirror * cls;  // mirrored lift at −α_s

  // Angles of the extended table, from −π to π.
  std::vector<double> alpha{-pi};
  append_span(alpha, -pi, -pi + an, o.max_step);
  append_span(alpha, -pi + an, -0.5 * pi, o.max_step);
  append_span(alpha, -0.5 * pi, -an, o.max_step);
  if (mirror) append_span(alpha, -as, alow, o.max_step);
  alpha.pop_back();  // alow comes with the data
  const std::size_t n_before = alpha.size();
  alpha.insert(alpha.end(), t.alpha.begin(), t.alpha.begin() + static_cast<long>(is) + 1);
  append_span(alpha, as, 0.5 * pi, o.max_step);
  append_span(alpha, 0.5 * pi, pi - as, o.max_step);
  append_span(alpha, pi - as, pi, o.max_step);

  PolarTable out;
  out.re = t.re;
  out.alpha = alpha;
  out.cl.resize(alpha.size());
  out.cd.resize(alpha.size());
  if (t.has_cm()) out.cm.assign(alpha.size(), nan);
  if (t.has_cp_min()) out.cp_min.assign(alpha.size(), nan);

  for (std::size_t i = 0; i < alpha.size(); ++i) {
    const double a = alpha[i];
    double cl, cd;
    if (i >= n_before && i <= n_before + is) {  // the kept data
      const std::size_t j = i - n_before;
      out.cl[i] = t.cl[j];
      out.cd[i] = std::max(t.cd[j], o.cd_min);
      if (t.has_cm()) out.cm[i] = t.cm[j];
      if (t.has_cp_min()) out.cp_min[i] = t.cp_min[j];
      continue;
    }
    if (a > as && a <= 0.5 * pi) {  // stalled, flat-plate form
      cl = fit.cl(a);
      cd = fit.cd(a);
    } else if (a > 0.5 * pi && a <= pi - as) {  // reversed flow
      cl = -k_mirror * fit.cl(pi - a);
      cd = fit.cd(pi - a);
    } else if (a > pi - as) {  // linear to 0 at 180°
      cl = (a - pi) / as * cls * k_mirror;
      cd = fit.cd(pi - a);
    } else if (a < -pi + an) {  // linear from 0 at −180°
      cl = (a + pi) / an * k_mirror * fit_n.cl(an);
      cd = fit_n.cd(a + pi);
    } else if (a < -0.5 * pi) {
      cl = k_mirror * fit_n.cl(a + pi);
      cd = fit_n.cd(a + pi);
    } else if (a <= -an) {
      cl = -f5 * fit_n.cl(-a);
      cd = fit_n.cd(-a);
    } else {  // between −α_s and the first data point: linear blend
      const double w = (a + as) / (alow + as);
      cl = cl_neg + w * (t.cl.front() - cl_neg);
      cd = cds + w * (t.cd.front() - cds);
    }
    out.cl[i] = cl;
    out.cd[i] = std::max(cd, o.cd_min);
  }
  return out;
}

}  // namespace hydrobem
