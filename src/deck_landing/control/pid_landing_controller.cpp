#include "deck_landing/control/pid_landing_controller.h"

#include <stdexcept>

#include <pluginlib/class_list_macros.hpp>

#include "deck_landing/control/param_loading.h"

namespace deck_landing {

namespace {
control::LandingParams fromConfig(const PidLandingControllerConfig& c) {
  control::LandingParams p;
  p.x = DECK_LANDING_GAINS_FROM_CONFIG(c, x);
  p.y = DECK_LANDING_GAINS_FROM_CONFIG(c, y);
  p.yaw = DECK_LANDING_GAINS_FROM_CONFIG(c, yaw);
  p.altitude = DECK_LANDING_GAINS_FROM_CONFIG(c, altitude);
  p.descent_rate_mps = c.descent_rate_mps;
  p.deck_heading_rad = c.deck_heading_rad;
  return p;
}

PidLandingControllerConfig toConfig(const control::LandingParams& p) {
  PidLandingControllerConfig c = PidLandingControllerConfig::__getDefault__();
  DECK_LANDING_GAINS_TO_CONFIG(p.x, c, x);
  DECK_LANDING_GAINS_TO_CONFIG(p.y, c, y);
  DECK_LANDING_GAINS_TO_CONFIG(p.yaw, c, yaw);
  DECK_LANDING_GAINS_TO_CONFIG(p.altitude, c, altitude);
  c.descent_rate_mps = p.descent_rate_mps;
  c.deck_heading_rad = p.deck_heading_rad;
  return c;
}
}  // namespace

control::LandingParams PidLandingController::params() const {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  return law_.params();
}

void PidLandingController::onInitialize() {
  ros::NodeHandle& nh = nodeHandle();
  control::LandingParams p;
  control::visitFields(
      p, [&](const std::string& key, double& value) { control_params::load(nh, key, &value); });
  control_params::validate(nh, p);  // before the server, which would clamp silently
  law_.setParams(p);
  ROS_INFO(
      "%s: x PID (%g, %g, %g) and y PID (%g, %g, %g) limit %g / %g rad; yaw PID (%g, %g, "
      "%g) limit %g rad/s; altitude PID (%g, %g, %g) limit %g m/s; descent %g m/s; deck "
      "heading %g rad",
      nh.getNamespace().c_str(), p.x.kp, p.x.ki, p.x.kd, p.y.kp, p.y.ki, p.y.kd, p.x.output_limit,
      p.y.output_limit, p.yaw.kp, p.yaw.ki, p.yaw.kd, p.yaw.output_limit, p.altitude.kp,
      p.altitude.ki, p.altitude.kd, p.altitude.output_limit, p.descent_rate_mps,
      p.deck_heading_rad);

  reconfigure_ =
      std::make_unique<dynamic_reconfigure::Server<PidLandingControllerConfig>>(mutex_, nh);
  reconfigure_->updateConfig(toConfig(p));
  reconfigure_->setCallback(
      [this](PidLandingControllerConfig& config, uint32_t level) { onReconfigure(config, level); });
}

void PidLandingController::onReconfigure(PidLandingControllerConfig& config, uint32_t) {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  const control::LandingParams p = fromConfig(config);
  std::string why;
  if (!p.isValid(&why)) {
    ROS_ERROR("%s: rejected a reconfiguration: %s", nodeHandle().getNamespace().c_str(),
              why.c_str());
    config = toConfig(law_.params());
    return;
  }
  law_.setParams(p);
}

void PidLandingController::onReset() {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  law_.reset();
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

  control::LandingOutput out;
  {
    boost::recursive_mutex::scoped_lock lock(mutex_);
    out = law_.update(in);
  }
  status_.finished = out.land_requested;
  status_.altitude_setpoint_m = out.altitude_setpoint_m;
  status_.detail = out.land_requested   ? "commit"
                   : !in.position_valid ? "no_position"
                   : in.descend         ? "descending"
                                        : "hovering";
  AttitudeCommand command;
  command.roll = out.command.roll_rad;
  command.pitch = out.command.pitch_rad;
  command.yaw_rate = out.command.yaw_rate_radps;
  command.vertical_speed = out.command.vertical_speed_mps;
  return command;
}

}  // namespace deck_landing

PLUGINLIB_EXPORT_CLASS(deck_landing::PidLandingController, deck_landing::FlightController)
