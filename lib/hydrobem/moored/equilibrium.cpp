#include "hydrobem/moored/equilibrium.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/QR>

#include "hydrobem/core/brent.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/inflow/current.hpp"
#include "hydrobem/moored/dynamics.hpp"

namespace hydrobem {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

RotorSpeedRule case_speed_rule(const MooredCase& mc) {
  if (mc.sim.rotor_dof) return {RotorSpeedRule::Kind::generator, 0.0};
  return {RotorSpeedRule::Kind::rpm, mc.sim.rotor_speed.at(0.0)};
}

namespace {

struct Pose {
  Vector3d r;
  Quaterniond q;
};

// The body at rest in the current `speed` (model.md §10): every load at a pose, summed about O in body axes.
class Balance {
 public:
  Balance(const MooredCase& mc, double speed, const RotorSpeedRule& rule) : mc_(mc), speed_(speed), rule_(rule) {
    mc_.sim.waves.reset();
    system_ = make_moored_system(mc_);
    if (mc_.mooring) warm_.resize(mc_.mooring->lines.size());
  }

  // The loads at p into `out` (parts, tensions, the rotor); returns their sum. `keep`: the lumped lines'
  // rest shapes become the next evaluation's start.
  Vector6d loads(const Pose& p, Equilibrium& out, bool keep) {
    const Matrix3d R = p.q.toRotationMatrix(), Rt = R.transpose();
    rotor_at(p, Rt, out);
    out.members.setZero();
    std::vector<StripWater> strips;
    for (const Member& m : mc_.body->members) {
      strips.clear();
      for (const Vector3d& cb : strip_centres(m)) strips.push_back({Rt * current(p.r + R * cb), Vector3d::Zero()});
      out.members += member_loads(m, Vector6d::Zero(), strips.data(), system_.fluid.density);
    }
    out.hydrostatic = weight_and_buoyancy(mc_.body->rigid, p.q, system_.fluid);
    out.lines.setZero();
    out.fairlead_tension.clear(), out.anchor_tension.clear(), out.laid.clear();
    if (mc_.mooring)
      for (std::size_t k = 0; k < mc_.mooring->lines.size(); ++k) {
        const MooringLine& l = mc_.mooring->lines[k];
        const Vector3d rf = p.r + R * l.fairlead;
        const int kind = system_.line_kind[k];
        Vector3d force;
        if (kind < 0) {
          const CatenaryLoads cl = catenary_loads(system_.catenary[-1 - kind], l.anchor, rf);
          if (!cl.solution.converged()) {
            out.note = "line " + l.props.name + ": " +
                       (cl.solution.status == CatenaryStatus::overstretched ? "the fairlead is beyond its reach"
                                                                             : "the catenary did not converge");
            return Vector6d::Constant(std::nan(""));
          }
          force = cl.on_fairlead;
          out.fairlead_tension.push_back(std::hypot(cl.solution.h, cl.solution.v));
          out.anchor_tension.push_back(std::hypot(cl.solution.anchor_h, cl.solution.anchor_v));
          out.laid.push_back(cl.solution.laid);
        } else {
          const LumpedLine& line = system_.lumped[kind];
          // From the last pose's shape; when that fails (the fairlead moved far), from the catenary's.
          LineRest rest = rest_at(line, rf, warm_[k].empty() ? line_start_shape(l.props, line, rf, system_.fluid) : warm_[k]);
          if (!rest.converged && !warm_[k].empty()) rest = rest_at(line, rf, line_start_shape(l.props, line, rf, system_.fluid));
          if (!rest.converged) {
            out.note = "line " + l.props.name + ": its rest shape was not found (a force of " + message_number(rest.residual) + " N left)";
            return Vector6d::Constant(std::nan(""));
          }
          force = rest.load.force;
          out.fairlead_tension.push_back(rest.load.fairlead_tension);
          out.anchor_tension.push_back(rest.load.anchor_tension);
          out.laid.push_back(laid_length(line, rest.r));
          if (keep) warm_[k] = rest.r;
        }
        out.lines += point_load(l.fairlead, Rt * force);
      }
    return out.rotor_load + out.members + out.hydrostatic + out.lines;
  }

  // The line at rest in the current at its start shape's nodes.
  LineRest rest_at(const LumpedLine& line, const Vector3d& rf, std::vector<double> start) const {
    std::vector<double> water;
    for (int n = 0; n < line.free_nodes(); ++n) {
      const Vector3d u = current(Vector3d(start.data() + 3 * n));
      water.insert(water.end(), {u.x(), u.y(), u.z()});
    }
    const Vector3d top = current(rf);
    water.insert(water.end(), {top.x(), top.y(), top.z()});
    return line_at_rest(line, rf, water.data(), std::move(start), false);  // Newton only: many poses are tried
  }

