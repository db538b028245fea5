#include "deck_landing/bridge/ardrone_bridge_ros.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

#include <sensor_msgs/Range.h>
#include <std_msgs/Header.h>
#include <std_msgs/String.h>
#include <std_msgs/UInt64MultiArray.h>
#include <std_srvs/Empty.h>
#include <boost/make_shared.hpp>

#include "deck_landing/geometry/frames.h"
#include "deck_landing/ros/field_loading_ros.h"
#include "deck_landing/ros/safe_time.h"

namespace deck_landing {

namespace db = bridge;

namespace {

const char* const kCounterLabels[] = {"rejected_driver_messages",
                                      "rejected_commands",
                                      "clamped_commands",
                                      "watchdog_hovers",
                                      "toggles",
                                      "toggle_retries",
                                      "failed_toggle_calls",
                                      "callback_exceptions"};

constexpr const char* kWho = "ardrone_bridge";

// `value` from the bridge's own key, else from the driver's node, else the default; `scale`
// turns the driver's unit into the bridge's (control_vz_max is in mm/s).
void loadDriverLimit(const ros::NodeHandle& own, const ros::NodeHandle& driver,
                     const std::string& key, double scale, double* value) {
  const ros::NodeHandle& from = own.hasParam(key) ? own : driver;
  if (!from.hasParam(key)) {
    ROS_INFO("ardrone_bridge: %s not set here nor in %s: %g (the driver's example setting)",
             key.c_str(), driver.getNamespace().c_str(), *value / scale);
    return;
  }
  double raw = *value / scale;
  std::set<std::string> read;
  field_loading::rosReader(from, kWho, &read).real(key, raw);
  *value = raw * scale;
  ROS_INFO("ardrone_bridge: %s = %g from %s", key.c_str(), raw, from.resolveName(key).c_str());
}

bool finite(const boost::array<double, 9>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// C' = S C S for a change of axes by the sign diagonal S (its own inverse).
boost::array<double, 9> flipCovariance(const boost::array<double, 9>& c) {
  const double s[3] = {1.0, -1.0, -1.0};
  boost::array<double, 9> out;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k)
      out[3 * r + k] = s[r] * c[3 * r + k] * s[k];
  return out;
}

}  // namespace

params::FieldList fieldList(ArdroneBridgeParams& p) {
  using params::Bounds;
  using params::real;
  using params::text;
  return {
      text("driver_node", p.driver_node, "where the driver's own limits are read from"),
      real("yaw_zero_heading_rad", p.yaw_zero_heading_rad, "rad", Bounds::within(-M_PI, M_PI),
           "heading (clockwise from north) where the driver's yaw is 0"),
      real("watchdog_timeout_s", p.watchdog_timeout_s, "s", Bounds::within(0.05, 5.0),
           "hover when no command came for"),
      real("watchdog_rate_hz", p.watchdog_rate_hz, "Hz", Bounds::within(1.0, 200.0),
           "the watchdog's rate"),
      params::boolean("toggle_camera", p.toggle_camera, "call togglecam (false: a replay)"),
      params::boolean("hold_until_connected", p.hold_until_connected,
                      "subscribe to the driver once the ground side subscribes"),
      real("toggle_timeout_s", p.tracker.toggle_timeout_s, "s", Bounds::within(0.1, 10.0),
           "a toggle without effect for this long is retried"),
      real("video_latency_s", p.video_latency_s, "s", Bounds::within(0.0, 2.0),
           "subtracted from the images' stamps"),
      real("navdata_latency_s", p.navdata_latency_s, "s", Bounds::within(0.0, 2.0),
           "subtracted from the IMU's and altitude's stamps"),
      real("min_range_m", p.min_range_m, "m", Bounds::within(0.0, 10.0), "the sonar's least range"),
      real("max_range_m", p.max_range_m, "m", Bounds::within(0.0, 100.0),
           "the sonar's greatest range"),
      real("sonar_field_of_view_rad", p.sonar_field_of_view_rad, "rad", Bounds::within(0.01, M_PI),
           "the sonar's cone"),
      real("max_stamp_lead_s", p.max_stamp_lead_s, "s", Bounds::within(0.0, 60.0),
           "a driver stamp further ahead of the clock is rejected"),
      text("body_frame", p.body_frame, "frame of the IMU and the commands"),
      text("sonar_frame", p.sonar_frame, "frame of the Range message"),
      text("front_camera_frame", p.front_camera_frame, "frame of the front camera's images"),
      text("bottom_camera_frame", p.bottom_camera_frame, "frame of the bottom camera's images"),
  };
}

ArdroneBridgeParams loadArdroneBridgeParams(const ros::NodeHandle& nh) {
  ArdroneBridgeParams p;
  const params::FieldList list = fieldList(p);
  // The driver's limits are read below, here or from the driver's node.
  field_loading::loadFields(nh, kWho, {&list},
                            {"euler_angle_max", "control_vz_max", "control_yaw"});
  if (p.max_range_m < p.min_range_m + 0.01)
    field_loading::fail(nh, kWho, "max_range_m", "must be at least min_range_m + 0.01 [m]");
  const ros::NodeHandle driver(ros::names::resolve("/" + p.driver_node));
  loadDriverLimit(nh, driver, "euler_angle_max", 1.0, &p.limits.euler_angle_max_rad);
  loadDriverLimit(nh, driver, "control_vz_max", 0.001, &p.limits.control_vz_max_mps);
  loadDriverLimit(nh, driver, "control_yaw", 1.0, &p.limits.control_yaw_radps);
  std::string why;
  if (!p.limits.isValid(&why))
    throw std::invalid_argument("parameter " + why + " (the bridge's, or the driver's)");
  return p;
}

ArdroneBridge::ArdroneBridge(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : params_(loadArdroneBridgeParams(private_nh)),
      nh_(nh),
      private_nh_(private_nh),
      watchdog_(params_.watchdog_timeout_s),
      tracker_(params_.tracker) {
  ROS_INFO(
      "ardrone_bridge: cmd_vel 1.0 = %.3f rad tilt, %.2f m/s climb, %.2f rad/s yaw; watchdog "
      "%.2f s; togglecam %s; latencies video %.3f s, navdata %.3f s; yaw zero at %.3f rad",
      params_.limits.euler_angle_max_rad, params_.limits.control_vz_max_mps,
      params_.limits.control_yaw_radps, params_.watchdog_timeout_s,
      params_.toggle_camera ? "on" : "off", params_.video_latency_s, params_.navdata_latency_s,
      params_.yaw_zero_heading_rad);

  counters_pub_ = private_nh_.advertise<std_msgs::UInt64MultiArray>("counters", 1, true);
  streaming_pub_ = private_nh_.advertise<std_msgs::String>("streaming_camera", 1, true);
  // Deep queues on what a recorder over TCP reads (rosbag); in this process they pass at once.
  cmd_vel_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 100);
  takeoff_pub_ = nh_.advertise<std_msgs::Empty>("ardrone/takeoff", 10);
  land_pub_ = nh_.advertise<std_msgs::Empty>("ardrone/land", 10);
  reset_pub_ = nh_.advertise<std_msgs::Empty>("ardrone/reset", 10);
  imu_pub_ = nh_.advertise<sensor_msgs::Imu>("imu", 2000);
  sonar_pub_ = nh_.advertise<sensor_msgs::Range>("sonar", 2000);
  flow_pub_ = nh_.advertise<geometry_msgs::TwistStamped>("flow_velocity", 2000);
  front_image_pub_ = nh_.advertise<sensor_msgs::Image>("front_camera/image_raw", 2);
  front_info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("front_camera/camera_info", 2);
  bottom_image_pub_ = nh_.advertise<sensor_msgs::Image>("bottom_camera/image_raw", 2);
  bottom_info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("bottom_camera/camera_info", 2);
  publishCounters();
  if (params_.toggle_camera) {
    togglecam_ = nh_.serviceClient<std_srvs::Empty>("ardrone/togglecam");
    toggler_ = std::thread(&ArdroneBridge::togglerLoop, this);
  }

  const auto onException = [this] { count(kCallbackExceptions); };
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  cmd_sub_ =
      subscribeGuarded(nh_, guard_, "cmd", 10, &ArdroneBridge::onCommand, this, hints, onException);
  takeoff_sub_ = subscribeGuarded(nh_, guard_, "takeoff", 10, &ArdroneBridge::onTakeoff, this,
                                  hints, onException);
  land_sub_ =
      subscribeGuarded(nh_, guard_, "land", 10, &ArdroneBridge::onLand, this, hints, onException);
  reset_sub_ =
      subscribeGuarded(nh_, guard_, "reset", 10, &ArdroneBridge::onReset, this, hints, onException);
  channel_sub_ = subscribeGuarded(nh_, guard_, "camera_channel", 10,
                                  &ArdroneBridge::onCameraChannel, this, hints, onException);
  estimate_sub_ = subscribeGuarded(nh_, guard_, "state_estimate", 10, &ArdroneBridge::onEstimate,
                                   this, hints, onException);
  if (params_.hold_until_connected) {
    hold_timer_ = nh_.createWallTimer(ros::WallDuration(0.02), [this](const ros::WallTimerEvent&) {
      if (!guard_.run("hold", [&] { connectDriver(); }))
        count(kCallbackExceptions);
    });
  } else {
    connectDriver();
  }
  watchdog_timer_ = nh_.createTimer(ros::Duration(1.0 / params_.watchdog_rate_hz),
                                    [this](const ros::TimerEvent& e) {
                                      if (!guard_.run("watchdog", [&] { onWatchdogTimer(e); }))
                                        count(kCallbackExceptions);
                                    });
}

void ArdroneBridge::connectDriver() {
  if (driver_connected_)
    return;
  // The mission too: before it commands, a lockstep simulator's tick would go unanswered.
  if (params_.hold_until_connected &&
      (cmd_sub_.getNumPublishers() == 0 || imu_pub_.getNumSubscribers() == 0 ||
       sonar_pub_.getNumSubscribers() == 0 || front_image_pub_.getNumSubscribers() == 0 ||
       bottom_image_pub_.getNumSubscribers() == 0)) {
    ROS_INFO_DELAYED_THROTTLE(5.0,
                              "ardrone_bridge: waiting for the mission's cmd and for "
                              "subscribers of imu, sonar and both cameras' image_raw");
    return;
  }
  hold_timer_.stop();
  driver_connected_ = true;
  const auto onException = [this] { count(kCallbackExceptions); };
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  imu_sub_ = subscribeGuarded(nh_, guard_, "ardrone/imu", 200, &ArdroneBridge::onDriverImu, this,
                              hints, onException);
  odom_sub_ = subscribeGuarded(nh_, guard_, "ardrone/odometry", 200,
                               &ArdroneBridge::onDriverOdometry, this, hints, onException);
  front_image_sub_ = subscribeGuarded(nh_, guard_, "ardrone/front/image_raw", 2,
                                      &ArdroneBridge::onFrontImage, this, hints, onException);
  bottom_image_sub_ = subscribeGuarded(nh_, guard_, "ardrone/bottom/image_raw", 2,
                                       &ArdroneBridge::onBottomImage, this, hints, onException);
  front_info_sub_ = subscribeGuarded(nh_, guard_, "ardrone/front/camera_info", 2,
                                     &ArdroneBridge::onFrontInfo, this, hints, onException);
  bottom_info_sub_ = subscribeGuarded(nh_, guard_, "ardrone/bottom/camera_info", 2,
                                      &ArdroneBridge::onBottomInfo, this, hints, onException);
  // Advertised only now: in a process shared with another subscriber of the driver's topics (a
  // recorder nodelet) the driver's subscriber counts cannot tell whether the bridge is one of
  // them, and a lockstep driver holds its clock until this topic exists.
  std_msgs::Header connected;
  connected.stamp = ros::Time::now();
  driver_connected_pub_ = private_nh_.advertise<std_msgs::Header>("driver_connected", 1, true);
  driver_connected_pub_.publish(connected);
  ROS_INFO("ardrone_bridge: the ground side is connected; so is the driver");
}

ArdroneBridge::~ArdroneBridge() {
  {
    std::lock_guard<std::mutex> lock(toggle_mutex_);
    stop_ = true;
  }
  toggle_cv_.notify_all();
  if (toggler_.joinable())
    toggler_.join();
}

std::uint64_t ArdroneBridge::count(Counter counter) {
  std::uint64_t n;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    n = ++counters_[counter];
  }
  publishCounters();
  return n;
}

