#include "hydrobem/optimize/design.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/interp.hpp"
#include "hydrobem/polar/blend.hpp"
#include "hydrobem/polar/polar_info.hpp"

namespace hydrobem {

namespace {

struct SectionDesign {
  double alpha = 0.0, cl = 0.0;  // design angle of attack (rad) and its lift coefficient
};

// The design point of a polar: its first (lowest-Re) table at alpha_design, or at its best cl/cd angle.
SectionDesign section_design(const Polar& p, const std::optional<double>& alpha_design) {
  const PolarTable& t = p.tables.front();
  const double a = alpha_design ? *alpha_design : summarize(t).alpha_ld_max;
  return {a, interp_linear(t.alpha, t.cl, a)};
}

}  // namespace

AirfoilMix design_airfoil(const DesignSettings& s, double r_over_R) {
  const auto& x = s.airfoil_r_over_R;
  if (r_over_R <= x.front()) return {0, 0.0};
  if (r_over_R >= x.back()) return {x.size() - 1, 0.0};
  std::size_t i = 0;
  while (x[i + 1] <= r_over_R) ++i;  // x[i] <= r/R < x[i + 1]
  return {i, (r_over_R - x[i]) / (x[i + 1] - x[i])};
}

namespace {

// Each station's polar: an index into `airfoils`, which gains one blend per station between two airfoils.
std::vector<std::size_t> station_polars(const DesignSettings& s, std::vector<Polar>& airfoils) {
  airfoils = s.airfoils;
  std::vector<std::size_t> out;
  for (double r : design_radii(s)) {
    const AirfoilMix m = design_airfoil(s, r / s.tip_radius);
    if (m.w == 0.0) {
      out.push_back(m.lo);
      continue;
    }
    Polar p = blend(s.airfoils[m.lo], s.airfoils[m.lo + 1], m.w);
    char weight[16];
    std::snprintf(weight, sizeof weight, "%.4f", m.w);
    p.name = s.airfoils[m.lo].name + "_" + s.airfoils[m.lo + 1].name + "_w" + weight;
    p.source = "hydrobem design: (1 - w) " + s.airfoils[m.lo].name + " + w " + s.airfoils[m.lo + 1].name + ", w = " +
               message_number(m.w) + " (linear in r/R between " + message_number(s.airfoil_r_over_R[m.lo]) + " and " +
               message_number(s.airfoil_r_over_R[m.lo + 1]) + ")";
    const std::string base = p.name;
    for (int k = 2; std::any_of(airfoils.begin(), airfoils.end(), [&](const Polar& q) { return q.name == p.name; }); ++k)
      p.name = base + "_" + std::to_string(k);
    out.push_back(airfoils.size());
    airfoils.push_back(std::move(p));
  }
  return out;
}

}  // namespace

std::vector<double> design_radii(const DesignSettings& s) {
  const int n = s.stations;
  const double h = s.hub_radius, R = s.tip_radius;
  std::vector<double> r(n);
  for (int i = 0; i < n; ++i) r[i] = h + (R - h) * 0.5 * (1.0 - std::cos(pi * i / (n - 1)));
  r.front() = h, r.back() = R;  // exactly, whatever the rounding of cos
  return r;
}

DesignSection optimum_section(DesignMethod method, int blades, double r, double lambda_r, double cl) {
  DesignSection d;
  if (method == DesignMethod::schmitz) {
    // Glauert's optimum with wake rotation in Schmitz's closed form. With this chord, §3 without losses
    // or drag gives a = cosφ/(1 + 2cosφ), a' = (1 − cosφ)/(2cosφ − 1) — Glauert's a' = (1 − 3a)/(4a − 1) —
    // and its residual vanishes at this φ: the analysed rotor runs exactly at the design point.
    d.phi = (2.0 / 3.0) * std::atan(1.0 / lambda_r);
    d.chord = 8.0 * pi * r * (1.0 - std::cos(d.phi)) / (blades * cl);
  } else {
    // Betz: a = 1/3, a' = 0, so tanφ = (1 − a)/λ_r = 2/(3λ_r). §3's a = k/(1 + k) = 1/3 needs k = 1/2 with
    // k = σ' cl cosφ/(4 sin²φ) (drag-free, F = 1), σ' = Bc/(2πr): c = 4πr sin²φ/(B cl cosφ) = 8πr sinφ/(3B cl λ_r).
    d.phi = std::atan(2.0 / (3.0 * lambda_r));
    d.chord = 8.0 * pi * r * std::sin(d.phi) / (3.0 * blades * cl * lambda_r);
  }
  return d;
}

std::vector<Problem> validate(const DesignSettings& s) {
  std::vector<Problem> p;
  const auto bad = [&](std::string where, std::string rule, double got) {
    p.push_back({std::move(where), rule + " (got " + message_number(got) + ")"});
  };
  // The same physical ranges as blade files (geometry/blade.cpp): up to 500 m, up to 100 blades.
  if (!(s.tsr > 0.0 && s.tsr <= 100.0)) bad("tsr", "must lie within (0, 100]", s.tsr);
  if (s.blades < 1 || s.blades > 100) bad("blades", "must lie within [1, 100]", s.blades);
  const bool tip_ok = s.tip_radius > 0.0 && s.tip_radius <= 500.0;
  if (!tip_ok) bad("tip_radius", "must lie within (0, 500] m", s.tip_radius);
  // A station sits at the hub, and stations need r > 0.
  if (!(s.hub_radius > 0.0)) bad("hub_radius", "must be > 0 (the first station sits at the hub)", s.hub_radius);
  else if (tip_ok && !(s.hub_radius < s.tip_radius))
    bad("hub_radius", "must be < the tip radius " + message_number(s.tip_radius) + " m", s.hub_radius);
  if (s.stations < 3 || s.stations > 1000) bad("stations", "must lie within [3, 1000]", s.stations);
  if (s.alpha_design && !(std::fabs(*s.alpha_design) < 0.5 * pi))
    bad("alpha_design", "must lie within (-90, 90) deg", *s.alpha_design / deg);

  if (s.airfoils.empty()) p.push_back({"airfoils", "at least one airfoil is required"});
  if (s.airfoil_r_over_R.size() != s.airfoils.size())
    p.push_back({"airfoils", "needs one r/R per airfoil (" + std::to_string(s.airfoil_r_over_R.size()) + " positions, " +
                                 std::to_string(s.airfoils.size()) + " polars)"});
  for (std::size_t i = 0; i < s.airfoil_r_over_R.size(); ++i) {
    const double x = s.airfoil_r_over_R[i];
    const std::string at = "airfoils/" + std::to_string(i);
    if (!(x >= 0.0 && x <= 1.0)) bad(at, "r/R must lie within [0, 1]", x);
    else if (i > 0 && !(x > s.airfoil_r_over_R[i - 1])) bad(at, "r/R must be strictly increasing", x);
  }
  for (std::size_t i = 0; i < s.airfoils.size(); ++i)
    if (s.airfoils[i].tables.empty()) p.push_back({"airfoils/" + std::to_string(i), "polar '" + s.airfoils[i].name + "' has no table"});
  if (!p.empty()) return p;

  // Each station's polar (an airfoil or a blend of two) must give lift at its design angle, inside its data.
  std::vector<Polar> polars;
  std::vector<std::size_t> at_station;
  try {
    at_station = station_polars(s, polars);
  } catch (const std::invalid_argument& e) {
    p.push_back({"airfoils", std::string("cannot blend neighbouring airfoils: ") + e.what()});
    return p;
  }
  std::vector<char> checked(polars.size(), 0);
  const auto radii = design_radii(s);
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const std::size_t i = at_station[k];
    if (checked[i]) continue;
    checked[i] = 1;
    const std::string at = "airfoils/" + std::to_string(design_airfoil(s, radii[k] / s.tip_radius).lo);
    const PolarTable& t = polars[i].tables.front();
    const SectionDesign d = section_design(polars[i], s.alpha_design);
    if (s.alpha_design && !(d.alpha >= t.alpha.front() && d.alpha <= t.alpha.back()))
      bad(at, "polar '" + polars[i].name + "': the design angle lies outside its first table's range [" +
                  message_number(t.alpha.front() / deg) + ", " + message_number(t.alpha.back() / deg) + "] deg",
          d.alpha / deg);
    else if (!(d.cl > 0.0))
      bad(at, "polar '" + polars[i].name + "': cl at the design angle " + message_number(d.alpha / deg) +
                  " deg must be > 0 (the optimum chord is 1/cl)", d.cl);
  }
  if (!p.empty()) return p;

