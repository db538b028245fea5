// Loads a detector's parameters through its one field list (visitFields(), vision/param_visitor.h)
// from the detector's private namespace: a missing key keeps the core's default, a key of another
// type fails, and so does any key that is neither a field nor one of the wrapper's own (a misspelt
// key would otherwise be ignored and its default used without a word). Each failure throws
// std::invalid_argument naming the parameter; the nodelet shells stop start-up on it.
#pragma once

#include <initializer_list>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <ros/ros.h>

#include "deck_landing/vision/param_visitor.h"

namespace deck_landing {
namespace vision {

namespace param_loading {
/// The raw value of `key`, false when absent.
inline bool raw(const ros::NodeHandle& nh, const std::string& key, XmlRpc::XmlRpcValue* value) {
  return nh.getParam(key, *value);
}

/// "<name>: parameter ~<key> <what>" as std::invalid_argument.
[[noreturn]] inline void fail(const std::string& name, const std::string& key,
                              const std::string& what) {
  throw std::invalid_argument(name + ": parameter ~" + key + " " + what);
}
}  // namespace param_loading

/// `Params` from `nh` (the detector's private namespace) through visitFields(); `name` starts the
/// error messages; `wrapper_keys` are the other keys the wrapper reads there.
template <typename Params>
Params loadDetectorParams(const ros::NodeHandle& nh, const std::string& name,
                          std::initializer_list<const char*> wrapper_keys) {
  using XmlRpc::XmlRpcValue;
  std::set<std::string> known(wrapper_keys.begin(), wrapper_keys.end());
  Params params;
  ParamVisitor visit;
  visit.integer = [&](const std::string& key, int& value) {
    known.insert(key);
    XmlRpcValue v;
    if (!param_loading::raw(nh, key, &v))
      return;
    if (v.getType() != XmlRpcValue::TypeInt)
      param_loading::fail(name, key, "must be an integer");
    value = static_cast<int>(v);
  };
  visit.real = [&](const std::string& key, double& value) {
    known.insert(key);
    XmlRpcValue v;
    if (!param_loading::raw(nh, key, &v))
      return;
    if (v.getType() == XmlRpcValue::TypeDouble) {
      value = static_cast<double>(v);
    } else if (v.getType() == XmlRpcValue::TypeInt) {
      value = static_cast<int>(v);
    } else {
      param_loading::fail(name, key, "must be a number");
    }
  };
  visit.boolean = [&](const std::string& key, bool& value) {
    known.insert(key);
    XmlRpcValue v;
    if (!param_loading::raw(nh, key, &v))
      return;
    if (v.getType() != XmlRpcValue::TypeBoolean)
      param_loading::fail(name, key, "must be true or false");
    value = static_cast<bool>(v);
  };
  visitFields(params, visit);
  // Every key under the namespace must be one of them.
  const std::string prefix = nh.getNamespace() + "/";
  std::vector<std::string> names;
  if (ros::param::getParamNames(names)) {
    for (const std::string& full : names) {
      if (full.compare(0, prefix.size(), prefix) != 0)
        continue;
      const std::string key = full.substr(prefix.size(), full.find('/', prefix.size()) -
                                                             prefix.size());
      if (known.count(key) == 0)
        param_loading::fail(name, key, "is not a parameter of this detector (misspelt?)");
    }
  }
  std::string why;
  if (!params.isValid(&why))
    throw std::invalid_argument(name + ": parameter ~" + why);
  return params;
}

}  // namespace vision
}  // namespace deck_landing
