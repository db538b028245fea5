// rostest: the simulator started from launch/sim.launch publishes every topic at its rate in sim
// time, steps in lockstep with the commands, and answers cmd, takeoff and land.
#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Empty.h>
#include <std_msgs/String.h>
#include <std_msgs/UInt64.h>
#include <tf2_ros/transform_listener.h>

#include "deck_landing/AttitudeCommand.h"
#include "deck_landing/CameraChannel.h"
#include "deck_sim/ros/simulator.h"

namespace {

// Spins until `done` holds or `timeout_s` of wall time passed.
template <typename Done>
bool waitFor(Done done, double timeout_s) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    if (done())
      return true;
    ros::WallDuration(0.002).sleep();
  }
  return done();
}

// Subscribes to everything; answers each bottom-camera frame with `command` (lockstep). Without
// `images`, it subscribes to neither image nor commands the drone (the lazy-camera test).
class Harness {
 public:
  explicit Harness(bool images) {
    if (images)
      subscribeImages();
    takeoff_pub_ = nh_.advertise<std_msgs::Empty>("takeoff", 1, true);
    land_pub_ = nh_.advertise<std_msgs::Empty>("land", 1, true);
    subs_.push_back(nh_.subscribe<sensor_msgs::CameraInfo>(
        "front_camera/camera_info", 100, [this](const sensor_msgs::CameraInfo::ConstPtr& m) {
          record("front_info", m->header.stamp);
          front_fx_ = m->K[0];
        }));
    subs_.push_back(nh_.subscribe<sensor_msgs::CameraInfo>(
        "bottom_camera/camera_info", 100, [this](const sensor_msgs::CameraInfo::ConstPtr& m) {
          record("bottom_info", m->header.stamp);
          bottom_fx_ = m->K[0];
        }));
    subs_.push_back(nh_.subscribe<std_msgs::UInt64>(
        "simulator/frames_rendered", 10,
        [this](const std_msgs::UInt64::ConstPtr& m) { frames_rendered_ = m->data; }));
    subscribeTheRest();
  }

  void subscribeImages() {
    cmd_pub_ = nh_.advertise<deck_landing::AttitudeCommand>("cmd", 10);
    subs_.push_back(nh_.subscribe<sensor_msgs::Image>(
        "front_camera/image_raw", 100, [this](const sensor_msgs::Image::ConstPtr& m) {
          record("front_image", m->header.stamp);
          image_ok_ = image_ok_ && m->width == 640 && m->height == 360 && m->encoding == "bgr8" &&
                      m->header.frame_id == "front_camera_optical";
        }));
    subs_.push_back(nh_.subscribe<sensor_msgs::Image>(
        "bottom_camera/image_raw", 100, [this](const sensor_msgs::Image::ConstPtr& m) {
          record("bottom_image", m->header.stamp);
          if (answering_) {
            deck_landing::AttitudeCommand c = command;
            c.header.stamp = m->header.stamp;
            cmd_pub_.publish(c);
          }
        }));
  }

