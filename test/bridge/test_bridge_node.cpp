// rostest: the ArdroneBridge wrapper built in this process (bridge_startup.test says what).
#include <atomic>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/UInt64MultiArray.h>
#include <std_srvs/Empty.h>

#include "deck_landing/AttitudeCommand.h"
#include "deck_landing/CameraChannel.h"
#include "deck_landing/StateEstimate.h"
#include "deck_landing/bridge/ardrone_bridge_ros.h"

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

std::string startupError(const std::string& ns) {
  try {
    deck_landing::loadArdroneBridgeParams(ros::NodeHandle("~" + ns));
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

template <typename Done>
bool waitFor(Done done, double wall_s = 5.0) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wall_s);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    if (done())
      return true;
    ros::WallDuration(0.005).sleep();
  }
  return done();
}

// A bridge under ~good with the driver's and the mission's sides of it.
class BridgeIo : public ::testing::Test {
 protected:
  void SetUp() override {
    bridge_ = std::make_unique<deck_landing::ArdroneBridge>(nh_, ros::NodeHandle("~good"));
    cmd_pub_ = nh_.advertise<deck_landing::AttitudeCommand>("cmd", 10);
    estimate_pub_ = nh_.advertise<deck_landing::StateEstimate>("state_estimate", 10);
    imu_pub_ = nh_.advertise<sensor_msgs::Imu>("ardrone/imu", 10);
    odom_pub_ = nh_.advertise<nav_msgs::Odometry>("ardrone/odometry", 10);
    front_pub_ = nh_.advertise<sensor_msgs::Image>("ardrone/front/image_raw", 10);
    bottom_pub_ = nh_.advertise<sensor_msgs::Image>("ardrone/bottom/image_raw", 10);
    channel_pub_ = nh_.advertise<deck_landing::CameraChannel>("camera_channel", 1, true);
    twist_sub_ = nh_.subscribe<geometry_msgs::Twist>(
        "cmd_vel", 100, [this](const geometry_msgs::Twist::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          twists_.push_back(*m);
        });
    imu_sub_ = nh_.subscribe<sensor_msgs::Imu>(
        "imu", 100, [this](const sensor_msgs::Imu::ConstPtr&) { ++imus_; });
    sonar_sub_ = nh_.subscribe<sensor_msgs::Range>("sonar", 100,
                                                   [this](const sensor_msgs::Range::ConstPtr& m) {
                                                     std::lock_guard<std::mutex> lock(mutex_);
                                                     last_range_ = m->range;
                                                     ++ranges_;
                                                   });
    front_image_sub_ = nh_.subscribe<sensor_msgs::Image>(
        "front_camera/image_raw", 10,
        [this](const sensor_msgs::Image::ConstPtr&) { ++front_images_; });
    image_sub_ = nh_.subscribe<sensor_msgs::Image>("bottom_camera/image_raw", 10,
                                                   [this](const sensor_msgs::Image::ConstPtr& m) {
                                                     std::lock_guard<std::mutex> lock(mutex_);
                                                     bottom_frame_id_ = m->header.frame_id;
                                                     ++bottom_images_;
                                                   });
    counters_sub_ = ros::NodeHandle("~good").subscribe<std_msgs::UInt64MultiArray>(
        "counters", 10, [this](const std_msgs::UInt64MultiArray::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          counters_ = m->data;
        });
    toggle_srv_ = nh_.advertiseService<std_srvs::Empty::Request, std_srvs::Empty::Response>(
        "ardrone/togglecam", [this](std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
          ++toggles_;
          return true;
        });
    ASSERT_TRUE(waitFor([this] {
      return cmd_pub_.getNumSubscribers() > 0 && imu_pub_.getNumSubscribers() > 0 &&
             odom_pub_.getNumSubscribers() > 0 && estimate_pub_.getNumSubscribers() > 0 &&
             front_pub_.getNumSubscribers() > 0 && twist_sub_.getNumPublishers() > 0 &&
             imu_sub_.getNumPublishers() > 0 && sonar_sub_.getNumPublishers() > 0 &&
             image_sub_.getNumPublishers() > 0 && counters_sub_.getNumPublishers() > 0;
    }));
  }

