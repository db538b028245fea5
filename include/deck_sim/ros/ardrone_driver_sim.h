// A simulated ardrone_autonomy driver (deck_landing/ArdroneDriverSim nodelet): the driver's
// standard-message interface over the simulator's own topics, so that the ground side flies the
// simulator exactly as it would fly an AR.Drone 2.0 through ardrone_autonomy. See docs/ardrone.md.
//
// Driver side (relative, in nh; the driver's names and types):
//   in:  cmd_vel (geometry_msgs/Twist, scaled by ~euler_angle_max, ~control_vz_max [mm/s],
//        ~control_yaw; all six zero: hover), ardrone/takeoff, ardrone/land, ardrone/reset
//        (std_msgs/Empty); service ardrone/togglecam (std_srvs/Empty: flips the video channel)
//   out: ardrone/imu (sensor_msgs/Imu, REP-103 axes, frame <drone_frame_id>_link),
//        at most ~navdata_rate_hz; ardrone/odometry (nav_msgs/Odometry: the levelled altitude in
//        pose.position.z, the velocity from the truth in the body axes, x and y integrated),
//        with each ultrasound reading; ardrone/image_raw + camera_info (the streaming camera's),
//        ardrone/front/... and ardrone/bottom/... (rgb8, as the driver's)
// Simulator side (in the namespace ~simulator_namespace): subscribes imu, sonar, both cameras'
// image_raw and camera_info, ground_truth/drone; publishes cmd (deck_landing/AttitudeCommand),
// takeoff, land, reset, camera_channel (latched).
//
// Stamps: like the real driver's, the time a message reaches the ground: here the newest
// simulator stamp relayed so far (an image that the simulator delays by its latency is stamped
// when it comes out, not when it was captured).
//
// Lockstep: each cmd_vel goes to the simulator as a cmd stamped with the capture time of the
// newest frame the ground side has published an estimate of (~lockstep_estimate_topic, a
// simulation aid: a real driver has no such input; empty or unpublished: the newest frame
// relayed), which is the tick that cmd_vel answers; a hover a watchdog sends before that
// estimate does not answer it. With ~hold_until_connected the
// simulator side is connected only once cmd_vel has a publisher and ardrone/imu,
// ardrone/odometry and both cameras' image topics have ~hold_subscribers subscribers each (the
// subscribers in this process count as one) and every topic of ~hold_until_advertised is
// advertised (e.g. a recorder nodelet's, once it has subscribed): the simulator holds its clock
// until then.
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Empty.h>
#include <std_srvs/Empty.h>

#include "deck_landing/StateEstimate.h"
#include "deck_landing/bridge/ardrone_conventions.h"
#include "deck_landing/ros/callback_guard.h"

namespace deck_sim {

class ArdroneDriverSim {
 public:
  /// Reads the parameters (config/ardrone_driver_sim.yaml); throws std::invalid_argument naming
  /// an unknown or bad one.
  ArdroneDriverSim(ros::NodeHandle nh, ros::NodeHandle private_nh);
  ArdroneDriverSim(const ArdroneDriverSim&) = delete;
  ArdroneDriverSim& operator=(const ArdroneDriverSim&) = delete;

 private:
  /// The driver's interface as ardrone_autonomy advertises it: navdata, images, camera_info, the
  /// command topics and ardrone/togglecam.
  void advertiseInterface();
  void connectSimulator();
  void onHoldTimer(const ros::WallTimerEvent& event);
  void onCmdVel(const geometry_msgs::Twist::ConstPtr& msg);
  void onTakeoff(const std_msgs::Empty::ConstPtr& msg);
  void onLand(const std_msgs::Empty::ConstPtr& msg);
  void onReset(const std_msgs::Empty::ConstPtr& msg);
  bool onToggleCam(std_srvs::Empty::Request& request, std_srvs::Empty::Response& response);
  void onSimImu(const sensor_msgs::Imu::ConstPtr& msg);
  void onSimSonar(const sensor_msgs::Range::ConstPtr& msg);
  void onSimTruth(const nav_msgs::Odometry::ConstPtr& msg);
  void onEstimate(const deck_landing::StateEstimate::ConstPtr& msg);
  void onSimFrontImage(const sensor_msgs::Image::ConstPtr& msg);
  void onSimBottomImage(const sensor_msgs::Image::ConstPtr& msg);
  void onSimFrontInfo(const sensor_msgs::CameraInfo::ConstPtr& msg);
  void onSimBottomInfo(const sensor_msgs::CameraInfo::ConstPtr& msg);
  void relayFrame(const sensor_msgs::Image& image, bool front);
  void publishChannel();
  /// Advances the driver's receive clock to `stamp` (never back) and returns it.
  ros::Time receiveTime(const ros::Time& stamp);

  ros::NodeHandle nh_, private_nh_, sim_nh_;
  deck_landing::CallbackGuard guard_{"ardrone_driver_sim"};
  std::mutex mutex_;

  // Parameters.
  deck_landing::bridge::DriverLimits limits_;
  double navdata_rate_hz_ = 50.0;
  double yaw_zero_heading_rad_ = 0.0;
  int hold_subscribers_ = 1;
  std::vector<std::string> hold_topics_;  ///< ~hold_until_advertised, resolved
  int lost_toggles_ = 0;  ///< the first this many togglecam calls take no effect (a lossy link)
  std::string base_frame_, front_frame_, bottom_frame_;

  bool front_streaming_ = true;  ///< the video channel: front (0) or bottom (1)
  int toggle_calls_ = 0;
  ros::Time receive_clock_;         ///< newest stamp relayed
  ros::Time newest_frame_capture_;  ///< the newest frame's capture time
  /// Frames relayed (arrival, capture) that no estimate has answered yet, oldest first.
  std::deque<std::pair<ros::Time, ros::Time>> unanswered_frames_;
  ros::Time answered_capture_;  ///< the newest frame the ground side has an estimate of
  double last_navdata_s_ = -1.0;
  double roll_rad_ = 0.0, pitch_rad_ = 0.0;  ///< the newest IMU attitude (Eq. 6)
  Eigen::Quaterniond driver_orientation_ = Eigen::Quaterniond::Identity();  ///< the same, driver's
  Eigen::Vector3d velocity_inertial_mps_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d odometry_xy_m_ = Eigen::Vector2d::Zero();
  double last_odometry_s_ = -1.0;
  sensor_msgs::CameraInfo front_info_, bottom_info_;
  std::uint64_t rejected_twists_ = 0;

  std::atomic<bool> connected_{false};  ///< the simulator side is up (set by the hold timer)
  ros::Publisher imu_pub_, odom_pub_, image_pub_, info_pub_, front_image_pub_, front_info_pub_,
      bottom_image_pub_, bottom_info_pub_;
  ros::Publisher sim_cmd_pub_, sim_takeoff_pub_, sim_land_pub_, sim_reset_pub_, sim_channel_pub_;
  // The inputs last, so that they are destroyed first: a callback on another thread must not run
  // while the members it uses are destroyed.
  ros::Subscriber estimate_sub_;
  ros::WallTimer hold_timer_;
  ros::Subscriber cmd_vel_sub_, takeoff_sub_, land_sub_, reset_sub_;
  ros::ServiceServer togglecam_srv_;
  ros::Subscriber sim_imu_sub_, sim_sonar_sub_, sim_truth_sub_, sim_front_sub_, sim_bottom_sub_,
      sim_front_info_sub_, sim_bottom_info_sub_;
};

}  // namespace deck_sim