void ArdroneBridge::publishCounters() {
  std_msgs::UInt64MultiArray msg;
  msg.layout.dim.resize(1);
  msg.layout.dim[0].label = "";
  for (const char* label : kCounterLabels)
    msg.layout.dim[0].label += (msg.layout.dim[0].label.empty() ? "" : ",") + std::string(label);
  msg.layout.dim[0].size = kCounterCount;
  msg.layout.dim[0].stride = kCounterCount;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    msg.data.assign(counters_.begin(), counters_.end());
  }
  counters_pub_.publish(msg);
}

void ArdroneBridge::rejectDriverMessage(const char* what, const char* why) {
  const std::uint64_t n = count(kRejectedDriverMessages);
  ROS_WARN_THROTTLE(2.0, "ardrone_bridge: %s rejected: %s (%llu driver messages so far)", what, why,
                    static_cast<unsigned long long>(n));
}

bool ArdroneBridge::driverTime(const ros::Time& stamp, double latency_s, const char* what,
                               ros::Time* out) {
  const ros::Time now = ros::Time::now();
  // The driver stamps what it receives with the ground computer's clock: an unset stamp is
  // taken as received now.
  const ros::Time received = stamp.isZero() ? now : stamp;
  if (ros_time::checkStamp(received, now, params_.max_stamp_lead_s, INFINITY) ==
      ros_time::StampCheck::kFromFuture) {
    rejectDriverMessage(what, "stamped in the future");
    return false;
  }
  *out = ros_time::timeFromSeconds(received.toSec() - latency_s);
  return true;
}