  sensor_msgs::Imu levelImu() const {
    sensor_msgs::Imu imu;
    imu.header.stamp = ros::Time::now();
    imu.orientation.w = 1.0;
    imu.linear_acceleration.z = 9.8;
    return imu;
  }
  void feedFresh() {
    deck_landing::StateEstimate e;
    e.header.stamp = ros::Time::now();
    estimate_pub_.publish(e);
    imu_pub_.publish(levelImu());
  }
  deck_landing::AttitudeCommand command(double roll, double pitch, double yaw_rate, double vz) {
    deck_landing::AttitudeCommand c;
    c.header.stamp = ros::Time::now();
    c.roll = roll;
    c.pitch = pitch;
    c.yaw_rate = yaw_rate;
    c.vertical_speed = vz;
    return c;
  }
  std::uint64_t counter(int i) {
    std::lock_guard<std::mutex> lock(mutex_);
    return counters_.size() > static_cast<std::size_t>(i) ? counters_[i] : 0;
  }
  // The first cmd_vel after the first `n` that `pick` accepts (the watchdog's timer may send
  // hovers between the commands).
  template <typename Pick>
  bool nextTwist(std::size_t n, geometry_msgs::Twist* twist, Pick pick) {
    return waitFor([&] {
      std::lock_guard<std::mutex> lock(mutex_);
      for (std::size_t i = n; i < twists_.size(); ++i) {
        if (pick(twists_[i])) {
          *twist = twists_[i];
          return true;
        }
      }
      return false;
    });
  }
  static bool isCommand(const geometry_msgs::Twist& t) { return t.angular.x != 0.0; }
  static bool any(const geometry_msgs::Twist&) { return true; }
  std::size_t twistCount() {
    std::lock_guard<std::mutex> lock(mutex_);
    return twists_.size();
  }

  // What the callbacks write, declared first so that it is destroyed last: the spinner's
  // threads run the callbacks until their subscriptions (below) are gone.
  std::mutex mutex_;
  std::deque<geometry_msgs::Twist> twists_;
  std::vector<std::uint64_t> counters_;
  std::atomic<int> imus_{0}, ranges_{0}, front_images_{0}, bottom_images_{0}, toggles_{0};
  float last_range_ = 0.0f;
  std::string bottom_frame_id_;

  ros::NodeHandle nh_;
  ros::Publisher cmd_pub_, estimate_pub_, imu_pub_, odom_pub_, front_pub_, bottom_pub_,
      channel_pub_;
  std::unique_ptr<deck_landing::ArdroneBridge> bridge_;
  ros::Subscriber twist_sub_, imu_sub_, sonar_sub_, front_image_sub_, image_sub_, counters_sub_;
  ros::ServiceServer toggle_srv_;
};

using Counter = deck_landing::ArdroneBridge::Counter;

}  // namespace

TEST(BridgeStartup, UnknownOrBadParametersAreNamed) {
  EXPECT_EQ(startupError("good"), "");
  std::string message = startupError("unknown");
  EXPECT_NE(message.find("unknown/euler_angle_mx"), std::string::npos) << message;
  message = startupError("bad_limit");
  EXPECT_NE(message.find("euler_angle_max"), std::string::npos) << message;
  message = startupError("bad_watchdog");
  EXPECT_NE(message.find("bad_watchdog/watchdog_timeout_s"), std::string::npos) << message;
  message = startupError("bad_type");
  EXPECT_NE(message.find("bad_type/toggle_camera"), std::string::npos) << message;
}

TEST(BridgeStartup, TheDriversLimitsComeFromItsNode) {
  const deck_landing::ArdroneBridgeParams p =
      deck_landing::loadArdroneBridgeParams(ros::NodeHandle("~good"));
  EXPECT_DOUBLE_EQ(p.limits.euler_angle_max_rad, 0.25);
  EXPECT_DOUBLE_EQ(p.limits.control_vz_max_mps, 1.0);  // 1000 mm/s
  EXPECT_DOUBLE_EQ(p.limits.control_yaw_radps, 2.0);
}

TEST_F(BridgeIo, ACommandIsScaledWithTheDriversSignsAndNanNeverReachesCmdVel) {
  feedFresh();
  ASSERT_TRUE(waitFor([this] { return imus_ > 0; }));
  std::size_t n = twistCount();
  cmd_pub_.publish(command(0.05, -0.1, 0.5, 0.5));
  geometry_msgs::Twist t;
  ASSERT_TRUE(nextTwist(n, &t, isCommand));
  EXPECT_NEAR(t.linear.x, 0.4, 1e-9);     // nose down 0.1 of 0.25 rad: forward
  EXPECT_NEAR(t.linear.y, -0.2, 1e-9);    // rolling right: -linear.y
  EXPECT_NEAR(t.linear.z, 0.5, 1e-9);     // 0.5 of 1.0 m/s
  EXPECT_NEAR(t.angular.z, -0.25, 1e-9);  // turning right: -angular.z
  EXPECT_NE(t.angular.x, 0.0);

  feedFresh();
  n = twistCount();
  cmd_pub_.publish(command(kNan, 0.0, 0.0, 0.1));
  EXPECT_TRUE(waitFor([this] { return counter(Counter::kRejectedCommands) >= 1; }));
  ASSERT_TRUE(nextTwist(n, &t, any));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t i = n; i < twists_.size(); ++i)
      EXPECT_FALSE(isCommand(twists_[i])) << "the NaN command went out";
  }
  for (double v : {t.linear.x, t.linear.y, t.linear.z, t.angular.x, t.angular.y, t.angular.z})
    EXPECT_EQ(v, 0.0) << "the hover, never a NaN";
}

