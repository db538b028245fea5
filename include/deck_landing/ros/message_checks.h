// Checks on incoming messages shared by the ROS wrappers: a message with a NaN or inf anywhere is
// rejected before it reaches a core library, and an estimate must also be physically plausible
// (finite is not enough: z_l = -6.9e94 m is finite).
#pragma once

#include <cmath>
#include <string>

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

/// Physical bounds of a plausible state estimate: what the drone and its sensors can produce.
/// Far wider than any flight, so that a valid estimate never fails them.
struct EstimateBounds {
  double max_horizontal_m = 100.0;  ///< |x_l|, |y_l| [m] (the front camera sees ~15 m)
  double min_altitude_m = -0.5;     ///< z_l [m] (height above the deck; noise near touchdown)
  double max_altitude_m = 20.0;     ///< z_l [m] (the sonar reads up to 6 m)
  double max_speed_mps = 30.0;      ///< |vx_l|, |vy_l|, |vz_l| [m/s]
  double max_heave_m = 10.0;        ///< |deck_heave| [m]
  double max_heave_rate_mps = 20.0;  ///< |deck_heave_rate| [m/s]
  double max_distance_m = 100.0;     ///< |approach_distance| [m]
};

/// True when `e` is finite, its angles are wrapped (roll, yaw, approach heading in [-pi, pi],
/// pitch in [-pi/2, pi/2]), its covariance has a non-negative diagonal, and every quantity lies
/// within `bounds`; otherwise false and `why` names the first field that fails.
inline bool plausible(const StateEstimate& e, const EstimateBounds& bounds = EstimateBounds(),
                      std::string* why = nullptr) {
  constexpr double kAngleSlack = 1e-9;  // wrapping in float64 may land a hair beyond pi
  const struct {
    const char* name;
    double value, low, high;
  } checks[] = {
      {"x_l", e.x_l, -bounds.max_horizontal_m, bounds.max_horizontal_m},
      {"y_l", e.y_l, -bounds.max_horizontal_m, bounds.max_horizontal_m},
      {"z_l", e.z_l, bounds.min_altitude_m, bounds.max_altitude_m},
      {"vx_l", e.vx_l, -bounds.max_speed_mps, bounds.max_speed_mps},
      {"vy_l", e.vy_l, -bounds.max_speed_mps, bounds.max_speed_mps},
      {"vz_l", e.vz_l, -bounds.max_speed_mps, bounds.max_speed_mps},
      {"roll", e.roll, -M_PI - kAngleSlack, M_PI + kAngleSlack},
      {"pitch", e.pitch, -M_PI_2 - kAngleSlack, M_PI_2 + kAngleSlack},
      {"yaw", e.yaw, -M_PI - kAngleSlack, M_PI + kAngleSlack},
      {"approach_heading", e.approach_heading, -M_PI - kAngleSlack, M_PI + kAngleSlack},
      {"approach_distance", e.approach_distance, -bounds.max_distance_m, bounds.max_distance_m},
      {"deck_heave", e.deck_heave, -bounds.max_heave_m, bounds.max_heave_m},
      {"deck_heave_rate", e.deck_heave_rate, -bounds.max_heave_rate_mps,
       bounds.max_heave_rate_mps},
  };
  for (const auto& check : checks) {
    if (!(check.value >= check.low && check.value <= check.high)) {  // false for NaN
      if (why)
        *why = std::string(check.name) + " outside its plausible range";
      return false;
    }
  }
  for (int i = 0; i < 6; ++i) {
    const double variance = e.covariance[7 * i];
    if (!(variance >= 0.0) || !std::isfinite(variance)) {
      if (why)
        *why = "covariance diagonal " + std::to_string(i) + " negative or not finite";
      return false;
    }
  }
  for (double value : e.covariance) {
    if (!std::isfinite(value)) {
      if (why)
        *why = "covariance not finite";
      return false;
    }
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
