#include "hydrobem/moored/dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include <Eigen/Cholesky>

#include "hydrobem/bem/off_axis.hpp"
#include "hydrobem/core/error.hpp"

namespace hydrobem {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

constexpr std::size_t body_size = 13;  // r_O, q, v, ω

std::optional<Seabed> seabed_of(const MooredCase& mc) {
  const auto& depth = mc.sim.env.site.water_depth;
  if (!mc.mooring || !depth) return std::nullopt;
  Seabed b = mc.mooring->seabed;
  b.depth = *depth;
  return b;
}

std::string line_pointer(std::size_t k) { return "/mooring/lines/" + std::to_string(k); }

}  // namespace

MooredSystem make_moored_system(const MooredCase& mc) {
  MooredSystem s;
  s.mc = &mc;
  s.fluid = mc.sim.env.fluid;
  s.body_free = mc.body.has_value();
  if (mc.body) {
    s.mass = rigid_body_mass(mc.body->rigid);
    for (const Member& m : mc.body->members) s.mass += member_added_mass(m, s.fluid.density);
    for (int k = 0; k < 6; ++k)
      if (mc.body->free[k]) s.free.push_back(k);
  }
  s.rotor_inertia = mc.sim.rotor_dof ? mc.sim.rotor_dof->inertia : mc.sim.rotor_inertia.value_or(0.0);
  s.water = make_water_field(mc.sim);
  s.size = body_size;
  s.stable_step = std::numeric_limits<double>::infinity();
  const std::optional<Seabed> bed = seabed_of(mc);
  if (mc.mooring)
    for (const MooringLine& l : mc.mooring->lines) {
      if (l.props.model == LineModel::lumped_mass) {
        s.line_kind.push_back(static_cast<int>(s.lumped.size()));
        s.lumped.push_back(make_lumped_line(l.props, l.anchor, s.fluid, bed));
        s.line_offset.push_back(s.size);
        s.size += 6 * static_cast<std::size_t>(s.lumped.back().free_nodes());
        s.stable_step = std::min(s.stable_step, line_stable_step(s.lumped.back()));
      } else {
        s.line_kind.push_back(-1 - static_cast<int>(s.catenary.size()));
        const bool on_bed = bed && l.anchor.z() <= -bed->depth + 1e-6;
        s.catenary.push_back(CatenaryLine{l.props.length, submerged_weight(l.props, s.fluid), l.props.ea, on_bed});
      }
    }
  const double dt = mc.sim.time.step;
  double h = dt;
  if (mc.mooring && mc.mooring->line_step) {
    h = *mc.mooring->line_step;
    if (h > s.stable_step)
      throw ModelLimit("/mooring/line_step_s", "a line step of " + message_number(h) + " s exceeds the lines' RK4 stability limit of " +
                                                   message_number(s.stable_step) +
                                                   " s (their fastest axial mode, set by EA, BA, the segment length and the mass per length; "
                                                   "model.md §10): give at most that, or leave line_step_s out for four fifths of it");
  } else if (std::isfinite(s.stable_step)) {
    h = line_step_fraction * s.stable_step;
  }
  s.sub_steps = std::max(1, static_cast<int>(std::ceil(dt / h - 1e-9)));
  s.sub_step = dt / s.sub_steps;
  return s;
}

void prescribed_point(const MooredSystem& s, double t, const Vector3d& xb, Vector3d& r, Vector3d& v) {
  const SimulationCase& c = s.mc->sim;
  const BodyKinematics k = body_kinematics(c.body_motion, t);
  const FlowAxes axes = flow_axes(c.yaw.at(t), c.tilt.at(t));
  const Vector3d ex(axes.d), ez(axes.up), ey = ez.cross(ex);  // earth axes in the mean frame (model.md §8)
  Matrix3d R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = k.rotation[i][j];
  const Vector3d w(k.angular_velocity), vb(k.velocity);
  const Vector3d m = Vector3d(k.offset) + R * xb, vm = R * (vb + w.cross(xb));
  r = Vector3d(m.dot(ex), m.dot(ey), m.dot(ez) - s.water.hub_depth);
  v = Vector3d(vm.dot(ex), vm.dot(ey), vm.dot(ez));
}

