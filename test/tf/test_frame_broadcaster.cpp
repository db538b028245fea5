// rostest: the FrameBroadcaster nodelet turns StateEstimate into tf N -> L -> B and rejects
// estimates with NaN or inf, counting them and warning.
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <std_msgs/UInt64.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/transform_listener.h>
#include <Eigen/Geometry>

#include "deck_landing/StateEstimate.h"
#include "deck_landing/geometry/frames.h"
#include "deck_landing/tf/frame_broadcaster_ros.h"

namespace dg = deck_landing::geometry;

namespace {

// Calls `step` every 50 ms until `done` returns true or `timeout_s` of wall time has passed.
template <typename Step, typename Done>
bool waitFor(Step step, Done done, double timeout_s) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    step();
    ros::spinOnce();
    if (done())
      return true;
    ros::WallDuration(0.05).sleep();
  }
  return done();
}

deck_landing::StateEstimate validEstimate() {
  deck_landing::StateEstimate e;
  e.header.frame_id = "L";
  e.stage = deck_landing::StateEstimate::STAGE_LANDING;
  e.x_l = 0.3;   // H 0.3 m north of the drone
  e.y_l = -0.2;  // and 0.2 m west
  e.z_l = 1.0;   // and 1 m below
  e.roll = 0.05;
  e.pitch = -0.1;
  e.yaw = 0.4;
  e.position_valid = e.altitude_valid = e.attitude_valid = e.yaw_valid = true;
  return e;
}

}  // namespace

// Built in this process: its start-up checks. A misspelt key would otherwise be ignored.
std::string startupError(const std::string& ns) {
  try {
    deck_landing::FrameBroadcasterRos broadcaster(ros::NodeHandle(ns), ros::NodeHandle("~" + ns));
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(FrameBroadcaster, AMisspeltOrBadParameterStopsStartUpNamingIt) {
  ros::param::set("~misspelt/body_fame", "B");
  std::string message = startupError("misspelt");
  EXPECT_NE(message.find("misspelt/body_fame"), std::string::npos) << message;
  ros::param::set("~not_a_point/h_centre_in_inertial", "origin");
  message = startupError("not_a_point");
  EXPECT_NE(message.find("h_centre_in_inertial"), std::string::npos) << message;
  ros::param::set("~not_a_name/local_frame", 3);
  message = startupError("not_a_name");
  EXPECT_NE(message.find("local_frame"), std::string::npos) << message;
  EXPECT_EQ(startupError("defaults"), "");
}

TEST(FrameBroadcaster, BroadcastsInertialLocalAndBody) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<deck_landing::StateEstimate>("state_estimate", 10);
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);

  const deck_landing::StateEstimate e = validEstimate();
  ASSERT_TRUE(waitFor(
      [&] {
        deck_landing::StateEstimate stamped = e;
        stamped.header.stamp = ros::Time::now();
        pub.publish(stamped);
      },
      [&] { return buffer.canTransform("N", "B", ros::Time(0)); }, 20.0))
      << "no N -> B transform";

  const Eigen::Isometry3d n_from_l =
      tf2::transformToEigen(buffer.lookupTransform("N", "L", ros::Time(0)));
  const Eigen::Isometry3d l_from_b =
      tf2::transformToEigen(buffer.lookupTransform("L", "B", ros::Time(0)));
  // The H centre is at (0.5, -0.25, 0.1) in N (the launch file's parameter): the drone is there
  // minus C_L^N (0.3, -0.2, 1.0) = (0.5 + 0.2, -0.25 - 0.3, 0.1 + 1.0).
  EXPECT_NEAR(n_from_l.translation().x(), 0.7, 1e-6);
  EXPECT_NEAR(n_from_l.translation().y(), -0.55, 1e-6);
  EXPECT_NEAR(n_from_l.translation().z(), 1.1, 1e-6);
  EXPECT_LT((n_from_l.linear() - dg::rotationLocalToInertial()).cwiseAbs().maxCoeff(), 1e-6);
  dg::EulerAngles angles;
  angles.roll_rad = e.roll;
  angles.pitch_rad = e.pitch;
  angles.yaw_rad = e.yaw;
  EXPECT_LT((l_from_b.linear() - dg::rotationBodyToLocal(angles)).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(l_from_b.translation().norm(), 0.0, 1e-9);
  // The H centre seen from N through L lands where the parameter says.
  const Eigen::Vector3d h_in_n = n_from_l * Eigen::Vector3d(e.x_l, e.y_l, e.z_l);
  EXPECT_TRUE(h_in_n.isApprox(Eigen::Vector3d(0.5, -0.25, 0.1), 1e-6));
}

TEST(FrameBroadcaster, RejectsNonFiniteEstimatesCountsAndWarns) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<deck_landing::StateEstimate>("state_estimate", 10);
  std::uint64_t rejected = 0;
  ros::Subscriber count_sub = nh.subscribe<std_msgs::UInt64>(
      "frame_broadcaster/rejected_estimates", 10,
      [&](const std_msgs::UInt64::ConstPtr& msg) { rejected = msg->data; });
  bool warned = false;
  ros::Subscriber log_sub = nh.subscribe<rosgraph_msgs::Log>(
      "/rosout", 100, [&](const rosgraph_msgs::Log::ConstPtr& log) {
        if (log->level == rosgraph_msgs::Log::WARN &&
            log->msg.find("NaN or inf") != std::string::npos)
          warned = true;
      });
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);

  // A poisoned estimate, far from the valid one, with a NaN in the covariance.
  deck_landing::StateEstimate bad = validEstimate();
  bad.x_l = 50.0;
  bad.covariance[7] = std::nan("");
  ASSERT_TRUE(waitFor(
      [&] {
        bad.header.stamp = ros::Time::now();
        pub.publish(bad);
      },
      [&] { return rejected >= 3 && warned; }, 20.0))
      << "rejected " << rejected << ", warned " << warned;

  deck_landing::StateEstimate inf_yaw = validEstimate();
  inf_yaw.yaw = INFINITY;
  const std::uint64_t before = rejected;
  ASSERT_TRUE(waitFor(
      [&] {
        inf_yaw.header.stamp = ros::Time::now();
        pub.publish(inf_yaw);
      },
      [&] { return rejected > before; }, 20.0));

  // Nothing of the poisoned estimates reached tf: N -> L never took the 50 m offset.
  if (buffer.canTransform("N", "L", ros::Time(0))) {
    const auto t = buffer.lookupTransform("N", "L", ros::Time(0));
    EXPECT_LT(std::fabs(t.transform.translation.y), 10.0);
  }
}

