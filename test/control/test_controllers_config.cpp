// config/controllers.yaml documents the laws' defaults: every parameter the plugins read is there
// with the core's default value, and the file holds no key the plugins would ignore (a typo).
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "deck_landing/control/approach_law.h"
#include "deck_landing/control/landing_law.h"

namespace dc = deck_landing::control;

namespace {

template <typename Params>
void expectSection(const YAML::Node& section, Params defaults) {
  ASSERT_TRUE(section.IsMap());
  std::set<std::string> visited;
  dc::visitFields(defaults, [&](const std::string& name, double& value) {
    visited.insert(name);
    const YAML::Node entry = section[name];
    ASSERT_TRUE(entry.IsDefined()) << name << " is missing";
    EXPECT_NEAR(entry.as<double>(), value, 1e-9) << name << " differs from the core's default";
  });
  for (const auto& entry : section) {
    const std::string key = entry.first.as<std::string>();
    EXPECT_TRUE(visited.count(key)) << key << " is not a parameter of the controller";
  }
}

}  // namespace

TEST(ControllersConfig, ApproachSectionMatchesTheDefaults) {
  const YAML::Node config = YAML::LoadFile(DECK_LANDING_CONFIG_DIR "/controllers.yaml");
  expectSection(config["approach"], dc::ApproachParams());
}

TEST(ControllersConfig, LandingSectionMatchesTheDefaults) {
  const YAML::Node config = YAML::LoadFile(DECK_LANDING_CONFIG_DIR "/controllers.yaml");
  expectSection(config["landing"], dc::LandingParams());
}

TEST(ControllersConfig, TheCheckNoticesAMissingKey) {
  YAML::Node section = YAML::Load("{heading_kp: 1.0}");
  dc::ApproachParams defaults;
  int missing = 0;
  dc::visitFields(defaults, [&](const std::string& name, double&) {
    missing += section[name].IsDefined() ? 0 : 1;
  });
  EXPECT_GT(missing, 10);
}
