// ROS wrapper of the mission state machine (deck_landing/Mission nodelet): loads the approach and
// the landing controller plugins by name, feeds the state machine with the estimate and the
// detections, and publishes the command, the takeoff and land calls and the mission status.
//
// Topics (relative, in nh): subscribes state_estimate, led_detection, h_detection; publishes cmd
// (one per state estimate, plus the hover command at watchdog_rate_hz while the estimate is
// stale), takeoff, land (std_msgs/Empty), mission_status (on every change and at
// status_rate_hz), camera_channel (deck_landing/CameraChannel, latched: the camera the phase looks
// through, on every switch, when ~camera_switching is true). Private: ~rejected_estimates
// (std_msgs/UInt64, latched: estimates with a NaN or inf, implausible, or stamped more than
// ~max_clock_lead_s ahead of this node's clock), ~callback_exceptions (std_msgs/UInt64, latched:
// exceptions contained in callbacks), ~altitude_setpoint (geometry_msgs/PointStamped in L: the
// reference (0, 0, z_d) of the estimate's (x_l, y_l, z_l), published with each command that has an
// altitude set-point), services ~start, ~abort, ~reset (std_srvs/Trigger). Parameters:
// config/mission.yaml; the controllers' under ~approach/ and ~landing/ (config/controllers.yaml).
#pragma once

#include <cstdint>
#include <string>

#include <geometry_msgs/TwistStamped.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <pluginlib/class_loader.hpp>

#include "deck_landing/CameraChannel.h"
#include "deck_landing/HSignDetection.h"
#include "deck_landing/LedDetection.h"
#include "deck_landing/MissionStatus.h"
#include "deck_landing/StateEstimate.h"
#include "deck_landing/control/flight_controller.h"
#include "deck_landing/mission/state_machine.h"
#include "deck_landing/params/field_list.h"
#include "deck_landing/ros/callback_guard.h"

namespace deck_landing {

/// The wrapper's own parameters (config/mission.yaml, beside the state machine's).
struct MissionRosParams {
  std::string approach_controller = "deck_landing/PidApproachController";  ///< pluginlib name
  std::string landing_controller = "deck_landing/PidLandingController";    ///< pluginlib name
  bool auto_start = false;         ///< start the mission as soon as the node runs
  bool camera_switching = true;    ///< select the phase's camera on camera_channel
  double status_rate_hz = 10.0;    ///< mission_status at least this often [Hz]
  double watchdog_rate_hz = 20.0;  ///< the stale-estimate check and the hover command [Hz]
  /// A stamp later than this node's clock by more than this is from the future [s]. In lockstep
  /// the steps follow the estimates' stamps, which may run ahead of this process's reading of
  /// /clock (by seconds on a loaded machine).
  double max_clock_lead_s = 5.0;
};

/// The one list of the wrapper's parameters; loaded with the state machine's
/// (mission::fieldList), and config/mission.yaml holds exactly the two lists' fields.
params::FieldList fieldList(MissionRosParams& params);

/// Loads the mission's parameters and the wrapper's from `private_nh` (see config/mission.yaml);
/// the controllers' namespaces (approach/, landing/) are theirs. Throws std::invalid_argument
/// naming a bad or unknown parameter.
mission::MissionParams loadMissionParams(const ros::NodeHandle& private_nh,
                                         MissionRosParams* wrapper);

class MissionRos {
 public:
  /// Reads the parameters, loads and initialises both controllers, subscribes and advertises.
  /// Throws std::invalid_argument naming a bad parameter or an unknown controller name.
  MissionRos(ros::NodeHandle nh, ros::NodeHandle private_nh);

  MissionRos(const MissionRos&) = delete;
  MissionRos& operator=(const MissionRos&) = delete;

  /// Estimates rejected so far: a field NaN or inf, implausible, or stamped from the future.
  std::uint64_t rejectedCount() const { return rejected_count_; }
  mission::Phase phase() const { return machine_.phase(); }

