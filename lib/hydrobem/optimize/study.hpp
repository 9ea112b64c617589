#pragma once
// A validated blade-optimisation study (model.md §9, issue 8): the starting rotor, the operating point,
// the variables, the objective, the constraints and the NLopt settings. The io layer reads it from a study
// file; optimize() runs it.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "hydrobem/bem/options.hpp"
#include "hydrobem/control/power_curve.hpp"
#include "hydrobem/geometry/blade.hpp"
#include "hydrobem/inflow/environment.hpp"
#include "hydrobem/inflow/resource.hpp"

namespace hydrobem {

// Values at control points in r/R (increasing, in (0, 1]), monotone-cubic (PCHIP) between them and held
// beyond the ends, applied to every analysis element; each value bounded.
struct ControlPoints {
  std::vector<double> r_over_R;
  double lower = 0.0, upper = 0.0;  // m (chord) or rad (twist)
};

struct Interval {
  double lower = 0.0, upper = 0.0;
};

struct Variables {
  std::optional<ControlPoints> chord, twist;
  std::optional<Interval> pitch;  // rad
  std::optional<Interval> tsr;    // λ; or rpm (rad/s) instead, never both
  std::optional<Interval> omega;
};

struct Operating {
  double speed = 2.0;                 // m/s
  std::optional<double> tsr, omega;   // exactly one (rad/s for omega)
  double pitch = 0.0;                 // rad
};

// Least squares against a table (tsr and any of cp, ct, cq), weights per coefficient.
struct FitTarget {
  std::vector<double> tsr, cp, ct, cq;  // cp/ct/cq empty when the table has no such column
  double weight_cp = 1.0, weight_ct = 0.0, weight_cq = 0.0;
  std::string file;  // as named in the study (for the summary)
};

// Annual energy of the power curve over a resource (model.md §4), maximised.
struct EnergyTarget {
  ControlSettings control;
  std::vector<double> speeds;  // m/s, increasing
  Resource resource;
};

struct Objective {
  enum class Kind { max_cp, max_energy, fit };
  Kind kind = Kind::max_cp;
  FitTarget fit;
  EnergyTarget energy;
};

struct CavitationLimit {
  double safety_factor = 1.0;
  std::vector<double> speeds;  // m/s: cavitation-free at the operating TSR and pitch at each
};

struct Constraints {
  std::optional<double> ct_max;  // over the operating points the objective uses
  std::optional<CavitationLimit> cavitation;
  bool chord_nonincreasing_outboard_of_max = false;
  bool twist_nonincreasing = false;
  std::optional<double> min_tip_chord, max_root_chord;  // m
  // Local solidity B c/(2π r) at every chord control point (r = r/R · R, not inside the hub) at most this.
  std::optional<double> max_local_solidity;
};

struct AlgorithmSettings {
  std::string name = "LD_SLSQP";  // any NLopt algorithm name
  std::string local;              // the local algorithm of G_MLSL*, AUGLAG*, ... (empty: none)
  double xtol_rel = 1e-6, ftol_rel = 0.0;
  int max_evaluations = 5000;
  int multistart = 1;
  unsigned seed = 1;
};

struct TransientCheck {
  std::optional<double> current_step;  // relative change of the current speed (−0.1: 10 % down)
  std::optional<double> rpm_step;      // relative change of the rotor speed
};

struct Study {
  std::string name;        // the study file, for best.json's source
  Blade blade;             // the starting blade (the design command's result when "start" is a design)
  Environment env;         // fluid, site (hub depth for cavitation), uniform current
  BemOptions model;
  Operating operating;
  Variables variables;
  Objective objective;
  Constraints constraints;
  AlgorithmSettings algorithm;
  std::optional<TransientCheck> check_transients;
};

}  // namespace hydrobem