// Two estimates of one stamp (the estimator publishes one per camera tick, and both cameras can
// tick at once): tf takes one transform per frame and stamp, so the second is not broadcast;
// rviz and every tf listener would warn TF_REPEATED_DATA about it.
TEST(FrameBroadcaster, BroadcastsOneTransformPerStamp) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<deck_landing::StateEstimate>("state_estimate", 10);
  std::map<ros::Time, int> body_transforms_by_stamp;
  ros::Subscriber tf_sub =
      nh.subscribe<tf2_msgs::TFMessage>("/tf", 100, [&](const tf2_msgs::TFMessage::ConstPtr& msg) {
        for (const auto& t : msg->transforms)
          if (t.child_frame_id == "B")
            ++body_transforms_by_stamp[t.header.stamp];
      });
  ASSERT_TRUE(waitFor(
      [] {}, [&] { return pub.getNumSubscribers() > 0 && tf_sub.getNumPublishers() > 0; }, 20.0));

  deck_landing::StateEstimate e = validEstimate();
  e.header.stamp = ros::Time(1000.0);
  pub.publish(e);
  e.yaw = 0.5;  // the second estimate of the same instant
  pub.publish(e);
  deck_landing::StateEstimate later = validEstimate();
  later.header.stamp = ros::Time(1000.05);
  pub.publish(later);
  ASSERT_TRUE(
      waitFor([] {}, [&] { return body_transforms_by_stamp.count(later.header.stamp); }, 20.0));
  EXPECT_EQ(body_transforms_by_stamp[ros::Time(1000.0)], 1);
  EXPECT_EQ(body_transforms_by_stamp[later.header.stamp], 1);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_frame_broadcaster");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
