#include "deck_landing/control/pid_approach_controller.h"

#include <cmath>

#include <pluginlib/class_list_macros.hpp>

namespace deck_landing {

AttitudeCommand PidApproachController::computeCommand(const ros::Time&, const ros::Duration& dt,
                                                      const StateEstimate& estimate,
                                                      const ControlTarget& target) {
  control::ApproachInput in;
  in.dt_s = dt.toSec();
  in.approach_valid = estimate.approach_valid;
  in.heading_rad = estimate.approach_heading;
  in.distance_m = estimate.approach_distance;
  in.altitude_valid = estimate.altitude_valid;
  in.altitude_m = estimate.z_l;
  in.leds_found = target.leds_found;
  in.led_u_px = target.led_u_px;

  const control::ApproachOutput out = updateLaw(in);
  status_.finished = out.switch_to_bottom_camera;
  status_.altitude_setpoint_m = in.altitude_valid ? out.altitude_setpoint_m : std::nan("");
  status_.detail = !in.approach_valid            ? "no_estimate"
                   : out.switch_to_bottom_camera ? "switch"
                   : !out.aligned                ? "aligning"
                   : out.descending              ? "descending"
                                                 : "approaching";
  return toCommand(out.command);
}

}  // namespace deck_landing

PLUGINLIB_EXPORT_CLASS(deck_landing::PidApproachController, deck_landing::FlightController)