  void subscribeTheRest() {
    subs_.push_back(nh_.subscribe<sensor_msgs::Imu>(
        "imu", 1000,
        [this](const sensor_msgs::Imu::ConstPtr& m) { record("imu", m->header.stamp); }));
    subs_.push_back(nh_.subscribe<sensor_msgs::Range>(
        "sonar", 1000, [this](const sensor_msgs::Range::ConstPtr& m) {
          record("sonar", m->header.stamp);
          range_ = m->range;
        }));
    subs_.push_back(nh_.subscribe<nav_msgs::Odometry>(
        "ground_truth/drone", 1000, [this](const nav_msgs::Odometry::ConstPtr& m) {
          record("drone", m->header.stamp);
          odom_ = *m;
        }));
    subs_.push_back(nh_.subscribe<geometry_msgs::PoseStamped>(
        "ground_truth/deck", 1000, [this](const geometry_msgs::PoseStamped::ConstPtr& m) {
          record("deck", m->header.stamp);
        }));
    subs_.push_back(nh_.subscribe<rosgraph_msgs::Clock>(
        "/clock", 1000,
        [this](const rosgraph_msgs::Clock::ConstPtr& m) {
          clock_monotonic_ = clock_monotonic_ && m->clock >= clock_;
          clock_ = m->clock;
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
    subs_.push_back(nh_.subscribe<std_msgs::String>(
        "simulator/flight_mode", 10,
        [this](const std_msgs::String::ConstPtr& m) { mode_ = m->data; }));
    subs_.push_back(nh_.subscribe<std_msgs::UInt64>(
        "simulator/lockstep_timeouts", 10,
        [this](const std_msgs::UInt64::ConstPtr& m) { timeouts_ = m->data; }));
    subs_.push_back(nh_.subscribe<std_msgs::UInt64>(
        "simulator/rejected_commands", 10,
        [this](const std_msgs::UInt64::ConstPtr& m) { rejected_ = m->data; }));
  }

  void record(const std::string& topic, const ros::Time& stamp) {
    stamps_[topic].push_back(stamp.toSec());
  }

  // Rate [Hz] of `topic` over the stamps after `from_s`.
  double rate(const std::string& topic, double from_s) const {
    std::vector<double> s;
    for (double t : stamps_.at(topic))
      if (t >= from_s)
        s.push_back(t);
    if (s.size() < 2)
      return 0.0;
    return (s.size() - 1) / (s.back() - s.front());
  }

  ros::NodeHandle nh_;
  ros::Publisher cmd_pub_, takeoff_pub_, land_pub_;
  std::vector<ros::Subscriber> subs_;
  std::map<std::string, std::vector<double>> stamps_;
  deck_landing::AttitudeCommand command;
  bool answering_ = true;
  bool image_ok_ = true;
  bool clock_monotonic_ = true;
  ros::Time clock_;
  nav_msgs::Odometry odom_;
  std::string mode_;
  std::uint64_t rejected_ = 0;
  std::uint64_t timeouts_ = 0;
  std::uint64_t frames_rendered_ = 0;
  double front_fx_ = 0, bottom_fx_ = 0;
  float range_ = 0;
};

Harness* harness = nullptr;

double simNow() {
  return harness->clock_.toSec();
}

}  // namespace

TEST(Simulator, PublishesEveryTopicAtItsRateInSimTime) {
  Harness& h = *harness;
  const std::map<std::string, double> expected = {
      {"front_image", 20.0}, {"bottom_image", 20.0}, {"front_info", 20.0}, {"bottom_info", 20.0},
      {"imu", 100.0},        {"sonar", 25.0},        {"drone", 100.0},     {"deck", 100.0}};
  // Every subscription connected first: on a loaded machine one can take a few seconds.
  const auto all_arrived = [&] {
    for (const auto& e : expected)
      if (!h.stamps_.count(e.first))
        return false;
    return simNow() > 0.5;
  };
  ASSERT_TRUE(waitFor(all_arrived, 30.0)) << "no clock, or a topic never arrived";
  const double from = simNow();
  ASSERT_TRUE(waitFor([&] { return simNow() > from + 3.0; }, 30.0))
      << "sim time stuck at " << simNow();
  EXPECT_TRUE(h.clock_monotonic_);
  for (const auto& e : expected) {
    ASSERT_TRUE(h.stamps_.count(e.first)) << e.first << " never arrived";
    EXPECT_NEAR(h.rate(e.first, from), e.second, 0.03 * e.second) << e.first;
  }
  EXPECT_TRUE(h.image_ok_);
  EXPECT_NEAR(h.bottom_fx_, 1.0 / 0.00146, 1e-6);
  EXPECT_NEAR(h.front_fx_, 320.0 / std::tan(M_PI / 6.0), 1e-6);
  // Landed at the paper's start: on the floor, 15 cm below the deck; the sonar sees the floor.
  EXPECT_NEAR(h.odom_.pose.pose.position.x, 0.9, 0.01);
  EXPECT_NEAR(h.odom_.pose.pose.position.y, -2.0, 0.01);
  EXPECT_EQ(h.odom_.child_frame_id, "B_truth");
  EXPECT_EQ(h.odom_.header.frame_id, "N");
  EXPECT_TRUE(std::isinf(h.range_) && h.range_ < 0);  // 1 cm: below the sonar's minimum

  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  EXPECT_TRUE(waitFor(
      [&] {
        return buffer.canTransform("N", "B_truth", ros::Time(0)) &&
               buffer.canTransform("N", "deck", ros::Time(0)) &&
               buffer.canTransform("B", "front_camera_optical", ros::Time(0)) &&
               buffer.canTransform("B", "bottom_camera_optical", ros::Time(0)) &&
               buffer.canTransform("B", "sonar", ros::Time(0)) &&
               // body_from_truth: the cameras hang off N through B_truth
               buffer.canTransform("N", "bottom_camera_optical", ros::Time(0));
      },
      10.0));
}

TEST(Simulator, LockstepWaitsForTheAnswer) {
  Harness& h = *harness;
  ASSERT_TRUE(waitFor([&] { return simNow() > 0.2; }, 20.0));
  h.answering_ = false;
  ros::WallDuration(0.3).sleep();  // let the answers in flight land
  ros::spinOnce();
  const double frozen = simNow();
  // No answer: within the 3 s timeout the clock stays at the last tick (one chunk of slack).
  waitFor([] { return false; }, 1.0);
  EXPECT_LE(simNow() - frozen, 0.051) << "the simulation ran ahead without answers";
  // After the 3 s timeout it gives the tick up and steps on to the next (one period, not one
  // chunk).
  // /clock comes in steps within a chunk: wait for the whole period, then see it wait again.
  const double before_timeout = simNow();
  ASSERT_TRUE(waitFor([&] { return simNow() >= before_timeout + 0.05 - 1e-6; }, 8.0));
  waitFor([] { return false; }, 1.0);
  EXPECT_LE(simNow() - before_timeout, 0.05 + 1e-6) << "more than one period without an answer";
  h.answering_ = true;
  deck_landing::AttitudeCommand c;
  c.header.stamp = h.clock_;
  h.cmd_pub_.publish(c);
  EXPECT_TRUE(waitFor([&] { return simNow() > frozen + 0.5; }, 10.0));
}

TEST(Simulator, AnswersTakeoffCommandAndLand) {
  Harness& h = *harness;
  ASSERT_TRUE(waitFor([&] { return !h.mode_.empty(); }, 20.0));
  EXPECT_EQ(h.mode_, "landed");
  h.takeoff_pub_.publish(std_msgs::Empty());
  // Climbs from -0.14 m to the takeoff height (0.8 m above the floor) and hovers.
  ASSERT_TRUE(
      waitFor([&] { return h.mode_ == "flying" && h.odom_.pose.pose.position.z > 0.5; }, 30.0))
      << "mode " << h.mode_ << ", z " << h.odom_.pose.pose.position.z;

  // Nose down (negative pitch): forward along x_B.
  h.command.pitch = -0.1;
  const double t0 = simNow();
  ASSERT_TRUE(waitFor([&] { return simNow() > t0 + 1.5; }, 20.0));
  EXPECT_GT(h.odom_.twist.twist.linear.x, 0.3);  // in B_truth
  EXPECT_NEAR(h.odom_.twist.twist.linear.y, 0.0, 0.05);

  // A NaN command is ignored and counted.
  const std::uint64_t before = h.rejected_;
  h.command.pitch = std::nan("");
  ASSERT_TRUE(waitFor([&] { return h.rejected_ > before; }, 10.0));
  h.command.pitch = 0.0;

  h.land_pub_.publish(std_msgs::Empty());
  ASSERT_TRUE(waitFor([&] { return h.mode_ == "landed"; }, 30.0)) << "mode " << h.mode_;
  const double t1 = simNow();
  ASSERT_TRUE(waitFor([&] { return simNow() > t1 + 0.5; }, 10.0));
  EXPECT_TRUE(std::isfinite(h.odom_.pose.pose.position.z));
  EXPECT_LT(h.odom_.pose.pose.position.z, 0.0);  // back on the floor (or the deck edge)
}

// Run by simulator_faults.test only: 120 ms latency and 20 % drops, answered by image stamp.
TEST(Simulator, ABadParameterStopsStartUpNamingIt) {
  // Read before anything is advertised: a wrapper that throws leaves no topic behind.
  ros::NodeHandle nh, bad("~bad_simulator");
  auto expectStartUpError = [&](const std::string& key, const std::string& naming) {
    try {
      deck_sim::SimulatorRos simulator(nh, bad);
      ADD_FAILURE() << key << ": started";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(naming), std::string::npos) << error.what();
    }
    bad.deleteParam(key);
  };
  bad.setParam("camera_channel", "side");
  expectStartUpError("camera_channel", bad.resolveName("camera_channel"));
  bad.setParam("lockstep_timout_s", 2.0);  // misspelt: would silently keep the default
  expectStartUpError("lockstep_timout_s", bad.resolveName("lockstep_timout_s"));
  bad.setParam("real_time_factor", "fast");
  expectStartUpError("real_time_factor", bad.resolveName("real_time_factor"));
  bad.setParam("body_frame", "");
  expectStartUpError("body_frame", bad.resolveName("body_frame"));
  bad.setParam("hold_until_subscribed", "imu");  // not a list
  expectStartUpError("hold_until_subscribed", "~hold_until_subscribed");
  bad.setParam("hold_until_subscribed", std::vector<std::string>{"imu", "cmd"});  // not published
  expectStartUpError("hold_until_subscribed", "'cmd'");
}

TEST(SimulatorFaults, LatencyAndDropsDoNotStallTheLockstep) {
  Harness& h = *harness;
  // In step: frames arrive and are answered (a connection made while the simulation runs may cost
  // a timeout or two first).
  ASSERT_TRUE(waitFor(
      [&] { return h.stamps_.count("bottom_image") && h.stamps_["bottom_image"].size() > 5; },
      40.0));
  const double sim0 = simNow();
  const std::uint64_t timeouts0 = h.timeouts_;
  ASSERT_TRUE(waitFor([&] { return simNow() > sim0 + 3.0; }, 30.0)) << "stuck at " << simNow();
  // Every delayed frame was answered in time and no dropped frame was waited for.
  EXPECT_EQ(h.timeouts_, timeouts0);
  const double rate = h.rate("bottom_image", sim0);
  EXPECT_GT(rate, 12.0);  // 20 Hz less the drops
  EXPECT_LT(rate, 19.0);

  // The latency: answer by hand, once the clock has settled. The simulator waits for the answer
  // at the step the frame came out, 120 ms after its capture.
  h.answering_ = false;
  ros::WallDuration(0.2).sleep();
  ros::spinOnce();
  for (int frame = 0; frame < 5; ++frame) {
    const size_t seen = h.stamps_["bottom_image"].size();
    deck_landing::AttitudeCommand answer;  // to the last frame, so that the next one comes
    answer.header.stamp = ros::Time(h.stamps_["bottom_image"].back());
    h.cmd_pub_.publish(answer);
    ASSERT_TRUE(waitFor([&] { return h.stamps_["bottom_image"].size() > seen; }, 10.0));
    const double stamp = h.stamps_["bottom_image"].back();
    waitFor([&] { return simNow() >= stamp + 0.12 - 1e-6; }, 1.0);
    waitFor([] { return false; }, 0.05);  // and stays there: the simulator waits for us
    EXPECT_NEAR(simNow() - stamp, 0.12, 1e-6) << "frame stamped " << stamp;
  }
  h.answering_ = true;
}

// Run by paced.test only (see its --gtest_filter): simulated time follows the real-time factor.
TEST(SimulatorPaced, SimulatedTimeRunsAtTheRealTimeFactor) {
  Harness& h = *harness;
  double factor = 0.0;
  ASSERT_TRUE(ros::param::get("~expected_real_time_factor", factor));
  h.answering_ = false;  // paced mode does not wait for commands
  ASSERT_TRUE(waitFor([&] { return simNow() > 0.2; }, 20.0));
  const double sim0 = simNow();
  const ros::WallTime wall0 = ros::WallTime::now();
  ASSERT_TRUE(waitFor([&] { return simNow() > sim0 + 3.0 * factor; }, 20.0));
  const double measured = (simNow() - sim0) / (ros::WallTime::now() - wall0).toSec();
  EXPECT_NEAR(measured, factor, 0.25 * factor);
}

// Run by simulator_lazy.test only (~subscribe_images false): nobody subscribes to an image at
// first, so nothing is rendered while camera_info keeps its rate; subscribing to the front
// camera's image starts that camera alone, unsubscribing stops it.
TEST(SimulatorLazy, ACameraRendersOnlyWhileItsImageIsSubscribed) {
  Harness& h = *harness;
  ASSERT_TRUE(waitFor(
      [&] {
        return simNow() > 0.5 && h.stamps_.count("front_info") && h.stamps_.count("bottom_info");
      },
      20.0))
      << "no clock or camera_info";
  double from = simNow();
  ASSERT_TRUE(waitFor([&] { return simNow() > from + 2.0; }, 30.0)) << "stuck at " << simNow();
  EXPECT_NEAR(h.rate("front_info", from), 20.0, 0.6);
  EXPECT_NEAR(h.rate("bottom_info", from), 20.0, 0.6);
  EXPECT_EQ(h.frames_rendered_, 0u) << "rendered with no image subscriber";

  std::vector<double> image_stamps;
  ros::Subscriber front = h.nh_.subscribe<sensor_msgs::Image>(
      "front_camera/image_raw", 100, [&](const sensor_msgs::Image::ConstPtr& m) {
        image_stamps.push_back(m->header.stamp.toSec());
      });
  ASSERT_TRUE(waitFor([&] { return image_stamps.size() >= 5; }, 20.0)) << "no front image";
  // The front camera alone: 20 rendered frames per simulated second, not 40.
  from = simNow();
  const std::uint64_t rendered0 = h.frames_rendered_;
  ASSERT_TRUE(waitFor([&] { return simNow() > from + 2.0; }, 30.0));
  const double rendered_rate = (h.frames_rendered_ - rendered0) / (simNow() - from);
  EXPECT_NEAR(rendered_rate, 20.0, 2.0);
  EXPECT_NEAR(h.rate("front_info", from), 20.0, 0.6);  // unchanged by the image's subscriber
  // Every image comes with its camera_info (the same stamp).
  const std::vector<double>& infos = h.stamps_["front_info"];
  for (double t : image_stamps)
    EXPECT_NE(std::find(infos.begin(), infos.end(), t), infos.end()) << "image at " << t;

  front.shutdown();
  ASSERT_TRUE(waitFor([&] { return simNow() > from + 3.0; }, 30.0));  // the unsubscription lands
  const std::uint64_t stopped = h.frames_rendered_;
  from = simNow();
  ASSERT_TRUE(waitFor([&] { return simNow() > from + 1.0; }, 30.0));
  EXPECT_EQ(h.frames_rendered_, stopped) << "still rendering without a subscriber";
}

TEST(SimulatorLazy, TheVideoChannelStreamsOneCameraAtATime) {
  // Like the AR.Drone: the camera selected on camera_channel streams, the other does not (its
  // camera_info goes on); a selection of neither camera is counted and ignored.
  Harness& h = *harness;
  std::map<std::string, std::vector<double>> images;
  std::string active;
  std::uint64_t rejected = 0;
  std::vector<ros::Subscriber> subs;
  for (const std::string camera : {"front", "bottom"}) {
    subs.push_back(h.nh_.subscribe<sensor_msgs::Image>(
        camera + "_camera/image_raw", 100,
        [&images, camera](const sensor_msgs::Image::ConstPtr& m) {
          images[camera].push_back(m->header.stamp.toSec());
        }));
  }
  subs.push_back(h.nh_.subscribe<std_msgs::String>(
      "simulator/active_camera", 1,
      [&](const std_msgs::String::ConstPtr& m) { active = m->data; }));
  subs.push_back(h.nh_.subscribe<std_msgs::UInt64>(
      "simulator/rejected_camera_channels", 1,
      [&](const std_msgs::UInt64::ConstPtr& m) { rejected = m->data; }));
  ASSERT_TRUE(
      waitFor([&] { return images["front"].size() > 3 && images["bottom"].size() > 3; }, 20.0))
      << "both cameras stream before any selection";
  // ~active_camera is latched, on a connection of its own: it may land after the images.
  ASSERT_TRUE(waitFor([&] { return !active.empty(); }, 10.0)) << "no ~active_camera";
  EXPECT_EQ(active, "both");
  ros::Publisher channel_pub = h.nh_.advertise<deck_landing::CameraChannel>("camera_channel", 1);
  ASSERT_TRUE(waitFor([&] { return channel_pub.getNumSubscribers() > 0; }, 10.0));

  // Selects `channel`; returns the simulated time by which the switch has taken effect.
  auto select = [&](std::uint8_t channel, const std::string& name) {
    deck_landing::CameraChannel msg;
    msg.channel = channel;
    channel_pub.publish(msg);
    EXPECT_TRUE(waitFor([&] { return active == name; }, 10.0)) << "active_camera: " << active;
    return simNow() + 0.1;  // frames already on their way to this tester
  };
  auto countAfter = [&](const std::string& camera, double from_s) {
    return std::count_if(images[camera].begin(), images[camera].end(),
                         [&](double t) { return t > from_s; });
  };

  double since = select(deck_landing::CameraChannel::BOTTOM, "bottom");
  ASSERT_TRUE(waitFor([&] { return simNow() > since + 1.5; }, 30.0));
  EXPECT_EQ(countAfter("front", since), 0) << "the front camera streams off its channel";
  EXPECT_NEAR(h.rate("bottom_info", since), 20.0, 0.6);
  EXPECT_NEAR(h.rate("front_info", since), 20.0, 0.6);  // camera_info goes on for both
  EXPECT_GE(countAfter("bottom", since), 25);           // 20 Hz for 1.5 s, less the last ones

  deck_landing::CameraChannel bad;
  bad.channel = 7;
  channel_pub.publish(bad);
  EXPECT_TRUE(waitFor([&] { return rejected == 1; }, 10.0)) << "rejected: " << rejected;
  EXPECT_EQ(active, "bottom");

  since = select(deck_landing::CameraChannel::FRONT, "front");
  ASSERT_TRUE(waitFor([&] { return simNow() > since + 1.5; }, 30.0));
  EXPECT_EQ(countAfter("bottom", since), 0) << "the bottom camera streams off its channel";
  EXPECT_GE(countAfter("front", since), 25);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_simulator");
  ros::NodeHandle nh;
  Harness h(ros::NodeHandle("~").param("subscribe_images", true));
  harness = &h;
  return RUN_ALL_TESTS();
}
