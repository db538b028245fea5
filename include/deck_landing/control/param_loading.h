// Reading parameters for the controllers and the mission: a present key must be a number; a
// missing key keeps the core's documented default. Either way the value in effect is logged
// (debug).
#pragma once

#include <set>
#include <stdexcept>
#include <string>

#include <ros/ros.h>

#include "deck_landing/control/pid.h"

namespace deck_landing {
namespace control_params {

/// `*value` from `nh`/`key` when present; throws std::invalid_argument naming the parameter
/// when it is present but not a number.
inline void load(const ros::NodeHandle& nh, const std::string& key, double* value) {
  XmlRpc::XmlRpcValue raw;
  if (nh.getParam(key, raw)) {
    if (raw.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
      *value = static_cast<double>(raw);
    } else if (raw.getType() == XmlRpc::XmlRpcValue::TypeInt) {
      *value = static_cast<int>(raw);
    } else {
      throw std::invalid_argument("parameter " + nh.resolveName(key) + " must be a number");
    }
  }
  ROS_DEBUG("%s = %g", nh.resolveName(key).c_str(), *value);
}

/// Every field visitFields(Params&, ...) names, from `nh` as load() reads one; returns their keys
/// (for strict_params::rejectUnknown).
template <typename Params>
std::set<std::string> loadFields(const ros::NodeHandle& nh, Params* params) {
  std::set<std::string> keys;
  visitFields(*params, [&](const std::string& key, double& value) {
    keys.insert(key);
    load(nh, key, &value);
  });
  return keys;
}

/// Throws std::invalid_argument "parameter <ns>/<why>" when `params` is not valid; the core's
/// `why` starts with the parameter's name.
template <typename Params>
void validate(const ros::NodeHandle& nh, const Params& params) {
  std::string why;
  if (!params.isValid(&why)) {
    throw std::invalid_argument("parameter " + nh.getNamespace() + "/" + why);
  }
}

}  // namespace control_params
}  // namespace deck_landing
