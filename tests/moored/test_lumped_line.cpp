// The lumped-mass line against independent references (model.md §10; issue 19 acceptance 2): the catenary
// at rest, a hanging chain's and an elastic bar's natural frequencies, energy conservation, the step limit.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "hydrobem/core/rk4.hpp"
#include "hydrobem/mooring/catenary.hpp"
#include "hydrobem/mooring/lumped_line.hpp"

using namespace hydrobem;
using Eigen::Vector3d;

namespace {

Fluid vacuum(double g) {
  Fluid f;
  f.density = 0.0;
  f.gravity = g;
  return f;
}

// The example line: 110 m of 40 kg/m, d 0.08 m, EA 5e8 N from an anchor on a 50 m seabed.
LineProperties example_line(int segments) {
  LineProperties p;
  p.length = 110.0;
  p.segments = segments;
  p.diameter = 0.08;
  p.mass_per_length = 40.0;
  p.ea = 5e8;
  p.ba = 4e5;
  return p;
}

// RK4 on [positions, velocities] of the free nodes, the fairlead held at rf.
struct Swing {
  LumpedLine line;
  Vector3d rf;
  std::vector<double> y;  // 3n positions then 3n velocities
  Rk4Workspace w;
  void step(double h) {
    const std::size_t n3 = y.size() / 2;
    rk4_step(0.0, h, y, w, [&](double, const double* s, double* d) {
      for (std::size_t i = 0; i < n3; ++i) d[i] = s[n3 + i];
      line_accelerations(line, s, s + n3, rf, Vector3d::Zero(), nullptr, d + n3);
    });
  }
  double energy() const {
    const std::size_t n3 = y.size() / 2;
    return line_energy(line, y.data(), y.data() + n3, rf, Vector3d::Zero());
  }
};

}  // namespace

TEST_CASE("lumped-mass line: at rest it converges to the catenary as the segments are refined", "[mooring][lumped]") {
  const Fluid sea;
  const Vector3d anchor(-100.0, 0.0, -50.0), fairlead(-3.03, 0.0, -0.05);
  const LineProperties p = example_line(40);
  const CatenaryLine cat{p.length, submerged_weight(p, sea), p.ea, true};
  const CatenaryLoads ref = catenary_loads(cat, anchor, fairlead);
  REQUIRE(ref.solution.converged());
  const double t_ref = std::hypot(ref.solution.h, ref.solution.v);
  std::vector<double> error;
  for (int n : {10, 20, 40, 80}) {
    const LineProperties pn = example_line(n);
    const LumpedLine line = make_lumped_line(pn, anchor, sea, Seabed{50.0, 3e6, 3e5});
    const LineRest rest = line_at_rest(line, fairlead, nullptr, line_start_shape(pn, line, fairlead, sea));
    INFO(n << " segments: " << rest.iterations << " Newton iterations, residual " << rest.residual << " N");
    REQUIRE(rest.converged);
    const double t = rest.load.force.norm();
    error.push_back(std::fabs(t / t_ref - 1.0));
    INFO(n << " segments: fairlead tension " << t << " N against the catenary's " << t_ref << " N");
    // The fairlead node's force points back along the line, as the catenary's.
    CHECK((rest.load.force.normalized() - ref.on_fairlead.normalized()).norm() < 5e-3);
  }
  INFO("relative errors at 10, 20, 40, 80 segments: " << error[0] << ", " << error[1] << ", " << error[2] << ", " << error[3]);
  CHECK(error[2] < 5e-3);
  // Each halving of the segment length divides the error by about 4: second order in l.
  for (int k = 0; k < 2; ++k) CHECK(error[k] / error[k + 1] == Approx(4.0).epsilon(0.25));
}

