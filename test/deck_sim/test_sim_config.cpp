// The simulator wrapper's field list against config/sim.yaml: the file holds exactly its fields
// (and the two parameters read beside the list), each with the struct's default. No roscore: the
// list is plain data.
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "deck_sim/ros/simulator.h"

namespace dp = deck_landing::params;
using Type = dp::Field::Type;

namespace {

const std::string kConfig = DECK_LANDING_CONFIG_DIR;

void expectEqual(const dp::Field& field, const YAML::Node& value) {
  switch (field.type) {
    case Type::kReal:
      EXPECT_EQ(value.as<double>(), *field.real) << field.name;
      break;
    case Type::kInteger:
      EXPECT_EQ(value.as<int>(), *field.integer) << field.name;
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
    case Type::kUnsigned:
    case Type::kVector:
      ADD_FAILURE() << field.name << ": the simulator's parameters have no seeds or vectors";
      break;
  }
}

}  // namespace

TEST(SimConfig, TheFileHoldsExactlyTheFieldsWithTheirDefaults) {
  const YAML::Node file = YAML::LoadFile(kConfig + "/sim.yaml");
  deck_sim::SimulatorRosParams defaults;
  std::set<std::string> names = {"scenario", "hold_until_subscribed"};  // read beside the list
  EXPECT_EQ(file["scenario"].as<std::string>(), "");
  EXPECT_TRUE(file["hold_until_subscribed"].IsSequence());
  EXPECT_EQ(file["hold_until_subscribed"].size(), 0u);
  for (const dp::Field& field : deck_sim::fieldList(defaults)) {
    EXPECT_TRUE(names.insert(field.name).second) << field.name << " listed twice";
    EXPECT_TRUE(field.problem().empty()) << field.problem();
    if (!file[field.name]) {
      ADD_FAILURE() << "sim.yaml has no " << field.name;
      continue;
    }
    expectEqual(field, file[field.name]);
  }
  for (const auto& entry : file) {
    EXPECT_EQ(names.count(entry.first.as<std::string>()), 1u)
        << "sim.yaml: " << entry.first.as<std::string>() << " is no parameter";
  }
  EXPECT_GT(names.size(), 15u);
}

TEST(SimConfig, EveryFieldHasADocAndAUnitOrIsNoNumber) {
  deck_sim::SimulatorRosParams p;
  for (const dp::Field& field : deck_sim::fieldList(p)) {
    const bool number = field.type == Type::kReal || field.type == Type::kInteger;
    EXPECT_EQ(std::string(field.unit).empty(), !number) << field.name;
    EXPECT_FALSE(std::string(field.doc).empty()) << field.name;
  }
}
