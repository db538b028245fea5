// Strict reading of a node's private parameters: a key the node does not know is an error, as is
// a value of the wrong type; the message names the parameter. For numbers see
// control/param_loading.h (control_params::load).
#pragma once

#include <algorithm>
#include <initializer_list>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <ros/ros.h>

namespace deck_landing {
namespace strict_params {

/// Throws std::invalid_argument naming the first parameter under `nh`'s namespace that is not
/// one of `known` or an entry of one (a map, or a namespace another part reads and checks, e.g.
/// the mission's "landing" for its controller); `where` says where they are listed.
inline void rejectUnknown(const ros::NodeHandle& nh, const std::set<std::string>& known,
                          const std::string& where) {
  std::vector<std::string> names;
  ros::param::getParamNames(names);
  const std::string prefix = nh.getNamespace() + "/";
  for (const std::string& name : names) {
    if (name.compare(0, prefix.size(), prefix) != 0)
      continue;
    const std::string key = name.substr(prefix.size());
    // A map's entries are listed as NAME/ENTRY: the map's name is the parameter.
    if (known.count(key.substr(0, key.find('/'))) == 0)
      throw std::invalid_argument("parameter " + name + " is unknown (" + where + " lists them)");
  }
}

inline void rejectUnknown(const ros::NodeHandle& nh, std::initializer_list<const char*> known,
                          const std::string& where) {
  rejectUnknown(nh, std::set<std::string>(known.begin(), known.end()), where);
}

/// `*value` from `nh`/`key` when present; it must be true or false.
inline void loadBool(const ros::NodeHandle& nh, const std::string& key, bool* value) {
  XmlRpc::XmlRpcValue raw;
  if (!nh.getParam(key, raw))
    return;
  if (raw.getType() != XmlRpc::XmlRpcValue::TypeBoolean)
    throw std::invalid_argument("parameter " + nh.resolveName(key) + " must be true or false");
  *value = static_cast<bool>(raw);
}

/// `*value` from `nh`/`key` when present; it must be an integer in [low, high].
inline void loadInt(const ros::NodeHandle& nh, const std::string& key, int low, int high,
                    int* value) {
  XmlRpc::XmlRpcValue raw;
  if (nh.getParam(key, raw)) {
    if (raw.getType() != XmlRpc::XmlRpcValue::TypeInt)
      throw std::invalid_argument("parameter " + nh.resolveName(key) + " must be an integer");
    *value = static_cast<int>(raw);
  }
  if (*value < low || *value > high)
    throw std::invalid_argument("parameter " + nh.resolveName(key) + " must lie in [" +
                                std::to_string(low) + ", " + std::to_string(high) + "]");
}

/// `*value` from `nh`/`key` when present; it must be a non-empty string.
inline void loadName(const ros::NodeHandle& nh, const std::string& key, std::string* value) {
  XmlRpc::XmlRpcValue raw;
  if (nh.getParam(key, raw)) {
    if (raw.getType() != XmlRpc::XmlRpcValue::TypeString)
      throw std::invalid_argument("parameter " + nh.resolveName(key) + " must be a string");
    *value = static_cast<std::string>(raw);
  }
  if (value->empty())
    throw std::invalid_argument("parameter " + nh.resolveName(key) + " must not be empty");
}

/// Throws std::invalid_argument naming `key` unless low <= value <= high (false for NaN).
inline void requireWithin(const ros::NodeHandle& nh, const std::string& key, double value,
                          double low, double high, const char* unit) {
  if (!(value >= low && value <= high))
    throw std::invalid_argument("parameter " + nh.resolveName(key) + " must lie in [" +
                                std::to_string(low) + ", " + std::to_string(high) + "] " + unit);
}

}  // namespace strict_params
}  // namespace deck_landing
