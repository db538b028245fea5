// The four control channels a law produces, as plain numbers (the ROS-free twin of
// msg/AttitudeCommand.msg, with the same sign conventions; paper Sec. 2.1.1, Eqs. 1-4).
//
// ROS-free: std only.
#pragma once

#include <algorithm>
#include <cmath>

namespace deck_landing {
namespace control {

struct AttitudeSetpoint {
  double roll_rad = 0.0;            ///< u1: positive rolls right, moves toward +y_B [rad]
  double pitch_rad = 0.0;           ///< u2: positive is nose up, moves toward -x_B [rad]
  double yaw_rate_radps = 0.0;      ///< u3: positive turns right (about z_B, down) [rad/s]
  double vertical_speed_mps = 0.0;  ///< u4: positive climbs [m/s]

  /// True when every channel is finite.
  bool isFinite() const {
    return std::isfinite(roll_rad) && std::isfinite(pitch_rad) && std::isfinite(yaw_rate_radps) &&
           std::isfinite(vertical_speed_mps);
  }
};

/// True when every channel is exactly zero: the AR.Drone's hover command, which its firmware
/// flies as a hold over the ground (ardrone_autonomy: an all-zero cmd_vel).
inline bool isHoverCommand(const AttitudeSetpoint& c) {
  return c.roll_rad == 0.0 && c.pitch_rad == 0.0 && c.yaw_rate_radps == 0.0 &&
         c.vertical_speed_mps == 0.0;
}

/// The platform's limits, applied to every command whatever law produced it.
struct CommandLimits {
  double max_tilt_rad = 0.35;           ///< |roll| and |pitch| [rad], > 0
  double max_yaw_rate_radps = 1.5;      ///< |yaw rate| [rad/s], > 0
  double max_vertical_speed_mps = 1.0;  ///< |vertical speed| [m/s], > 0
};

/// `command` with each channel clamped to `limits`; a non-finite channel becomes 0.
inline AttitudeSetpoint saturate(const AttitudeSetpoint& command, const CommandLimits& limits) {
  auto clamp = [](double value, double limit) {
    return std::isfinite(value) ? std::clamp(value, -limit, limit) : 0.0;
  };
  AttitudeSetpoint out;
  out.roll_rad = clamp(command.roll_rad, limits.max_tilt_rad);
  out.pitch_rad = clamp(command.pitch_rad, limits.max_tilt_rad);
  out.yaw_rate_radps = clamp(command.yaw_rate_radps, limits.max_yaw_rate_radps);
  out.vertical_speed_mps = clamp(command.vertical_speed_mps, limits.max_vertical_speed_mps);
  return out;
}

}  // namespace control
}  // namespace deck_landing
