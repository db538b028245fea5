// ROS wrapper of the bridge between the mission and the ardrone_autonomy driver
// (deck_landing/ArdroneBridge nodelet). Only the driver's standard-message interface is used;
// the conventions are those of deck_landing/bridge/ardrone_conventions.h. See docs/ardrone.md.
//
// Topics (relative, in nh):
//   mission side, in:  cmd (deck_landing/AttitudeCommand), takeoff, land, reset (std_msgs/Empty),
//                      camera_channel (deck_landing/CameraChannel), state_estimate
//   mission side, out: imu (sensor_msgs/Imu: B in N, frame ~body_frame), sonar (sensor_msgs/Range
//                      along z_B, frame ~sonar_frame), flow_velocity (geometry_msgs/TwistStamped:
//                      navdata's vx, vy as forward, right), front_camera/image_raw + camera_info,
//                      bottom_camera/image_raw + camera_info (frames ~front_camera_frame,
//                      ~bottom_camera_frame)
//   driver side, out:  cmd_vel (geometry_msgs/Twist), ardrone/takeoff, ardrone/land, ardrone/reset
//   driver side, in:   ardrone/imu, ardrone/odometry, ardrone/front/image_raw + camera_info,
//                      ardrone/bottom/image_raw + camera_info; service ardrone/togglecam
//                      (std_srvs/Empty), called from a thread of its own
//   private, latched:  ~counters (std_msgs/UInt64MultiArray, labelled: rejected driver messages,
//                      rejected commands, clamped commands, watchdog hovers, toggles, toggle
//                      retries, failed toggle calls, callback exceptions), ~streaming_camera
//                      (std_msgs/String)
// With ~hold_until_connected the driver's sensors are subscribed to only once cmd has a publisher
// (the mission) and imu, sonar and both cameras' image_raw have subscribers (a simulated driver or
// a replay then waits for it). Every command goes out as one cmd_vel, unless the watchdog has
// expired (no estimate, no navdata or no command for ~watchdog_timeout_s): then the hover twist,
// also at ~watchdog_rate_hz while it stays expired. Parameters: config/ardrone_bridge.yaml; an
// unknown or bad one throws std::invalid_argument naming it.
#pragma once

#include <array>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/Empty.h>

#include "deck_landing/AttitudeCommand.h"
#include "deck_landing/CameraChannel.h"
#include "deck_landing/StateEstimate.h"
#include "deck_landing/bridge/ardrone_conventions.h"
#include "deck_landing/bridge/link_monitor.h"
#include "deck_landing/params/field_list.h"
#include "deck_landing/ros/callback_guard.h"

namespace deck_landing {

/// The bridge's parameters (config/ardrone_bridge.yaml).
struct ArdroneBridgeParams {
  bridge::DriverLimits limits;
  std::string driver_node = "ardrone_driver";  ///< where the driver's own limits are read from
  double yaw_zero_heading_rad =
      0.0;  ///< heading (clockwise from north) where the driver's yaw is 0
  double watchdog_timeout_s = 0.5;
  double watchdog_rate_hz = 20.0;
  bool toggle_camera = true;  ///< false: never call togglecam (a replay: nobody answers)
  /// Subscribe to the driver's sensors only once the ground side subscribes to the outputs.
  bool hold_until_connected = true;
  bridge::ChannelTrackerParams tracker;
  double video_latency_s = 0.0;    ///< subtracted from the images' stamps (receipt times) [s]
  double navdata_latency_s = 0.0;  ///< subtracted from the IMU's and altitude's stamps [s]
  double min_range_m = 0.05;       ///< the ultrasound's limits, for the Range message [m]
  double max_range_m = 6.0;
  double sonar_field_of_view_rad = 0.44;
  /// A driver stamp further ahead of this node's clock is rejected [s]. Not less: in lockstep
  /// this process's /clock lags the stamps (by seconds on a loaded machine), as the estimator's
  /// and the mission's max_clock_lead_s allow for.
  double max_stamp_lead_s = 5.0;
  std::string body_frame = "B", sonar_frame = "sonar";
  std::string front_camera_frame = "front_camera_optical";
  std::string bottom_camera_frame = "bottom_camera_optical";
};

/// The bridge's parameters with their bounds, by their ROS names (config/ardrone_bridge.yaml),
/// all but the driver's limits (read here or from the driver's node).
params::FieldList fieldList(ArdroneBridgeParams& params);

/// Loads and checks the parameters in `private_nh` (the driver's limits from
/// /<driver_node>/... when not set here). Throws std::invalid_argument naming an unknown or bad
/// parameter.
ArdroneBridgeParams loadArdroneBridgeParams(const ros::NodeHandle& private_nh);

class ArdroneBridge {
 public:
  ArdroneBridge(ros::NodeHandle nh, ros::NodeHandle private_nh);
  ~ArdroneBridge();
  ArdroneBridge(const ArdroneBridge&) = delete;
  ArdroneBridge& operator=(const ArdroneBridge&) = delete;

