#include "hydrobem/moored/run.hpp"

#include <cmath>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/moored/equilibrium.hpp"

namespace hydrobem {

using Eigen::Vector3d;

std::vector<std::string> moored_channel_names(const MooredCase& mc) {
  std::vector<std::string> n{"body_x_m", "body_y_m", "body_z_m", "body_roll_deg", "body_pitch_deg", "body_yaw_deg",
                             "body_vx_mps", "body_vy_mps", "body_vz_mps", "body_roll_rate_dps", "body_pitch_rate_dps",
                             "body_yaw_rate_dps"};
  if (mc.mooring)
    for (const MooringLine& l : mc.mooring->lines) {
      n.push_back("line_" + l.props.name + "_fairlead_tension_N");
      n.push_back("line_" + l.props.name + "_anchor_tension_N");
    }
  if (mc.body)  // the body's load breakdown about O in body axes (model.md §10)
    for (const char* part : {"rotor", "members", "lines", "weight_buoyancy"})
      for (const char* c : {"fx_N", "fy_N", "fz_N", "mx_Nm", "my_Nm", "mz_Nm"}) n.push_back(std::string("load_") + part + "_" + c);
  return n;
}

MooredDriver::MooredDriver(const MooredSystem& s, const Vector3d& position, const Eigen::Quaterniond& attitude)
    : s_(s), x_(initial_moored_state(s, position, attitude)), w_(s.size) {
  refresh();
}

Inputs MooredDriver::start(const SimulationCase& c) {
  Inputs in = inputs_at(c, 0.0);
  if (s_.body_free) in.body = rotor_kinematics(s_, body_pose(s_, x_));
  return in;
}

void MooredDriver::hold(const Outputs& o) {
  const SimulationCase& c = s_.mc->sim;
  HeldLoads& h = held_;
  h.members = at_state_.members;
  h.line_water = at_state_.line_water;  // copied into the storage it has
  h.omega = o[Channel::rpm];
  // The shaft passes the hydrodynamic torque when the speed is held, the generator's when the rotor is free.
  const double shaft = c.rotor_dof ? c.rotor_dof->generator.torque_at(h.omega) : o[Channel::torque];
  h.rotor << o[Channel::thrust], o[Channel::fy], o[Channel::fz], shaft, o[Channel::tilt_moment], o[Channel::yaw_moment];
  held_time_ = x_.time;
}

void MooredDriver::refresh() {
  const MooredCase& mc = *s_.mc;
  HeldLoads& h = at_state_;
  h.members.setZero();
  const BodyPose pose = body_pose(s_, x_);
  const double t = x_.time;
  if (mc.body) {
    Vector6d nu;
    nu << pose.velocity, pose.angular_velocity;
    const Eigen::Matrix3d Rt = pose.attitude.toRotationMatrix().transpose();
    for (const Member& m : mc.body->members) {
      strips_.clear();
      for (const Vector3d& cb : strip_centres(m)) {
        const WaterAt w = water_at(s_.water, pose.position + pose.attitude * cb, t);
        strips_.push_back({Rt * w.u, Rt * w.a});
      }
      h.members += member_loads(m, nu, strips_.data(), s_.fluid.density);
    }
  }
  if (mc.mooring) {
    h.line_water.resize(s_.lumped.size());
    for (std::size_t k = 0; k < mc.mooring->lines.size(); ++k) {
      const int kind = s_.line_kind[k];
      if (kind < 0) continue;
      const LumpedLine& line = s_.lumped[kind];
      std::vector<double>& water = h.line_water[kind];
      water.clear();
      const std::size_t off = s_.line_offset[kind];
      for (int n = 0; n < line.free_nodes(); ++n) {
        const WaterAt w = water_at(s_.water, Vector3d(x_.y.data() + off + 3 * n), t);
        water.insert(water.end(), {w.u.x(), w.u.y(), w.u.z()});
      }
      Vector3d rf = pose.position + pose.attitude * mc.mooring->lines[k].fairlead, vf;
      if (!s_.body_free) prescribed_point(s_, t, mc.mooring->lines[k].fairlead, rf, vf);
      const WaterAt w = water_at(s_.water, rf, t);
      water.insert(water.end(), {w.u.x(), w.u.y(), w.u.z()});
    }
  }
  breakdown_ = load_breakdown(s_, x_, h);
}

// The body stays submerged and the state finite (model.md §10): otherwise the run stops with the key to change.
void MooredDriver::check_state(double t) const {
  for (double v : x_.y)
    if (!std::isfinite(v))
      throw ModelLimit(s_.mc->mooring ? "/mooring/line_step_s" : "/time/step_s",
                       "the body's and lines' motion diverged by t = " + message_number(t) + " s: a smaller step (the lines' limit is " +
                           message_number(s_.stable_step) + " s)");
  if (!s_.body_free) return;
  const double top = x_.y[2] + s_.mc->sim.rotor.tip_radius;
  if (top > 0.0)
    throw ModelLimit("/body/initial/position_m", "at t = " + message_number(t) + " s the rotor's tips reach z = " + message_number(top) +
                                                     " m, above the mean surface: the body model holds fully submerged bodies only");
}

Inputs MooredDriver::next(const SimulationCase& c, const Inputs& now, const Outputs& now_out, double t_next) {
  if (!(held_time_ == now.time)) hold(now_out);
  pending_ = t_next;
  Inputs in = inputs_at(c, t_next);
  if (!s_.body_free) return in;  // the rotor's motion is prescribed: nothing to predict
  in.body = rotor_kinematics(s_, predict_pose(s_, x_, held_, t_next - now.time));
  return in;
}

void MooredDriver::advance_to(double t) {
  if (!(pending_ == t)) return;
  advance_moored(s_, x_, held_, t - x_.time, w_);
  x_.time = t;  // the sub-steps' sum, without its rounding
  pending_ = std::nan("");
  check_state(t);
  refresh();
}

std::function<void()> MooredDriver::beside() {
  return [this] { advance_to(pending_); };
}

bool MooredDriver::steady(const SimulationCase& c, double t, double& omega, double& power, double& thrust, bool& converged) {
  if (!s_.body_free) return false;  // lines on a prescribed body: the rotor's own steady state
  MooredCase m = *s_.mc;
  m.sim.pitch = Schedule::constant(c.pitch.at(t));
  const RotorSpeedRule rule = c.rotor_dof ? RotorSpeedRule{RotorSpeedRule::Kind::generator, 0.0}
                                          : RotorSpeedRule{RotorSpeedRule::Kind::rpm, c.rotor_speed.at(t)};
  const Equilibrium e = moored_equilibrium(m, c.current_speed.at(t), rule, m.body->start.position, m.body->start.attitude);
  omega = e.omega, power = e.rotor.power, thrust = e.rotor.thrust, converged = e.converged;
  return true;
}

std::vector<double> MooredDriver::row(const Outputs& o) {
  advance_to(pending_);  // done beside the step already, when the run goes through simulate()
  hold(o);  // the next step's, too (the same state and outputs)
  const BodyPose p = body_pose(s_, x_);
  LoadBreakdown& b = breakdown_;
  b.rotor = held_.rotor;
  const Vector3d rpy = roll_pitch_yaw(p.attitude) / deg, v = p.attitude * p.velocity, w = p.angular_velocity / deg;
  std::vector<double> r{p.position.x(), p.position.y(), p.position.z(), rpy.x(), rpy.y(), rpy.z(), v.x(), v.y(), v.z(),
                        w.x(), w.y(), w.z()};
  for (std::size_t k = 0; k < b.fairlead_tension.size(); ++k) r.insert(r.end(), {b.fairlead_tension[k], b.anchor_tension[k]});
  if (s_.mc->body)
    for (const Vector6d* part : {&b.rotor, &b.members, &b.lines, &b.hydrostatic}) r.insert(r.end(), part->data(), part->data() + 6);
  return r;
}

MooredSummary simulate_moored(const MooredCase& mc, const MooredHooks& hooks) {
  const BodyStart start = mc.body ? mc.body->start : BodyStart{};
  return simulate_moored(mc, start.position, start.attitude, hooks);
}

MooredSummary simulate_moored(const MooredCase& mc, const Vector3d& position, const Eigen::Quaterniond& attitude,
                              const MooredHooks& hooks) {
  const MooredSystem s = make_moored_system(mc);
  MooredDriver driver(s, position, attitude);
  const SimulationCase& c = mc.sim;
  const double end = step_time(step_count(c.time), c.time.step);
  const double t0 = c.summary_window ? (*c.summary_window)[0] : 0.75 * end, t1 = c.summary_window ? (*c.summary_window)[1] : end;
  std::vector<WindowStats> stats(moored_channel_names(mc).size(), WindowStats(t0, t1));
  RunHooks rh;
  rh.progress = hooks.progress;
  // Every step feeds the statistics; the caller's row hook sees every output_every-th, as simulate()'s.
  std::vector<double> extra;
  rh.step = [&](const Outputs& o) {
    extra = driver.row(o);
    for (std::size_t k = 0; k < extra.size(); ++k) stats[k].add(o[Channel::time], extra[k]);
  };
  if (hooks.row) rh.row = [&](const Outputs& o) { hooks.row(o, extra); };
  MooredSummary out;
  out.rotor = simulate(c, rh, &driver);
  for (const WindowStats& w : stats) out.extra.push_back(w.stats());
  return out;
}

}  // namespace hydrobem
