#include "hydrobem/unsteady/channels.hpp"

#include "hydrobem/core/constants.hpp"

namespace hydrobem {

const ChannelInfo& channel_info(std::size_t c) {
  static constexpr double rpm = 2.0 * pi / 60.0;  // the case file's (and the CLI's) conversions
  static constexpr ChannelInfo info[channel_count] = {
      {"time_s", 1.0}, {"azimuth_deg", deg}, {"rpm", rpm}, {"current_speed_mps", 1.0}, {"yaw_deg", deg},
      {"pitch_deg", deg}, {"power_W", 1.0}, {"torque_Nm", 1.0}, {"thrust_N", 1.0}, {"fy_N", 1.0}, {"fz_N", 1.0},
      {"tilt_moment_Nm", 1.0}, {"yaw_moment_Nm", 1.0}, {"cp", 1.0}, {"ct", 1.0}, {"mean_axial_induction", 1.0},
      {"tau1_s", 1.0}, {"blade1_root_flap_Nm", 1.0}, {"blade1_root_edge_Nm", 1.0}, {"gyro_tilt_Nm", 1.0},
      {"gyro_yaw_Nm", 1.0}, {"min_cavitation_margin", 1.0}, {"surface_elevation_hub_m", 1.0}, {"wave_u_hub_mps", 1.0},
      {"wave_w_hub_mps", 1.0}};
  return info[c];
}

}  // namespace hydrobem
