// Checks on incoming messages shared by the ROS wrappers: a message with a NaN or inf anywhere is
// rejected before it reaches a core library.
#pragma once

#include <cmath>

#include "deck_landing/AttitudeCommand.h"
#include "deck_landing/StateEstimate.h"

namespace deck_landing {
namespace ros_checks {

/// True when every floating-point field of the estimate is finite.
inline bool allFinite(const StateEstimate& e) {
  const double scalars[] = {e.x_l,
                            e.y_l,
                            e.z_l,
                            e.vx_l,
                            e.vy_l,
                            e.vz_l,
                            e.roll,
                            e.pitch,
                            e.yaw,
                            e.approach_heading,
                            e.approach_distance,
                            e.deck_heave,
                            e.deck_heave_rate};
  for (double value : scalars) {
    if (!std::isfinite(value))
      return false;
  }
  for (double value : e.covariance) {
    if (!std::isfinite(value))
      return false;
  }
  return true;
}

/// True when every field of the command is finite.
inline bool allFinite(const AttitudeCommand& c) {
  return std::isfinite(c.roll) && std::isfinite(c.pitch) && std::isfinite(c.yaw_rate) &&
         std::isfinite(c.vertical_speed);
}

}  // namespace ros_checks
}  // namespace deck_landing
