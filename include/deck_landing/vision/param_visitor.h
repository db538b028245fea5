// One list of a detector's parameters, by name: visitFields(params, visitor) calls the visitor
// with each field and its parameter's name (as in config/h_sign_detector.yaml and
// config/led_detector.yaml). The ROS wrappers load through it and reject any other key under the
// detector's namespace (a misspelt key fails at start-up, naming it); the config test checks the
// YAML files against it both ways.
//
// ROS-free: std only.
#pragma once

#include "deck_landing/params/field_list.h"

namespace deck_landing {
namespace vision {

/// Receives each field once, by its type. An enumeration is visited as its int. (One visitor for
/// every parameter set: params::ParamVisitor, whose field lists the estimator uses.)
using ParamVisitor = params::ParamVisitor;

}  // namespace vision
}  // namespace deck_landing
