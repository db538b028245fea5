// A parameter set's field list (params/field_list.h) to and from the dynamic_reconfigure config
// generated from its .cfg, by name: each .cfg entry is named as the field's ROS parameter, so the
// list is the only mapping, and neither a detector nor a controller plugin writes one by hand.
// A .cfg may offer a part of the list (the detectors leave their tracking out); an entry that is
// no field of the list, or of another type (a double for a real, an int for an integer, a bool for
// a boolean), is a programming error: std::logic_error naming it. The tests of the .cfg files'
// defaults (test_controller_plugins, test_vision_config) check the entries against the lists.
#pragma once

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <dynamic_reconfigure/Config.h>

#include "deck_landing/params/field_list.h"

namespace deck_landing {
namespace reconfigure_fields {

/// The field of `list` named `name`, of type `type`; throws std::logic_error "<who>: ..." when
/// there is none.
inline const params::Field& field(const params::FieldList& list, const std::string& name,
                                  params::Field::Type type, const std::string& who) {
  const auto found = std::find_if(list.begin(), list.end(),
                                  [&](const params::Field& f) { return f.name == name; });
  if (found == list.end())
    throw std::logic_error(who + ": the reconfigure parameter " + name + " is no field");
  if (found->type != type)
    throw std::logic_error(who + ": the reconfigure parameter " + name +
                           " is not of its field's type");
  return *found;
}

/// Every field of `list` that the config has an entry for, set from it; the others as they are.
template <typename Config>
void fieldsFromConfig(const Config& config, const params::FieldList& list, const std::string& who) {
  using Type = params::Field::Type;
  dynamic_reconfigure::Config message;
  config.__toMessage__(message);
  for (const auto& entry : message.doubles)
    *field(list, entry.name, Type::kReal, who).real = entry.value;
  for (const auto& entry : message.ints)
    field(list, entry.name, Type::kInteger, who).setInteger(entry.value);
  for (const auto& entry : message.bools)
    *field(list, entry.name, Type::kBoolean, who).boolean = entry.value;
  if (!message.strs.empty())
    throw std::logic_error(who + ": the reconfigure parameter " + message.strs.front().name +
                           " is text, which no field list maps");
}

/// The config's defaults with every entry set from its field of `list`.
template <typename Config>
Config configFromFields(const params::FieldList& list, const std::string& who) {
  using Type = params::Field::Type;
  dynamic_reconfigure::Config message;
  Config::__getDefault__().__toMessage__(message);
  for (auto& entry : message.doubles)
    entry.value = *field(list, entry.name, Type::kReal, who).real;
  for (auto& entry : message.ints)
    entry.value = field(list, entry.name, Type::kInteger, who).integerValue();
  for (auto& entry : message.bools)
    entry.value = *field(list, entry.name, Type::kBoolean, who).boolean;
  Config config = Config::__getDefault__();
  if (!config.__fromMessage__(message))
    throw std::logic_error(who + ": the config did not take its own message");
  return config;
}

/// "name value, name value, ..." of the numbers and booleans of `list`, for a start-up log line.
inline std::string describe(const params::FieldList& list) {
  using Type = params::Field::Type;
  std::ostringstream text;
  const char* separator = "";
  for (const params::Field& f : list) {
    text << separator << f.name << " ";
    if (f.type == Type::kReal)
      text << *f.real;
    else if (f.type == Type::kInteger)
      text << f.integerValue();
    else if (f.type == Type::kBoolean)
      text << (*f.boolean ? "true" : "false");
    else if (f.type == Type::kChoice)
      text << f.choice.get();
    else if (f.type == Type::kText)
      text << *f.text;
    else
      text << "(" << f.size << " numbers)";
    separator = ", ";
  }
  return text.str();
}

}  // namespace reconfigure_fields
}  // namespace deck_landing
