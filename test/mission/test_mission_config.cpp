// config/mission.yaml documents the state machine's defaults: the file holds exactly the core's
// fields (visitFields()), each with its default value, beside the wrapper's own keys, and no
// unknown key. The check is test/common/field_yaml_checks.h's, as for the other files.
#include <map>
#include <set>
#include <string>

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "../common/field_yaml_checks.h"
#include "deck_landing/mission/state_machine.h"

namespace dm = deck_landing::mission;
namespace dp = deck_landing::params;
namespace field_yaml = deck_landing::field_yaml;

namespace {
// The keys read outside the core's field list (by the mission's wrapper).
const std::set<std::string> kWrapperKeys = {
    "approach_controller", "landing_controller", "auto_start", "status_rate_hz",
    "watchdog_rate_hz",    "max_go_arounds",     "safe_end",   "camera_switching",
    "max_clock_lead_s"};
constexpr double kTolerance = 1e-9;

std::map<std::string, YAML::Node> leaves() {
  return field_yaml::loadLeaves(DECK_LANDING_CONFIG_DIR "/mission.yaml");
}
}  // namespace

TEST(MissionConfig, HoldsExactlyTheFieldsWithTheirDefaults) {
  const auto file = leaves();
  dm::MissionParams defaults;
  dp::FieldList list;
  dm::visitFields(defaults, field_yaml::collectReals(&list));
  const std::set<std::string> names =
      field_yaml::expectHoldsExactly(file, list, kWrapperKeys, "mission.yaml", kTolerance);
  EXPECT_GT(names.size(), 40u);  // the list was read, not an empty one
  // The wrapper's keys, with the defaults of the wrapper and the core.
  EXPECT_EQ(file.at("max_go_arounds").as<int>(), defaults.max_go_arounds);
  EXPECT_EQ(file.at("safe_end").as<std::string>(), "hover");
  EXPECT_EQ(defaults.safe_end, dm::SafeEnd::kHover);
  EXPECT_TRUE(file.at("camera_switching").as<bool>());  // the AR.Drone's one video channel
  EXPECT_EQ(file.at("approach_controller").as<std::string>(), "deck_landing/PidApproachController");
  EXPECT_EQ(file.at("landing_controller").as<std::string>(), "deck_landing/PidLandingController");
}

// The check itself: a misspelt key beside the right ones fails it.
TEST(MissionConfig, TheCheckNoticesAMisspeltKey) {
  auto file = leaves();
  file["hover_altitude"] = file.at("hover_altitude_m");
  dm::MissionParams defaults;
  dp::FieldList list;
  dm::visitFields(defaults, field_yaml::collectReals(&list));
  EXPECT_NONFATAL_FAILURE(
      field_yaml::expectHoldsExactly(file, list, kWrapperKeys, "edited", kTolerance),
      "edited: hover_altitude is no field of the list");
}