void ArdroneBridge::publishTwist(const db::DriverTwist& t) {
  auto msg = boost::make_shared<geometry_msgs::Twist>();
  msg->linear.x = t.linear_x;
  msg->linear.y = t.linear_y;
  msg->linear.z = t.linear_z;
  msg->angular.x = t.angular_x;
  msg->angular.y = t.angular_y;
  msg->angular.z = t.angular_z;
  cmd_vel_pub_.publish(msg);
}

void ArdroneBridge::onCommand(const AttitudeCommand::ConstPtr& msg) {
  // The watchdog's clock: the command's stamp (the estimate's it answers), which follows the
  // sensors' stamps even where this process's /clock lags them.
  const double t_s =
      msg->header.stamp.isZero() ? ros::Time::now().toSec() : msg->header.stamp.toSec();
  control::AttitudeSetpoint command;
  command.roll_rad = msg->roll;
  command.pitch_rad = msg->pitch;
  command.yaw_rate_radps = msg->yaw_rate;
  command.vertical_speed_mps = msg->vertical_speed;
  db::LinkInput stale;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (command.isFinite())
      watchdog_.feed(db::LinkInput::kCommand, t_s);
    stale = watchdog_.staleInput(t_s);
  }
  if (stale != db::LinkInput::kCount && stale != db::LinkInput::kCommand) {
    count(kWatchdogHovers);
    reportStale(stale, "hover instead of the command");
    publishTwist(db::hoverTwist());
    return;
  }
  db::CommandOutcome outcome;
  const db::DriverTwist twist = db::toDriverTwist(command, params_.limits, &outcome);
  if (outcome == db::CommandOutcome::kRejected) {
    const std::uint64_t n = count(kRejectedCommands);
    ROS_WARN_THROTTLE(1.0, "ardrone_bridge: command with a NaN or inf: hover (%llu so far)",
                      static_cast<unsigned long long>(n));
  } else if (outcome == db::CommandOutcome::kClamped) {
    const std::uint64_t n = count(kClampedCommands);
    ROS_WARN_THROTTLE(1.0,
                      "ardrone_bridge: command (roll %.3f, pitch %.3f, yaw rate %.3f, vz %.3f) "
                      "beyond the driver's limits, clamped to +-1 (%llu so far)",
                      msg->roll, msg->pitch, msg->yaw_rate, msg->vertical_speed,
                      static_cast<unsigned long long>(n));
  }
  publishTwist(twist);
}

