// The part the PID controller plugins (PidApproachController, PidLandingController) share: a
// FlightController around one ROS-free control law, whose parameters come from ~<name>/ (every
// field the core's visitFields() names), are validated before the dynamic_reconfigure server
// starts (it would clamp a bad value silently) and are retuned live, a bad set being rejected and
// the values in effect published back. The law is shared with the reconfigure callback under one
// lock. The config's entries are named as the fields, so visitFields() maps them both ways
// (ros/reconfigure_fields.h); a plugin derives from it and supplies only computeCommand().
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>
#include <boost/thread/recursive_mutex.hpp>

#include "deck_landing/control/attitude_setpoint.h"
#include "deck_landing/control/flight_controller.h"
#include "deck_landing/control/param_loading.h"
#include "deck_landing/ros/reconfigure_fields.h"
#include "deck_landing/ros/strict_params.h"

namespace deck_landing {

/// `Law`: a control law with a Params type, params(), setParams(), update() and reset();
/// `Config`: its dynamic_reconfigure config.
template <typename Law, typename Config>
class LawController : public FlightController {
 public:
  using Params = typename Law::Params;

  /// The parameters in effect.
  Params params() const {
    boost::recursive_mutex::scoped_lock lock(mutex_);
    return law_.params();
  }

 protected:
  LawController() = default;

  /// One step of the law, under the lock the reconfigure callback takes too.
  template <typename Input>
  auto updateLaw(const Input& input) {
    boost::recursive_mutex::scoped_lock lock(mutex_);
    return law_.update(input);
  }

  /// The law's set-point as the message's channels.
  static AttitudeCommand toCommand(const control::AttitudeSetpoint& setpoint) {
    AttitudeCommand command;
    command.roll = setpoint.roll_rad;
    command.pitch = setpoint.pitch_rad;
    command.yaw_rate = setpoint.yaw_rate_radps;
    command.vertical_speed = setpoint.vertical_speed_mps;
    return command;
  }

  void onInitialize() override {
    ros::NodeHandle& nh = nodeHandle();
    Params p;
    // visitFields(Params&, ...) is the law's, in control::, found through its argument.
    strict_params::rejectUnknown(nh, control_params::loadFields(nh, &p), "config/controllers.yaml");
    control_params::validate(nh, p);  // before the server, which would clamp silently
    law_.setParams(p);
    ROS_INFO("%s: %s", nh.getNamespace().c_str(), reconfigure_fields::describe(p).c_str());

    reconfigure_ = std::make_unique<dynamic_reconfigure::Server<Config>>(mutex_, nh);
    reconfigure_->updateConfig(reconfigure_fields::configFromParams<Config>(p));
    reconfigure_->setCallback(
        [this](Config& config, std::uint32_t level) { onReconfigure(config, level); });
  }

  void onReset() override {
    boost::recursive_mutex::scoped_lock lock(mutex_);
    law_.reset();
  }

 private:
  void onReconfigure(Config& config, std::uint32_t /*level*/) {
    boost::recursive_mutex::scoped_lock lock(mutex_);
    const Params p = reconfigure_fields::paramsFromConfig<Params>(config);
    std::string why;
    if (!p.isValid(&why)) {
      ROS_ERROR("%s: rejected a reconfiguration: %s", nodeHandle().getNamespace().c_str(),
                why.c_str());
      // The server publishes what is in effect.
      config = reconfigure_fields::configFromParams<Config>(law_.params());
      return;
    }
    law_.setParams(p);
  }

  mutable boost::recursive_mutex mutex_;  // the law, shared with the reconfigure callback
  Law law_;
  std::unique_ptr<dynamic_reconfigure::Server<Config>> reconfigure_;
};

}  // namespace deck_landing
