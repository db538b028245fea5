// config/ardrone_bridge.yaml documents the bridge's defaults: the file holds exactly the bridge's
// field list (fieldList(ArdroneBridgeParams&)), each with its default, and no unknown key. The
// driver's limits are read from the driver's node unless set here, so the file leaves them out.
#include <set>
#include <string>

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "../common/field_yaml_checks.h"
#include "deck_landing/bridge/ardrone_bridge_ros.h"

namespace dp = deck_landing::params;
namespace field_yaml = deck_landing::field_yaml;

TEST(ArdroneBridgeConfig, HoldsExactlyTheFieldsWithTheirDefaults) {
  deck_landing::ArdroneBridgeParams defaults;
  const std::set<std::string> names = field_yaml::expectHoldsExactly(
      field_yaml::loadLeaves(DECK_LANDING_CONFIG_DIR "/ardrone_bridge.yaml"),
      deck_landing::fieldList(defaults), {}, "ardrone_bridge.yaml");
  EXPECT_GT(names.size(), 15u);  // the list was read, not an empty one
}

// The check itself: a misspelt key beside the right ones fails it.
TEST(ArdroneBridgeConfig, TheCheckNoticesAMisspeltKey) {
  auto leaves = field_yaml::loadLeaves(DECK_LANDING_CONFIG_DIR "/ardrone_bridge.yaml");
  leaves["watchdog_timeout"] = leaves.at("watchdog_timeout_s");
  deck_landing::ArdroneBridgeParams defaults;
  EXPECT_NONFATAL_FAILURE(
      field_yaml::expectHoldsExactly(leaves, deck_landing::fieldList(defaults), {}, "edited"),
      "edited: watchdog_timeout is no field of the list");
}

// Every field has a unit (a number) or none (a name, a switch), and says what it is.
TEST(ArdroneBridgeConfig, EveryFieldHasAUnitOrIsNoNumber) {
  deck_landing::ArdroneBridgeParams defaults;
  for (const dp::Field& field : deck_landing::fieldList(defaults)) {
    const bool number = field.type == dp::Field::Type::kReal;
    EXPECT_EQ(std::string(field.unit).empty(), !number) << field.name;
    EXPECT_FALSE(std::string(field.doc).empty()) << field.name;
  }
}
