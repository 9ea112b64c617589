#include "hydrobem/mooring/lumped_line.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include <Eigen/LU>

#include "hydrobem/core/rk4.hpp"
#include "hydrobem/mooring/catenary.hpp"

namespace hydrobem {

using Eigen::Vector3d;

LumpedLine make_lumped_line(const LineProperties& p, const Vector3d& anchor, const Fluid& fluid, const std::optional<Seabed>& seabed) {
  LumpedLine line;
  line.segments = p.segments;
  line.l = p.length / p.segments;
  line.anchor = anchor;
  line.ea = p.ea;
  line.ba_per_l = p.ba / line.l;
  const double area = line_area(p), ell = line.l;
  line.mass = p.mass_per_length * ell;
  line.added_normal = fluid.density * area * ell * p.ca_normal;
  line.added_tangential = fluid.density * area * ell * p.ca_tangential;
  line.net_weight = submerged_weight(p, fluid) * ell;
  line.drag_normal = 0.5 * fluid.density * p.cd_normal * p.diameter * ell;
  line.drag_tangential = 0.5 * fluid.density * p.cd_tangential * pi * p.diameter * ell;
  if (seabed) {
    line.bed = true;
    line.bed_depth = seabed->depth;
    line.bed_stiffness = seabed->stiffness * p.diameter * ell;
    line.bed_damping = seabed->damping * p.diameter * ell;
  }
  return line;
}

namespace {

// A node's weight, drag and seabed contact (model.md §10), `share` of a free node's (½ at the fairlead).
Vector3d node_load(const LumpedLine& line, const Vector3d& x, const Vector3d& v, const Vector3d& tangent, const double* water,
                   double share) {
  Vector3d u = -v;
  if (water) u += Vector3d(water[0], water[1], water[2]);
  const double along = u.dot(tangent);  // |u_t| = |u·t|: one square root fewer
  const Vector3d un = u - along * tangent;
  Vector3d f = share * (line.drag_normal * un.norm() * un + line.drag_tangential * std::fabs(along) * along * tangent);
  f.z() -= share * line.net_weight;
  if (line.bed) {
    const double below = -line.bed_depth - x.z();
    if (below > 0.0) f.z() += share * (line.bed_stiffness * below - line.bed_damping * v.z());
  }
  return f;
}

Vector3d tangent_of(const Vector3d& before, const Vector3d& after) {
  const Vector3d d = after - before;
  const double n = d.norm();
  return n > 0.0 ? Vector3d(d / n) : Vector3d::Zero();
}

// Static node forces (velocities zero) of every free node into g (3 per node); returns the fairlead's load.
FairleadLoad static_forces(const LumpedLine& line, const double* r, const Vector3d& rf, const double* water, double* g) {
  const int n = line.free_nodes();
  std::vector<double> zero(3 * static_cast<std::size_t>(n), 0.0);
  // accelerations scaled back to forces: run the dynamic balance and undo each node's mass matrix
  std::vector<double> a(3 * static_cast<std::size_t>(n));
  const FairleadLoad load = line_accelerations(line, r, zero.data(), rf, Vector3d::Zero(), water, a.data());
  const double alpha = line.mass + line.added_normal, beta = line.added_tangential - line.added_normal;
  for (int k = 0; k < n; ++k) {
    const Vector3d before = k == 0 ? line.anchor : Vector3d(r + 3 * (k - 1));
    const Vector3d after = k == n - 1 ? rf : Vector3d(r + 3 * (k + 1));
    const Vector3d t = tangent_of(before, after);
    const Vector3d acc(a.data() + 3 * k);
    const Vector3d f = alpha * acc + beta * t.dot(acc) * t;  // M a, M = α I + β t tᵀ
    for (int c = 0; c < 3; ++c) g[3 * k + c] = f[c];
  }
  return load;
}

}  // namespace

namespace {

// The kernel's arrays, one per coordinate (structure of arrays, so Eigen evaluates two or four nodes per
// instruction: the square roots and divisions are most of the cost), kept per thread so that no call
// allocates. Nodes 0 … n+1 run anchor to fairlead; segment j joins node j to j+1; the node arrays below
// them hold the free nodes 1 … n.
struct LineScratch {
  Eigen::ArrayXd x, y, z, vx, vy, vz;                        // nodes 0 … n+1
  Eigen::ArrayXd qx, qy, qz, f, length, inv;                 // segments: unit direction, T + BA λ̇/l
  Eigen::ArrayXd tx, ty, tz, ux, uy, uz, along, cn, fx, fy, fz;  // free nodes: tangent, relative water, loads
  void resize(Eigen::Index n) {
    for (Eigen::ArrayXd* a : {&x, &y, &z, &vx, &vy, &vz}) a->resize(n + 2);
    for (Eigen::ArrayXd* a : {&qx, &qy, &qz, &f, &length, &inv}) a->resize(n + 1);
    for (Eigen::ArrayXd* a : {&tx, &ty, &tz, &ux, &uy, &uz, &along, &cn, &fx, &fy, &fz}) a->resize(n);
  }
};

}  // namespace

FairleadLoad line_accelerations(const LumpedLine& line, const double* r, const double* v, const Vector3d& rf, const Vector3d& vf,
                                const double* water, double* accel) {
  using Eigen::ArrayXd;
  const int n = line.free_nodes();
  thread_local LineScratch w;
  w.resize(n);
  w.x[0] = line.anchor.x(), w.y[0] = line.anchor.y(), w.z[0] = line.anchor.z();
  w.vx[0] = w.vy[0] = w.vz[0] = 0.0;
  for (int k = 0; k < n; ++k) {
    w.x[k + 1] = r[3 * k], w.y[k + 1] = r[3 * k + 1], w.z[k + 1] = r[3 * k + 2];
    w.vx[k + 1] = v[3 * k], w.vy[k + 1] = v[3 * k + 1], w.vz[k + 1] = v[3 * k + 2];
  }
  w.x[n + 1] = rf.x(), w.y[n + 1] = rf.y(), w.z[n + 1] = rf.z();
  w.vx[n + 1] = vf.x(), w.vy[n + 1] = vf.y(), w.vz[n + 1] = vf.z();
  // Segments: length, direction, tension (none in compression unless the rest solve asks) and internal
  // damping on λ̇ = q·(v_b − v_a); coincident nodes have no direction and no force.
  const int ns = n + 1;
  w.qx = w.x.tail(ns) - w.x.head(ns), w.qy = w.y.tail(ns) - w.y.head(ns), w.qz = w.z.tail(ns) - w.z.head(ns);
  w.length = (w.qx.square() + w.qy.square() + w.qz.square()).sqrt();
  w.inv = (w.length > 0.0).select(w.length.inverse(), 0.0);
  w.qx *= w.inv, w.qy *= w.inv, w.qz *= w.inv;
  const double floor = line.compression ? -std::numeric_limits<double>::infinity() : 0.0;
  w.f = (w.length > 0.0).select((line.ea * (w.length / line.l - 1.0)).max(floor), 0.0) +
        line.ba_per_l * (w.qx * (w.vx.tail(ns) - w.vx.head(ns)) + w.qy * (w.vy.tail(ns) - w.vy.head(ns)) + w.qz * (w.vz.tail(ns) - w.vz.head(ns)));
  FairleadLoad out;
  // What the anchor holds: the bottom segment and its node's half share (as the catenary's √(H² + V_a²)).
  const Vector3d q0(w.qx[0], w.qy[0], w.qz[0]);
  out.anchor_tension = (w.f[0] * q0 + node_load(line, line.anchor, Vector3d::Zero(), q0, nullptr, 0.5)).norm();
  if (n > 0) {
    // Free nodes: the tangent (node k−1 to k+1); drag on the water's velocity relative to the node, split
    // across and along it (|u_t| = |u·t|); net weight; seabed. Then M⁻¹ by Sherman–Morrison, M = α I + β t tᵀ.
    w.tx = w.x.tail(n) - w.x.head(n), w.ty = w.y.tail(n) - w.y.head(n), w.tz = w.z.tail(n) - w.z.head(n);
    w.cn = (w.tx.square() + w.ty.square() + w.tz.square()).sqrt();
    w.cn = (w.cn > 0.0).select(w.cn.inverse(), 0.0);
    w.tx *= w.cn, w.ty *= w.cn, w.tz *= w.cn;
    const auto vx = w.vx.segment(1, n), vy = w.vy.segment(1, n), vz = w.vz.segment(1, n);
    if (water) {
      const Eigen::Map<const ArrayXd, 0, Eigen::InnerStride<3>> wx(water, n), wy(water + 1, n), wz(water + 2, n);
      w.ux = wx - vx, w.uy = wy - vy, w.uz = wz - vz;
    } else {
      w.ux = -vx, w.uy = -vy, w.uz = -vz;
    }
    w.along = w.ux * w.tx + w.uy * w.ty + w.uz * w.tz;
    w.ux -= w.along * w.tx, w.uy -= w.along * w.ty, w.uz -= w.along * w.tz;  // now the normal part u_n
    w.cn = line.drag_normal * (w.ux.square() + w.uy.square() + w.uz.square()).sqrt();
    w.along = line.drag_tangential * w.along.abs() * w.along;  // now the axial drag
    w.fx = w.f.tail(n) * w.qx.tail(n) - w.f.head(n) * w.qx.head(n) + w.cn * w.ux + w.along * w.tx;
    w.fy = w.f.tail(n) * w.qy.tail(n) - w.f.head(n) * w.qy.head(n) + w.cn * w.uy + w.along * w.ty;
    w.fz = w.f.tail(n) * w.qz.tail(n) - w.f.head(n) * w.qz.head(n) + w.cn * w.uz + w.along * w.tz - line.net_weight;
    if (line.bed) {
      const auto below = -line.bed_depth - w.z.segment(1, n);
      w.fz += (below > 0.0).select(line.bed_stiffness * below - line.bed_damping * vz, 0.0);
    }
    const double alpha = line.mass + line.added_normal, beta = line.added_tangential - line.added_normal;
    const double beta_ratio = beta / (alpha + beta), inv_alpha = 1.0 / alpha;
    w.cn = beta_ratio * (w.tx * w.fx + w.ty * w.fy + w.tz * w.fz);  // now β/(α+β) t·f
    Eigen::Map<ArrayXd, 0, Eigen::InnerStride<3>> ax(accel, n), ay(accel + 1, n), az(accel + 2, n);
    ax = (w.fx - w.cn * w.tx) * inv_alpha, ay = (w.fy - w.cn * w.ty) * inv_alpha, az = (w.fz - w.cn * w.tz) * inv_alpha;
  }
  // The fairlead node: what the top segment and the node's own half share pass to the body.
  const Vector3d q(w.qx[n], w.qy[n], w.qz[n]);
  out.force = -w.f[n] * q + node_load(line, rf, vf, q, water ? water + 3 * n : nullptr, 0.5);
  out.fairlead_tension = out.force.norm();  // what the fairlead holds, as the catenary's √(H² + V²)
  const Eigen::Matrix3d qq = q * q.transpose();
  out.mass = 0.5 * (line.mass * Eigen::Matrix3d::Identity() + line.added_normal * (Eigen::Matrix3d::Identity() - qq) + line.added_tangential * qq);
  return out;
}

double line_energy(const LumpedLine& line, const double* r, const double* v, const Vector3d& rf, const Vector3d& vf) {
  const int n = line.free_nodes();
  double e = 0.0;
  const auto node = [&](const Vector3d& x, const Vector3d& u, double share) {
    e += share * (0.5 * line.mass * u.squaredNorm() + line.net_weight * x.z());
    const double below = line.bed ? -line.bed_depth - x.z() : 0.0;
    if (below > 0.0) e += share * 0.5 * line.bed_stiffness * below * below;
  };
  Vector3d prev = line.anchor;
  for (int k = 0; k <= n; ++k) {
    const Vector3d x = k < n ? Vector3d(r + 3 * k) : rf;
    node(x, k < n ? Vector3d(v + 3 * k) : vf, k < n ? 1.0 : 0.5);
    const double stretch = (x - prev).norm() - line.l;
    if (stretch > 0.0) e += 0.5 * line.ea / line.l * stretch * stretch;
    prev = x;
  }
  return e;
}

double line_stable_step(const LumpedLine& line) {
  // s² + 2γ s + ω² = 0: the roots −γ ± √(γ² − ω²), complex when underdamped.
  const auto worst = [](double gamma, double omega2) {
    const std::complex<double> root = std::sqrt(std::complex<double>(gamma * gamma - omega2, 0.0));
    return std::min(rk4_stable_step(-gamma + root), rk4_stable_step(-gamma - root));
  };
  const double mt = line.mass + line.added_tangential;
  double h = worst(2.0 * line.ba_per_l / mt, 4.0 * line.ea / line.l / mt);
  if (line.bed) {
    const double mn = line.mass + line.added_normal;
    h = std::min(h, worst(0.5 * line.bed_damping / mn, line.bed_stiffness / mn));
  }
  return h;
}

namespace {
LineRest rest_newton(const LumpedLine& line, const Vector3d& rf, const double* water, std::vector<double> start);
}

// Two passes: first with segments that also push back, whose balance is smooth (a start on the catenary has
// chords shorter than l by l³κ²/24, often more than their stretch, and a segment without stiffness stalls
// Newton); then the line's own rule from there, which changes nothing when every segment is taut.
// When both fail (a line in a strong current streamed far from its catenary), continuation in the water's
// speed: still water first, then a fifth of the speed more each time, each from the last shape. Should a stage
// fail, the line is let go from the last shape with a damping time of 1 s on every node until it stops
// (dynamic relaxation, at most 60 s of line time), and Newton finishes from there.
LineRest line_at_rest(const LumpedLine& line, const Vector3d& rf, const double* water, std::vector<double> start, bool relax) {
  const auto two_pass = [&](const double* u, std::vector<double> from) {
    LumpedLine smooth = line;
    smooth.compression = true;
    LineRest first = rest_newton(smooth, rf, u, std::move(from));
    LineRest rest = rest_newton(line, rf, u, std::move(first.r));
    rest.iterations += first.iterations;
    return rest;
  };
  LineRest rest = two_pass(water, start);
  if (rest.converged || !water) return rest;
  int iterations = rest.iterations;
  const std::size_t n3 = start.size();
  std::vector<double> scaled(n3 + 3), shape = start;
  for (int stage = 0; stage <= 5; ++stage) {
    for (std::size_t i = 0; i < scaled.size(); ++i) scaled[i] = 0.2 * stage * water[i];
    rest = two_pass(scaled.data(), shape);
    iterations += rest.iterations;
    if (!rest.converged) break;
    shape = rest.r;
  }
  if (rest.converged || !relax) {
    rest.iterations = iterations;
    return rest;
  }
  std::vector<double> y(2 * n3, 0.0);
  std::copy(shape.begin(), shape.end(), y.begin());
  Rk4Workspace w(y.size());
  const double h = 0.5 * line_stable_step(line), tau = 1.0;
  for (double t = 0.0; t < 60.0; t += h) {
    rk4_step(t, h, y, w, [&](double, const double* s, double* d) {
      for (std::size_t i = 0; i < n3; ++i) d[i] = s[n3 + i];
      line_accelerations(line, s, s + n3, rf, Vector3d::Zero(), water, d + n3);
      for (std::size_t i = 0; i < n3; ++i) d[n3 + i] -= s[n3 + i] / tau;
    });
    double fastest = 0.0;
    for (std::size_t i = n3; i < 2 * n3; ++i) fastest = std::max(fastest, std::fabs(y[i]));
    if (fastest < 1e-4) break;
  }
  y.resize(n3);
  LineRest relaxed = rest_newton(line, rf, water, std::move(y));
  relaxed.iterations += iterations;
  return relaxed;
}

namespace {
LineRest rest_newton(const LumpedLine& line, const Vector3d& rf, const double* water, std::vector<double> start) {
  const int n = line.free_nodes();
  const std::size_t size = 3 * static_cast<std::size_t>(n);
  LineRest rest;
  rest.r = std::move(start);
  std::vector<double> g(size), trial(size), probe(size), gp(size);
  const auto largest = [](const std::vector<double>& f) {
    double m = 0.0;
    for (double x : f) m = std::max(m, std::fabs(x));
    return m;
  };
  const auto squares = [](const std::vector<double>& f) {
    double s = 0.0;
    for (double x : f) s += x * x;
    return s;
  };
  rest.load = static_forces(line, rest.r.data(), rf, water, g.data());
  rest.residual = largest(g);
  const double tolerance = 1e-12 * line.ea + 1e-10 * (std::fabs(line.net_weight) + line.mass * 9.81);
  // The static balance couples each node to its neighbours only: a block-tridiagonal Jacobian, its columns
  // found three nodes at a time by finite differences, and solved by block elimination.
  using Block = Eigen::Matrix3d;
  std::vector<Block> lower(n), diag(n), upper(n);
  const double delta = 1e-7 * std::max(line.l, 1.0);
  for (int it = 0; it < 100 && !(rest.residual <= tolerance); ++it) {
    rest.iterations = it + 1;
    for (int colour = 0; colour < 3; ++colour)
      for (int c = 0; c < 3; ++c) {
        probe = rest.r;
        for (int k = colour; k < n; k += 3) probe[3 * k + c] += delta;
        static_forces(line, probe.data(), rf, water, gp.data());
        for (int k = colour; k < n; k += 3)
          for (int row = std::max(k - 1, 0); row <= std::min(k + 1, n - 1); ++row) {
            Block& b = row == k ? diag[row] : row < k ? upper[row] : lower[row];
            for (int i = 0; i < 3; ++i) b(i, c) = (gp[3 * row + i] - g[3 * row + i]) / delta;
          }
      }
    // Slack segments carry no stiffness: a small spring keeps the blocks invertible.
    const double floor = 1e-9 * line.ea / line.l;
    for (int k = 0; k < n; ++k) diag[k] -= floor * Block::Identity();
    // Block Thomas: forward elimination, back substitution, for J δ = −g.
    std::vector<Block> cp(n);
    std::vector<Vector3d> dp(n);
    for (int k = 0; k < n; ++k) {
      Block m = diag[k];
      Vector3d rhs = -Vector3d(g.data() + 3 * k);
      if (k > 0) {
        m -= lower[k] * cp[k - 1];
        rhs -= lower[k] * dp[k - 1];
      }
      const Eigen::PartialPivLU<Block> lu(m);
      cp[k] = lu.solve(upper[k]);
      dp[k] = lu.solve(rhs);
    }
    std::vector<Vector3d> step(n);
    for (int k = n - 1; k >= 0; --k) step[k] = dp[k] - (k + 1 < n ? Vector3d(cp[k] * step[k + 1]) : Vector3d::Zero());
    double scale = 1.0;
    bool moved = false;
    for (int tries = 0; tries < 40; ++tries, scale *= 0.5) {
      for (int k = 0; k < n; ++k)
        for (int c = 0; c < 3; ++c) trial[3 * k + c] = rest.r[3 * k + c] + scale * step[k][c];
      const FairleadLoad load = static_forces(line, trial.data(), rf, water, gp.data());
      const double r1 = squares(gp);  // Newton's step descends the sum of squares (not always the largest)
      if (std::isfinite(r1) && r1 < squares(g)) {
        rest.r.swap(trial), g.swap(gp), rest.load = load, rest.residual = largest(g), moved = true;
        break;
      }
    }
    if (!moved) break;
  }
  rest.converged = rest.residual <= tolerance;
  return rest;
}
}  // namespace

std::vector<double> line_start_shape(const LineProperties& p, const LumpedLine& line, const Vector3d& rf, const Fluid& fluid) {
  const int n = line.free_nodes();
  std::vector<double> r(3 * static_cast<std::size_t>(n));
  const double w = submerged_weight(p, fluid);
  const bool on_bed = line.bed && line.anchor.z() <= -line.bed_depth + 1e-9 * p.length;
  const CatenaryLine cat{p.length, w, p.ea, on_bed};
  const Vector3d d = rf - line.anchor, horizontal(d.x(), d.y(), 0.0);
  const double span = horizontal.norm();
  const Vector3d along = span > 0.0 ? Vector3d(horizontal / span) : Vector3d(1.0, 0.0, 0.0);
  const CatenarySolution sol = w > 0.0 ? solve_catenary(cat, span, d.z()) : CatenarySolution{};
  for (int k = 1; k <= n; ++k) {
    Vector3d x;
    if (sol.converged()) {
      const Eigen::Vector2d pz = catenary_point(cat, sol, span, k * line.l);
      x = line.anchor + pz.x() * along + Vector3d(0.0, 0.0, pz.y());
    } else {
      x = line.anchor + d * (static_cast<double>(k) / line.segments);
    }
    for (int c = 0; c < 3; ++c) r[3 * (k - 1) + c] = x[c];
  }
  return r;
}

}  // namespace hydrobem
