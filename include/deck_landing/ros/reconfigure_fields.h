// A parameter set of real fields (params/real_fields.h) to and from the dynamic_reconfigure config
// generated from its .cfg, by name: the .cfg names each entry as the field's ROS parameter, so the
// struct's visitFields() is the only mapping and no plugin writes one by hand. A field the config
// lacks is a programming error (std::logic_error naming it); the test of the .cfg's defaults
// (test_controller_plugins) checks both name sets are equal.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

#include <dynamic_reconfigure/Config.h>

#include "deck_landing/params/real_fields.h"

namespace deck_landing {
namespace reconfigure_fields {

/// The double named `name` in `message`; throws std::logic_error when there is none.
inline double& entry(dynamic_reconfigure::Config& message, const std::string& name) {
  for (dynamic_reconfigure::DoubleParameter& parameter : message.doubles) {
    if (parameter.name == name)
      return parameter.value;
  }
  throw std::logic_error("reconfigure_fields: the .cfg has no entry " + name);
}

/// `Params` (its defaults for any field not visited) with every field visitFields() names set
/// from the config's entry of that name.
template <typename Params, typename Config>
Params paramsFromConfig(const Config& config) {
  dynamic_reconfigure::Config message;
  config.__toMessage__(message);
  Params params;
  // visitFields(Params&, ...) is the struct's, found through its argument.
  visitFields(params,
              [&](const std::string& name, double& value) { value = entry(message, name); });
  return params;
}

/// The config's defaults with every entry that names a field of `params` set to that field.
template <typename Config, typename Params>
Config configFromParams(Params params) {
  dynamic_reconfigure::Config message;
  Config::__getDefault__().__toMessage__(message);
  visitFields(params,
              [&](const std::string& name, double& value) { entry(message, name) = value; });
  Config config = Config::__getDefault__();
  if (!config.__fromMessage__(message))
    throw std::logic_error("reconfigure_fields: the config did not take its own message");
  return config;
}

/// "name value, name value, ..." of every field of `params`, for a start-up log line.
template <typename Params>
std::string describe(Params params) {
  std::ostringstream text;
  const char* separator = "";
  visitFields(params, [&](const std::string& name, double& value) {
    text << separator << name << " " << value;
    separator = ", ";
  });
  return text.str();
}

}  // namespace reconfigure_fields
}  // namespace deck_landing