TEST_CASE("lumped-mass line: a hanging chain's transverse frequencies are (j0,n/2) sqrt(g/L)", "[mooring][lumped]") {
  // 10 m of chain from a fixed top point, its lower end free: the test integrates that end from the
  // fairlead's load and mass. Frequencies from the linearised equations about the hanging rest state.
  const double g = 9.81, L = 10.0, mu = 2.0;
  LineProperties p;
  p.length = L;
  p.segments = 60;
  p.mass_per_length = mu;
  p.ea = 1e9;
  p.diameter = 0.01;
  const Fluid f = vacuum(g);
  const LumpedLine line = make_lumped_line(p, Vector3d::Zero(), f, std::nullopt);
  const int n = line.free_nodes(), N = p.segments;
  // Rest: segment k (from the top) holds the N − k free nodes below it and the half-mass end.
  std::vector<double> z(N + 1, 0.0);
  for (int k = 1; k <= N; ++k) z[k] = z[k - 1] - line.l * (1.0 + mu * line.l * g * (N - k + 0.5) / p.ea);
  // x-accelerations of nodes 1 … N for x-displacements of nodes 1 … N.
  const auto accel = [&](const std::vector<double>& x) {
    std::vector<double> r(3 * n), v(3 * n, 0.0), a(3 * n);
    for (int k = 1; k <= n; ++k) r[3 * (k - 1)] = x[k - 1], r[3 * (k - 1) + 2] = z[k];
    const Vector3d end(x[N - 1], 0.0, z[N]);
    const FairleadLoad load = line_accelerations(line, r.data(), v.data(), end, Vector3d::Zero(), nullptr, a.data());
    std::vector<double> out(N);
    for (int k = 0; k < n; ++k) out[k] = a[3 * k];
    out[N - 1] = load.force.x() / load.mass(0, 0);
    return out;
  };
  Eigen::MatrixXd A(N, N);
  const double delta = 1e-6;
  for (int j = 0; j < N; ++j) {
    std::vector<double> xp(N, 0.0), xm(N, 0.0);
    xp[j] = delta, xm[j] = -delta;
    const auto ap = accel(xp), am = accel(xm);
    for (int i = 0; i < N; ++i) A(i, j) = (ap[i] - am[i]) / (2.0 * delta);
  }
  Eigen::EigenSolver<Eigen::MatrixXd> eig(A);
  std::vector<double> omega;
  for (int i = 0; i < N; ++i) omega.push_back(std::sqrt(-eig.eigenvalues()[i].real()));
  std::sort(omega.begin(), omega.end());
  const double j0[3] = {2.404825557695773, 5.520078110286311, 8.653727912911013};
  for (int m = 0; m < 3; ++m) {
    const double exact = 0.5 * j0[m] * std::sqrt(g / L);
    INFO("mode " << m + 1 << ": " << omega[m] << " rad/s against " << exact);
    CHECK(omega[m] == Approx(exact).epsilon(0.02));
  }
}