namespace {

// The fairlead of line k at a state: earth position and velocity.
void fairlead_of(const MooredSystem& s, double t, const double* y, std::size_t k, Vector3d& r, Vector3d& v) {
  const Vector3d& xb = s.mc->mooring->lines[k].fairlead;
  if (!s.body_free) return prescribed_point(s, t, xb, r, v);
  const Quaterniond q = Quaterniond(y[3], y[4], y[5], y[6]).normalized();
  const Vector3d vb(y + 7), w(y + 10);
  r = Vector3d(y) + q * xb;
  v = q * (vb + w.cross(xb));
}

void catenary_failed(std::size_t k, const CatenaryLoads& c) {
  const std::string why = c.solution.status == CatenaryStatus::overstretched
                              ? "the fairlead is beyond the line's reach (a straight-line strain above " +
                                    message_number(100.0 * catenary_max_strain) + " %)"
                              : "the catenary equations did not converge (residual " + message_number(c.solution.residual) + " m)";
  throw ModelLimit(line_pointer(k), "at a span of " + message_number(c.span) + " m: " + why);
}

}  // namespace

namespace {

// A line's pull on the body at its fairlead (earth frame) and, for a lumped line, its fairlead node's mass
// (earth axes), which the body carries.
struct Pull {
  Vector3d force = Vector3d::Zero();
  Matrix3d mass = Matrix3d::Zero();
};

// The body's rates (r_O, q, ν) under the held rotor and member loads, weight and buoyancy, Coriolis, the
// spin's gyroscopic reaction and each line's pull (model.md §10). Held DOFs: their rows and columns become
// identity rows with zero load, so their accelerations are zero.
void body_rates(const MooredSystem& s, const double* y, const HeldLoads& held, const Pull* pulls, double* dydt) {
  const MooredCase& mc = *s.mc;
  const Quaterniond q = Quaterniond(y[3], y[4], y[5], y[6]).normalized();
  const Vector3d vb(y + 7), w(y + 10);
  Vector6d nu;
  nu << vb, w;
  Matrix6d M = s.mass;
  Vector6d F = held.rotor + held.members + weight_and_buoyancy(mc.body->rigid, q, s.fluid) - coriolis_centripetal(mc.body->rigid, nu);
  F.tail<3>() -= w.cross(Vector3d(s.rotor_inertia * held.omega, 0.0, 0.0));
  const Matrix3d R = q.toRotationMatrix();
  if (mc.mooring)
    for (std::size_t k = 0; k < mc.mooring->lines.size(); ++k) {
      // The fairlead node moves with the body: its mass joins the body's, with its centripetal share.
      const Vector3d& xb = mc.mooring->lines[k].fairlead;
      const Matrix3d mf = R.transpose() * pulls[k].mass * R;
      F += point_load(xb, R.transpose() * pulls[k].force - mf * (w.cross(vb) + w.cross(w.cross(xb))));
      M += point_mass(xb, mf);
    }
  const auto& freedom = mc.body->free;
  for (int k = 0; k < 6; ++k)
    if (!freedom[k]) M.row(k).setZero(), M.col(k).setZero(), M(k, k) = 1.0, F[k] = 0.0;
  // M is symmetric positive definite (mass and added masses, identity rows for held DOFs): Cholesky.
  const Vector6d nu_dot = M.llt().solve(F);
  const Vector3d r_dot = q * vb;
  const Quaterniond q_dot(0.5 * (q * Quaterniond(0.0, w.x(), w.y(), w.z())).coeffs());
  for (int i = 0; i < 3; ++i) dydt[i] = r_dot[i];
  dydt[3] = q_dot.w(), dydt[4] = q_dot.x(), dydt[5] = q_dot.y(), dydt[6] = q_dot.z();
  for (int i = 0; i < 6; ++i) dydt[7 + i] = nu_dot[i];
}

// Every line's pull at a state; a lumped line's node accelerations into dydt (its velocities too) when given.
void line_pulls(const MooredSystem& s, double t, const double* y, const HeldLoads& held, Pull* pulls, double* dydt) {
  const MooredCase& mc = *s.mc;
  thread_local std::vector<double> scratch;
  for (std::size_t k = 0; k < mc.mooring->lines.size(); ++k) {
    Vector3d rf, vf;
    fairlead_of(s, t, y, k, rf, vf);
    const int kind = s.line_kind[k];
    if (kind >= 0) {
      const LumpedLine& line = s.lumped[kind];
      const std::size_t off = s.line_offset[kind], n3 = 3 * static_cast<std::size_t>(line.free_nodes());
      double* accel = dydt ? dydt + off + n3 : (scratch.resize(n3), scratch.data());
      if (dydt)
        for (std::size_t i = 0; i < n3; ++i) dydt[off + i] = y[off + n3 + i];
      const double* water = held.line_water.empty() ? nullptr : held.line_water[kind].data();
      const FairleadLoad L = line_accelerations(line, y + off, y + off + n3, rf, vf, water, accel);
      pulls[k] = {L.force, L.mass};
    } else if (s.body_free) {
      const CatenaryLoads c = catenary_loads(s.catenary[-1 - kind], mc.mooring->lines[k].anchor, rf);
      if (!c.solution.converged()) catenary_failed(k, c);
      pulls[k] = {c.on_fairlead, Matrix3d::Zero()};
    }
  }
}

}  // namespace

