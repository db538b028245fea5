// The four control channels a law produces, as plain numbers (the ROS-free twin of
// msg/AttitudeCommand.msg, with the same sign conventions; paper Sec. 2.1.1, Eqs. 1-4).
//
// ROS-free: std only.
#pragma once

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

}  // namespace control
}  // namespace deck_landing
