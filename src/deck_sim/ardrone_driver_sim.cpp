#include "deck_sim/ros/ardrone_driver_sim.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <sensor_msgs/image_encodings.h>
#include <boost/make_shared.hpp>
#include <opencv2/imgproc.hpp>

#include "deck_landing/AttitudeCommand.h"
#include "deck_landing/CameraChannel.h"
#include "deck_landing/geometry/frames.h"
#include "deck_landing/params/field_list.h"
#include "deck_landing/ros/field_loading_ros.h"

namespace deck_sim {

namespace db = deck_landing::bridge;
namespace dp = deck_landing::params;

namespace {

Eigen::Quaterniond toEigen(const geometry_msgs::Quaternion& q) {
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z);
}

geometry_msgs::Quaternion toMsg(const Eigen::Quaterniond& q) {
  geometry_msgs::Quaternion m;
  m.w = q.w();
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  return m;
}

}  // namespace

ArdroneDriverSim::ArdroneDriverSim(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh), private_nh_(private_nh) {
  double vz_max_mm_s = limits_.control_vz_max_mps * 1000.0;
  std::string sim_ns = "sim";
  bool hold = true;
  int video_channel = 0;
  std::string frame_id = "ardrone_base";
  {
    using dp::Bounds;
    using dp::real;
    // config/ardrone_driver_sim.yaml; the topic lists are read below.
    const dp::FieldList list = {
        real("euler_angle_max", limits_.euler_angle_max_rad, "rad", Bounds::finite(),
             "tilt at |linear.x| = 1"),
        real("control_vz_max", vz_max_mm_s, "mm/s", Bounds::finite(), "climb at |linear.z| = 1"),
        real("control_yaw", limits_.control_yaw_radps, "rad/s", Bounds::finite(),
             "yaw rate at |angular.z| = 1"),
        real("navdata_rate_hz", navdata_rate_hz_, "Hz", Bounds::within(1.0, 1000.0),
             "navdata at most this often"),
        real("yaw_zero_heading_rad", yaw_zero_heading_rad_, "rad", Bounds::within(-M_PI, M_PI),
             "heading where the reported yaw is 0"),
        dp::text("simulator_namespace", sim_ns, "the simulator's namespace"),
        dp::boolean("hold_until_connected", hold, "hold the lockstep until the ground side is up"),
        dp::integer("hold_subscribers", hold_subscribers_, "-", Bounds::within(1, 10),
                    "subscribers each held topic needs"),
        dp::integer("lost_toggles", lost_toggles_, "-", Bounds::within(0, 1000),
                    "togglecam calls that have no effect"),
        dp::integer("video_channel", video_channel, "-", Bounds::within(0, 1),
                    "the camera streaming at start: 0 front, 1 bottom"),
        dp::text("drone_frame_id", frame_id, "prefix of the driver's frame ids"),
    };
    deck_landing::field_loading::loadFields(private_nh_, "ardrone_driver_sim", {&list},
                                            {"hold_until_advertised", "lockstep_estimate_topic"});
  }
  limits_.control_vz_max_mps = vz_max_mm_s / 1000.0;
  std::string why;
  if (!limits_.isValid(&why))
    throw std::invalid_argument("parameter " + private_nh_.getNamespace() + "/" + why);
  sim_nh_ = ros::NodeHandle(nh_, sim_ns);
  if (private_nh_.hasParam("hold_until_advertised") &&
      !private_nh_.getParam("hold_until_advertised", hold_topics_))
    throw std::invalid_argument("parameter " + private_nh_.resolveName("hold_until_advertised") +
                                " must be a list of topic names");
  for (std::string& topic : hold_topics_)
    topic = nh_.resolveName(topic);
  front_streaming_ = video_channel == 0;
  std::string estimate_topic = "state_estimate";
  if (private_nh_.hasParam("lockstep_estimate_topic") &&
      !private_nh_.getParam("lockstep_estimate_topic", estimate_topic))
    throw std::invalid_argument("parameter " + private_nh_.resolveName("lockstep_estimate_topic") +
                                " must be a topic name (or empty)");
  if (!estimate_topic.empty())
    estimate_sub_ = deck_landing::subscribeGuarded(nh_, guard_, estimate_topic, 100,
                                                   &ArdroneDriverSim::onEstimate, this);
  base_frame_ = frame_id + "_link";
  front_frame_ = frame_id + "_frontcam";
  bottom_frame_ = frame_id + "_bottomcam";

  advertiseInterface();
  ROS_INFO(
      "ardrone_driver_sim: cmd_vel 1.0 = %.3f rad, %.0f mm/s, %.2f rad/s; navdata at most %.0f "
      "Hz; the %s camera streams; simulator in '%s'%s",
      limits_.euler_angle_max_rad, vz_max_mm_s, limits_.control_yaw_radps, navdata_rate_hz_,
      front_streaming_ ? "front" : "bottom", sim_nh_.getNamespace().c_str(),
      hold ? "; held until the ground side connects" : "");
  if (hold) {
    hold_timer_ =
        nh_.createWallTimer(ros::WallDuration(0.02), &ArdroneDriverSim::onHoldTimer, this);
  } else {
    connectSimulator();
  }
}