void moored_rates(const MooredSystem& s, double t, const double* y, const HeldLoads& held, double* dydt) {
  for (std::size_t i = 0; i < body_size; ++i) dydt[i] = 0.0;
  thread_local std::vector<Pull> pulls;
  pulls.resize(s.line_kind.size());
  if (s.mc->mooring) line_pulls(s, t, y, held, pulls.data(), dydt);
  if (s.body_free) body_rates(s, y, held, pulls.data(), dydt);
}

BodyPose predict_pose(const MooredSystem& s, const MooredState& x, const HeldLoads& held, double dt) {
  thread_local std::vector<Pull> pulls;
  thread_local MooredState body;
  thread_local Rk4Workspace w(body_size);
  pulls.resize(s.line_kind.size());
  if (s.mc->mooring) line_pulls(s, x.time, x.y.data(), held, pulls.data(), nullptr);
  body.time = x.time + dt;
  body.y.assign(x.y.begin(), x.y.begin() + body_size);
  rk4_step(x.time, dt, body.y, w, [&](double, const double* y, double* d) { body_rates(s, y, held, pulls.data(), d); });
  return body_pose(s, body);
}

MooredState initial_moored_state(const MooredSystem& s, const Vector3d& position, const Quaterniond& attitude) {
  MooredState x;
  x.y.assign(s.size, 0.0);
  for (int i = 0; i < 3; ++i) x.y[i] = position[i];
  const Quaterniond q = attitude.normalized();
  x.y[3] = q.w(), x.y[4] = q.x(), x.y[5] = q.y(), x.y[6] = q.z();
  if (s.body_free) {
    const BodyStart& b = s.mc->body->start;
    const Vector3d v = q.conjugate() * b.velocity;
    for (int i = 0; i < 3; ++i) x.y[7 + i] = s.mc->body->free[i] ? v[i] : 0.0, x.y[10 + i] = s.mc->body->free[3 + i] ? b.angular_velocity[i] : 0.0;
  }
  if (!s.mc->mooring) return x;
  for (std::size_t k = 0; k < s.mc->mooring->lines.size(); ++k) {
    const int kind = s.line_kind[k];
    if (kind < 0) continue;
    Vector3d rf, vf;
    fairlead_of(s, 0.0, x.y.data(), k, rf, vf);
    const LumpedLine& line = s.lumped[kind];
    const LineProperties& props = s.mc->mooring->lines[k].props;
    std::vector<double> shape = line_start_shape(props, line, rf, s.fluid);
    // At rest in the water of t = 0 (the current's drag on the start shape's nodes).
    std::vector<double> water;
    for (int n = 0; n < line.free_nodes(); ++n) {
      const WaterAt a = water_at(s.water, Vector3d(shape.data() + 3 * n), 0.0);
      water.insert(water.end(), {a.u.x(), a.u.y(), a.u.z()});
    }
    const WaterAt top = water_at(s.water, rf, 0.0);
    water.insert(water.end(), {top.u.x(), top.u.y(), top.u.z()});
    const LineRest rest = line_at_rest(line, rf, water.data(), std::move(shape));
    std::copy(rest.r.begin(), rest.r.end(), x.y.begin() + static_cast<long>(s.line_offset[kind]));
  }
  return x;
}

