// config/mission.yaml documents the state machine's defaults: every parameter is there with the
// core's default value, and the file holds no unknown key.
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "deck_landing/mission/state_machine.h"

namespace dm = deck_landing::mission;

TEST(MissionConfig, MatchesTheDefaults) {
  const YAML::Node config = YAML::LoadFile(DECK_LANDING_CONFIG_DIR "/mission.yaml");
  ASSERT_TRUE(config.IsMap());
  dm::MissionParams defaults;
  std::set<std::string> known = {
      "approach_controller", "landing_controller", "auto_start", "status_rate_hz",
      "watchdog_rate_hz",    "max_go_arounds",     "safe_end",   "camera_switching",
      "max_clock_lead_s"};
  dm::visitFields(defaults, [&](const std::string& name, double& value) {
    known.insert(name);
    const YAML::Node entry = config[name];
    ASSERT_TRUE(entry.IsDefined()) << name << " is missing";
    EXPECT_NEAR(entry.as<double>(), value, 1e-9) << name << " differs from the core's default";
  });
  EXPECT_EQ(config["max_go_arounds"].as<int>(), defaults.max_go_arounds);
  EXPECT_EQ(config["safe_end"].as<std::string>(), "hover");
  EXPECT_TRUE(config["camera_switching"].as<bool>());  // the AR.Drone's one video channel
  EXPECT_EQ(defaults.safe_end, dm::SafeEnd::kHover);
  EXPECT_EQ(config["approach_controller"].as<std::string>(), "deck_landing/PidApproachController");
  EXPECT_EQ(config["landing_controller"].as<std::string>(), "deck_landing/PidLandingController");
  for (const auto& entry : config) {
    const std::string key = entry.first.as<std::string>();
    EXPECT_TRUE(known.count(key)) << key << " is not a parameter of the mission";
  }
}
