// The scenario loader's `include:` key: included files first, in order, then the file's own keys
// (maps merge, anything else replaces); paths relative to the including file; cycles, missing
// files and bad keys in an included file are errors naming that file. And the shipped envelopes.
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "deck_sim/scenario.h"

using deck_sim::Scenario;
using deck_sim::ScenarioError;

namespace {

const std::string kDir = DECK_SIM_SCENARIO_DIR;

class IncludeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/deck_sim_include_XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
    ASSERT_EQ(std::system(("mkdir -p " + dir_ + "/sub").c_str()), 0);
  }
  void TearDown() override { std::system(("rm -rf " + dir_).c_str()); }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path) << text;
    return path;
  }
  std::string errorOf(const std::string& path) {
    try {
      deck_sim::loadScenario(path);
    } catch (const ScenarioError& error) {
      return error.what();
    }
    return "";
  }

  std::string dir_;
};

}  // namespace

TEST_F(IncludeTest, LaterKeysOverrideAndMapsMerge) {
  write("sub/base.yaml",
        "seed: 3\nimu: {rate_hz: 20.0, yaw_noise_std_rad: 0.01}\n"
        "deck: {ship: {heave: [{amplitude_m: 0.5, period_s: 8, phase_rad: 0}]}}\n");
  write("sub/second.yaml", "imu: {rate_hz: 50.0}\nsonar: {noise_std_m: 0.02}\n");
  const std::string top = write(
      "top.yaml",
      "sonar: {noise_std_m: 0.03}\ninclude: [sub/base.yaml, sub/second.yaml]\n"
      "deck: {ship: {heave: []}}\n");
  const Scenario s = deck_sim::loadScenario(top);
  EXPECT_EQ(s.seed, 3u);                          // from the first file only
  EXPECT_EQ(s.imu.rate_hz, 50.0);                 // the second file overrides the first
  EXPECT_EQ(s.imu.yaw_noise_std_rad, 0.01);       // the map merged: the first file's other key
  EXPECT_EQ(s.sonar.noise_std_m, 0.03);           // the file's own key wins, wherever it stands
  EXPECT_TRUE(s.deck.ship.heave.empty());         // a list replaces, it does not append
  EXPECT_EQ(s.sonar.rate_hz, Scenario().sonar.rate_hz);  // untouched keys keep the defaults
}

TEST_F(IncludeTest, PathsAreRelativeToTheIncludingFileAndNest) {
  write("sub/inner.yaml", "seed: 11\n");
  write("sub/outer.yaml", "include: inner.yaml\ncamera_rate_hz: 10.0\n");  // next to outer.yaml
  const Scenario s = deck_sim::loadScenario(write("top.yaml", "include: sub/outer.yaml\n"));
  EXPECT_EQ(s.seed, 11u);
  EXPECT_EQ(s.camera_rate_hz, 10.0);
  // An absolute path too.
  const Scenario abs = deck_sim::loadScenario(
      write("abs.yaml", "include: " + dir_ + "/sub/inner.yaml\n"));
  EXPECT_EQ(abs.seed, 11u);
  // Text without a file: relative to the directory given.
  EXPECT_EQ(deck_sim::parseScenario("include: inner.yaml", dir_ + "/sub").seed, 11u);
}

TEST_F(IncludeTest, CyclesAreErrorsNamingTheFiles) {
  write("a.yaml", "include: b.yaml\n");
  write("b.yaml", "include: a.yaml\n");
  const std::string error = errorOf(dir_ + "/a.yaml");
  EXPECT_NE(error.find("include cycle"), std::string::npos) << error;
  EXPECT_NE(error.find("a.yaml"), std::string::npos) << error;
  EXPECT_NE(error.find("b.yaml"), std::string::npos) << error;
  write("self.yaml", "include: self.yaml\n");
  EXPECT_NE(errorOf(dir_ + "/self.yaml").find("include cycle"), std::string::npos);
}