  Vector3d current(const Vector3d& x) const {
    const SimulationCase& c = mc_.sim;
    return Vector3d(speed_ * speed_ratio(c.env.profile, c.env.site, x.z() + system_.water.hub_depth), 0.0, 0.0);
  }

  // Another current speed, the lines' shapes kept as the next start (continuation).
  void set_speed(double speed) { speed_ = speed; }

  double force_scale() const {
    const RigidBody& b = mc_.body->rigid;
    const double g = system_.fluid.gravity, R = mc_.sim.rotor.disc_radius();
    return std::max({g * b.mass, g * system_.fluid.density * b.displaced_volume,
                     0.5 * system_.fluid.density * pi * R * R * speed_ * speed_, 1.0});
  }

 private:
  // The segments whose both nodes rest on the seabed (below −h).
  static double laid_length(const LumpedLine& line, const std::vector<double>& r) {
    if (!line.bed) return 0.0;
    double z_prev = line.anchor.z(), laid = 0.0;
    for (int n = 0; n < line.free_nodes(); ++n) {
      const double z = r[3 * n + 2];
      if (z < -line.bed_depth && z_prev < -line.bed_depth) laid += line.l;
      z_prev = z;
    }
    return laid;
  }

  void rotor_at(const Pose& p, const Matrix3d& Rt, Equilibrium& out) {
    const SimulationCase& c = mc_.sim;
    const Vector3d d = Rt * Vector3d::UnitX();  // the current's direction in body axes (model.md §1, §6)
    out.inflow_yaw = std::atan2(d.y(), d.x());
    out.inflow_tilt = std::asin(std::clamp(d.z(), -1.0, 1.0));
    out.hub_speed = speed_ * speed_ratio(c.env.profile, c.env.site, p.r.z() + system_.water.hub_depth);
    out.rotor = RotorPerformance{};
    out.rotor_load.setZero();
    out.omega = 0.0;
    if (!(out.hub_speed > 0.0)) {
      out.omega = rule_.kind == RotorSpeedRule::Kind::rpm ? rule_.value : 0.0;
      return;  // slack water: the rotor parked or turning in still water, unloaded
    }
    Environment env = c.env;
    env.site.hub_depth = -p.r.z();
    BemOptions o = c.options;
    o.azimuths = c.azimuths;
    const double pitch = c.pitch.at(0.0), per_tsr = out.hub_speed / c.rotor.disc_radius();
    const auto solve_at = [&](double omega) {
      return solve(c.rotor, env, OperatingPoint{out.hub_speed, omega, pitch, out.inflow_yaw, out.inflow_tilt}, o);
    };
    if (rule_.kind == RotorSpeedRule::Kind::rpm) out.omega = rule_.value;
    else if (rule_.kind == RotorSpeedRule::Kind::tsr) out.omega = rule_.value * per_tsr;
    else {  // the generator's balance, counted up from standstill (as free_rotor_equilibrium)
      const Generator& g = c.rotor_dof->generator;
      out.omega = first_torque_balance([&](double omega) { return solve_at(omega).torque - g.torque_at(omega); }, per_tsr, 1e-12);
      if (std::isnan(out.omega)) out.omega = 0.0;  // no balance below λ = 20: parked
    }
    out.rotor = solve_at(out.omega);
    out.rotor_load << out.rotor.thrust, out.rotor.fy, out.rotor.fz, out.rotor.torque, out.rotor.tilt_moment, out.rotor.yaw_moment;
  }

