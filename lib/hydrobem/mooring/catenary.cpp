#include "hydrobem/mooring/catenary.hpp"

#include <algorithm>
#include <cmath>

namespace hydrobem {

namespace {

// asinh a − asinh b and √(1+a²) − √(1+b²) for a − b = d ≥ 0, without the cancellation of the taut limit
// (wL/H → 0, where a ≈ b): a√(1+b²) − b√(1+a²) = (a² − b²)/(a√(1+b²) + b√(1+a²)) when a and b share a sign.
struct ArcDifferences {
  double asinh, root;  // the two differences
  double sa, sb;       // √(1+a²), √(1+b²)
  double inner;        // a√(1+b²) − b√(1+a²)
};
ArcDifferences arc_differences(double a, double b, double d) {
  ArcDifferences r;
  r.sa = std::hypot(1.0, a);
  r.sb = std::hypot(1.0, b);
  r.inner = a * b > 0.0 ? d * (a + b) / (a * r.sb + b * r.sa) : a * r.sb - b * r.sa;
  r.asinh = std::asinh(r.inner);
  r.root = d * (a + b) / (r.sa + r.sb);
  return r;
}

// (x_F, z_F) of the closed forms at (H, V) and their Jacobian (model.md §10).
struct Span {
  double x, z, dxdh, dxdv, dzdh, dzdv;
};

Span span(const CatenaryLine& l, double h, double v) {
  const double L = l.length, w = l.weight, ea = l.ea;
  Span s;
  if (l.seabed && v < w * L) {  // resting on the seabed over L_B = L − V/w
    const double a = v / h, sa = std::hypot(1.0, a), as = std::asinh(a);
    s.x = L - v / w + (h / w) * as + h * L / ea;
    s.z = (h / w) * (a * a / (sa + 1.0)) + v * v / (2.0 * ea * w);
    s.dxdh = (as - a / sa) / w + L / ea;
    s.dxdv = -(a * a / (sa * (1.0 + sa))) / w;
    s.dzdh = s.dxdv;
    s.dzdv = (a / sa) / w + v / (ea * w);
    return s;
  }
  const double a = v / h, b = (v - w * L) / h, d = w * L / h;
  const ArcDifferences r = arc_differences(a, b, d);
  s.x = (h / w) * r.asinh + h * L / ea;
  s.z = L * (a + b) / (r.sa + r.sb) + (v * L - 0.5 * w * L * L) / ea;
  s.dxdh = (r.asinh - r.inner / (r.sa * r.sb)) / w + L / ea;
  s.dxdv = -(L / h) * (a + b) / ((r.sa + r.sb) * r.sa * r.sb);
  s.dzdh = s.dxdv;
  s.dzdv = r.inner / (r.sa * r.sb * w) + L / ea;
  return s;
}

void set_anchor(const CatenaryLine& l, CatenarySolution& sol) {
  const double hanging = sol.v - l.weight * l.length;
  if (l.seabed && hanging < 0.0) {  // frictionless seabed: the anchor feels H alone
    sol.laid = std::max(l.length - sol.v / l.weight, 0.0);
    sol.anchor_h = sol.h, sol.anchor_v = 0.0;
  } else {
    sol.laid = 0.0;
    sol.anchor_h = sol.h, sol.anchor_v = hanging;
  }
}

// x_F = 0: H = 0, the line vertical or folded below its lower end; z(V) is piecewise linear.
double vertical_tension(const CatenaryLine& l, double z_f) {
  const double L = l.length, w = l.weight, ea = l.ea, sag = w * L * L / (2.0 * ea);
  if (z_f >= L + sag) return (z_f - L) * ea / L + 0.5 * w * L;     // taut, fairlead above
  if (z_f <= -L - sag) return (z_f + L) * ea / L + 0.5 * w * L;    // taut, fairlead below
  return 0.5 * w * L + z_f / (2.0 / w + L / ea);                  // folded: both ends carry weight
}

}  // namespace

CatenarySolution solve_catenary(const CatenaryLine& l, double x_f, double z_f) {
  CatenarySolution sol;
  const double L = l.length, w = l.weight, ea = l.ea;
  if (std::hypot(x_f, z_f) > L * (1.0 + catenary_max_strain)) {
    sol.status = CatenaryStatus::overstretched;
    return sol;
  }
  if (l.seabed) {
    // Slack: the part hanging from the fairlead, s from z_f = s + w s²/(2EA), reaches the seabed and the
    // rest lies there spanning x_f or less (H = 0; with no friction nothing holds it straighter).
    const double s = z_f > 0.0 ? 2.0 * z_f / (1.0 + std::sqrt(1.0 + 2.0 * w * z_f / ea)) : 0.0;
    if (s <= L && x_f <= L - s) {
      sol.status = CatenaryStatus::converged;
      sol.v = w * s;
      sol.laid = L - s;
      return sol;
    }
    if (z_f <= 0.0) {  // the fairlead on the seabed, the line stretched flat along it
      sol.status = CatenaryStatus::converged;
      sol.h = sol.anchor_h = ea * (x_f / L - 1.0);
      sol.laid = L;
      return sol;
    }
  }
  if (x_f == 0.0) {
    sol.status = CatenaryStatus::converged;
    sol.v = vertical_tension(l, z_f);
    sol.anchor_v = sol.v - w * L;
    return sol;
  }
  // Newton from Peyrot and Goulois' start (as MAP++), with a backtracking line search on |residual|.
  const double chord2 = x_f * x_f + z_f * z_f;
  const double lambda = L * L <= chord2 ? 0.2 : std::sqrt(3.0 * ((L * L - z_f * z_f) / (x_f * x_f) - 1.0));
  double h = std::max(std::fabs(w * x_f / (2.0 * lambda)), 1e-12 * w * L);
  double v = 0.5 * w * (z_f / std::tanh(lambda) + L);
  const double tolerance = 1e-12 * std::max(L, 1.0);
  auto residual = [&](const Span& s) { return std::hypot(s.x - x_f, s.z - z_f); };
  Span s = span(l, h, v);
  double r = residual(s);
  for (int it = 0; it < 200; ++it) {
    sol.iterations = it;
    if (r <= tolerance) break;
    const double det = s.dxdh * s.dzdv - s.dxdv * s.dzdh;
    if (!(std::fabs(det) > 0.0) || !std::isfinite(det)) break;
    const double rx = s.x - x_f, rz = s.z - z_f;
    const double dh = -(s.dzdv * rx - s.dxdv * rz) / det, dv = -(-s.dzdh * rx + s.dxdh * rz) / det;
    double step = 1.0;
    bool moved = false;
    for (int k = 0; k < 60; ++k, step *= 0.5) {
      const double h1 = h + step * dh, v1 = v + step * dv;
      if (!(h1 >= 0.1 * h)) continue;  // H stays positive: at most a tenfold fall per step
      const Span s1 = span(l, h1, v1);
      const double r1 = residual(s1);
      if (std::isfinite(r1) && r1 < r) {
        h = h1, v = v1, s = s1, r = r1, moved = true;
        break;
      }
    }
    if (!moved) break;
  }
  sol.h = h, sol.v = v, sol.residual = r;
  sol.status = r <= 1e-9 * std::max(L, 1.0) ? CatenaryStatus::converged : CatenaryStatus::not_converged;
  set_anchor(l, sol);
  return sol;
}

Eigen::Vector2d catenary_point(const CatenaryLine& l, const CatenarySolution& sol, double x_f, double s) {
  const double w = l.weight, ea = l.ea;
  if (sol.h == 0.0) {  // slack or vertical (solve_catenary's closed-form cases)
    if (sol.laid > 0.0) {
      if (s <= sol.laid) return {x_f * s / sol.laid, 0.0};
      const double hang = s - sol.laid;
      return {x_f, hang + w * hang * hang / (2.0 * ea)};
    }
    const double va = sol.anchor_v;  // V(σ) = V_a + wσ; z climbs where V > 0 and falls where V < 0
    return {x_f, (std::fabs(va + w * s) - std::fabs(va)) / w + (va * s + 0.5 * w * s * s) / ea};
  }
  const double h = sol.h;
  if (sol.laid > 0.0) {
    const double laid = sol.laid;
    if (s <= laid) return {s * (1.0 + h / ea), 0.0};
    const double sigma = s - laid, a = w * sigma / h, sa = std::hypot(1.0, a);
    return {laid * (1.0 + h / ea) + (h / w) * std::asinh(a) + h * sigma / ea,
            (h / w) * (a * a / (sa + 1.0)) + w * sigma * sigma / (2.0 * ea)};
  }
  const double va = sol.anchor_v;
  const ArcDifferences r = arc_differences((va + w * s) / h, va / h, w * s / h);
  return {(h / w) * r.asinh + h * s / ea, (h / w) * r.root + (va * s + 0.5 * w * s * s) / ea};
}

CatenaryLoads catenary_loads(const CatenaryLine& l, const Eigen::Vector3d& anchor, const Eigen::Vector3d& fairlead) {
  CatenaryLoads out;
  const Eigen::Vector3d d = fairlead - anchor;
  const Eigen::Vector3d horizontal(d.x(), d.y(), 0.0);
  out.span = horizontal.norm();
  if (out.span > 0.0) out.along = horizontal / out.span;
  out.solution = solve_catenary(l, out.span, d.z());
  const CatenarySolution& s = out.solution;
  const Eigen::Vector3d up(0.0, 0.0, 1.0);
  out.on_fairlead = -s.h * out.along - s.v * up;
  out.on_anchor = s.anchor_h * out.along + s.anchor_v * up;
  return out;
}

}  // namespace hydrobem
