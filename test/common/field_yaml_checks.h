// Shared by the tests that a shipped YAML file holds exactly a field list's fields, each with the
// struct's default (config/sim.yaml, config/estimator.yaml, config/scenarios/reference.yaml, the
// detectors', config/controllers.yaml, config/mission.yaml): the file's leaves by their nested
// names, one field against its YAML value, and the whole check.
// Header-only, for gtest targets that link yaml-cpp.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "deck_landing/params/field_list.h"

namespace deck_landing {
namespace field_yaml {

/// The leaves of `node` by their nested name ("kf1.sonar_sigma_m"); a list is a leaf.
inline void flatten(const YAML::Node& node, const std::string& prefix,
                    std::map<std::string, YAML::Node>* leaves) {
  for (const auto& entry : node) {
    const std::string name = prefix + entry.first.as<std::string>();
    if (entry.second.IsMap())
      flatten(entry.second, name + ".", leaves);
    else
      (*leaves)[name] = entry.second;
  }
}

/// The leaves of the YAML file at `path` (flatten()).
inline std::map<std::string, YAML::Node> loadLeaves(const std::string& path) {
  std::map<std::string, YAML::Node> leaves;
  flatten(YAML::LoadFile(path), "", &leaves);
  return leaves;
}

/// Expects the file's `value` to be the field's value, exactly (a vector element by element), or
/// a real within `tolerance` of it when that is above 0 (a file that writes pi / 36 in 10 digits).
inline void expectEqual(const params::Field& field, const YAML::Node& value,
                        double tolerance = 0.0) {
  using Type = params::Field::Type;
  switch (field.type) {
    case Type::kReal:
      if (tolerance > 0.0)
        EXPECT_NEAR(value.as<double>(), *field.real, tolerance) << field.name;
      else
        EXPECT_EQ(value.as<double>(), *field.real) << field.name;
      break;
    case Type::kInteger:
      EXPECT_EQ(value.as<int>(), field.integerValue()) << field.name;
      break;
    case Type::kUnsigned:
      EXPECT_EQ(value.as<std::uint64_t>(), *field.unsigned_integer) << field.name;
      break;
    case Type::kBoolean:
      EXPECT_EQ(value.as<bool>(), *field.boolean) << field.name;
      break;
    case Type::kText:
      EXPECT_EQ(value.as<std::string>(), *field.text) << field.name;
      break;
    case Type::kChoice:
      EXPECT_EQ(value.as<std::string>(), field.choice.get()) << field.name;
      break;
    case Type::kVector:
      ASSERT_TRUE(value.IsSequence()) << field.name;
      ASSERT_EQ(value.size(), static_cast<std::size_t>(field.size)) << field.name;
      for (int i = 0; i < field.size; ++i)
        EXPECT_EQ(value[i].as<double>(), field.vector[i]) << field.name << "[" << i << "]";
      break;
  }
}

/// Expects `leaves` (a file's, named `file_name` in the messages) to hold every field of `list`
/// once, with the field's value (expectEqual(), reals within `tolerance` when above 0), and no
/// other key but those in `beside` (read outside the list). Returns the names checked, `beside`
/// included, for a test to see that the list was not empty.
inline std::set<std::string> expectHoldsExactly(const std::map<std::string, YAML::Node>& leaves,
                                                const params::FieldList& list,
                                                const std::set<std::string>& beside,
                                                const std::string& file_name,
                                                double tolerance = 0.0) {
  std::set<std::string> names = beside;
  for (const params::Field& field : list) {
    EXPECT_TRUE(names.insert(field.name).second) << field.name << " listed twice";
    EXPECT_TRUE(field.problem().empty()) << field.problem();
    const auto entry = leaves.find(field.name);
    if (entry == leaves.end()) {
      ADD_FAILURE() << file_name << " has no " << field.name;
      continue;
    }
    expectEqual(field, entry->second, tolerance);
  }
  for (const auto& entry : leaves) {
    EXPECT_EQ(names.count(entry.first), 1u)
        << file_name << ": " << entry.first << " is no field of the list";
  }
  return names;
}

}  // namespace field_yaml
}  // namespace deck_landing
