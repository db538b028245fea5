#include "deck_landing/control/pid_approach_controller.h"

#include <cmath>

#include <pluginlib/class_list_macros.hpp>

#include "deck_landing/control/param_loading.h"

namespace deck_landing {

control::ApproachParams PidApproachController::fromConfig(
    const PidApproachControllerConfig& c) const {
  control::ApproachParams p;
  p.heading = DECK_LANDING_GAINS_FROM_CONFIG(c, heading);
  p.distance = DECK_LANDING_GAINS_FROM_CONFIG(c, distance);
  p.altitude = DECK_LANDING_GAINS_FROM_CONFIG(c, altitude);
  p.align_threshold_rad = c.align_threshold_rad;
  p.align_hysteresis_rad = c.align_hysteresis_rad;
  p.align_lateral_m = c.align_lateral_m;
  p.min_forward_pitch_rad = c.min_forward_pitch_rad;
  p.descend_u_px = c.descend_u_px;
  p.descent_rate_mps = c.descent_rate_mps;
  p.min_altitude_m = c.min_altitude_m;
  return p;
}

PidApproachControllerConfig PidApproachController::toConfig(
    const control::ApproachParams& p) const {
  PidApproachControllerConfig c = PidApproachControllerConfig::__getDefault__();
  DECK_LANDING_GAINS_TO_CONFIG(p.heading, c, heading);
  DECK_LANDING_GAINS_TO_CONFIG(p.distance, c, distance);
  DECK_LANDING_GAINS_TO_CONFIG(p.altitude, c, altitude);
  c.align_threshold_rad = p.align_threshold_rad;
  c.align_hysteresis_rad = p.align_hysteresis_rad;
  c.align_lateral_m = p.align_lateral_m;
  c.min_forward_pitch_rad = p.min_forward_pitch_rad;
  c.descend_u_px = p.descend_u_px;
  c.descent_rate_mps = p.descent_rate_mps;
  c.min_altitude_m = p.min_altitude_m;
  return c;
}

void PidApproachController::logParams(const control::ApproachParams& p) {
  ROS_INFO(
      "%s: heading PID (%g, %g, %g) limit %g rad/s; forward while |psi| < %g rad or "
      "< %g m across the track; distance "
      "PID (%g, %g, %g) limit %g rad; altitude PID (%g, %g, %g) limit %g m/s; descend above "
      "u = %g px at %g m/s to >= %g m",
      nodeHandle().getNamespace().c_str(), p.heading.kp, p.heading.ki, p.heading.kd,
      p.heading.output_limit, p.align_threshold_rad, p.align_lateral_m, p.distance.kp,
      p.distance.ki, p.distance.kd, p.distance.output_limit, p.altitude.kp, p.altitude.ki,
      p.altitude.kd, p.altitude.output_limit, p.descend_u_px, p.descent_rate_mps, p.min_altitude_m);
}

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
