#pragma once
// The polar one blade element uses: every Re table resampled on one common α grid, blended between
// the airfoils of the neighbouring stations once, at set-up (model.md §2). Lookup is linear in α and
// linear in Re (clamped outside the Re range).
#include <cmath>
#include <cstddef>
#include <vector>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/interp.hpp"
#include "hydrobem/polar/polar.hpp"

namespace hydrobem {

struct AeroCoefficients {
  double cl = 0.0, cd = 0.0;
  double cm = std::nan("");      // NaN when unavailable
  double cp_min = std::nan("");  // NaN when unavailable
};

class ElementPolar {
 public:
  ElementPolar() = default;
  // (1 − w)·a + w·b on the union of both polars' α grids and Re values. Each table must span ±180°.
  static ElementPolar blend(const Polar& a, const Polar& b, double w);
  static ElementPolar from(const Polar& p) { return blend(p, p, 0.0); }

  // α in radians (any value: wrapped to [−π, π)).
  AeroCoefficients lookup(double alpha, double re) const {
    std::size_t hint = 0;
    const Stencil s = stencil(alpha, re, hint);
    AeroCoefficients c;
    c.cl = s.eval(cl_);
    c.cd = s.eval(cd_);
    if (!cm_.empty()) c.cm = s.eval(cm_);
    if (!cp_min_.empty()) c.cp_min = s.eval(cp_min_);
    return c;
  }
  // The two Re rows and their weight for one Reynolds number, located once per element solve.
  struct ReRows {
    std::size_t row0 = 0, row1 = 0;
    double t = 0.0;
  };
  ReRows rows(double re) const {
    if (re_.size() < 2) return {};
    const Segment sr = locate(re_, re);
    return {sr.i * alpha_.size(), (sr.i + 1) * alpha_.size(), sr.t};
  }
  // The hot path of the BEM residual: cl and cd only; `hint` carries the α segment between calls.
  void lift_drag(double alpha, const ReRows& r, double& cl, double& cd, std::size_t& hint) const {
    if (alpha < -pi || alpha >= pi) alpha = std::remainder(alpha, 2.0 * pi);
    const Segment sa = locate(alpha_, alpha, hint);
    const Stencil s{r.row0 + sa.i, r.row1 + sa.i, sa.t, r.t};
    cl = s.eval(cl_);
    cd = s.eval(cd_);
  }
  void lift_drag(double alpha, double re, double& cl, double& cd) const {
    std::size_t hint = 0;
    const Stencil s = stencil(alpha, re, hint);
    cl = s.eval(cl_);
    cd = s.eval(cd_);
  }

  // cp_min alone (NaN when unavailable), for cavitation margins; `hint`: the α segment to try first.
  double cp_min_at(double alpha, double re, std::size_t hint = 0) const {
    if (cp_min_.empty()) return std::nan("");
    return stencil(alpha, re, hint).eval(cp_min_);
  }
  bool has_cp_min() const { return !cp_min_.empty(); }
  bool re_dependent() const { return re_.size() > 1; }
  const std::vector<double>& alpha() const { return alpha_; }
  const std::vector<double>& reynolds() const { return re_; }

 private:
  struct Stencil {
    std::size_t i0, i1;  // flat indices of the α segment start in the two Re rows
    double ta, tr;
    double eval(const std::vector<double>& v) const {
      const double lo = v[i0] + ta * (v[i0 + 1] - v[i0]);
      if (tr == 0.0) return lo;
      const double hi = v[i1] + ta * (v[i1 + 1] - v[i1]);
      return lo + tr * (hi - lo);
    }
  };
  Stencil stencil(double alpha, double re, std::size_t& hint) const {
    if (alpha < -pi || alpha >= pi) alpha = std::remainder(alpha, 2.0 * pi);
    const Segment sa = locate(alpha_, alpha, hint);
    const std::size_t n = alpha_.size();
    if (re_.size() < 2) return {sa.i, sa.i, sa.t, 0.0};
    const Segment sr = locate(re_, re);
    return {sr.i * n + sa.i, (sr.i + 1) * n + sa.i, sa.t, sr.t};
  }

  std::vector<double> alpha_, re_;
  std::vector<double> cl_, cd_, cm_, cp_min_;  // [re][alpha], row-major
};

}  // namespace hydrobem