  MooredCase mc_;
  double speed_;
  RotorSpeedRule rule_;
  MooredSystem system_;
  std::vector<std::vector<double>> warm_;
};

Pose moved(const Pose& p, int dof, double by) {
  Pose out = p;
  if (dof < 3) out.r[dof] += by;
  else out.q = (p.q * Quaterniond(Eigen::AngleAxisd(by, Vector3d::Unit(dof - 3)))).normalized();
  return out;
}

}  // namespace

namespace {

// Newton from pose p at the balance's speed.
Equilibrium newton(const MooredCase& mc, Balance& balance, Pose p) {
  std::vector<int> free;
  for (int k = 0; k < 6; ++k)
    if (mc.body->free[k]) free.push_back(k);
  const double fs = balance.force_scale(), ls = std::max(mc.sim.rotor.disc_radius(), 1.0);
  const auto size = [&](const Vector6d& g) {  // the weighted largest free imbalance
    double m = 0.0;
    for (int k : free) {
      if (!std::isfinite(g[k])) return std::numeric_limits<double>::infinity();  // a line not solved there
      m = std::max(m, std::fabs(g[k]) / (k < 3 ? fs : fs * ls));
    }
    return m;
  };
  Equilibrium out, trial;
  Vector6d g = balance.loads(p, out, true);
  double r = size(g);
  const double tolerance = 1e-9;
  const int n = static_cast<int>(free.size());
  for (int it = 0; it < 60 && r > tolerance; ++it) {
    out.iterations = it + 1;
    Eigen::MatrixXd J(n, n);
    Eigen::VectorXd rhs(n);
    for (int a = 0; a < n; ++a) {
      const double h = free[a] < 3 ? 1e-3 * ls : 1e-4;  // above the rest solves' and the BEM's noise
      Equilibrium scratch;
      const Vector6d gp = balance.loads(moved(p, free[a], h), scratch, false);
      for (int b = 0; b < n; ++b) J(b, a) = (gp[free[b]] - g[free[b]]) / h;
      rhs[a] = -g[free[a]];
    }
    const Eigen::VectorXd step = J.colPivHouseholderQr().solve(rhs);
    if (!step.allFinite()) break;
    // At most a rotation of 0.3 rad and a line's worth of travel per iteration, then backtracking.
    double scale = 1.0;
    for (int a = 0; a < n; ++a)
      scale = std::min(scale, free[a] < 3 ? 10.0 * ls / std::max(std::fabs(step[a]), 1e-300) : 0.3 / std::max(std::fabs(step[a]), 1e-300));
    bool moved_on = false;
    for (int tries = 0; tries < 30; ++tries, scale *= 0.5) {
      Pose q = p;
      for (int a = 0; a < n; ++a) q = moved(q, free[a], scale * step[a]);
      const Vector6d gq = balance.loads(q, trial, false);
      const double rq = size(gq);
      if (rq < r) {
        p = q;
        g = balance.loads(p, out, true);
        r = size(g);
        moved_on = true;
        break;
      }
    }
    if (!moved_on) break;
  }
  out.position = p.r;
  out.attitude = p.q;
  out.converged = r <= tolerance;
  out.force_residual = out.moment_residual = 0.0;
  for (int k : free) {
    double& worst = k < 3 ? out.force_residual : out.moment_residual;
    worst = std::isfinite(g[k]) ? std::max(worst, std::fabs(g[k])) : std::nan("");
  }
  if (!out.converged && out.note.empty())
    out.note = "Newton stalled with the loads out of balance by " + message_number(out.force_residual) + " N and " +
               message_number(out.moment_residual) + " N m";
  return out;
}

}  // namespace

namespace {

// A balance above the surface is not one the model holds (model.md §10: fully submerged bodies).
void check_submerged(const MooredCase& mc, Equilibrium& e) {
  if (!e.converged) return;
  double top = e.position.z() + mc.sim.rotor.tip_radius;
  for (const Member& m : mc.body->members)
    for (const Vector3d& end : {m.end_a, m.end_b}) top = std::max(top, (e.position + e.attitude * end).z() + 0.5 * m.diameter);
  if (top > 0.0) {
    e.converged = false;
    e.note = "the loads balance with the body " + message_number(top) + " m above the mean surface, where the model does not hold";
  }
}

}  // namespace

// From the given pose at the speed itself; failing that, in four steps of speed (a quarter of it first), each
// from the last's pose and line shapes (a line streamed far from its catenary is found on the way).
Equilibrium moored_equilibrium(const MooredCase& mc, double speed, const RotorSpeedRule& rule, const Vector3d& position,
                               const Quaterniond& attitude) {
  const Pose start{position, attitude.normalized()};
  Balance direct(mc, speed, rule);
  Equilibrium e = newton(mc, direct, start);
  check_submerged(mc, e);
  if (e.converged || !(speed > 0.0)) return e;
  Balance steps(mc, 0.25 * speed, rule);
  Pose p = start;
  for (int k = 1; k <= 4; ++k) {
    steps.set_speed(0.25 * k * speed);
    const Equilibrium stage = newton(mc, steps, p);
    if (!stage.converged) return e;  // the direct attempt's account
    p = {stage.position, stage.attitude};
    if (k == 4) {
      Equilibrium last = stage;
      check_submerged(mc, last);
      return last;
    }
  }
  return e;
}

}  // namespace hydrobem
