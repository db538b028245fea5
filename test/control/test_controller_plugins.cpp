// rostest: deck_landing/PidApproachController and deck_landing/PidLandingController loaded through
// pluginlib as deck_landing::FlightController, with their parameters from the parameter server.
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include <dynamic_reconfigure/Reconfigure.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <pluginlib/class_loader.hpp>

#include "deck_landing/PidApproachControllerConfig.h"
#include "deck_landing/PidLandingControllerConfig.h"
#include "deck_landing/control/approach_law.h"
#include "deck_landing/control/flight_controller.h"
#include "deck_landing/control/landing_law.h"
#include "deck_landing/ros/reconfigure_fields.h"

using deck_landing::AttitudeCommand;
using deck_landing::ControlTarget;
using deck_landing::FlightController;
using deck_landing::StateEstimate;

namespace {

constexpr const char* kApproach = "deck_landing/PidApproachController";
constexpr const char* kLanding = "deck_landing/PidLandingController";
const ros::Duration kDt(0.05);

// Made in main() and destroyed there, before ROS shuts down and the plugin library unloads.
std::unique_ptr<pluginlib::ClassLoader<FlightController>> g_loader;

pluginlib::ClassLoader<FlightController>& loader() {
  return *g_loader;
}

pluginlib::UniquePtr<FlightController> make(const std::string& type, const std::string& name) {
  pluginlib::UniquePtr<FlightController> controller = loader().createUniqueInstance(type);
  controller->initialize(name, ros::NodeHandle("~"));
  return controller;
}

StateEstimate approachEstimate(double heading_rad, double distance_m) {
  StateEstimate e;
  e.stage = StateEstimate::STAGE_APPROACH;
  e.approach_valid = true;
  e.approach_heading = heading_rad;
  e.approach_distance = distance_m;
  e.altitude_valid = true;
  e.z_l = 2.0;
  return e;
}

StateEstimate landingEstimate(double x_l, double y_l, double z_l) {
  StateEstimate e;
  e.stage = StateEstimate::STAGE_LANDING;
  e.position_valid = e.altitude_valid = e.attitude_valid = e.yaw_valid = true;
  e.x_l = x_l;
  e.y_l = y_l;
  e.z_l = z_l;
  return e;
}

std::string invalidArgumentOf(const std::string& type, const std::string& name) {
  try {
    make(type, name);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

// The .cfg's defaults, by name, against the core's: the same set of names and values.
template <typename Config, typename Params>
void expectSameDefaults(Params defaults) {
  dynamic_reconfigure::Config message;
  Config::__getDefault__().__toMessage__(message);
  std::map<std::string, double> cfg;
  for (const auto& p : message.doubles)
    cfg[p.name] = p.value;
  EXPECT_TRUE(message.ints.empty() && message.bools.empty() && message.strs.empty());
  const deck_landing::params::FieldList list = fieldList(defaults);
  for (const deck_landing::params::Field& field : list) {
    ASSERT_TRUE(cfg.count(field.name)) << field.name << " is not in the .cfg";
    EXPECT_NEAR(cfg[field.name], *field.real, 1e-9) << field.name;
  }
  EXPECT_EQ(list.size(), cfg.size());
}

// Every field of `Params` set to a value of its own, through the config and back.
template <typename Config, typename Params>
void expectRoundTrip() {
  namespace rf = deck_landing::reconfigure_fields;
  Params original;
  double offset = 0.0;
  const deck_landing::params::FieldList sent = fieldList(original);
  for (const deck_landing::params::Field& field : sent)
    *field.real += (offset += 0.001);
  const Config config = rf::configFromFields<Config>(sent, "test");
  Params back;
  const deck_landing::params::FieldList received = fieldList(back);
  rf::fieldsFromConfig(config, received, "test");
  ASSERT_EQ(received.size(), sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i)
    EXPECT_DOUBLE_EQ(*received[i].real, *sent[i].real) << sent[i].name;
}

}  // namespace

TEST(ControllerPlugins, ConfigConversionsCarryEveryFieldBothWays) {
  expectRoundTrip<deck_landing::PidApproachControllerConfig,
                  deck_landing::control::ApproachParams>();
  expectRoundTrip<deck_landing::PidLandingControllerConfig, deck_landing::control::LandingParams>();
}

// A .cfg entry that is no field of the list (here: the list without its first field), or one of
// another type, is a programming error naming it, both ways.
TEST(ControllerPlugins, AnEntryThatIsNoFieldIsAnErrorNamingIt) {
  using deck_landing::PidApproachControllerConfig;
  namespace rf = deck_landing::reconfigure_fields;
  deck_landing::control::ApproachParams params;
  deck_landing::params::FieldList list = fieldList(params);
  const std::string missing = list.front().name;
  list.erase(list.begin());
  try {
    rf::configFromFields<PidApproachControllerConfig>(list, "test");
    FAIL() << "no error";
  } catch (const std::logic_error& error) {
    EXPECT_NE(std::string(error.what()).find(missing), std::string::npos) << error.what();
  }
  EXPECT_THROW(rf::fieldsFromConfig(PidApproachControllerConfig::__getDefault__(), list, "test"),
               std::logic_error);
  int not_a_real = 1;
  list.insert(list.begin(), deck_landing::params::integer(missing, not_a_real, "-",
                                                          deck_landing::params::Bounds(), ""));
  EXPECT_THROW(rf::fieldsFromConfig(PidApproachControllerConfig::__getDefault__(), list, "test"),
               std::logic_error);
}

TEST(ControllerPlugins, ReconfigureDefaultsAreTheLawsDefaults) {
  expectSameDefaults<deck_landing::PidApproachControllerConfig>(
      deck_landing::control::ApproachParams());
  expectSameDefaults<deck_landing::PidLandingControllerConfig>(
      deck_landing::control::LandingParams());
}

TEST(ControllerPlugins, BothNamesResolveAndAnUnknownOneFails) {
  EXPECT_TRUE(loader().isClassAvailable(kApproach));
  EXPECT_TRUE(loader().isClassAvailable(kLanding));
  EXPECT_NO_THROW(loader().createUniqueInstance(kApproach));
  EXPECT_NO_THROW(loader().createUniqueInstance(kLanding));
  EXPECT_FALSE(loader().isClassAvailable("deck_landing/NoSuchController"));
  EXPECT_THROW(loader().createUniqueInstance("deck_landing/NoSuchController"),
               pluginlib::PluginlibException);
}

TEST(ControllerPlugins, ApproachControllerTurnsPitchesAndSwitches) {
  auto controller = make(kApproach, "approach");
  EXPECT_EQ(controller->name(), "approach");
  ControlTarget target;
  target.leds_found = true;
  target.led_u_px = 200.0;
  const ros::Time t0(100.0);
  // Platform on the left: turn left, no pitch while misaligned.
  AttitudeCommand cmd = controller->update(t0, kDt, approachEstimate(0.3, 2.0), target);
  EXPECT_LT(cmd.yaw_rate, 0.0);
  EXPECT_EQ(cmd.pitch, 0.0);
  EXPECT_EQ(cmd.header.frame_id, "B");
  EXPECT_EQ(cmd.header.stamp, t0);
  EXPECT_FALSE(controller->status().finished);
  // Aligned: nose down, toward the platform.
  cmd = controller->update(t0 + kDt, kDt, approachEstimate(0.01, 2.0), target);
  EXPECT_LT(cmd.pitch, 0.0);
  // l < 0: finished, the mission switches to the bottom camera.
  controller->update(t0 + kDt * 2.0, kDt, approachEstimate(0.0, -0.05), target);
  EXPECT_TRUE(controller->status().finished);
  controller->reset();
  EXPECT_FALSE(controller->status().finished);
  // NaN in: never NaN out.
  StateEstimate bad = approachEstimate(std::nan(""), 2.0);
  cmd = controller->update(t0 + kDt * 3.0, kDt, bad, target);
  EXPECT_TRUE(std::isfinite(cmd.yaw_rate) && std::isfinite(cmd.pitch));
}

TEST(ControllerPlugins, LandingControllerHoldsOverTheHAndRequestsLand) {
  auto controller = make(kLanding, "landing");
  ControlTarget target;
  target.hover_altitude_m = 1.0;
  target.commit_height_m = 0.26;
  const ros::Time t0(200.0);
  AttitudeCommand cmd = controller->update(t0, kDt, landingEstimate(0.3, 0.2, 1.0), target);
  EXPECT_LT(cmd.pitch, 0.0);  // H ahead: forward
  EXPECT_GT(cmd.roll, 0.0);   // H right: roll right
  EXPECT_FALSE(controller->status().finished);
  target.descend = true;
  cmd = controller->update(t0 + ros::Duration(2.0), kDt, landingEstimate(0, 0, 1.0), target);
  cmd = controller->update(t0 + ros::Duration(4.0), kDt, landingEstimate(0, 0, 1.0), target);
  EXPECT_LT(cmd.vertical_speed, 0.0);  // the planner's z_d has moved below 1 m
  EXPECT_NEAR(controller->status().altitude_setpoint_m, 1.0 - 0.15 * 2.0, 1e-6);
  controller->update(t0 + ros::Duration(4.05), kDt, landingEstimate(0, 0, 0.2), target);
  EXPECT_TRUE(controller->status().finished);
}

TEST(ControllerPlugins, ParametersComeFromTheControllersNamespace) {
  // ~tuned_approach/heading_output_limit: 0.3 bounds the yaw rate.
  auto approach = make(kApproach, "tuned_approach");
  AttitudeCommand cmd =
      approach->update(ros::Time(1.0), kDt, approachEstimate(1.5, 2.0), ControlTarget());
  EXPECT_NEAR(cmd.yaw_rate, -0.3, 1e-9);
  auto landing = make(kLanding, "tuned_landing");
  cmd = landing->update(ros::Time(1.0), kDt, landingEstimate(5.0, 0.0, 1.0), ControlTarget());
  EXPECT_NEAR(cmd.pitch, -0.05, 1e-9);
  // The defaults of config/controllers.yaml otherwise: 0.8 rad/s.
  auto standard = make(kApproach, "approach");
  cmd = standard->update(ros::Time(1.0), kDt, approachEstimate(1.5, 2.0), ControlTarget());
  EXPECT_NEAR(cmd.yaw_rate, -0.8, 1e-9);
}

TEST(ControllerPlugins, BadParametersFailByName) {
  std::string message = invalidArgumentOf(kApproach, "negative_approach");
  EXPECT_NE(message.find("negative_approach/heading_kp"), std::string::npos) << message;
  message = invalidArgumentOf(kLanding, "negative_landing");
  EXPECT_NE(message.find("negative_landing/altitude_output_limit"), std::string::npos) << message;
  message = invalidArgumentOf(kLanding, "text_landing");
  EXPECT_NE(message.find("text_landing/yaw_kd"), std::string::npos) << message;
}

TEST(ControllerPlugins, LifecycleIsEnforced) {
  auto controller = loader().createUniqueInstance(kApproach);
  EXPECT_FALSE(controller->isInitialized());
  EXPECT_THROW(controller->update(ros::Time(1.0), kDt, StateEstimate(), ControlTarget()),
               std::logic_error);
  controller->initialize("approach", ros::NodeHandle("~"));
  EXPECT_TRUE(controller->isInitialized());
  EXPECT_THROW(controller->initialize("approach", ros::NodeHandle("~")), std::logic_error);
}

TEST(ControllerPlugins, DynamicReconfigureRetunesLive) {
  auto controller = make(kApproach, "reconfigured_approach");
  const std::string service =
      ros::NodeHandle("~").resolveName("reconfigured_approach") + "/set_parameters";
  ASSERT_TRUE(ros::service::waitForService(service, ros::Duration(10.0))) << service;
  dynamic_reconfigure::Reconfigure srv;
  dynamic_reconfigure::DoubleParameter limit;
  limit.name = "heading_output_limit";
  limit.value = 0.2;
  srv.request.config.doubles.push_back(limit);
  ASSERT_TRUE(ros::service::call(service, srv));
  AttitudeCommand cmd =
      controller->update(ros::Time(1.0), kDt, approachEstimate(1.5, 2.0), ControlTarget());
  EXPECT_NEAR(cmd.yaw_rate, -0.2, 1e-9);

  // A value the law rejects (hysteresis above the threshold) leaves the old one in effect.
  dynamic_reconfigure::Reconfigure bad;
  dynamic_reconfigure::DoubleParameter hysteresis;
  hysteresis.name = "align_hysteresis_rad";
  hysteresis.value = 0.5;
  bad.request.config.doubles.push_back(hysteresis);
  ASSERT_TRUE(ros::service::call(service, bad));
  bool reported_old = false;
  for (const auto& p : bad.response.config.doubles) {
    if (p.name == "align_hysteresis_rad")
      reported_old = std::fabs(p.value - 0.0174532925) < 1e-6;
  }
  EXPECT_TRUE(reported_old);
  // Still pitches forward at 3 degrees (with a 0.5 rad hysteresis it would not).
  controller->reset();
  cmd = controller->update(ros::Time(2.0), kDt, approachEstimate(0.05, 2.0), ControlTarget());
  EXPECT_LT(cmd.pitch, 0.0);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_controller_plugins");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(1);  // serves the reconfigure services while the tests call them
  spinner.start();
  g_loader = std::make_unique<pluginlib::ClassLoader<FlightController>>(
      "deck_landing", "deck_landing::FlightController");
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  g_loader.reset();
  return result;
}
