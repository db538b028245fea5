#include "deck_landing/control/pid_landing_controller.h"

#include <pluginlib/class_list_macros.hpp>

namespace deck_landing {

AttitudeCommand PidLandingController::computeCommand(const ros::Time& time, const ros::Duration& dt,
                                                     const StateEstimate& estimate,
                                                     const ControlTarget& target) {
  control::LandingInput in;
  in.time_s = time.toSec();
  in.dt_s = dt.toSec();
  in.position_valid = estimate.position_valid;
  in.x_l_m = estimate.x_l;
  in.y_l_m = estimate.y_l;
  in.yaw_valid = estimate.yaw_valid;
  in.yaw_rad = estimate.yaw;
  in.altitude_valid = estimate.altitude_valid;
  in.altitude_m = estimate.z_l;
  in.descend = target.descend;
  in.hover_altitude_m = target.hover_altitude_m;
  in.commit_height_m = target.commit_height_m;

  const control::LandingOutput out = updateLaw(in);
  status_.finished = out.land_requested;
  status_.altitude_setpoint_m = out.altitude_setpoint_m;
  status_.detail = out.land_requested   ? "commit"
                   : !in.position_valid ? "no_position"
                   : in.descend         ? "descending"
                                        : "hovering";
  return toCommand(out.command);
}

}  // namespace deck_landing

PLUGINLIB_EXPORT_CLASS(deck_landing::PidLandingController, deck_landing::FlightController)
