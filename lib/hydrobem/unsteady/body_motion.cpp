#include "hydrobem/unsteady/body_motion.hpp"

#include <cmath>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/core/interp.hpp"

namespace hydrobem {

namespace {

// Positions q and rates q' of the six DOFs at t.
void sample(const BodyMotion& m, double t, double q[6], double dq[6]) {
  for (int k = 0; k < 6; ++k) q[k] = dq[k] = 0.0;
  if (m.kind == BodyMotion::Kind::harmonic) {
    for (const auto& h : m.harmonics) {
      const double w = 2.0 * pi / h.period, arg = w * t + h.phase;
      q[static_cast<int>(h.dof)] += h.amplitude * std::sin(arg);
      dq[static_cast<int>(h.dof)] += h.amplitude * w * std::cos(arg);
    }
  } else if (m.kind == BodyMotion::Kind::table) {
    const auto& tt = m.table.time;
    const std::size_t n = tt.size();
    const Segment s = locate(tt, t);
    for (int k = 0; k < 6; ++k) {
      const auto& y = m.table.dof[k];
      q[k] = lerp_at(y, s);
      // Central differences at the samples (one-sided at the ends), then linear in time between them.
      const auto rate = [&](std::size_t i) {
        const std::size_t lo = i == 0 ? 0 : i - 1, hi = i + 1 == n ? n - 1 : i + 1;
        return (y[hi] - y[lo]) / (tt[hi] - tt[lo]);
      };
      dq[k] = t <= tt.front() || t >= tt.back() ? 0.0 : rate(s.i) + s.t * (rate(s.i + 1) - rate(s.i));
    }
  }
}

}  // namespace

BodyKinematics body_kinematics(const BodyMotion& m, double t) {
  BodyKinematics k;
  if (m.kind == BodyMotion::Kind::fixed || m.kind == BodyMotion::Kind::external) return k;
  double q[6], dq[6];
  sample(m, t, q, dq);
  k.moving = true;
  const double cr = std::cos(q[3]), sr = std::sin(q[3]), cp = std::cos(q[4]), sp = std::sin(q[4]);
  const double cy = std::cos(q[5]), sy = std::sin(q[5]);
  // R = Rz(yaw) Ry(pitch) Rx(roll): rotor frame → mean frame.
  const double R[3][3] = {{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
                          {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
                          {-sp, cp * sr, cp * cr}};
  for (int i = 0; i < 3; ++i) {
    k.offset[i] = q[i];
    for (int j = 0; j < 3; ++j) k.rotation[i][j] = R[i][j];
  }
  // Hub velocity and angular velocity in the rotor frame: v_rotor = Rᵀ v_mean; for ZYX angles
  // ω_body = (roll' − yaw' sin pitch, pitch' cos roll + yaw' cos pitch sin roll, −pitch' sin roll + yaw' cos pitch cos roll).
  for (int i = 0; i < 3; ++i) k.velocity[i] = R[0][i] * dq[0] + R[1][i] * dq[1] + R[2][i] * dq[2];
  k.angular_velocity[0] = dq[3] - dq[5] * sp;
  k.angular_velocity[1] = dq[4] * cr + dq[5] * cp * sr;
  k.angular_velocity[2] = -dq[4] * sr + dq[5] * cp * cr;
  return k;
}

BodyKinematics extrapolated(const BodyKinematics& k, double dt) {
  if (!k.moving) return k;
  BodyKinematics out = k;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.offset[i] += k.rotation[i][j] * k.velocity[j] * dt;
  const double* w = k.angular_velocity;
  const double rate = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]), angle = rate * dt;
  if (!(rate > 0.0)) return out;
  const double u[3] = {w[0] / rate, w[1] / rate, w[2] / rate}, c = std::cos(angle), s = std::sin(angle);
  double E[3][3];  // exp([ω]× dt) = c I + s [u]× + (1 − c) u uᵀ
  const double ux[3][3] = {{0, -u[2], u[1]}, {u[2], 0, -u[0]}, {-u[1], u[0], 0}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) E[i][j] = (i == j ? c : 0.0) + s * ux[i][j] + (1.0 - c) * u[i] * u[j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double sum = 0.0;
      for (int m = 0; m < 3; ++m) sum += k.rotation[i][m] * E[m][j];
      out.rotation[i][j] = sum;
    }
  return out;
}

}  // namespace hydrobem
