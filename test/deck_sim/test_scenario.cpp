// Scenario YAML: the reference file lists exactly the defaults; the shipped experiment files load;
// an unknown key, a wrong type or an out-of-range value fails with a message naming the key.
#include <string>

#include <gtest/gtest.h>

#include "deck_sim/scenario.h"

using deck_sim::Scenario;
using deck_sim::ScenarioError;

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

}  // namespace

TEST(Scenario, ReferenceFileEqualsTheDefaults) {
  const Scenario reference = deck_sim::loadScenario(kDir + "/reference.yaml");
  EXPECT_EQ(deck_sim::scenarioToYaml(reference), deck_sim::scenarioToYaml(Scenario()));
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
        "approach_paper_start", "demo", "approach_leds_hidden", "landing_h_hidden"}) {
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