TEST_CASE("lumped-mass line: an elastic bar's axial frequency and energy conserved to RK4's order", "[mooring][lumped]") {
  // A 20 m bar between fixed ends 1 % stretched, no gravity, no water, no damping: axial mode 1 at
  // (π/L) √(EA/μ). Started in that mode's shape, integrated, its period from the upward zero crossings.
  const double L = 20.0, mu = 5.0, ea = 2e6;
  LineProperties p;
  p.length = L;
  p.segments = 40;
  p.mass_per_length = mu;
  p.ea = ea;
  p.diameter = 0.02;
  Swing s{make_lumped_line(p, Vector3d::Zero(), vacuum(0.0), std::nullopt), Vector3d(1.01 * L, 0.0, 0.0), {}, Rk4Workspace{}};
  const int n = s.line.free_nodes();
  s.y.assign(6 * n, 0.0);
  for (int k = 1; k <= n; ++k) s.y[3 * (k - 1)] = 1.01 * L * k / p.segments + 1e-3 * std::sin(pi * k / p.segments);
  s.w = Rk4Workspace(s.y.size());
  const double omega = pi / L * std::sqrt(ea / mu), period = 2.0 * pi / omega;
  const double h = 0.5 * line_stable_step(s.line);
  const int mid = n / 2;
  double last = std::nan(""), first_crossing = 0.0, t = 0.0;
  int crossings = 0;
  double prev = s.y[3 * n + 3 * mid];  // the middle node's axial velocity
  while (t < 20.5 * period) {
    s.step(h);
    t += h;
    const double now = s.y[3 * n + 3 * mid];
    if (prev < 0.0 && now >= 0.0) {
      const double tc = t - h * now / (now - prev);
      if (crossings == 0) first_crossing = tc;
      last = tc;
      ++crossings;
    }
    prev = now;
  }
  const double measured = (last - first_crossing) / (crossings - 1);
  INFO(crossings << " crossings, period " << measured << " s against " << period << " s");
  CHECK(measured == Approx(period).epsilon(0.01));

  // Energy: a sagging line swinging about its chord in vacuum with gravity, no damping; the drift over 20 of
  // its swings falls with the step as RK4's error does.
  const auto drift = [&](double step) {
    LineProperties q = p;
    q.ea = 1e5;
    q.segments = 20;
    q.length = 10.0;
    q.mass_per_length = 1.0;
    Swing c{make_lumped_line(q, Vector3d::Zero(), vacuum(9.81), std::nullopt), Vector3d(8.0, 0.0, 0.0), {}, Rk4Workspace{}};
    const LineRest rest = line_at_rest(c.line, c.rf, nullptr, line_start_shape(q, c.line, c.rf, vacuum(9.81)));
    REQUIRE(rest.converged);
    const int m = c.line.free_nodes();
    c.y.assign(6 * m, 0.0);
    for (int k = 0; k < 3 * m; ++k) c.y[k] = rest.r[k];
    c.w = Rk4Workspace(c.y.size());
    const Swing at_rest = c;
    // Swung 0.3 rad about the chord (the x axis) as a rigid catenary: no stretch, all gravity.
    for (int k = 0; k < m; ++k) {
      const double zk = rest.r[3 * k + 2];
      c.y[3 * k + 1] = -zk * std::sin(0.3);
      c.y[3 * k + 2] = zk * std::cos(0.3);
    }
    const double e0 = c.energy(), swing = 2.0 * pi * std::sqrt(3.0 / 9.81);  // about its sag's pendulum time
    double worst = 0.0;
    for (double time = 0.0; time < 20.0 * swing; time += step) {
      c.step(step);
      worst = std::max(worst, std::fabs(c.energy() - e0));
    }
    return worst / (e0 - at_rest.energy());  // relative to the swing's own energy
  };
  const double h0 = 0.5 * line_stable_step(make_lumped_line([&] {
    LineProperties q = p;
    q.ea = 1e5, q.segments = 20, q.length = 10.0, q.mass_per_length = 1.0;
    return q;
  }(), Vector3d::Zero(), vacuum(9.81), std::nullopt));
  // At a quarter of the stable step the swing's tension changes still ring the axial modes at ωh ≈ 0.7, outside
  // RK4's asymptotic range (the error falls 7-fold per halving from h_max/2); from h_max/4 on it falls as h⁴.
  const double d1 = drift(0.25 * h0), d2 = drift(0.125 * h0);
  INFO("largest relative energy change over 20 swings: " << d1 << " at h " << 0.25 * h0 << " s, " << d2 << " at half that");
  CHECK(d1 < 1e-8);
  CHECK(d1 / d2 > 11.0);
}

TEST_CASE("lumped-mass line: the step limit is where RK4 stops holding the line", "[mooring][lumped]") {
  // The example line, undamped and damped, its nodes jolted: below the limit the energy stays bounded,
  // a little above it the fastest mode grows without bound.
  for (double ba : {0.0, 4e5}) {
    LineProperties p = example_line(40);
    p.ba = ba;
    const Fluid sea;
    const Vector3d anchor(-100.0, 0.0, -50.0), fairlead(-3.03, 0.0, -0.05);
    const LumpedLine line = make_lumped_line(p, anchor, sea, Seabed{50.0, 3e6, 3e5});
    const LineRest rest = line_at_rest(line, fairlead, nullptr, line_start_shape(p, line, fairlead, sea));
    REQUIRE(rest.converged);
    const double limit = line_stable_step(line);
    const auto grows = [&](double h) {
      Swing s{line, fairlead, {}, Rk4Workspace{}};
      const int n = line.free_nodes();
      s.y.assign(6 * n, 0.0);
      for (int k = 0; k < 3 * n; ++k) s.y[k] = rest.r[k] + 1e-4 * ((k * 7919) % 13 - 6) / 6.0;  // every mode excited
      s.w = Rk4Workspace(s.y.size());
      const double e0 = s.energy();
      for (int k = 0; k < 4000; ++k) {
        s.step(h);
        if (!(std::fabs(s.energy()) < 1e3 * std::fabs(e0) + 1e9)) return true;
      }
      return false;
    };
    INFO("BA " << ba << ": limit " << limit << " s");
    CHECK_FALSE(grows(0.95 * limit));
    CHECK(grows(1.3 * limit));
  }
}

