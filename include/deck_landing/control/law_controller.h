// The part the PID controller plugins (PidApproachController, PidLandingController) share: a
// FlightController around one ROS-free control law, whose parameters come from ~<name>/ through
// the core's field list (fieldList(Params&): a misspelt key, a value of another type or out of its
// bounds stops start-up naming it, ros/field_loading_ros.h), are validated before the
// dynamic_reconfigure server starts (it would clamp a bad value silently) and are retuned live, a
// bad set being rejected and the values in effect published back. The law is shared with the
// reconfigure callback under one lock. The config's entries are named as the fields, so the same
// list maps them both ways (ros/reconfigure_fields.h); a plugin derives from it and supplies only
// computeCommand().
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>
#include <boost/thread/recursive_mutex.hpp>

#include "deck_landing/control/attitude_setpoint.h"
#include "deck_landing/control/flight_controller.h"
#include "deck_landing/params/field_list.h"
#include "deck_landing/ros/field_loading_ros.h"
#include "deck_landing/ros/reconfigure_fields.h"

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
    // fieldList(Params&) is the law's, in control::, found through its argument.
    const params::FieldList list = fieldList(p);
    field_loading::loadFields(nh, kWho, {&list});
    std::string why;
    if (!p.isValid(&why))  // the checks that relate fields; before the server, which would clamp
      field_loading::failOnProblem(nh, kWho, why);
    law_.setParams(p);
    ROS_INFO("%s: %s", nh.getNamespace().c_str(), reconfigure_fields::describe(list).c_str());

    reconfigure_ = std::make_unique<dynamic_reconfigure::Server<Config>>(mutex_, nh);
    reconfigure_->updateConfig(configOf(p));
    reconfigure_->setCallback(
        [this](Config& config, std::uint32_t level) { onReconfigure(config, level); });
  }

  void onReset() override {
    boost::recursive_mutex::scoped_lock lock(mutex_);
    law_.reset();
  }

 private:
  static constexpr const char* kWho = "controller";

  static Config configOf(Params p) {
    return reconfigure_fields::configFromFields<Config>(fieldList(p), kWho);
  }

  void onReconfigure(Config& config, std::uint32_t /*level*/) {
    boost::recursive_mutex::scoped_lock lock(mutex_);
    Params p = law_.params();
    reconfigure_fields::fieldsFromConfig(config, fieldList(p), kWho);
    std::string why;
    if (!p.isValid(&why)) {
      ROS_ERROR("%s: rejected a reconfiguration: %s", nodeHandle().getNamespace().c_str(),
                why.c_str());
      // The server publishes what is in effect.
      config = configOf(law_.params());
      return;
    }
    law_.setParams(p);
  }

  mutable boost::recursive_mutex mutex_;  // the law, shared with the reconfigure callback
  Law law_;
  std::unique_ptr<dynamic_reconfigure::Server<Config>> reconfigure_;
};

}  // namespace deck_landing
