// rostest: the Mission nodelet through takeoff -> climb -> search -> approach -> hover -> land ->
// landed, driven by scripted StateEstimate, LedDetection and HSignDetection messages at 20 Hz,
// checking mission_status, cmd, takeoff and land; on the way a NaN estimate (hover command,
// counted) and a stale estimate (hover command from the watchdog); then abort and reset.
#include <cmath>
#include <functional>
#include <string>

#include <geometry_msgs/PointStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/Empty.h>
#include <std_msgs/UInt64.h>
#include <std_srvs/Trigger.h>

#include "deck_landing/AttitudeCommand.h"
#include "deck_landing/HSignDetection.h"
#include "deck_landing/LedDetection.h"
#include "deck_landing/MissionStatus.h"
#include "deck_landing/StateEstimate.h"

using deck_landing::AttitudeCommand;
using deck_landing::MissionStatus;

namespace {

// The scripted world and what the mission says back.
class World {
 public:
  World() {
    estimate_pub_ = nh_.advertise<deck_landing::StateEstimate>("state_estimate", 10);
    leds_pub_ = nh_.advertise<deck_landing::LedDetection>("led_detection", 10);
    h_pub_ = nh_.advertise<deck_landing::HSignDetection>("h_detection", 10);
    cmd_sub_ =
        nh_.subscribe<AttitudeCommand>("cmd", 100, [this](const AttitudeCommand::ConstPtr& m) {
          cmd = *m;
          ++cmds;
        });
    status_sub_ = nh_.subscribe<MissionStatus>("mission_status", 100,
                                               [this](const MissionStatus::ConstPtr& m) {
                                                 status = *m;
                                                 ++statuses;
                                               });
    takeoff_sub_ = nh_.subscribe<std_msgs::Empty>(
        "takeoff", 10, [this](const std_msgs::Empty::ConstPtr&) { ++takeoffs; });
    land_sub_ = nh_.subscribe<std_msgs::Empty>(
        "land", 10, [this](const std_msgs::Empty::ConstPtr&) { ++lands; });
    rejected_sub_ = nh_.subscribe<std_msgs::UInt64>(
        "mission/rejected_estimates", 10,
        [this](const std_msgs::UInt64::ConstPtr& m) { rejected = m->data; });
    setpoint_sub_ = nh_.subscribe<geometry_msgs::PointStamped>(
        "mission/altitude_setpoint", 10,
        [this](const geometry_msgs::PointStamped::ConstPtr& m) { setpoint = *m; });
    estimate.altitude_valid = true;
    estimate.attitude_valid = true;
  }

  /// One 50 ms tick: publishes what is set (unless paused), spins, sleeps to the next tick.
  void tick() {
    const ros::Time now = ros::Time::now();
    if (publishing) {
      deck_landing::StateEstimate e = estimate;
      e.header.stamp = now;
      e.header.frame_id = "L";
      estimate_pub_.publish(e);
      ++estimates;
      deck_landing::LedDetection leds;
      leds.header.stamp = now;
      leds.found = leds_found;
      leds.u = led_u;
      leds.v = 180.0;
      leds_pub_.publish(leds);
      deck_landing::HSignDetection h;
      h.header.stamp = now;
      h.found = h_found;
      h.u = 320.0;
      h.v = 180.0;
      h_pub_.publish(h);
    }
    ros::WallDuration(0.05).sleep();
    ros::spinOnce();
  }

  /// Ticks until `done` or `timeout_s` of wall time.
  bool until(const std::function<bool()>& done, double timeout_s) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::ok() && ros::WallTime::now() < deadline) {
      tick();
      if (done())
        return true;
    }
    return done();
  }
  bool untilPhase(std::uint8_t phase, double timeout_s) {
    return until([&] { return status.phase == phase; }, timeout_s);
  }

  bool call(const std::string& service, std::string* message = nullptr) {
    std_srvs::Trigger srv;
    if (!ros::service::waitForService(service, ros::Duration(10.0)))
      return false;
    if (!ros::service::call(service, srv))
      return false;
    if (message)
      *message = srv.response.message;
    return srv.response.success;
  }

  deck_landing::StateEstimate estimate;
  bool leds_found = false;
  double led_u = 200.0;
  bool h_found = false;
  bool publishing = true;

  AttitudeCommand cmd;
  MissionStatus status;
  int cmds = 0, statuses = 0, takeoffs = 0, lands = 0, estimates = 0;
  std::uint64_t rejected = 0;
  geometry_msgs::PointStamped setpoint;

 private:
  ros::NodeHandle nh_;
  ros::Publisher estimate_pub_, leds_pub_, h_pub_;
  ros::Subscriber cmd_sub_, status_sub_, takeoff_sub_, land_sub_, rejected_sub_, setpoint_sub_;
};

