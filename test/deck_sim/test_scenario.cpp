// Scenario YAML: the reference file lists exactly the field list's keys with their defaults; the
// shipped files load and read back from their YAML unchanged; an unknown key, a wrong type or an
// out-of-range value fails with a message naming the key.
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "../common/field_yaml_checks.h"
#include "deck_sim/scenario.h"
#include "deck_sim/scenario_fields.h"

using deck_sim::Scenario;
using deck_sim::ScenarioError;
namespace dp = deck_landing::params;
namespace field_yaml = deck_landing::field_yaml;
using Type = dp::Field::Type;

namespace {

const std::string kDir = DECK_SIM_SCENARIO_DIR;

// The message of the error `yaml` raises ("" when it parses).
std::string errorOf(const std::string& yaml) {
  try {
    deck_sim::parseScenario(yaml);
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "";
}

// A list's items in the file equal the list's, field by field.
void expectEqual(const deck_sim::ItemList& list, const YAML::Node& value) {
  ASSERT_TRUE(value.IsSequence()) << list.name;
  ASSERT_EQ(value.size(), list.size()) << list.name;
  for (std::size_t i = 0; i < list.size(); ++i) {
    std::map<std::string, YAML::Node> keys;
    field_yaml::flatten(value[i], "", &keys);
    for (const dp::Field& field : list.item(i)) {
      const auto key = keys.find(field.name);
      if (key == keys.end())
        ADD_FAILURE() << list.name << "[" << i << "] has no " << field.name;
      else
        field_yaml::expectEqual(field, key->second);
    }
    EXPECT_EQ(keys.size(), list.item(i).size()) << list.name << "[" << i << "]";
  }
}

// The defaults with one valid item in each list (a ship's deck, for its lists).
Scenario withOneItemInEachList() {
  Scenario s;
  s.deck.model = deck_sim::DeckModelType::kShip;
  s.deck.ship.heave.resize(1);
  s.deck.ship.roll.resize(1);
  s.deck.ship.pitch.resize(1);
  s.faults.distractor_lights.resize(1);
  s.faults.occlusions.push_back({deck_sim::Camera::kBottom, 1.0, 2.0});
  s.faults.sensor_faults.resize(1);
  s.faults.link_cuts.resize(1);
  s.faults.clock_jumps.push_back({1.0, 2.0});
  s.faults.node_restarts.push_back({"mission", 1.0, 2.0});
  return s;
}

}  // namespace

// Key for key: every entry of the field list is in config/scenarios/reference.yaml with the
// default, and the file has no key the list lacks (but `include`, resolved before the list).
TEST(Scenario, ReferenceFileHoldsExactlyTheFieldsWithTheirDefaults) {
  const std::map<std::string, YAML::Node> file = field_yaml::loadLeaves(kDir + "/reference.yaml");
  Scenario defaults;
  std::set<std::string> names;
  for (const deck_sim::ScenarioEntry& entry : deck_sim::scenarioFields(defaults)) {
    EXPECT_TRUE(names.insert(entry.name()).second) << entry.name() << " listed twice";
    const auto value = file.find(entry.name());
    if (value == file.end()) {
      ADD_FAILURE() << "reference.yaml has no " << entry.name();
    } else if (entry.list) {
      expectEqual(*entry.list, value->second);
    } else {
      field_yaml::expectEqual(entry.field, value->second);
    }
  }
  for (const auto& entry : file) {
    if (entry.first != "include")
      EXPECT_EQ(names.count(entry.first), 1u)
          << "reference.yaml: " << entry.first << " is no key of the field list";
  }
  EXPECT_GT(names.size(), 130u);  // the list was walked, not an empty one
  // The reader agrees: the file read is the defaults.
  EXPECT_EQ(deck_sim::scenarioToYaml(deck_sim::loadScenario(kDir + "/reference.yaml")),
            deck_sim::scenarioToYaml(Scenario()));
}

TEST(Scenario, EveryFieldHasADocAndAUnitOrIsNoNumber) {
  Scenario s = withOneItemInEachList();
  const auto expectDocumented = [](const dp::Field& field, const std::string& name) {
    const bool number = field.type == Type::kReal || field.type == Type::kInteger ||
                        field.type == Type::kVector || field.type == Type::kUnsigned;
    EXPECT_EQ(std::string(field.unit).empty(), !number) << name;
    EXPECT_FALSE(std::string(field.doc).empty()) << name;
  };
  int lists = 0;
  for (const deck_sim::ScenarioEntry& entry : deck_sim::scenarioFields(s)) {
    if (!entry.list) {
      expectDocumented(entry.field, entry.field.name);
      continue;
    }
    ++lists;
    ASSERT_GE(entry.list->size(), 1u) << entry.name();
    for (const dp::Field& field : entry.list->item(0))
      expectDocumented(field, entry.name() + "[0]." + field.name);
  }
  EXPECT_EQ(lists, 10);
}

// Each number set beyond its bounds (NaN for a real or a vector's element, one below the lowest
// for an integer) fails validate() naming that key: the list's bounds are the range checks.
TEST(Scenario, EachBoundIsCheckedAndNamesItsKey) {
  const std::size_t count = [] {
    Scenario s;
    return deck_sim::scenarioFields(s).size();
  }();
  int checked = 0;
  for (std::size_t i = 0; i < count; ++i) {
    Scenario s;
    const deck_sim::ScenarioEntry entry = deck_sim::scenarioFields(s)[i];
    const dp::Field& field = entry.field;
    if (entry.list)
      continue;
    if (field.type == Type::kReal) {
      *field.real = NAN;
    } else if (field.type == Type::kVector) {
      field.vector[field.size - 1] = NAN;
    } else if (field.type == Type::kInteger) {
      *field.integer = static_cast<int>(field.bounds.low) - 1;
    } else {
      continue;
    }
    ++checked;
    try {
      s.validate();
      ADD_FAILURE() << field.name << " out of bounds passes";
    } catch (const ScenarioError& error) {
      EXPECT_NE(std::string(error.what()).find("'" + field.name + "'"), std::string::npos)
          << error.what();
    }
  }
  EXPECT_GT(checked, 110);
}

// Likewise each number of a list's item, named by the item's path.
TEST(Scenario, EachBoundOfAnItemIsCheckedAndNamesItsKey) {
  const Scenario valid = withOneItemInEachList();
  ASSERT_NO_THROW(valid.validate());
  const std::size_t count = [&] {
    Scenario s = valid;
    return deck_sim::scenarioFields(s).size();
  }();
  int checked = 0;
  for (std::size_t i = 0; i < count; ++i) {
    Scenario probe = valid;
    const deck_sim::ScenarioEntry entry = deck_sim::scenarioFields(probe)[i];
    if (!entry.list)
      continue;
    const std::size_t fields = entry.list->item(0).size();
    for (std::size_t k = 0; k < fields; ++k) {
      Scenario s = valid;
      const deck_sim::ScenarioEntry item_entry = deck_sim::scenarioFields(s)[i];
      const dp::Field field = item_entry.list->item(0)[k];
      if (field.type == Type::kReal)
        *field.real = NAN;
      else if (field.type == Type::kVector)
        field.vector[0] = NAN;
      else
        continue;
      ++checked;
      const std::string key = "'" + entry.name() + "[0]." + field.name + "'";
      try {
        s.validate();
        ADD_FAILURE() << key << " out of bounds passes";
      } catch (const ScenarioError& error) {
        EXPECT_NE(std::string(error.what()).find(key), std::string::npos) << error.what();
      }
    }
  }
  EXPECT_GT(checked, 20);
}

// Every shipped file (scenarios and envelopes): its YAML reads back as the same scenario, and
// writing that again gives the same text.
TEST(Scenario, EveryShippedFileReadsBackFromItsYaml) {
  int files = 0;
  for (const std::string dir : {kDir, kDir + "/../envelopes"}) {
    for (const auto& file : std::filesystem::recursive_directory_iterator(dir)) {
      if (file.path().extension() != ".yaml")
        continue;
      SCOPED_TRACE(file.path().string());
      ++files;
      const std::string yaml = deck_sim::scenarioToYaml(deck_sim::loadScenario(file.path()));
      EXPECT_EQ(deck_sim::scenarioToYaml(deck_sim::parseScenario(yaml)), yaml);
    }
  }
  EXPECT_GT(files, 40);
}

TEST(Scenario, YamlRoundTrip) {
  Scenario s = deck_sim::loadScenario(kDir + "/hover_moving.yaml");
  s.faults.distractor_lights.push_back({Eigen::Vector3d(1.0, 2.0, -0.1), 0.02});
  s.deck.ship.heave.push_back({0.5, 8.0, 0.1});
  s.render.background = deck_sim::Background::kSea;
  s.seed = 12345678901234ULL;
  const Scenario back = deck_sim::parseScenario(deck_sim::scenarioToYaml(s));
  EXPECT_EQ(deck_sim::scenarioToYaml(back), deck_sim::scenarioToYaml(s));
  EXPECT_EQ(back.seed, 12345678901234ULL);
  ASSERT_EQ(back.faults.distractor_lights.size(), 1u);
  EXPECT_EQ(back.faults.distractor_lights[0].position_m.y(), 2.0);
}

TEST(Scenario, ShippedExperimentsLoad) {
  for (const char* name :
       {"hover_stationary", "hover_moving", "landing_stationary", "landing_moving", "approach",
        "approach_paper_start", "demo", "approach_leds_hidden", "landing_h_hidden", "approach_far",
        "search_area_exhausted", "landing_real", "deck_underway", "deck_underway_1mps"}) {
    SCOPED_TRACE(name);
    EXPECT_NO_THROW(deck_sim::loadScenario(kDir + "/" + name + ".yaml"));
  }
  const Scenario paper = deck_sim::loadScenario(kDir + "/approach_paper_start.yaml");
  EXPECT_EQ(paper.initial.position_m.head<2>(), Eigen::Vector2d(0.9, -2.0));
  EXPECT_FALSE(paper.initial.flying);
  EXPECT_EQ(deck_sim::loadScenario(kDir + "/hover_moving.yaml").deck.model,
            deck_sim::DeckModelType::kEmulator);
  EXPECT_EQ(deck_sim::loadScenario(kDir + "/landing_moving.yaml").deck.model,
            deck_sim::DeckModelType::kEmulator);
  EXPECT_EQ(deck_sim::loadScenario(kDir + "/hover_stationary.yaml").deck.model,
            deck_sim::DeckModelType::kStationary);
  EXPECT_NEAR(deck_sim::loadScenario(kDir + "/approach.yaml").initial.yaw_spread_rad, M_PI, 1e-12);
}

TEST(Scenario, UnknownKeysAreNamed) {
  EXPECT_NE(errorOf("sed: 3").find("'sed': unknown key"), std::string::npos) << errorOf("sed: 3");
  EXPECT_NE(errorOf("deck: {emulator: {servo: []}}").find("'deck.emulator.servo'"),
            std::string::npos);
  EXPECT_NE(errorOf("faults: {distractor_lights: [{position_m: [0, 0, 0], colour: red}]}")
                .find("'faults.distractor_lights[0].colour'"),
            std::string::npos);
}

TEST(Scenario, WrongTypesAreNamed) {
  EXPECT_NE(errorOf("drone: {mass_kg: heavy}").find("'drone.mass_kg': expected a finite number"),
            std::string::npos);
  EXPECT_NE(errorOf("drone: {mass_kg: .nan}").find("'drone.mass_kg'"), std::string::npos);
  EXPECT_NE(
      errorOf("initial: {position_m: [1, 2]}").find("'initial.position_m': expected a list of 3"),
      std::string::npos);
  EXPECT_NE(errorOf("initial: {flying: maybe}").find("'initial.flying'"), std::string::npos);
  EXPECT_NE(errorOf("seed: -3").find("'seed'"), std::string::npos);
  EXPECT_NE(errorOf("deck: stationary").find("'deck': must be a map"), std::string::npos);
  EXPECT_NE(errorOf("deck: {model: boat}").find("'deck.model'"), std::string::npos);
  EXPECT_NE(errorOf("render: {background: space}").find("'render.background'"), std::string::npos);
  EXPECT_NE(
      errorOf("deck: {emulator: {servos: [{amplitude_m: 0.01}]}}").find("'deck.emulator.servos'"),
      std::string::npos);
  EXPECT_NE(errorOf("a: [").find("not valid YAML"), std::string::npos);
}

TEST(Scenario, OutOfRangeValuesAreNamed) {
  EXPECT_NE(errorOf("drone: {mass_kg: -1}").find("'drone.mass_kg'"), std::string::npos);
  const std::string servo =
      errorOf("deck: {emulator: {servos: [{period_s: 1}, {period_s: 0}, {period_s: 1}]}}");
  EXPECT_NE(servo.find("'deck.emulator.servos[1].period_s'"), std::string::npos) << servo;
  EXPECT_NE(errorOf("imu: {rate_hz: 33}").find("'imu.rate_hz'"), std::string::npos);
  EXPECT_NE(errorOf("physics_rate_hz: 100").find("'physics_rate_hz'"), std::string::npos);
  EXPECT_NE(
      errorOf("faults: {sonar_outlier_probability: 2}").find("'faults.sonar_outlier_probability'"),
      std::string::npos);
  EXPECT_NE(
      errorOf("faults: {frame_drop_probability: 1.5}").find("'faults.frame_drop_probability'"),
      std::string::npos);
  EXPECT_NE(errorOf("cameras: {bottom: {k_over_f: 0}}").find("'cameras.bottom.k_over_f'"),
            std::string::npos);
  EXPECT_NE(errorOf("pad: {plate_size_m: 0.1}").find("'pad.plate_size_m'"), std::string::npos);
  EXPECT_NE(errorOf("initial: {yaw_spread_rad: 4}").find("'initial.yaw_spread_rad'"),
            std::string::npos);
  EXPECT_NE(errorOf("sonar: {max_range_m: 0.01}").find("'sonar.max_range_m'"), std::string::npos);
  EXPECT_EQ(errorOf(""), "");  // an empty scenario is all defaults
}

TEST(Scenario, OcclusionsParseAndTheirErrorsNameTheKey) {
  const Scenario s = deck_sim::parseScenario(
      "faults: {occlusions: [{camera: front, start_s: 30, duration_s: 3},"
      " {camera: bottom, start_s: 41.5, duration_s: 1}]}");
  ASSERT_EQ(s.faults.occlusions.size(), 2u);
  EXPECT_EQ(s.faults.occlusions[0].camera, deck_sim::Camera::kFront);
  EXPECT_EQ(s.faults.occlusions[1].camera, deck_sim::Camera::kBottom);
  EXPECT_EQ(s.faults.occlusions[1].start_s, 41.5);
  EXPECT_EQ(s.faults.occlusions[1].duration_s, 1.0);
  EXPECT_TRUE(s.faults.occlusions[0].covers(deck_sim::Camera::kFront, 30.0));
  EXPECT_TRUE(s.faults.occlusions[0].covers(deck_sim::Camera::kFront, 32.99));
  EXPECT_FALSE(s.faults.occlusions[0].covers(deck_sim::Camera::kFront, 33.0));
  EXPECT_FALSE(s.faults.occlusions[0].covers(deck_sim::Camera::kFront, 29.99));
  EXPECT_FALSE(s.faults.occlusions[0].covers(deck_sim::Camera::kBottom, 31.0));
  const Scenario back = deck_sim::parseScenario(deck_sim::scenarioToYaml(s));
  EXPECT_EQ(deck_sim::scenarioToYaml(back), deck_sim::scenarioToYaml(s));

  const std::string camera =
      errorOf("faults: {occlusions: [{camera: side, start_s: 1, duration_s: 1}]}");
  EXPECT_NE(camera.find("'faults.occlusions[0].camera': 'side' is not front or bottom"),
            std::string::npos)
      << camera;
  EXPECT_NE(errorOf("faults: {occlusions: [{start_s: 1, duration_s: 1}]}")
                .find("'faults.occlusions[0].camera': missing"),
            std::string::npos);
  const std::string duration = errorOf(
      "faults: {occlusions: [{camera: front, start_s: 1, duration_s: 1},"
      " {camera: bottom, start_s: 1, duration_s: -2}]}");
  EXPECT_NE(duration.find("'faults.occlusions[1].duration_s': must be positive"), std::string::npos)
      << duration;
  EXPECT_NE(errorOf("faults: {occlusions: [{camera: front, start_s: -1, duration_s: 1}]}")
                .find("'faults.occlusions[0].start_s': must not be negative"),
            std::string::npos);
  EXPECT_NE(errorOf("faults: {occlusions: [{camera: front, start_s: x, duration_s: 1}]}")
                .find("'faults.occlusions[0].start_s': expected a finite number"),
            std::string::npos);
  EXPECT_NE(errorOf("faults: {occlusions: [{camera: front, start_s: 1, length_s: 1}]}")
                .find("'faults.occlusions[0].length_s'"),
            std::string::npos);
  EXPECT_NE(
      errorOf("faults: {occlusions: {camera: front}}").find("'faults.occlusions': expected a list"),
      std::string::npos);
}

TEST(Scenario, MissingFileIsNamed) {
  try {
    deck_sim::loadScenario("/nonexistent/x.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/x.yaml"), std::string::npos);
  }
}