BodyPose body_pose(const MooredSystem& s, const MooredState& x) {
  BodyPose p;
  if (s.body_free) {
    p.position = Vector3d(x.y.data());
    p.attitude = Quaterniond(x.y[3], x.y[4], x.y[5], x.y[6]).normalized();
    p.velocity = Vector3d(x.y.data() + 7);
    p.angular_velocity = Vector3d(x.y.data() + 10);
    return p;
  }
  const SimulationCase& c = s.mc->sim;
  const BodyKinematics k = body_kinematics(c.body_motion, x.time);
  Vector3d v;
  prescribed_point(s, x.time, Vector3d::Zero(), p.position, v);
  Matrix3d R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = k.rotation[i][j];
  p.attitude = Quaterniond(R);
  p.velocity = Vector3d(k.velocity);
  p.angular_velocity = Vector3d(k.angular_velocity);
  return p;
}

LoadBreakdown load_breakdown(const MooredSystem& s, const MooredState& x, const HeldLoads& held) {
  const MooredCase& mc = *s.mc;
  LoadBreakdown b;
  b.rotor = held.rotor;
  b.members = held.members;
  const BodyPose pose = body_pose(s, x);
  if (mc.body) b.hydrostatic = weight_and_buoyancy(mc.body->rigid, pose.attitude, s.fluid);
  if (!mc.mooring) return b;
  const Matrix3d Rt = pose.attitude.toRotationMatrix().transpose();
  std::vector<double> scratch;
  for (std::size_t k = 0; k < mc.mooring->lines.size(); ++k) {
    Vector3d rf, vf;
    fairlead_of(s, x.time, x.y.data(), k, rf, vf);
    const Vector3d& xb = mc.mooring->lines[k].fairlead;
    const int kind = s.line_kind[k];
    Vector3d force;
    if (kind >= 0) {
      const LumpedLine& line = s.lumped[kind];
      const std::size_t off = s.line_offset[kind], n3 = 3 * static_cast<std::size_t>(line.free_nodes());
      scratch.resize(n3);
      const double* water = held.line_water.empty() ? nullptr : held.line_water[kind].data();
      const FairleadLoad L = line_accelerations(line, x.y.data() + off, x.y.data() + off + n3, rf, vf, water, scratch.data());
      force = L.force;
      b.fairlead_tension.push_back(L.fairlead_tension);
      b.anchor_tension.push_back(L.anchor_tension);
      b.laid.push_back(std::nan(""));
    } else {
      const CatenaryLoads c = catenary_loads(s.catenary[-1 - kind], mc.mooring->lines[k].anchor, rf);
      if (!c.solution.converged()) catenary_failed(k, c);
      force = c.on_fairlead;
      b.fairlead_tension.push_back(std::hypot(c.solution.h, c.solution.v));
      b.anchor_tension.push_back(std::hypot(c.solution.anchor_h, c.solution.anchor_v));
      b.laid.push_back(c.solution.laid);
    }
    b.lines += point_load(xb, Rt * force);
  }
  return b;
}

void advance_moored(const MooredSystem& s, MooredState& x, const HeldLoads& held, double dt, Rk4Workspace& w) {
  if (w.y.size() != s.size) w = Rk4Workspace(s.size);
  const int n = std::max(1, static_cast<int>(std::lround(dt / s.sub_step)));
  const double h = dt / n;
  for (int k = 0; k < n; ++k) {
    rk4_step(x.time, h, x.y, w, [&](double t, const double* y, double* d) { moored_rates(s, t, y, held, d); });
    x.time += h;
    if (s.body_free) {
      const Quaterniond q = Quaterniond(x.y[3], x.y[4], x.y[5], x.y[6]).normalized();
      x.y[3] = q.w(), x.y[4] = q.x(), x.y[5] = q.y(), x.y[6] = q.z();
    }
  }
}

double body_energy(const MooredSystem& s, const MooredState& x) {
  const BodyPose p = body_pose(s, x);
  Vector6d nu;
  nu << p.velocity, p.angular_velocity;
  return 0.5 * nu.dot(s.mass * nu) + hydrostatic_energy(s.mc->body->rigid, p.position, p.attitude, s.fluid);
}

BodyKinematics rotor_kinematics(const MooredSystem& s, const BodyPose& p) {
  BodyKinematics k;
  k.moving = true;
  const Vector3d offset = p.position - Vector3d(0.0, 0.0, -s.water.hub_depth);
  const Matrix3d R = p.attitude.toRotationMatrix();
  for (int i = 0; i < 3; ++i) {
    k.offset[i] = offset[i];
    k.velocity[i] = p.velocity[i];
    k.angular_velocity[i] = p.angular_velocity[i];
    for (int j = 0; j < 3; ++j) k.rotation[i][j] = R(i, j);
  }
  return k;
}

}  // namespace hydrobem
