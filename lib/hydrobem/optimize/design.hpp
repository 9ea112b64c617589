#pragma once
// The classical optimum rotor from momentum theory (model.md §9, issue 8 `hydrobem design`): chord and
// twist of a blade of B blades at design TSR λ, each section at its design angle of attack.
#include <cstddef>
#include <optional>
#include <vector>

#include "hydrobem/geometry/blade.hpp"

namespace hydrobem {

enum class DesignMethod {
  betz,     // Betz's optimum without wake rotation: a = 1/3 everywhere
  schmitz,  // Glauert/Schmitz's optimum with wake rotation: φ = (2/3) atan(1/λ_r)
};

struct DesignSettings {
  double tsr = 7.0;
  int blades = 3;
  double tip_radius = 1.0, hub_radius = 0.1;  // m
  // Airfoils along the span: polars placed at r/R (increasing, in [0, 1]), blended linearly in r/R
  // between neighbours as blade files blend their stations' airfoils (flat beyond the first and last).
  std::vector<double> airfoil_r_over_R;
  std::vector<Polar> airfoils;
  DesignMethod method = DesignMethod::schmitz;
  std::optional<double> alpha_design;  // rad; empty: each station's best cl/cd angle
  int stations = 20;                   // stations written to the blade, cosine-spaced, hub and tip included
  // Written to the blade (applied per element by the analysis, model.md §2); the design angles are the 2-D
  // polars'.
  RotationalCorrection rotational_correction = RotationalCorrection::none;
  double rotational_tsr = 7.0;
};

// Every problem of the settings, each naming its field: "tsr", "blades", "tip_radius", "hub_radius",
// "stations", "alpha_design", "airfoils" or "airfoils/<i>" (the design command maps them to its options).
std::vector<Problem> validate(const DesignSettings& s);

// The optimum blade: stations with chord and twist (pitch 0) and "elements": "stations" (a valid
// DesignSettings: validate() first). Its airfoils are the given ones, then one blended polar per station
// that lies between two of them (polar/blend.hpp), named "<a>_<b>_w<weight>" with a `source` saying so:
// each station is designed and analysed with the polar it has.
Blade design_blade(const DesignSettings& s);

// The pieces of design_blade, for tests and the optimiser's start.
// Station radii r_i = h + (R − h)(1 − cos(π i/(n − 1)))/2, i = 0 … n − 1: finer at both ends.
std::vector<double> design_radii(const DesignSettings& s);
// The airfoils a station at r/R blends: (1 − w)·airfoils[lo] + w·airfoils[lo + 1], w = 0 when it takes one.
struct AirfoilMix {
  std::size_t lo = 0;
  double w = 0.0;
};
AirfoilMix design_airfoil(const DesignSettings& s, double r_over_R);
struct DesignSection {
  double phi = 0.0, chord = 0.0;  // inflow angle (rad) and chord (m) of the optimum annulus
};
// The optimum annulus at radius r (m), local speed ratio λ_r = λ r/R and design lift cl, without tip or
// hub loss (F = 1: the design formulas are the annulus optimum; the analysis adds the losses).
DesignSection optimum_section(DesignMethod method, int blades, double r, double lambda_r, double cl);

}  // namespace hydrobem
