// config/mission.yaml documents the mission's defaults: the file holds exactly the state machine's
// fields and the wrapper's (their two field lists), each with its default value, and no unknown
// key. The check is test/common/field_yaml_checks.h's, as for the other files.
#include <map>
#include <set>
#include <string>

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "../common/field_yaml_checks.h"
#include "deck_landing/mission/mission_ros.h"
#include "deck_landing/mission/state_machine.h"

namespace dm = deck_landing::mission;
namespace dp = deck_landing::params;
namespace field_yaml = deck_landing::field_yaml;

namespace {
constexpr double kTolerance = 1e-9;

std::map<std::string, YAML::Node> leaves() {
  return field_yaml::loadLeaves(DECK_LANDING_CONFIG_DIR "/mission.yaml");
}

// The state machine's list and the wrapper's, bound to `core` and `wrapper`.
dp::FieldList bothLists(dm::MissionParams* core, deck_landing::MissionRosParams* wrapper) {
  dp::FieldList list = dm::fieldList(*core);
  return dp::append(list, deck_landing::fieldList(*wrapper));
}
}  // namespace

TEST(MissionConfig, HoldsExactlyTheFieldsWithTheirDefaults) {
  dm::MissionParams core;
  deck_landing::MissionRosParams wrapper;
  const std::set<std::string> names = field_yaml::expectHoldsExactly(
      leaves(), bothLists(&core, &wrapper), {}, "mission.yaml", kTolerance);
  EXPECT_GT(names.size(), 40u);  // the list was read, not an empty one
  EXPECT_TRUE(names.count("safe_end") && names.count("max_go_arounds") &&
              names.count("approach_controller"));
}

// The check itself: a misspelt key beside the right ones fails it.
TEST(MissionConfig, TheCheckNoticesAMisspeltKey) {
  auto file = leaves();
  file["hover_altitude"] = file.at("hover_altitude_m");
  dm::MissionParams core;
  deck_landing::MissionRosParams wrapper;
  EXPECT_NONFATAL_FAILURE(
      field_yaml::expectHoldsExactly(file, bothLists(&core, &wrapper), {}, "edited", kTolerance),
      "edited: hover_altitude is no field of the list");
}

// Every field has a unit (a number) or none (a name, a switch), and says what it is.
TEST(MissionConfig, EveryFieldHasAUnitOrIsNoNumber) {
  dm::MissionParams core;
  deck_landing::MissionRosParams wrapper;
  for (const dp::Field& field : bothLists(&core, &wrapper)) {
    const bool number =
        field.type == dp::Field::Type::kReal || field.type == dp::Field::Type::kInteger;
    EXPECT_EQ(std::string(field.unit).empty(), !number) << field.name;
    EXPECT_FALSE(std::string(field.doc).empty()) << field.name;
  }
}
