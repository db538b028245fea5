// Loads a parameter set through its field list (params/field_list.h) from a node's private
// namespace: a missing key keeps the struct's default, a key of another type (or a name that is
// not one of a choice's) fails, and so does any key under the namespace that is no field of the
// lists (a misspelt key would otherwise be ignored and its default used without a word). A field
// "kf1.sonar_sigma_m" is the parameter ~kf1/sonar_sigma_m. Each failure throws
// std::invalid_argument "<who>: parameter <its full name> <what>"; the shells stop start-up on it.
#pragma once

#include <algorithm>
#include <initializer_list>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <ros/ros.h>

#include "deck_landing/params/field_list.h"

namespace deck_landing {
namespace field_loading {

/// The ROS parameter of field `name`: '/' for '.'.
inline std::string parameterKey(std::string name) {
  std::replace(name.begin(), name.end(), '.', '/');
  return name;
}

/// "<who>: parameter <nh's namespace>/<key> <what>" as std::invalid_argument.
[[noreturn]] inline void fail(const ros::NodeHandle& nh, const std::string& who,
                              const std::string& key, const std::string& what) {
  throw std::invalid_argument(who + ": parameter " + nh.resolveName(key) + " " + what);
}

/// Throws when `problem` ("<field name> must be ...", from Field::problem() or an isValid()) is
/// not empty, naming the field as its parameter under `nh`.
inline void failOnProblem(const ros::NodeHandle& nh, const std::string& who,
                          const std::string& problem) {
  if (problem.empty())
    return;
  const std::size_t space = problem.find(' ');
  fail(nh, who, parameterKey(problem.substr(0, space)),
       space == std::string::npos ? "is not valid" : problem.substr(space + 1));
}

/// A visitor that reads each field it is given from `nh` when its parameter is present (a number,
/// an integer, true or false, a string, a list of numbers: anything else fails), and adds the
/// parameter to `known`. Seeds are no ROS parameter (a list with one needs its own reader).
/// params::visitFields() walks a list with it.
inline params::ParamVisitor rosReader(const ros::NodeHandle& nh, const std::string& who,
                                      std::set<std::string>* known) {
  using XmlRpc::XmlRpcValue;
  // The raw value of field `name`, false when absent; its key goes to `known` either way.
  const auto raw = [nh, known](const std::string& name, XmlRpcValue* value) {
    const std::string key = parameterKey(name);
    known->insert(key);
    return nh.getParam(key, *value);
  };
  params::ParamVisitor visit;
  visit.real = [raw, nh, who](const std::string& name, double& value) {
    XmlRpcValue v;
    if (!raw(name, &v))
      return;
    if (v.getType() == XmlRpcValue::TypeDouble)
      value = static_cast<double>(v);
    else if (v.getType() == XmlRpcValue::TypeInt)
      value = static_cast<int>(v);
    else
      fail(nh, who, parameterKey(name), "must be a number");
  };
  visit.integer = [raw, nh, who](const std::string& name, int& value) {
    XmlRpcValue v;
    if (!raw(name, &v))
      return;
    if (v.getType() != XmlRpcValue::TypeInt)
      fail(nh, who, parameterKey(name), "must be an integer");
    value = static_cast<int>(v);
  };
  visit.boolean = [raw, nh, who](const std::string& name, bool& value) {
    XmlRpcValue v;
    if (!raw(name, &v))
      return;
    if (v.getType() != XmlRpcValue::TypeBoolean)
      fail(nh, who, parameterKey(name), "must be true or false");
    value = static_cast<bool>(v);
  };
  visit.text = [raw, nh, who](const std::string& name, std::string& value) {
    XmlRpcValue v;
    if (!raw(name, &v))
      return;
    if (v.getType() != XmlRpcValue::TypeString)
      fail(nh, who, parameterKey(name), "must be a string");
    value = static_cast<std::string>(v);
  };
  visit.vector = [raw, nh, who](const std::string& name, double* values, int size) {
    XmlRpcValue v;
    if (!raw(name, &v))
      return;
    const std::string what = "must be a list of " + std::to_string(size) + " numbers";
    if (v.getType() != XmlRpcValue::TypeArray || v.size() != size)
      fail(nh, who, parameterKey(name), what);
    for (int i = 0; i < size; ++i) {
      if (v[i].getType() == XmlRpcValue::TypeDouble)
        values[i] = static_cast<double>(v[i]);
      else if (v[i].getType() == XmlRpcValue::TypeInt)
        values[i] = static_cast<int>(v[i]);
      else
        fail(nh, who, parameterKey(name), what);
    }
  };
  return visit;
}

/// Throws naming the first parameter under `nh`'s namespace that is not one of `known` or an entry
/// of one: a map's entries, or a namespace that another part reads and checks itself (the
/// mission's "landing" for its controller), are listed as NAME/ENTRY and NAME is the parameter.
inline void rejectUnknownKeys(const ros::NodeHandle& nh, const std::string& who,
                              const std::set<std::string>& known) {
  const std::string prefix = nh.getNamespace() + "/";
  std::vector<std::string> names;
  if (!ros::param::getParamNames(names))
    return;
  for (const std::string& full : names) {
    if (full.compare(0, prefix.size(), prefix) != 0)
      continue;
    const std::string key = full.substr(prefix.size());
    if (known.count(key) == 0 && known.count(key.substr(0, key.find('/'))) == 0)
      fail(nh, who, key, "is not a parameter of the " + who + " (misspelt?)");
  }
}

/// Every field of `lists` from `nh` (see the file comment), each then checked against its bounds
/// (and a choice against its names). Checks that relate fields are the caller's (isValid()), and
/// so are the parameters `other_keys` (read by the caller, not unknown).
inline void loadFields(const ros::NodeHandle& nh, const std::string& who,
                       std::initializer_list<const params::FieldList*> lists,
                       const std::set<std::string>& other_keys = {}) {
  std::set<std::string> known = other_keys;
  const params::ParamVisitor reader = rosReader(nh, who, &known);
  for (const params::FieldList* list : lists) {
    params::visitFields(*list, reader);
    for (const params::Field& field : *list) {
      // visitFields() leaves a choice unchanged when the name read is none of its own.
      std::string chosen;
      if (field.type == params::Field::Type::kChoice &&
          nh.getParam(parameterKey(field.name), chosen) && !field.choice.set(chosen)) {
        fail(nh, who, parameterKey(field.name),
             "must be " + field.choiceText() + ", not \"" + chosen + "\"");
      }
      failOnProblem(nh, who, field.problem());
    }
  }
  rejectUnknownKeys(nh, who, known);
}

}  // namespace field_loading
}  // namespace deck_landing