  enum Counter {
    kRejectedDriverMessages = 0,
    kRejectedCommands,
    kClampedCommands,
    kWatchdogHovers,
    kToggles,
    kToggleRetries,
    kFailedToggleCalls,
    kCallbackExceptions,
    kCounterCount
  };

 private:
  void onCommand(const AttitudeCommand::ConstPtr& msg);
  void onTakeoff(const std_msgs::Empty::ConstPtr& msg);
  void onLand(const std_msgs::Empty::ConstPtr& msg);
  void onReset(const std_msgs::Empty::ConstPtr& msg);
  void onCameraChannel(const CameraChannel::ConstPtr& msg);
  void onEstimate(const StateEstimate::ConstPtr& msg);
  void onDriverImu(const sensor_msgs::Imu::ConstPtr& msg);
  void onDriverOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  void onFrontImage(const sensor_msgs::Image::ConstPtr& msg);
  void onBottomImage(const sensor_msgs::Image::ConstPtr& msg);
  void onFrontInfo(const sensor_msgs::CameraInfo::ConstPtr& msg);
  void onBottomInfo(const sensor_msgs::CameraInfo::ConstPtr& msg);
  void onWatchdogTimer(const ros::TimerEvent& event);
  /// Subscribes to the driver's sensors once imu, sonar and both cameras' image_raw have
  /// subscribers (~hold_until_connected), so that the ground side sees the first message too.
  void connectDriver();

  void relayImage(const sensor_msgs::Image& msg, bridge::VideoChannel channel);
  void relayInfo(const sensor_msgs::CameraInfo& msg, bridge::VideoChannel channel);
  /// The time of a driver stamp on this node's clock after `latency_s`, or false (counted,
  /// reported) for one from the future.
  bool driverTime(const ros::Time& stamp, double latency_s, const char* what, ros::Time* out);
  void rejectDriverMessage(const char* what, const char* why);
  /// Reports the watchdog's hover: a warning for an input that stopped, once for one not come yet.
  void reportStale(bridge::LinkInput stale, const char* action);
  void publishTwist(const bridge::DriverTwist& twist);
  /// Counts one more and publishes ~counters; the new count.
  std::uint64_t count(Counter counter);
  void publishCounters();
  void togglerLoop();

  ArdroneBridgeParams params_;
  ros::NodeHandle nh_, private_nh_;
  CallbackGuard guard_{"ardrone_bridge"};

  std::mutex mutex_;  // guards everything below but the toggler's own state
  bridge::Watchdog watchdog_;
  bridge::ChannelTracker tracker_;
  double roll_rad_ = 0.0, pitch_rad_ = 0.0;  // the latest IMU attitude, for the altitude
  bool have_altitude_ = false;
  double last_altitude_m_ = 0.0;  // a repeated altitude is not published again
  bool hovering_for_watchdog_ = false;
  std::array<std::uint64_t, kCounterCount> counters_{};
  ros::Publisher counters_pub_, streaming_pub_, driver_connected_pub_;

  ros::Publisher cmd_vel_pub_, takeoff_pub_, land_pub_, reset_pub_;
  ros::Publisher imu_pub_, sonar_pub_, flow_pub_;
  ros::Publisher front_image_pub_, front_info_pub_, bottom_image_pub_, bottom_info_pub_;
  bool driver_connected_ = false;

  // togglecam runs on a thread of its own: in one nodelet manager with one worker, a call made
  // from a callback would wait for a service whose callback waits for that same worker.
  ros::ServiceClient togglecam_;
  std::mutex toggle_mutex_;
  std::condition_variable toggle_cv_;
  bool toggle_requested_ = false;
  bool stop_ = false;
  std::thread toggler_;

  // The inputs last, so that they are destroyed first: a callback on another thread must not run
  // while the members it uses are destroyed (the toggler's state above, a publisher).
  ros::Subscriber cmd_sub_, takeoff_sub_, land_sub_, reset_sub_, channel_sub_, estimate_sub_;
  ros::Subscriber imu_sub_, odom_sub_, front_image_sub_, bottom_image_sub_, front_info_sub_,
      bottom_info_sub_;
  ros::Timer watchdog_timer_;
  ros::WallTimer hold_timer_;
};

}  // namespace deck_landing