void ArdroneBridge::onTakeoff(const std_msgs::Empty::ConstPtr& msg) {
  takeoff_pub_.publish(msg);
}

void ArdroneBridge::onLand(const std_msgs::Empty::ConstPtr& msg) {
  land_pub_.publish(msg);
}

void ArdroneBridge::onReset(const std_msgs::Empty::ConstPtr& msg) {
  reset_pub_.publish(msg);
}

void ArdroneBridge::onCameraChannel(const CameraChannel::ConstPtr& msg) {
  if (msg->channel != CameraChannel::FRONT && msg->channel != CameraChannel::BOTTOM) {
    count(kRejectedCommands);
    ROS_WARN_THROTTLE(1.0, "ardrone_bridge: camera_channel %u is neither FRONT nor BOTTOM",
                      static_cast<unsigned>(msg->channel));
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    tracker_.want(msg->channel == CameraChannel::FRONT ? db::VideoChannel::kFront
                                                       : db::VideoChannel::kBottom);
  }
  toggle_cv_.notify_all();
}

void ArdroneBridge::onEstimate(const StateEstimate::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  watchdog_.feed(db::LinkInput::kEstimate, msg->header.stamp.toSec());
}

void ArdroneBridge::onDriverImu(const sensor_msgs::Imu::ConstPtr& msg) {
  const auto& q = msg->orientation;
  const auto& w = msg->angular_velocity;
  const auto& a = msg->linear_acceleration;
  const double fields[] = {q.w, q.x, q.y, q.z, w.x, w.y, w.z, a.x, a.y, a.z};
  if (!std::all_of(std::begin(fields), std::end(fields),
                   [](double v) { return std::isfinite(v); }) ||
      !finite(msg->orientation_covariance) || !finite(msg->angular_velocity_covariance) ||
      !finite(msg->linear_acceleration_covariance))
    return rejectDriverMessage("ardrone/imu", "a field is NaN or inf");
  db::ImuReading driver;
  driver.orientation = Eigen::Quaterniond(q.w, q.x, q.y, q.z);
  if (std::fabs(driver.orientation.norm() - 1.0) > 0.01)
    return rejectDriverMessage("ardrone/imu", "the orientation is not a unit quaternion");
  driver.orientation.normalize();
  driver.angular_velocity_radps = Eigen::Vector3d(w.x, w.y, w.z);
  driver.linear_acceleration_mps2 = Eigen::Vector3d(a.x, a.y, a.z);
  ros::Time stamp;
  if (!driverTime(msg->header.stamp, params_.navdata_latency_s, "ardrone/imu", &stamp))
    return;
  const db::ImuReading body = db::driverImuToBody(driver, params_.yaw_zero_heading_rad);

  auto out = boost::make_shared<sensor_msgs::Imu>();
  out->header.stamp = stamp;
  out->header.frame_id = params_.body_frame;
  out->orientation.w = body.orientation.w();
  out->orientation.x = body.orientation.x();
  out->orientation.y = body.orientation.y();
  out->orientation.z = body.orientation.z();
  out->angular_velocity.x = body.angular_velocity_radps.x();
  out->angular_velocity.y = body.angular_velocity_radps.y();
  out->angular_velocity.z = body.angular_velocity_radps.z();
  out->linear_acceleration.x = body.linear_acceleration_mps2.x();
  out->linear_acceleration.y = body.linear_acceleration_mps2.y();
  out->linear_acceleration.z = body.linear_acceleration_mps2.z();
  out->orientation_covariance = flipCovariance(msg->orientation_covariance);
  out->angular_velocity_covariance = flipCovariance(msg->angular_velocity_covariance);
  out->linear_acceleration_covariance = flipCovariance(msg->linear_acceleration_covariance);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const geometry::EulerAngles angles = geometry::eulerAnglesFromRotation(
        geometry::rotationLocalToInertial().transpose() * body.orientation.toRotationMatrix());
    roll_rad_ = angles.roll_rad;
    pitch_rad_ = angles.pitch_rad;
    watchdog_.feed(db::LinkInput::kDriver, stamp.toSec());
  }
  imu_pub_.publish(out);
}