TEST_F(BridgeIo, NanInAnyDriverFieldIsCountedAndNeverPassedOn) {
  const int imus_before = imus_;
  sensor_msgs::Imu imu = levelImu();
  imu.angular_velocity.y = kNan;
  imu_pub_.publish(imu);
  imu = levelImu();
  imu.orientation_covariance[4] = kNan;
  imu_pub_.publish(imu);
  nav_msgs::Odometry odom;
  odom.header.stamp = ros::Time::now();
  odom.pose.pose.position.z = kNan;
  odom_pub_.publish(odom);
  EXPECT_TRUE(waitFor([this] { return counter(Counter::kRejectedDriverMessages) >= 3; }));
  EXPECT_EQ(imus_, imus_before);
  // A good altitude: a range along z_B (level here), and the firmware's 0 on the ground is -inf.
  const int ranges_before = ranges_;
  odom.pose.pose.position.z = 1.25;
  odom_pub_.publish(odom);
  ASSERT_TRUE(waitFor([&] { return ranges_ > ranges_before; }));
  EXPECT_FLOAT_EQ(last_range_, 1.25f);
  odom.pose.pose.position.z = 0.0;
  odom_pub_.publish(odom);
  ASSERT_TRUE(waitFor([&] { return ranges_ > ranges_before + 1; }));
  EXPECT_TRUE(std::isinf(last_range_) && last_range_ < 0.0f);
}

TEST_F(BridgeIo, WithoutAnEstimateTheWatchdogCommandsTheHover) {
  // Navdata keeps coming but no estimate: the watchdog's timer commands the hover.
  const std::uint64_t hovers = counter(Counter::kWatchdogHovers);
  const std::size_t n = twistCount();
  EXPECT_TRUE(waitFor([&] {
    imu_pub_.publish(levelImu());
    ros::WallDuration(0.02).sleep();
    return counter(Counter::kWatchdogHovers) > hovers && twistCount() > n;
  }));
  geometry_msgs::Twist t;
  ASSERT_TRUE(nextTwist(n, &t, any));
  EXPECT_EQ(t.linear.x, 0.0);
  EXPECT_EQ(t.angular.x, 0.0);
}

TEST_F(BridgeIo, ImagesAreRelayedAndALostToggleIsRetried) {
  sensor_msgs::Image image;
  image.header.stamp = ros::Time::now();
  image.header.frame_id = "ardrone_base_frontcam";
  image.width = 4;
  image.height = 2;
  image.encoding = "rgb8";
  image.step = 12;
  image.data.assign(24, 0);
  deck_landing::CameraChannel channel;
  channel.channel = deck_landing::CameraChannel::BOTTOM;
  channel_pub_.publish(channel);
  // The front camera keeps streaming: the toggle was lost; after toggle_timeout_s it is called
  // again.
  EXPECT_TRUE(waitFor([&] {
    image.header.stamp = ros::Time::now();
    front_pub_.publish(image);
    ros::WallDuration(0.02).sleep();
    return toggles_ >= 2;
  }));
  EXPECT_TRUE(waitFor([this] { return counter(Counter::kToggleRetries) >= 1; }));
  // Now the bottom camera streams: relayed with the package's frame, and no more toggles.
  image.header.frame_id = "ardrone_base_bottomcam";
  EXPECT_TRUE(waitFor([&] {
    image.header.stamp = ros::Time::now();
    bottom_pub_.publish(image);
    ros::WallDuration(0.02).sleep();
    return bottom_images_ > 0;
  }));
  const int toggles = toggles_;
  for (int i = 0; i < 30; ++i) {  // 0.6 s of bottom frames: twice the toggle timeout
    image.header.stamp = ros::Time::now();
    bottom_pub_.publish(image);
    ros::WallDuration(0.02).sleep();
  }
  EXPECT_EQ(toggles_, toggles);
  std::lock_guard<std::mutex> lock(mutex_);
  EXPECT_EQ(bottom_frame_id_, "bottom_camera_optical");
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_bridge_node");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
