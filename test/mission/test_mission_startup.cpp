// rostest: the Mission wrapper's start-up checks, with the class built in this process.
#include <memory>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <ros/ros.h>

#include "deck_landing/mission/mission_ros.h"

namespace {

// The start-up error of a Mission whose private parameters are under ~<ns>, or "" when it
// starts.
std::string startupError(const std::string& ns) {
  try {
    deck_landing::MissionRos mission(ros::NodeHandle(ns), ros::NodeHandle("~" + ns));
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST(MissionStartup, GoodParametersLoadBothControllers) {
  deck_landing::MissionRos mission(ros::NodeHandle("good"), ros::NodeHandle("~good"));
  EXPECT_EQ(mission.phase(), deck_landing::mission::Phase::kIdle);
  // Both controllers were initialised under ~good/approach and ~good/landing: their reconfigure
  // services exist.
  EXPECT_TRUE(ros::service::exists(
      ros::NodeHandle("~good").resolveName("approach") + "/set_parameters", false));
  EXPECT_TRUE(ros::service::exists(
      ros::NodeHandle("~good").resolveName("landing") + "/set_parameters", false));
}

TEST(MissionStartup, AnUnknownControllerNameIsNamed) {
  std::string message = startupError("unknown_approach");
  EXPECT_NE(message.find("deck_landing/NoSuchController"), std::string::npos) << message;
  EXPECT_NE(message.find("approach_controller"), std::string::npos) << message;
  // The message lists what is declared, to help with a typo.
  EXPECT_NE(message.find("deck_landing/PidApproachController"), std::string::npos) << message;
  message = startupError("unknown_landing");
  EXPECT_NE(message.find("other_package/Nonexistent"), std::string::npos) << message;
  EXPECT_NE(message.find("landing_controller"), std::string::npos) << message;
}

TEST(MissionStartup, ANegativeGainIsNamed) {
  const std::string message = startupError("negative_gain");
  EXPECT_NE(message.find("negative_gain/landing/x_kp"), std::string::npos) << message;
}

TEST(MissionStartup, BadMissionParametersAreNamed) {
  std::string message = startupError("bad_hover");
  EXPECT_NE(message.find("bad_hover/hover_altitude_m"), std::string::npos) << message;
  message = startupError("bad_safe_end");
  EXPECT_NE(message.find("safe_end"), std::string::npos) << message;
  EXPECT_NE(message.find("sideways"), std::string::npos) << message;
  message = startupError("bad_go_arounds");
  EXPECT_NE(message.find("max_go_arounds"), std::string::npos) << message;
}

// A misspelt key would otherwise be ignored and its default flown without a word.
TEST(MissionStartup, AMisspeltKeyIsNamed) {
  std::string message = startupError("misspelt_mission");
  EXPECT_NE(message.find("misspelt_mission/comit_height_m is not a parameter of the mission"),
            std::string::npos)
      << message;
  message = startupError("misspelt_gain");
  EXPECT_NE(message.find("misspelt_gain/landing/x_kpp"), std::string::npos) << message;
  message = startupError("bad_auto_start");
  EXPECT_NE(message.find("auto_start"), std::string::npos) << message;
  EXPECT_NE(message.find("true or false"), std::string::npos) << message;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_mission_startup");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