void ArdroneBridge::onDriverOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  const double altitude_m = msg->pose.pose.position.z;
  if (!std::isfinite(altitude_m))
    return rejectDriverMessage("ardrone/odometry", "the altitude is NaN or inf");
  ros::Time stamp;
  if (!driverTime(msg->header.stamp, params_.navdata_latency_s, "ardrone/odometry", &stamp))
    return;
  double range_m;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    watchdog_.feed(db::LinkInput::kDriver, stamp.toSec());
    // The altitude repeats between the ultrasound's readings (~25 Hz) in navdata at up to
    // 200 Hz: a repeat is no new measurement, and the estimator would count it as one.
    const bool repeat = have_altitude_ && altitude_m == last_altitude_m_;
    have_altitude_ = true;
    last_altitude_m_ = altitude_m;
    if (repeat)
      return;
    // The firmware's altitude is vertical; the estimator levels a range along z_B itself.
    range_m = db::rangeFromAltitude(altitude_m, roll_rad_, pitch_rad_);
  }
  auto out = boost::make_shared<sensor_msgs::Range>();
  out->header.stamp = stamp;
  out->header.frame_id = params_.sonar_frame;
  out->radiation_type = sensor_msgs::Range::ULTRASOUND;
  out->field_of_view = static_cast<float>(params_.sonar_field_of_view_rad);
  out->min_range = static_cast<float>(params_.min_range_m);
  out->max_range = static_cast<float>(params_.max_range_m);
  out->range =
      static_cast<float>(db::rep117Range(range_m, params_.min_range_m, params_.max_range_m));
  sonar_pub_.publish(out);
  // The navdata's flow velocity with it (the mission holds the drone still with it).
  const Eigen::Vector2d flow =
      db::flowFromDriverTwist(msg->twist.twist.linear.x, msg->twist.twist.linear.y);
  if (flow.allFinite()) {
    auto velocity = boost::make_shared<geometry_msgs::TwistStamped>();
    velocity->header.stamp = stamp;
    velocity->header.frame_id = params_.body_frame;
    velocity->twist.linear.x = flow.x();
    velocity->twist.linear.y = flow.y();
    flow_pub_.publish(velocity);
  }
}

