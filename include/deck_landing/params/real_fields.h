// The parameter sets whose fields are all real numbers (the control laws', the velocity hold's,
// the mission's) list them through one function each, `visitFields(params, ..., visitor)`, which
// calls the visitor with every field's name, as its ROS parameter and its dynamic_reconfigure
// entry are named, and a reference to it. That one list drives the ROS loading, the reconfigure
// conversions (ros/reconfigure_fields.h) and the tests of the shipped YAML.
//
// ROS-free: std only.
#pragma once

#include <functional>
#include <string>

namespace deck_landing {
namespace params {

/// Called with each real field's name and the field itself.
using RealFieldVisitor = std::function<void(const std::string& name, double& value)>;

}  // namespace params
}  // namespace deck_landing