namespace {

// Each number of `list(params)` set beyond its bounds (NaN, or one below an integer's lowest) makes
// Params::isValid() false with a message that starts with the field's name: the part's own
// validation walks the same list as the scenario's.
template <typename Params, typename List>
void expectIsValidChecksEachBound(const char* part, List list) {
  SCOPED_TRACE(part);
  const Params defaults;
  std::string why;
  ASSERT_TRUE(defaults.isValid(&why)) << why;
  const std::size_t count = [&] {
    Params p;
    return list(p).size();
  }();
  int checked = 0;
  for (std::size_t i = 0; i < count; ++i) {
    Params p = defaults;
    const dp::Field field = list(p)[i];
    if (field.type == Type::kReal)
      *field.real = NAN;
    else if (field.type == Type::kVector)
      field.vector[0] = NAN;
    else if (field.type == Type::kInteger)
      *field.integer = static_cast<int>(field.bounds.low) - 1;
    else
      continue;
    ++checked;
    EXPECT_FALSE(p.isValid(&why)) << field.name;
    EXPECT_EQ(why.rfind(field.name + " ", 0), 0u) << field.name << ": " << why;
  }
  EXPECT_GE(checked, 1);
}

}  // namespace

TEST(ScenarioParts, EachIsValidChecksTheBoundsOfItsList) {
  using namespace deck_sim;
  expectIsValidChecksEachBound<ImuParams>("imu", [](ImuParams& p) { return fieldList(p); });
  expectIsValidChecksEachBound<OpticalFlowParams>(
      "optical_flow", [](OpticalFlowParams& p) { return fieldList(p); });
  expectIsValidChecksEachBound<SonarParams>("sonar", [](SonarParams& p) { return fieldList(p); });
  expectIsValidChecksEachBound<DroneParams>("drone", [](DroneParams& p) { return fieldList(p); });
  expectIsValidChecksEachBound<SeaStateParams>("sea",
                                               [](SeaStateParams& p) { return fieldList(p); });
  expectIsValidChecksEachBound<EmulatorParams>("emulator",
                                               [](EmulatorParams& p) { return fieldList(p); });
  expectIsValidChecksEachBound<ShipParams>("ship", [](ShipParams& p) { return fieldList(p); });
  expectIsValidChecksEachBound<ImageEffects>("camera", [](ImageEffects& p) {
    dp::FieldList list = fieldList(p);
    return dp::append(list, cameraErrorFieldList(p));
  });
  expectIsValidChecksEachBound<SceneParams>("render", [](SceneParams& p) { return fieldList(p); });
}