void ArdroneDriverSim::advertiseInterface() {
  // The driver's interface, as ardrone_autonomy advertises it.
  imu_pub_ = nh_.advertise<sensor_msgs::Imu>("ardrone/imu", 2000);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("ardrone/odometry", 2000);
  // Images: a recorder over TCP (rosbag) must keep up with a lockstep run, or lose frames.
  image_pub_ = nh_.advertise<sensor_msgs::Image>("ardrone/image_raw", 200);
  info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("ardrone/camera_info", 200);
  front_image_pub_ = nh_.advertise<sensor_msgs::Image>("ardrone/front/image_raw", 200);
  front_info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("ardrone/front/camera_info", 200);
  bottom_image_pub_ = nh_.advertise<sensor_msgs::Image>("ardrone/bottom/image_raw", 200);
  bottom_info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("ardrone/bottom/camera_info", 200);
  cmd_vel_sub_ =
      deck_landing::subscribeGuarded(nh_, guard_, "cmd_vel", 10, &ArdroneDriverSim::onCmdVel, this);
  takeoff_sub_ = deck_landing::subscribeGuarded(nh_, guard_, "ardrone/takeoff", 10,
                                                &ArdroneDriverSim::onTakeoff, this);
  land_sub_ = deck_landing::subscribeGuarded(nh_, guard_, "ardrone/land", 10,
                                             &ArdroneDriverSim::onLand, this);
  reset_sub_ = deck_landing::subscribeGuarded(nh_, guard_, "ardrone/reset", 10,
                                              &ArdroneDriverSim::onReset, this);
  togglecam_srv_ = nh_.advertiseService("ardrone/togglecam", &ArdroneDriverSim::onToggleCam, this);
}

void ArdroneDriverSim::onHoldTimer(const ros::WallTimerEvent&) {
  if (connected_)
    return;
  const int n = hold_subscribers_;
  if (cmd_vel_sub_.getNumPublishers() == 0 || static_cast<int>(imu_pub_.getNumSubscribers()) < n ||
      static_cast<int>(odom_pub_.getNumSubscribers()) < n ||
      static_cast<int>(front_image_pub_.getNumSubscribers()) < n ||
      static_cast<int>(bottom_image_pub_.getNumSubscribers()) < n) {
    ROS_INFO_THROTTLE(5.0,
                      "ardrone_driver_sim: waiting for cmd_vel's publisher and %d subscriber(s) "
                      "of ardrone/imu, ardrone/odometry and both cameras",
                      n);
    return;
  }
  if (!hold_topics_.empty()) {
    // Someone in this process (a recorder nodelet) counts as one subscriber with the bridge:
    // its own topic being advertised says it has subscribed.
    ros::master::V_TopicInfo advertised;
    if (!ros::master::getTopics(advertised))
      return;
    for (const std::string& topic : hold_topics_) {
      if (std::none_of(advertised.begin(), advertised.end(),
                       [&topic](const ros::master::TopicInfo& t) { return t.name == topic; }))
        return;
    }
  }
  hold_timer_.stop();
  connectSimulator();
}

