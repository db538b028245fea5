// The part the PID controller plugins (PidApproachController, PidLandingController) share: a
// FlightController around one ROS-free control law, whose parameters come from ~<name>/ (every
// field the core's visitFields() names), are validated before the dynamic_reconfigure server
// starts (it would clamp a bad value silently) and are retuned live, a bad set being rejected and
// the values in effect published back. The law is shared with the reconfigure callback under one
// lock. A plugin derives from it and supplies the conversions to and from its config, the
// start-up log line and computeCommand().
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

  /// Hook: the law's parameters from a reconfigure request (checked by the caller).
  virtual Params fromConfig(const Config& config) const = 0;
  /// Hook: the config showing `params` (fields the law has not keep the config's defaults).
  virtual Config toConfig(const Params& params) const = 0;
  /// Hook: logs the parameters in effect at start-up (one ROS_INFO line).
  virtual void logParams(const Params& params) = 0;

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
    visitFields(
        p, [&](const std::string& key, double& value) { control_params::load(nh, key, &value); });
    control_params::validate(nh, p);  // before the server, which would clamp silently
    law_.setParams(p);
    logParams(p);

    reconfigure_ = std::make_unique<dynamic_reconfigure::Server<Config>>(mutex_, nh);
    reconfigure_->updateConfig(toConfig(p));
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
    const Params p = fromConfig(config);
    std::string why;
    if (!p.isValid(&why)) {
      ROS_ERROR("%s: rejected a reconfiguration: %s", nodeHandle().getNamespace().c_str(),
                why.c_str());
      config = toConfig(law_.params());  // the server publishes what is in effect
      return;
    }
    law_.setParams(p);
  }

  mutable boost::recursive_mutex mutex_;  // the law, shared with the reconfigure callback
  Law law_;
  std::unique_ptr<dynamic_reconfigure::Server<Config>> reconfigure_;
};

}  // namespace deck_landing