 private:
  /// The plugin `type` (named by ~`type_param`), initialised under ~`name`.
  pluginlib::UniquePtr<FlightController> loadController(const std::string& type_param,
                                                        const std::string& type,
                                                        const std::string& name);
  void onEstimate(const StateEstimate::ConstPtr& estimate);
  void onLeds(const LedDetection::ConstPtr& detection);
  void onH(const HSignDetection::ConstPtr& detection);
  void onWatchdog(const ros::TimerEvent& event);
  void onStatusTimer(const ros::TimerEvent& event);
  bool onStart(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  bool onAbort(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  bool onReset(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);

  /// One step of the state machine at `now`; publishes the command when `publish_cmd` or the
  /// estimate is stale, stamped `cmd_stamp`.
  void step(const ros::Time& now, bool publish_cmd, const ros::Time& cmd_stamp);
  AttitudeCommand controllerCommand(const mission::MissionOutput& out, const ros::Time& now,
                                    const ros::Time& cmd_stamp, double* altitude_setpoint_m,
                                    bool* finished);
  mission::MissionInput makeInput(const ros::Time& now) const;
  void publishStatus(const ros::Time& now);
  void publishHover(const ros::Time& stamp);
  /// Publishes camera_channel when switching cameras and the phase's camera is not the one
  /// last published.
  void publishCamera(const ros::Time& stamp);
  bool estimateStale(const ros::Time& now) const;
  /// Counts and reports a rejected estimate; the hover command, stamped `now`.
  void rejectEstimate(const char* why, const ros::Time& now);
  /// False (counted) for a detection stamped more than max_clock_lead_s ahead of `now`.
  bool detectionStampUsable(const ros::Time& stamp, const ros::Time& now);
  void onFlow(const geometry_msgs::TwistStamped::ConstPtr& flow);
  /// Runs `callback` inside guard_; publishes ~callback_exceptions when it threw.
  template <typename Callback>
  void guarded(const char* where, Callback&& callback);
  template <bool (MissionRos::*Handler)(std_srvs::Trigger::Request&, std_srvs::Trigger::Response&)>
  bool guardedService(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  void publishExceptionCount();

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  // Declared before the controllers: the loader must outlive the instances it made.
  pluginlib::ClassLoader<FlightController> loader_;
  pluginlib::UniquePtr<FlightController> approach_;
  pluginlib::UniquePtr<FlightController> landing_;
  MissionRosParams wrapper_params_;  // before machine_: its loading fills it
  mission::MissionStateMachine machine_;

  bool auto_start_ = false;  ///< ~auto_start, until the mission has started once
  bool camera_published_ = false;
  mission::Camera published_camera_ = mission::Camera::kFront;
  bool has_estimate_ = false;
  StateEstimate estimate_;
  ros::Time estimate_stamp_;
  mission::DetectionSample leds_;
  double led_u_px_ = 0.0;
  mission::DetectionSample h_;
  mission::FlowSample flow_;
  std::uint64_t rejected_flow_ = 0;

  mission::CommandSource last_source_ = mission::CommandSource::kMission;
  ros::Time last_control_stamp_;

  mission::MissionOutput last_output_;
  ros::Time last_step_time_;
  std::uint64_t rejected_count_ = 0;
  std::uint64_t rejected_detections_ = 0;
  CallbackGuard guard_;

  ros::Publisher cmd_pub_;
  ros::Publisher takeoff_pub_;
  ros::Publisher land_pub_;
  ros::Publisher status_pub_;
  ros::Publisher camera_pub_;
  ros::Publisher phase_marker_pub_;  ///< ~phase_marker: the phase as text above the drone (lazy)
  ros::Publisher rejected_pub_;
  ros::Publisher rejected_flow_pub_;
  ros::Publisher exceptions_pub_;
  ros::Publisher setpoint_pub_;
  // The inputs last, so that they are destroyed first: a callback on another thread must not
  // run while the members it uses are destroyed (a nodelet unloaded, a restart).
  ros::Subscriber estimate_sub_;
  ros::Subscriber leds_sub_;
  ros::Subscriber h_sub_;
  ros::Subscriber flow_sub_;
  ros::ServiceServer start_srv_;
  ros::ServiceServer abort_srv_;
  ros::ServiceServer reset_srv_;
  ros::Timer watchdog_timer_;
  ros::Timer status_timer_;
};

}  // namespace deck_landing
