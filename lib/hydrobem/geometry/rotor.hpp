#pragma once
// The rotor as the solvers see it: analysis elements with their own pre-blended polars.
#include <vector>

#include "hydrobem/geometry/blade.hpp"
#include "hydrobem/polar/element_polar.hpp"
#include "hydrobem/polar/viterna.hpp"

namespace hydrobem {

struct Element {
  double r = 0.0;      // m along the blade
  double chord = 0.0;  // m
  double twist = 0.0;  // rad
  ElementPolar polar;
};

struct Rotor {
  int blades = 3;
  double tip_radius = 0.0;  // m along the blade
  double hub_radius = 0.0;  // m along the blade
  double precone = 0.0;     // rad
  std::vector<Element> elements;  // increasing r, within [hub_radius, tip_radius]

  // Swept-disc radius (m) used for the coefficients: the tip's distance from the axis.
  double disc_radius() const;
};

// Builds the elements of a valid blade (validate() first). The blade's rotational correction is applied
// first, per element (tables without a zero-lift crossing, such as cylinders, are left as they are);
// then tables that do not reach ±180° are extended with Viterna, CDmax from the aspect ratio
// R/c(0.75R) unless `viterna` says otherwise.
Rotor make_rotor(const Blade& blade, const ViternaOptions* viterna = nullptr);

// The extension options make_rotor uses by default: AR = R / c(0.75 R) (model.md §2).
ViternaOptions default_extension(const Blade& blade);

// Element radii of a spec: the centres of `count` annuli between hub h and tip R, uniform in r or
// cosine-spaced (finer at both ends).
std::vector<double> element_radii(double h, double R, const ElementSpec& spec);

// Chord at radius r by linear interpolation of the stations (clamped at the ends).
double chord_at(const Blade& blade, double r);

}  // namespace hydrobem