void ArdroneBridge::onFrontImage(const sensor_msgs::Image::ConstPtr& msg) {
  relayImage(*msg, db::VideoChannel::kFront);
}

void ArdroneBridge::onBottomImage(const sensor_msgs::Image::ConstPtr& msg) {
  relayImage(*msg, db::VideoChannel::kBottom);
}

void ArdroneBridge::onFrontInfo(const sensor_msgs::CameraInfo::ConstPtr& msg) {
  relayInfo(*msg, db::VideoChannel::kFront);
}

void ArdroneBridge::onBottomInfo(const sensor_msgs::CameraInfo::ConstPtr& msg) {
  relayInfo(*msg, db::VideoChannel::kBottom);
}

void ArdroneBridge::relayImage(const sensor_msgs::Image& msg, db::VideoChannel channel) {
  const bool front = channel == db::VideoChannel::kFront;
  const char* what = front ? "ardrone/front/image_raw" : "ardrone/bottom/image_raw";
  ros::Time stamp;
  if (!driverTime(msg.header.stamp, params_.video_latency_s, what, &stamp))
    return;
  bool switched;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    switched = tracker_.streaming() != channel;
    tracker_.onImage(channel, stamp.toSec());
  }
  if (switched) {
    std_msgs::String name;
    name.data = db::videoChannelName(channel);
    streaming_pub_.publish(name);
    ROS_INFO("ardrone_bridge: the %s camera streams", name.data.c_str());
  }
  toggle_cv_.notify_all();
  ros::Publisher& pub = front ? front_image_pub_ : bottom_image_pub_;
  if (pub.getNumSubscribers() == 0)
    return;
  // The pixels are not checked here: the detectors count a bad image themselves.
  auto out = boost::make_shared<sensor_msgs::Image>(msg);
  out->header.stamp = stamp;
  out->header.frame_id = front ? params_.front_camera_frame : params_.bottom_camera_frame;
  pub.publish(out);
}

