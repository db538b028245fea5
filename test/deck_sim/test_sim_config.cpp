// The simulator wrapper's field list against config/sim.yaml: the file holds exactly its fields
// (and the two parameters read beside the list), each with the struct's default. No roscore: the
// list is plain data.
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "../common/field_yaml_checks.h"
#include "deck_sim/ros/simulator.h"

namespace dp = deck_landing::params;
namespace field_yaml = deck_landing::field_yaml;
using Type = dp::Field::Type;

namespace {

const std::string kConfig = DECK_LANDING_CONFIG_DIR;

}  // namespace

TEST(SimConfig, TheFileHoldsExactlyTheFieldsWithTheirDefaults) {
  const std::map<std::string, YAML::Node> file = field_yaml::loadLeaves(kConfig + "/sim.yaml");
  ASSERT_EQ(file.count("scenario"), 1u);
  EXPECT_EQ(file.at("scenario").as<std::string>(), "");
  ASSERT_EQ(file.count("hold_until_subscribed"), 1u);
  EXPECT_TRUE(file.at("hold_until_subscribed").IsSequence());
  EXPECT_EQ(file.at("hold_until_subscribed").size(), 0u);
  deck_sim::SimulatorRosParams defaults;
  const std::set<std::string> names = field_yaml::expectHoldsExactly(
      file, deck_sim::fieldList(defaults), {"scenario", "hold_until_subscribed"}, "sim.yaml");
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
