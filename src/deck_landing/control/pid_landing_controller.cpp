#include "deck_landing/control/pid_landing_controller.h"


#include <pluginlib/class_list_macros.hpp>

#include "deck_landing/control/param_loading.h"

namespace deck_landing {

control::LandingParams PidLandingController::fromConfig(const PidLandingControllerConfig& c) const {
  control::LandingParams p;
  p.x = DECK_LANDING_GAINS_FROM_CONFIG(c, x);
  p.y = DECK_LANDING_GAINS_FROM_CONFIG(c, y);
  p.yaw = DECK_LANDING_GAINS_FROM_CONFIG(c, yaw);
  p.altitude = DECK_LANDING_GAINS_FROM_CONFIG(c, altitude);
  p.descent_rate_mps = c.descent_rate_mps;
  p.deck_heading_rad = c.deck_heading_rad;
  return p;
}

PidLandingControllerConfig PidLandingController::toConfig(const control::LandingParams& p) const {
  PidLandingControllerConfig c = PidLandingControllerConfig::__getDefault__();
  DECK_LANDING_GAINS_TO_CONFIG(p.x, c, x);
  DECK_LANDING_GAINS_TO_CONFIG(p.y, c, y);
  DECK_LANDING_GAINS_TO_CONFIG(p.yaw, c, yaw);
  DECK_LANDING_GAINS_TO_CONFIG(p.altitude, c, altitude);
  c.descent_rate_mps = p.descent_rate_mps;
  c.deck_heading_rad = p.deck_heading_rad;
  return c;
}

void PidLandingController::logParams(const control::LandingParams& p) {
  ROS_INFO(
      "%s: x PID (%g, %g, %g) and y PID (%g, %g, %g) limit %g / %g rad; yaw PID (%g, %g, "
      "%g) limit %g rad/s; altitude PID (%g, %g, %g) limit %g m/s; descent %g m/s; deck "
      "heading %g rad",
      nodeHandle().getNamespace().c_str(), p.x.kp, p.x.ki, p.x.kd, p.y.kp, p.y.ki, p.y.kd,
      p.x.output_limit, p.y.output_limit, p.yaw.kp, p.yaw.ki, p.yaw.kd, p.yaw.output_limit,
      p.altitude.kp, p.altitude.ki, p.altitude.kd, p.altitude.output_limit, p.descent_rate_mps,
      p.deck_heading_rad);
}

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
