#pragma once
// The output channels of a simulation, in the time series' column order (issue 7's contract). Values are
// held in SI (rad, rad/s); dividing by `unit` gives the column's unit (deg, rpm) at the edge, the inverse of
// the case file's conversion, so 15° reads back as 15.
#include <array>
#include <cstddef>

namespace hydrobem {

enum class Channel {
  time, azimuth, rpm, current_speed, yaw, pitch, power, torque, thrust, fy, fz, tilt_moment, yaw_moment, cp, ct,
  mean_axial_induction, tau1, blade1_root_flap, blade1_root_edge, gyro_tilt, gyro_yaw, min_cavitation_margin,
  surface_elevation_hub, wave_u_hub, wave_w_hub,  // at the hub's actual position, earth frame (model.md §8)
  count
};
constexpr std::size_t channel_count = static_cast<std::size_t>(Channel::count);

struct ChannelInfo {
  const char* name;  // CSV column, SI unit suffix
  double unit;       // column value = SI value / unit (the SI size of one column unit)
};
const ChannelInfo& channel_info(std::size_t channel);

// One row: every channel in SI. NaN: unavailable (e.g. the cavitation margin without cp_min).
struct Outputs {
  std::array<double, channel_count> value{};
  double& operator[](Channel c) { return value[static_cast<std::size_t>(c)]; }
  double operator[](Channel c) const { return value[static_cast<std::size_t>(c)]; }
};

}  // namespace hydrobem