bool isHover(const AttitudeCommand& c) {
  return c.roll == 0.0 && c.pitch == 0.0 && c.yaw_rate == 0.0 && c.vertical_speed == 0.0;
}

}  // namespace

TEST(Mission, FliesAWholeScriptedMission) {
  World w;
  ASSERT_TRUE(w.until([&] { return w.statuses > 0; }, 20.0)) << "no mission_status";
  EXPECT_EQ(w.status.phase, MissionStatus::PHASE_IDLE);
  EXPECT_EQ(w.status.phase_name, "idle");
  // Status at a steady rate (10 Hz) while nothing changes.
  const int before = w.statuses;
  w.until([] { return false; }, 1.0);
  EXPECT_GE(w.statuses - before, 6);
  // One command per estimate, zero while idle.
  EXPECT_GT(w.cmds, 0);
  EXPECT_TRUE(isHover(w.cmd));

  std::string message;
  ASSERT_TRUE(w.call("mission/start", &message)) << message;
  ASSERT_TRUE(w.untilPhase(MissionStatus::PHASE_TAKEOFF, 5.0));
  ASSERT_TRUE(w.until([&] { return w.takeoffs > 0; }, 5.0));
  EXPECT_FALSE(w.call("mission/start", &message));  // already under way
  EXPECT_NE(message.find("takeoff"), std::string::npos) << message;

  // Airborne: climb to 2 m with a positive vertical speed.
  w.estimate.z_l = 0.6;
  ASSERT_TRUE(w.untilPhase(MissionStatus::PHASE_CLIMB, 5.0));
  EXPECT_EQ(w.status.reason, "airborne");
  ASSERT_TRUE(w.until([&] { return w.cmd.vertical_speed > 0.1; }, 5.0));
  ASSERT_TRUE(w.until([&] { return w.setpoint.point.z == 2.0; }, 5.0));  // the search altitude

  // At 2 m: search, yawing right in place.
  w.estimate.z_l = 2.0;
  ASSERT_TRUE(w.untilPhase(MissionStatus::PHASE_SEARCH, 5.0));
  ASSERT_TRUE(w.until([&] { return w.cmd.yaw_rate > 0.3 && w.cmd.pitch == 0.0; }, 5.0));

  // LEDs found on the left: approach, turning left, not yet forward.
  w.leds_found = true;
  w.estimate.stage = deck_landing::StateEstimate::STAGE_APPROACH;
  w.estimate.approach_valid = true;
  w.estimate.approach_heading = 0.3;
  w.estimate.approach_distance = 1.5;
  ASSERT_TRUE(w.untilPhase(MissionStatus::PHASE_APPROACH, 5.0));
  EXPECT_EQ(w.status.reason, "leds_found");
  ASSERT_TRUE(w.until(
      [&] { return w.status.active_controller == "deck_landing/PidApproachController"; }, 2.0));
  ASSERT_TRUE(w.until([&] { return w.cmd.yaw_rate < -0.1; }, 5.0));
  EXPECT_EQ(w.cmd.pitch, 0.0);

  // Aligned: forward (nose down).
  w.estimate.approach_heading = 0.01;
  ASSERT_TRUE(w.until([&] { return w.cmd.pitch < -0.01; }, 5.0));

  // A poisoned estimate: the hover command, counted.
  w.estimate.x_l = std::nan("");
  ASSERT_TRUE(w.until([&] { return w.rejected >= 1 && isHover(w.cmd); }, 5.0))
      << "rejected " << w.rejected;
  w.estimate.x_l = 0.0;
  ASSERT_TRUE(w.until([&] { return w.cmd.pitch < -0.01; }, 5.0));
  EXPECT_EQ(w.status.phase, MissionStatus::PHASE_APPROACH);

  // The estimate stops: the watchdog's hover commands keep coming.
  w.publishing = false;
  const int cmds_before_pause = w.cmds;
  w.until([] { return false; }, 1.0);
  EXPECT_GE(w.cmds - cmds_before_pause, 8);  // about 20 Hz after the first 0.2 s
  EXPECT_TRUE(isHover(w.cmd));
  w.publishing = true;
  ASSERT_TRUE(w.until([&] { return w.cmd.pitch < -0.01; }, 5.0));

  // l < 0: the bottom camera takes over; hover with the landing controller.
  w.estimate.approach_distance = -0.05;
  w.estimate.z_l = 1.0;
  ASSERT_TRUE(w.untilPhase(MissionStatus::PHASE_HOVER, 5.0));
  EXPECT_EQ(w.status.reason, "switch_to_bottom_camera");
  w.leds_found = false;
  w.estimate.approach_valid = false;
  w.estimate.stage = deck_landing::StateEstimate::STAGE_LANDING;
  w.h_found = true;
  w.estimate.position_valid = w.estimate.yaw_valid = true;
  w.estimate.x_l = 3.0;  // the H far ahead: the landing controller's 0.2 rad, saturated to 0.1
  ASSERT_TRUE(w.until([&] { return w.cmd.pitch < -0.01; }, 5.0));
  w.until([] { return false; }, 0.3);
  EXPECT_DOUBLE_EQ(w.cmd.pitch, -0.1);
  w.estimate.x_l = 0.3;  // the H ahead: forward
  ASSERT_TRUE(w.until([&] { return w.cmd.pitch < -0.01 && w.cmd.pitch > -0.1; }, 5.0));
  ASSERT_TRUE(w.until(
      [&] { return w.status.active_controller == "deck_landing/PidLandingController"; }, 2.0));
  EXPECT_EQ(w.status.phase, MissionStatus::PHASE_HOVER);  // not settled 0.3 m off

  // Settled over the H for hover_settle_s: land, descending along the planner.
  w.estimate.x_l = 0.02;
  ASSERT_TRUE(w.untilPhase(MissionStatus::PHASE_LAND, 5.0));
  EXPECT_EQ(w.status.reason, "hover_settled");
  ASSERT_TRUE(w.until([&] { return w.cmd.vertical_speed < -0.05; }, 5.0));
  // The planner's reference z_d = c - q t, published for plots.
  ASSERT_TRUE(w.until([&] { return w.setpoint.point.z > 0.0 && w.setpoint.point.z < 0.95; }, 5.0))
      << w.setpoint.point.z;
  EXPECT_EQ(w.setpoint.header.frame_id, "L");
  EXPECT_EQ(w.lands, 0);  // never above the commit height

  // Below the commit height: land is called, then touchdown.
  w.estimate.z_l = 0.2;
  w.h_found = false;
  ASSERT_TRUE(w.until([&] { return w.lands > 0; }, 5.0));
  ASSERT_TRUE(w.until([&] { return w.status.reason == "land_committed"; }, 2.0));
  EXPECT_EQ(w.status.phase, MissionStatus::PHASE_LAND);
  w.estimate.z_l = 0.03;
  ASSERT_TRUE(w.untilPhase(MissionStatus::PHASE_LANDED, 5.0));
  EXPECT_EQ(w.status.reason, "touchdown");
  EXPECT_EQ(w.status.go_arounds, 0u);
  EXPECT_EQ(w.status.phase_name, "landed");

  // One command per estimate throughout (the watchdog added the pause's hover commands).
  EXPECT_GE(w.cmds, w.estimates - 5);
}

TEST(Mission, AbortAndReset) {
  World w;
  std::string message;
  ASSERT_TRUE(w.call("mission/reset", &message)) << message;
  ASSERT_TRUE(w.untilPhase(MissionStatus::PHASE_IDLE, 5.0));
  EXPECT_FALSE(w.call("mission/abort", &message));  // nothing in flight
  ASSERT_TRUE(w.call("mission/start", &message)) << message;
  w.estimate.z_l = 0.8;
  ASSERT_TRUE(w.untilPhase(MissionStatus::PHASE_CLIMB, 5.0));
  ASSERT_TRUE(w.call("mission/abort", &message)) << message;
  ASSERT_TRUE(w.untilPhase(MissionStatus::PHASE_ABORTED, 5.0));
  EXPECT_EQ(w.status.reason, "abort_requested");
  ASSERT_TRUE(w.until([&] { return isHover(w.cmd); }, 2.0));
  ASSERT_TRUE(w.call("mission/reset", &message)) << message;
  ASSERT_TRUE(w.untilPhase(MissionStatus::PHASE_IDLE, 5.0));
  EXPECT_EQ(w.status.reason, "reset_requested");
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_mission");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