// The kernel evaluates all nodes at once (structure of arrays); here each node's balance of model.md §10 is
// written out on its own, with the node mass matrix solved as a 3 × 3 system, on a line tangled enough to
// reach every branch: taut and slack segments, nodes below the seabed, a current, a moving fairlead.
TEST_CASE("lumped-mass line: every node's acceleration is its own force balance over its mass matrix", "[mooring][lumped]") {
  LineProperties p = example_line(12);
  p.ca_normal = 1.0, p.ca_tangential = 0.3, p.cd_normal = 1.2, p.cd_tangential = 0.05;
  Fluid water;
  const Seabed bed{50.0, 3e6, 3e5};
  const Vector3d anchor(-100.0, 0.0, -50.0), rf(0.0, 1.0, -2.0), vf(0.3, -0.2, 0.1);
  for (const bool compression : {false, true}) {
    LumpedLine line = make_lumped_line(p, anchor, water, bed);
    line.compression = compression;
    const int n = line.free_nodes();
    std::vector<double> r(3 * n), v(3 * n), u(3 * (n + 1)), a(3 * n);
    for (int k = 0; k < n; ++k) {
      const double s = (k + 1.0) / (n + 1.0);
      const Vector3d x = anchor + s * (rf - anchor) + Vector3d(3.0 * std::sin(7.0 * k), 2.0 * std::cos(5.0 * k), -4.0 * std::sin(3.0 * k) - (k < 2 ? 6.0 : 0.0));  // the first two under the bed
      for (int c = 0; c < 3; ++c) r[3 * k + c] = x[c], v[3 * k + c] = 0.4 * std::sin(k + 2.0 * c);
    }
    for (int k = 0; k <= n; ++k) u[3 * k] = 1.5, u[3 * k + 1] = 0.2 * std::cos(k), u[3 * k + 2] = 0.05;
    line_accelerations(line, r.data(), v.data(), rf, vf, u.data(), a.data());
    const double ell = p.length / p.segments, area = pi * p.diameter * p.diameter / 4.0;
    const auto pos = [&](int k) { return k == 0 ? anchor : k == n + 1 ? rf : Vector3d(r.data() + 3 * (k - 1)); };
    const auto vel = [&](int k) { return k == 0 ? Vector3d::Zero() : k == n + 1 ? vf : Vector3d(v.data() + 3 * (k - 1)); };
    // segment i from node i−1 to i (model.md's numbering): tension EA(λ/l − 1) if taut, damping BA λ̇/l
    const auto segment = [&](int i) {
      const Vector3d d = pos(i) - pos(i - 1);
      const double lambda = d.norm(), rate = d.dot(vel(i) - vel(i - 1)) / lambda;
      const double tension = lambda > ell || compression ? p.ea * (lambda / ell - 1.0) : 0.0;
      return Vector3d((tension + p.ba * rate / ell) * d / lambda);
    };
    int below = 0, slack = 0;
    for (int k = 1; k <= n; ++k) {
      const Vector3d t = (pos(k + 1) - pos(k - 1)).normalized();
      const Vector3d rel = Vector3d(u.data() + 3 * (k - 1)) - vel(k);
      const Vector3d rt = rel.dot(t) * t, rn = rel - rt;
      Vector3d f = segment(k + 1) - segment(k);
      f += 0.5 * water.density * p.cd_normal * p.diameter * ell * rn.norm() * rn;
      f += 0.5 * water.density * p.cd_tangential * pi * p.diameter * ell * rt.norm() * rt;
      f.z() -= (p.mass_per_length - water.density * area) * water.gravity * ell;
      const double z = pos(k).z();
      if (z < -bed.depth) f.z() += (bed.stiffness * (-bed.depth - z) - bed.damping * vel(k).z()) * p.diameter * ell, ++below;
      if ((pos(k) - pos(k - 1)).norm() < ell) ++slack;
      const Eigen::Matrix3d tt = t * t.transpose();
      const Eigen::Matrix3d m = p.mass_per_length * ell * Eigen::Matrix3d::Identity() +
                                water.density * area * ell * (p.ca_normal * (Eigen::Matrix3d::Identity() - tt) + p.ca_tangential * tt);
      const Vector3d expected = m.lu().solve(f), got(a.data() + 3 * (k - 1));
      CHECK((got - expected).norm() <= 1e-11 * expected.norm() + 1e-12);
    }
    CHECK(below > 0);  // the branches were reached
    CHECK(slack > 0);
  }
}