void ArdroneDriverSim::connectSimulator() {
  connected_ = true;
  sim_cmd_pub_ = sim_nh_.advertise<deck_landing::AttitudeCommand>("cmd", 100);
  sim_takeoff_pub_ = sim_nh_.advertise<std_msgs::Empty>("takeoff", 10);
  sim_land_pub_ = sim_nh_.advertise<std_msgs::Empty>("land", 10);
  sim_reset_pub_ = sim_nh_.advertise<std_msgs::Empty>("reset", 10);
  sim_channel_pub_ = sim_nh_.advertise<deck_landing::CameraChannel>("camera_channel", 1, true);
  publishChannel();
  using deck_landing::subscribeGuarded;
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  sim_imu_sub_ =
      subscribeGuarded(sim_nh_, guard_, "imu", 200, &ArdroneDriverSim::onSimImu, this, hints);
  sim_sonar_sub_ =
      subscribeGuarded(sim_nh_, guard_, "sonar", 50, &ArdroneDriverSim::onSimSonar, this, hints);
  sim_truth_sub_ = subscribeGuarded(sim_nh_, guard_, "ground_truth/drone", 200,
                                    &ArdroneDriverSim::onSimTruth, this, hints);
  sim_front_info_sub_ = subscribeGuarded(sim_nh_, guard_, "front_camera/camera_info", 5,
                                         &ArdroneDriverSim::onSimFrontInfo, this, hints);
  sim_bottom_info_sub_ = subscribeGuarded(sim_nh_, guard_, "bottom_camera/camera_info", 5,
                                          &ArdroneDriverSim::onSimBottomInfo, this, hints);
  sim_front_sub_ = subscribeGuarded(sim_nh_, guard_, "front_camera/image_raw", 5,
                                    &ArdroneDriverSim::onSimFrontImage, this, hints);
  sim_bottom_sub_ = subscribeGuarded(sim_nh_, guard_, "bottom_camera/image_raw", 5,
                                     &ArdroneDriverSim::onSimBottomImage, this, hints);
  ROS_INFO("ardrone_driver_sim: the ground side is connected; so is the simulator");
}

ros::Time ArdroneDriverSim::receiveTime(const ros::Time& stamp) {
  receive_clock_ = std::max(receive_clock_, stamp);
  return receive_clock_;
}

void ArdroneDriverSim::publishChannel() {
  deck_landing::CameraChannel channel;
  channel.header.stamp = receive_clock_;
  channel.channel =
      front_streaming_ ? deck_landing::CameraChannel::FRONT : deck_landing::CameraChannel::BOTTOM;
  sim_channel_pub_.publish(channel);
}

void ArdroneDriverSim::onCmdVel(const geometry_msgs::Twist::ConstPtr& msg) {
  db::DriverTwist twist;
  twist.linear_x = msg->linear.x;
  twist.linear_y = msg->linear.y;
  twist.linear_z = msg->linear.z;
  twist.angular_x = msg->angular.x;
  twist.angular_y = msg->angular.y;
  twist.angular_z = msg->angular.z;
  deck_landing::control::AttitudeSetpoint setpoint;
  bool hover;
  if (!db::fromDriverTwist(twist, limits_, &setpoint, &hover)) {
    ++rejected_twists_;
    ROS_WARN_THROTTLE(1.0, "ardrone_driver_sim: cmd_vel with a NaN or inf: hover (%llu so far)",
                      static_cast<unsigned long long>(rejected_twists_));
  }
  auto cmd = boost::make_shared<deck_landing::AttitudeCommand>();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // The tick this cmd_vel answers (lockstep): the newest frame the ground side has an estimate
    // of. A hover sent before that estimate (a watchdog's) must not answer the frame, or the
    // simulator steps on while the ground side still works on it.
    // Before the first estimate: 1 ns, which answers no tick (zero would answer any).
    const bool by_estimate = estimate_sub_ && estimate_sub_.getNumPublishers() > 0;
    cmd->header.stamp = !by_estimate                 ? newest_frame_capture_
                        : answered_capture_.isZero() ? ros::Time(0, 1)
                                                     : answered_capture_;
  }
  cmd->header.frame_id = "B";
  // The hover is the all-zero command, which the simulated firmware takes as its hover.
  cmd->roll = setpoint.roll_rad;
  cmd->pitch = setpoint.pitch_rad;
  cmd->yaw_rate = setpoint.yaw_rate_radps;
  cmd->vertical_speed = setpoint.vertical_speed_mps;
  if (connected_)
    sim_cmd_pub_.publish(cmd);
}

void ArdroneDriverSim::onTakeoff(const std_msgs::Empty::ConstPtr& msg) {
  if (connected_)
    sim_takeoff_pub_.publish(msg);
}

void ArdroneDriverSim::onLand(const std_msgs::Empty::ConstPtr& msg) {
  if (connected_)
    sim_land_pub_.publish(msg);
}

void ArdroneDriverSim::onReset(const std_msgs::Empty::ConstPtr& msg) {
  if (connected_)
    sim_reset_pub_.publish(msg);
}