  // The chord must fit the rotor (the blade file's rule); report the widest station only.
  const Blade b = design_blade(s);
  const Station* widest = &b.stations.front();
  for (const auto& st : b.stations)
    if (st.chord > widest->chord) widest = &st;
  if (!(widest->chord <= s.tip_radius))
    bad("tsr", "the optimum chord at r = " + message_number(widest->r) + " m exceeds the tip radius " +
                   message_number(s.tip_radius) + " m (raise the TSR, the blade count or the design cl)", widest->chord);
  return p;
}

Blade design_blade(const DesignSettings& s) {
  Blade b;
  b.blades = s.blades;
  b.tip_radius = s.tip_radius;
  b.hub_radius = s.hub_radius;
  b.elements = Elements::stations();
  b.rotational_correction = s.rotational_correction;
  b.rotational_tsr = s.rotational_tsr;
  const auto at_station = station_polars(s, b.airfoils);
  const auto radii = design_radii(s);
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const double r = radii[k];
    const SectionDesign d = section_design(b.airfoils[at_station[k]], s.alpha_design);
    const DesignSection o = optimum_section(s.method, s.blades, r, s.tsr * r / s.tip_radius, d.cl);
    b.stations.push_back({r, o.chord, o.phi - d.alpha, at_station[k]});  // θ = φ − α_d at pitch 0 (§3)
  }
  return b;
}

}  // namespace hydrobem