TEST_F(IncludeTest, MissingFilesAndBadKeysNameTheirFile) {
  const std::string top = write("top.yaml", "include: nowhere.yaml\n");
  const std::string missing = errorOf(top);
  EXPECT_NE(missing.find("'" + dir_ + "/nowhere.yaml'"), std::string::npos) << missing;
  EXPECT_NE(missing.find("included from '" + top + "'"), std::string::npos) << missing;

  write("bad.yaml", "imu: {rate: 20}\n");
  const std::string bad = errorOf(write("uses_bad.yaml", "include: bad.yaml\n"));
  EXPECT_NE(bad.find(dir_ + "/bad.yaml: scenario key 'imu.rate': unknown key"), std::string::npos)
      << bad;
  write("bad_type.yaml", "drone: {mass_kg: heavy}\n");
  const std::string type = errorOf(write("uses_bad_type.yaml", "include: [bad_type.yaml]\n"));
  EXPECT_NE(type.find("bad_type.yaml: scenario key 'drone.mass_kg'"), std::string::npos) << type;
  EXPECT_NE(errorOf(write("num.yaml", "include: {a: 1}\n")).find("scenario key 'include'"),
            std::string::npos);
  // A value out of range once merged names the key.
  write("range.yaml", "imu: {rate_hz: 33}\n");
  EXPECT_NE(errorOf(write("uses_range.yaml", "include: range.yaml\n")).find("'imu.rate_hz'"),
            std::string::npos);
}

TEST(Envelopes, ExperimentFilesCarryThePaperLabEnvelope) {
  const Scenario lab = deck_sim::loadScenario(kDir + "/../envelopes/paper_lab.yaml");
  EXPECT_EQ(lab.imu.rate_hz, 20.0);
  EXPECT_EQ(lab.faults.latency_s, 0.1);
  for (const char* name : {"hover_stationary", "hover_moving", "landing_stationary",
                           "landing_moving", "approach", "demo"}) {
    SCOPED_TRACE(name);
    const Scenario s = deck_sim::loadScenario(kDir + "/" + name + ".yaml");
    EXPECT_EQ(s.imu.rate_hz, 20.0);
    EXPECT_EQ(s.imu.roll_pitch_noise_std_rad, 0.004);
    EXPECT_EQ(s.sonar.rate_hz, 20.0);
    EXPECT_EQ(s.sonar.noise_std_m, 0.008);
    EXPECT_EQ(s.faults.latency_s, 0.1);
    EXPECT_EQ(s.bottom_camera.noise_std, 4.0);
    EXPECT_EQ(s.front_camera.blur_sigma_px, 0.8);
  }
}

TEST(Envelopes, RealExperimentFilesLayTheArdroneEnvelopeOverTheExperiment) {
  const Scenario real = deck_sim::loadScenario(kDir + "/../envelopes/ardrone_real.yaml");
  EXPECT_TRUE(real.drone.hover_mode);
  EXPECT_EQ(real.imu.rate_hz, 20.0);  // its own include: the paper's envelope under it
  for (const char* name : {"hover_stationary", "hover_moving", "landing_stationary",
                           "landing_moving"}) {
    SCOPED_TRACE(name);
    const Scenario experiment = deck_sim::loadScenario(kDir + "/" + name + ".yaml");
    const Scenario s = deck_sim::loadScenario(kDir + "/" + name + "_real.yaml");
    EXPECT_EQ(s.deck.model, experiment.deck.model);
    EXPECT_EQ(s.initial.position_m, experiment.initial.position_m);
    EXPECT_TRUE(s.drone.hover_mode);
    EXPECT_EQ(s.drone.attitude_time_constant_s, real.drone.attitude_time_constant_s);
    EXPECT_EQ(s.bottom_camera.jpeg_quality, real.bottom_camera.jpeg_quality);
    EXPECT_EQ(s.command_link.latency_s, real.command_link.latency_s);
  }
}