bool ArdroneDriverSim::onToggleCam(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (++toggle_calls_ <= lost_toggles_) {
    ROS_WARN("ardrone_driver_sim: togglecam call %d lost on the way (~lost_toggles %d)",
             toggle_calls_, lost_toggles_);
    return true;  // the driver answers; the drone never switched
  }
  front_streaming_ = !front_streaming_;
  ROS_INFO("ardrone_driver_sim: togglecam: the %s camera streams",
           front_streaming_ ? "front" : "bottom");
  if (connected_)
    publishChannel();
  return true;
}

void ArdroneDriverSim::onSimImu(const sensor_msgs::Imu::ConstPtr& msg) {
  db::ImuReading body;
  body.orientation = toEigen(msg->orientation);
  body.angular_velocity_radps =
      Eigen::Vector3d(msg->angular_velocity.x, msg->angular_velocity.y, msg->angular_velocity.z);
  body.linear_acceleration_mps2 = Eigen::Vector3d(
      msg->linear_acceleration.x, msg->linear_acceleration.y, msg->linear_acceleration.z);
  const db::ImuReading driver = db::bodyImuToDriver(body, yaw_zero_heading_rad_);
  const deck_landing::geometry::EulerAngles attitude =
      deck_landing::geometry::eulerAnglesFromRotation(
          deck_landing::geometry::rotationLocalToInertial().transpose() *
          body.orientation.toRotationMatrix());

  std::lock_guard<std::mutex> lock(mutex_);
  roll_rad_ = attitude.roll_rad;
  pitch_rad_ = attitude.pitch_rad;
  driver_orientation_ = driver.orientation;
  const double t_s = msg->header.stamp.toSec();
  // The driver publishes navdata at its loop rate, whatever the IMU's.
  if (last_navdata_s_ >= 0.0 && t_s < last_navdata_s_ + 1.0 / navdata_rate_hz_ - 1e-6)
    return;
  last_navdata_s_ = t_s;
  const ros::Time stamp = receiveTime(msg->header.stamp);

  auto imu = boost::make_shared<sensor_msgs::Imu>();
  imu->header.stamp = stamp;
  imu->header.frame_id = base_frame_;
  imu->orientation = toMsg(driver.orientation);
  imu->angular_velocity.x = driver.angular_velocity_radps.x();
  imu->angular_velocity.y = driver.angular_velocity_radps.y();
  imu->angular_velocity.z = driver.angular_velocity_radps.z();
  imu->linear_acceleration.x = driver.linear_acceleration_mps2.x();
  imu->linear_acceleration.y = driver.linear_acceleration_mps2.y();
  imu->linear_acceleration.z = driver.linear_acceleration_mps2.z();
  // The driver's covariances are its ~cov/* parameters, zero (unknown) when unset.
  imu_pub_.publish(imu);
}

void ArdroneDriverSim::onSimSonar(const sensor_msgs::Range::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  // -inf (too near: on the ground) reads 0, as the firmware does; +inf (no echo) its ceiling.
  if (std::isnan(msg->range))
    return;
  const double range =
      std::isinf(msg->range) ? (msg->range < 0 ? 0.0 : msg->max_range) : msg->range;
  // The firmware's altitude: the ultrasound reading levelled by the attitude.
  const double altitude_m = std::clamp(db::altitudeFromRange(range, roll_rad_, pitch_rad_), 0.0,
                                       static_cast<double>(msg->max_range));
  const double t_s = msg->header.stamp.toSec();
  const ros::Time stamp = receiveTime(msg->header.stamp);
  // With each ultrasound reading (the driver repeats the altitude in every navdata packet in
  // between, which the bridge drops again): the altitude is then stamped when it was measured.
  auto odom = boost::make_shared<nav_msgs::Odometry>();
  odom->header.stamp = stamp;
  odom->header.frame_id = "odom";
  odom->child_frame_id = base_frame_;
  odom->pose.pose.position.z = altitude_m;
  // The optical-flow velocity (here the truth) in the body axes, and x, y integrated from it in
  // the driver's world, as the driver does.
  const Eigen::Matrix3d world = db::driverWorldToInertial(yaw_zero_heading_rad_);
  if (last_odometry_s_ >= 0.0 && t_s > last_odometry_s_)
    odometry_xy_m_ +=
        (world.transpose() * velocity_inertial_mps_).head<2>() * (t_s - last_odometry_s_);
  last_odometry_s_ = t_s;
  odom->pose.pose.position.x = odometry_xy_m_.x();
  odom->pose.pose.position.y = odometry_xy_m_.y();
  odom->pose.pose.orientation = toMsg(driver_orientation_);
  const Eigen::Vector3d v_body = driver_orientation_.toRotationMatrix().transpose() *
                                 world.transpose() * velocity_inertial_mps_;
  odom->twist.twist.linear.x = v_body.x();
  odom->twist.twist.linear.y = v_body.y();
  odom->twist.twist.linear.z = v_body.z();
  odom_pub_.publish(odom);
}

