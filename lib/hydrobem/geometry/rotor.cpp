#include "hydrobem/geometry/rotor.hpp"

#include <cmath>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/interp.hpp"

namespace hydrobem {

double Rotor::disc_radius() const { return tip_radius * std::cos(precone); }

namespace {

std::vector<double> column(const Blade& b, double Station::*field) {
  std::vector<double> v;
  v.reserve(b.stations.size());
  for (const auto& s : b.stations) v.push_back(s.*field);
  return v;
}

}  // namespace

std::vector<double> element_radii(double h, double R, const ElementSpec& spec) {
  std::vector<double> r(spec.count);
  for (int i = 0; i < spec.count; ++i) {
    const double u = (i + 0.5) / spec.count;  // annulus centre in [0, 1]
    const double s = spec.spacing == Spacing::uniform ? u : 0.5 * (1.0 - std::cos(pi * u));
    r[i] = h + (R - h) * s;
  }
  return r;
}

double chord_at(const Blade& b, double r) {
  return interp_linear(column(b, &Station::r), column(b, &Station::chord), r);
}

ViternaOptions default_extension(const Blade& b) {
  ViternaOptions vo;
  vo.aspect_ratio = b.tip_radius / chord_at(b, 0.75 * b.tip_radius);
  return vo;
}

Rotor make_rotor(const Blade& b, const ViternaOptions* viterna) {
  Rotor rotor;
  rotor.blades = b.blades;
  rotor.tip_radius = b.tip_radius;
  rotor.hub_radius = b.hub_radius;
  rotor.precone = b.precone;

  // 360° extension where a table stops short (model.md §2); AR = R / c(0.75 R) by default.
  const ViternaOptions vo = viterna ? *viterna : default_extension(b);
  const auto extended = [&](Polar p) {
    for (auto& t : p.tables)
      if (!covers_360(t)) t = extend_360(t, vo);
    return p;
  };
  // Without a rotational correction every element of an airfoil shares one extended polar.
  std::vector<Polar> polars;
  for (const auto& p : b.airfoils) polars.push_back(extended(p));
  const bool rotational = b.rotational_correction != RotationalCorrection::none;
  const auto polar_at = [&](std::size_t airfoil, double r, double chord) {
    if (!rotational) return polars[airfoil];
    Polar p = b.airfoils[airfoil];
    for (auto& t : p.tables)
      if (linear_lift(t)) t = correct_3d(t, b.rotational_correction, r / b.tip_radius, chord / r, b.rotational_tsr);
    return extended(std::move(p));
  };

  if (!b.elements.interpolated()) {
    for (const auto& s : b.stations)
      rotor.elements.push_back({s.r, s.chord, s.twist, ElementPolar::from(polar_at(s.airfoil, s.r, s.chord))});
    return rotor;
  }
  const auto rs = column(b, &Station::r), cs = column(b, &Station::chord), ts = column(b, &Station::twist);
  for (double r : element_radii(b.hub_radius, b.tip_radius, b.elements.spec)) {
    const Segment seg = locate(rs, r);
    const auto& s0 = b.stations[seg.i];
    const auto& s1 = b.stations[seg.i + 1];
    const double w = (s0.airfoil == s1.airfoil) ? 0.0 : seg.t;
    const double chord = lerp_at(cs, seg);
    rotor.elements.push_back({r, chord, lerp_at(ts, seg),
                              ElementPolar::blend(polar_at(s0.airfoil, r, chord), polar_at(s1.airfoil, r, chord), w)});
  }
  return rotor;
}

}  // namespace hydrobem