void ArdroneBridge::relayInfo(const sensor_msgs::CameraInfo& msg, db::VideoChannel channel) {
  const bool front = channel == db::VideoChannel::kFront;
  ros::Publisher& pub = front ? front_info_pub_ : bottom_info_pub_;
  ros::Time stamp;
  if (pub.getNumSubscribers() == 0 ||
      !driverTime(msg.header.stamp, params_.video_latency_s,
                  front ? "ardrone/front/camera_info" : "ardrone/bottom/camera_info", &stamp))
    return;
  auto out = boost::make_shared<sensor_msgs::CameraInfo>(msg);
  out->header.stamp = stamp;
  out->header.frame_id = front ? params_.front_camera_frame : params_.bottom_camera_frame;
  pub.publish(out);
}

void ArdroneBridge::reportStale(db::LinkInput stale, const char* action) {
  bool seen;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    seen = watchdog_.seen(stale);
  }
  // An input that stopped is a fault; one that has not come yet is the start of a flight (the
  // driver or the estimator still coming up), said once.
  if (seen) {
    ROS_WARN_THROTTLE(1.0, "ardrone_bridge: no %s for %.2f s: %s", db::linkInputName(stale),
                      params_.watchdog_timeout_s, action);
  } else {
    ROS_INFO_ONCE("ardrone_bridge: no %s yet: %s until it comes", db::linkInputName(stale), action);
  }
}

void ArdroneBridge::onWatchdogTimer(const ros::TimerEvent&) {
  const double now_s = ros::Time::now().toSec();
  db::LinkInput stale;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stale = watchdog_.staleInput(now_s);
    const bool was = hovering_for_watchdog_;
    hovering_for_watchdog_ = stale != db::LinkInput::kCount;
    if (!hovering_for_watchdog_ && was)
      ROS_INFO("ardrone_bridge: estimate, navdata and commands fresh again");
  }
  if (stale == db::LinkInput::kCount)
    return;
  count(kWatchdogHovers);
  reportStale(stale, "commanding the hover");
  publishTwist(db::hoverTwist());
  toggle_cv_.notify_all();  // the toggler's retries follow this timer's clock too
}

void ArdroneBridge::togglerLoop() {
  std::unique_lock<std::mutex> lock(toggle_mutex_);
  while (!stop_ && ros::ok()) {
    // Woken by a selection, an image or the timer; the wall timeout bounds the wait otherwise.
    toggle_cv_.wait_for(lock, std::chrono::milliseconds(100));
    if (stop_)
      break;
    bool toggle;
    db::VideoChannel wanted;
    {
      std::lock_guard<std::mutex> state(mutex_);
      const double now_s = ros::Time::now().toSec();
      toggle = tracker_.shouldToggle(now_s);
      if (toggle)
        tracker_.toggled(now_s);
      wanted = tracker_.wanted();
    }
    if (!toggle)
      continue;
    lock.unlock();
    std_srvs::Empty call;
    const bool ok = togglecam_.waitForExistence(ros::Duration(0.5)) && togglecam_.call(call);
    lock.lock();
    {
      std::lock_guard<std::mutex> state(mutex_);
      if (ok)
        tracker_.callReturned(ros::Time::now().toSec());
      counters_[kToggles] = tracker_.toggles();
      counters_[kToggleRetries] = tracker_.retries();
      if (!ok)
        ++counters_[kFailedToggleCalls];
    }
    publishCounters();
    if (!ok) {
      ROS_WARN_THROTTLE(2.0, "ardrone_bridge: the call of %s failed; retried after %.1f s",
                        togglecam_.getService().c_str(), params_.tracker.toggle_timeout_s);
    } else {
      ROS_INFO("ardrone_bridge: togglecam called (%s camera wanted)", db::videoChannelName(wanted));
    }
  }
}

}  // namespace deck_landing
