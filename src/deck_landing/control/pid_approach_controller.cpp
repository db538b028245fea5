#include "deck_landing/control/pid_approach_controller.h"

#include <cmath>
#include <stdexcept>

#include <pluginlib/class_list_macros.hpp>

#include "deck_landing/control/param_loading.h"

namespace deck_landing {

namespace {
control::ApproachParams fromConfig(const PidApproachControllerConfig& c) {
  control::ApproachParams p;
  p.heading = DECK_LANDING_GAINS_FROM_CONFIG(c, heading);
  p.distance = DECK_LANDING_GAINS_FROM_CONFIG(c, distance);
  p.altitude = DECK_LANDING_GAINS_FROM_CONFIG(c, altitude);
  p.align_threshold_rad = c.align_threshold_rad;
  p.align_hysteresis_rad = c.align_hysteresis_rad;
  p.min_forward_pitch_rad = c.min_forward_pitch_rad;
  p.descend_u_px = c.descend_u_px;
  p.descent_rate_mps = c.descent_rate_mps;
  p.min_altitude_m = c.min_altitude_m;
  return p;
}

PidApproachControllerConfig toConfig(const control::ApproachParams& p) {
  PidApproachControllerConfig c = PidApproachControllerConfig::__getDefault__();
  DECK_LANDING_GAINS_TO_CONFIG(p.heading, c, heading);
  DECK_LANDING_GAINS_TO_CONFIG(p.distance, c, distance);
  DECK_LANDING_GAINS_TO_CONFIG(p.altitude, c, altitude);
  c.align_threshold_rad = p.align_threshold_rad;
  c.align_hysteresis_rad = p.align_hysteresis_rad;
  c.min_forward_pitch_rad = p.min_forward_pitch_rad;
  c.descend_u_px = p.descend_u_px;
  c.descent_rate_mps = p.descent_rate_mps;
  c.min_altitude_m = p.min_altitude_m;
  return c;
}
}  // namespace

control::ApproachParams PidApproachController::params() const {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  return law_.params();
}

void PidApproachController::onInitialize() {
  ros::NodeHandle& nh = nodeHandle();
  control::ApproachParams p;
  control::visitFields(
      p, [&](const std::string& key, double& value) { control_params::load(nh, key, &value); });
  control_params::validate(nh, p);  // before the server, which would clamp silently
  law_.setParams(p);
  ROS_INFO(
      "%s: heading PID (%g, %g, %g) limit %g rad/s; forward while |psi| < %g rad; distance "
      "PID (%g, %g, %g) limit %g rad; altitude PID (%g, %g, %g) limit %g m/s; descend above "
      "u = %g px at %g m/s to >= %g m",
      nh.getNamespace().c_str(), p.heading.kp, p.heading.ki, p.heading.kd, p.heading.output_limit,
      p.align_threshold_rad, p.distance.kp, p.distance.ki, p.distance.kd, p.distance.output_limit,
      p.altitude.kp, p.altitude.ki, p.altitude.kd, p.altitude.output_limit, p.descend_u_px,
      p.descent_rate_mps, p.min_altitude_m);

  reconfigure_ =
      std::make_unique<dynamic_reconfigure::Server<PidApproachControllerConfig>>(mutex_, nh);
  reconfigure_->updateConfig(toConfig(p));
  reconfigure_->setCallback([this](PidApproachControllerConfig& config, uint32_t level) {
    onReconfigure(config, level);
  });
}

void PidApproachController::onReconfigure(PidApproachControllerConfig& config, uint32_t) {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  const control::ApproachParams p = fromConfig(config);
  std::string why;
  if (!p.isValid(&why)) {
    ROS_ERROR("%s: rejected a reconfiguration: %s", nodeHandle().getNamespace().c_str(),
              why.c_str());
    config = toConfig(law_.params());  // the server publishes what is in effect
    return;
  }
  law_.setParams(p);
}

void PidApproachController::onReset() {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  law_.reset();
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

  control::ApproachOutput out;
  {
    boost::recursive_mutex::scoped_lock lock(mutex_);
    out = law_.update(in);
  }
  status_.finished = out.switch_to_bottom_camera;
  status_.altitude_setpoint_m = in.altitude_valid ? out.altitude_setpoint_m : std::nan("");
  status_.detail = !in.approach_valid            ? "no_estimate"
                   : out.switch_to_bottom_camera ? "switch"
                   : !out.aligned                ? "aligning"
                   : out.descending              ? "descending"
                                                 : "approaching";
  AttitudeCommand command;
  command.roll = out.command.roll_rad;
  command.pitch = out.command.pitch_rad;
  command.yaw_rate = out.command.yaw_rate_radps;
  command.vertical_speed = out.command.vertical_speed_mps;
  return command;
}

}  // namespace deck_landing

PLUGINLIB_EXPORT_CLASS(deck_landing::PidApproachController, deck_landing::FlightController)
