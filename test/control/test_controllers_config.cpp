// config/controllers.yaml documents the laws' defaults: each section holds exactly the fields the
// plugins read (their fieldList()), each with the core's default value, and no key the plugins
// would ignore (a typo). The check is test/common/field_yaml_checks.h's, as for the other files.
#include <map>
#include <set>
#include <string>

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "../common/field_yaml_checks.h"
#include "deck_landing/control/approach_law.h"
#include "deck_landing/control/landing_law.h"

namespace dc = deck_landing::control;
namespace dp = deck_landing::params;
namespace field_yaml = deck_landing::field_yaml;

namespace {

// The file writes angles such as 5 degrees in ten digits.
constexpr double kTolerance = 1e-9;

// The leaves of `section` of config/controllers.yaml.
std::map<std::string, YAML::Node> sectionLeaves(const std::string& section) {
  const YAML::Node config = YAML::LoadFile(DECK_LANDING_CONFIG_DIR "/controllers.yaml");
  std::map<std::string, YAML::Node> leaves;
  EXPECT_TRUE(config[section].IsMap()) << section;
  field_yaml::flatten(config[section], "", &leaves);
  return leaves;
}

// The field list of `Params`, bound to `*params`.
template <typename Params>
dp::FieldList fields(Params* params) {
  return dc::fieldList(*params);
}

}  // namespace

TEST(ControllersConfig, ApproachSectionHoldsExactlyTheFieldsWithTheirDefaults) {
  dc::ApproachParams defaults;
  const std::set<std::string> names = field_yaml::expectHoldsExactly(
      sectionLeaves("approach"), fields(&defaults), {}, "controllers.yaml approach", kTolerance);
  EXPECT_GT(names.size(), 15u);  // the list was read, not an empty one
}

TEST(ControllersConfig, LandingSectionHoldsExactlyTheFieldsWithTheirDefaults) {
  dc::LandingParams defaults;
  const std::set<std::string> names = field_yaml::expectHoldsExactly(
      sectionLeaves("landing"), fields(&defaults), {}, "controllers.yaml landing", kTolerance);
  EXPECT_GT(names.size(), 20u);
}

// The check itself: a section with a misspelt key beside the right ones, or without a field,
// fails.
TEST(ControllersConfig, TheCheckNoticesAMisspeltOrMissingKey) {
  const auto shipped = sectionLeaves("approach");
  dc::ApproachParams defaults;
  const dp::FieldList list = fields(&defaults);
  auto misspelt = shipped;
  misspelt["heading_kpp"] = shipped.at("heading_kp");
  EXPECT_NONFATAL_FAILURE(field_yaml::expectHoldsExactly(misspelt, list, {}, "edited", kTolerance),
                          "edited: heading_kpp is no field of the list");
  auto missing = shipped;
  missing.erase("heading_kp");
  EXPECT_NONFATAL_FAILURE(field_yaml::expectHoldsExactly(missing, list, {}, "edited", kTolerance),
                          "edited has no heading_kp");
}