void ArdroneDriverSim::onEstimate(const deck_landing::StateEstimate::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  // An estimate is stamped no earlier than the arrival of the frame it was made of (the newest
  // input the estimator had then): every frame that arrived by then is answered.
  while (!unanswered_frames_.empty() &&
         unanswered_frames_.front().first.toSec() <= msg->header.stamp.toSec() + 1e-6) {
    answered_capture_ = std::max(answered_capture_, unanswered_frames_.front().second);
    unanswered_frames_.pop_front();
  }
}

void ArdroneDriverSim::onSimTruth(const nav_msgs::Odometry::ConstPtr& msg) {
  // nav_msgs/Odometry's twist is in the child frame (B); the velocity in N.
  const Eigen::Vector3d v_body(msg->twist.twist.linear.x, msg->twist.twist.linear.y,
                               msg->twist.twist.linear.z);
  std::lock_guard<std::mutex> lock(mutex_);
  velocity_inertial_mps_ = toEigen(msg->pose.pose.orientation).normalized() * v_body;
}

void ArdroneDriverSim::onSimFrontInfo(const sensor_msgs::CameraInfo::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  front_info_ = *msg;
}

void ArdroneDriverSim::onSimBottomInfo(const sensor_msgs::CameraInfo::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  bottom_info_ = *msg;
}

void ArdroneDriverSim::onSimFrontImage(const sensor_msgs::Image::ConstPtr& msg) {
  relayFrame(*msg, true);
}

void ArdroneDriverSim::onSimBottomImage(const sensor_msgs::Image::ConstPtr& msg) {
  relayFrame(*msg, false);
}

void ArdroneDriverSim::relayFrame(const sensor_msgs::Image& image, bool front) {
  auto out = boost::make_shared<sensor_msgs::Image>();
  auto info = boost::make_shared<sensor_msgs::CameraInfo>();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    newest_frame_capture_ = std::max(newest_frame_capture_, image.header.stamp);
    out->header.stamp = receiveTime(image.header.stamp);
    unanswered_frames_.emplace_back(out->header.stamp, image.header.stamp);
    if (unanswered_frames_.size() > 1000)  // nobody answers: forget the oldest
      unanswered_frames_.pop_front();
    *info = front ? front_info_ : bottom_info_;
  }
  out->header.frame_id = front ? front_frame_ : bottom_frame_;
  info->header = out->header;
  ros::Publisher& camera_pub = front ? front_image_pub_ : bottom_image_pub_;
  if (camera_pub.getNumSubscribers() + image_pub_.getNumSubscribers() > 0) {
    // The driver decodes the video into rgb8.
    out->height = image.height;
    out->width = image.width;
    out->encoding = sensor_msgs::image_encodings::RGB8;
    out->step = image.width * 3;
    out->data.resize(static_cast<std::size_t>(out->step) * out->height);
    const bool bgr = image.encoding == sensor_msgs::image_encodings::BGR8;
    if (image.data.size() >= static_cast<std::size_t>(image.step) * image.height &&
        image.step >= image.width * 3) {
      const cv::Mat in(static_cast<int>(image.height), static_cast<int>(image.width), CV_8UC3,
                       const_cast<std::uint8_t*>(image.data.data()), image.step);
      cv::Mat dst(static_cast<int>(out->height), static_cast<int>(out->width), CV_8UC3,
                  out->data.data(), out->step);
      if (bgr)
        cv::cvtColor(in, dst, cv::COLOR_BGR2RGB);
      else
        in.copyTo(dst);
    }
  }
  // camera_info first, as the simulator publishes them (the estimator then has the model before
  // the frame's detection).
  (front ? front_info_pub_ : bottom_info_pub_).publish(info);
  info_pub_.publish(info);
  camera_pub.publish(out);
  image_pub_.publish(out);
}

}  // namespace deck_sim
