// ROS wrapper of the shared estimator (deck_landing::estimation::Estimator): subscribes to the IMU,
// the sonar, both detections and both camera_infos, publishes deck_landing/StateEstimate on a timer
// in ROS time (sim time under /clock). The tf N -> L -> B comes from the FrameBroadcaster nodelet
// listening to the same state_estimate (see launch/estimator.launch).
//
// Private topics (all std_msgs, latched): ~rejected_inputs (UInt64MultiArray: inputs rejected, by
// source and reason), ~clock_resets, ~implausible_estimates (estimates dropped as physically
// impossible: the filters reset), ~callback_exceptions (exceptions contained in callbacks).
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Range.h>
#include <Eigen/Core>

#include "deck_landing/HSignDetection.h"
#include "deck_landing/LedDetection.h"
#include "deck_landing/StateEstimate.h"
#include "deck_landing/estimation/estimator.h"
#include "deck_landing/params/field_list.h"
#include "deck_landing/ros/callback_guard.h"

namespace deck_landing {

/// The parameters of the wrapper itself (the estimator's are EstimatorParams).
struct EstimatorRosParams {
  double publish_rate_hz = 30.0;  ///< state_estimate rate, in ROS time [Hz]
  /// Instead of the timer: one estimate per camera tick, stamped with the tick, once the LED and
  /// the H detection of that tick have both arrived (or the one whose topic has a publisher). A
  /// lockstep simulator then gets exactly one answer per tick: fast and deterministic.
  bool publish_on_detections = false;
  /// With publish_on_detections: the cameras stream one at a time (the mission switches them, as
  /// the AR.Drone's single video channel), so a tick has one frame and its first detection
  /// completes it.
  bool one_camera_per_tick = false;
  /// Take the clock the core sees from the newest input stamp within the future tolerance (with
  /// the timer, the later of that and ROS time): under /clock the sensors' stamps are the
  /// simulator's own time, and this process's reading of /clock can fall seconds behind them on a
  /// loaded machine, or run ahead of them by a tick.
  bool clock_from_stamps = false;
  std::string frame_id = "L";  ///< header.frame_id of state_estimate
  /// How the IMU's orientation and vectors are expressed: world "enu" (REP-103) or "ned" (L);
  /// body "flu" (REP-103 base_link) or "frd" (the paper's B).
  std::string imu_world_frame = "enu";
  std::string imu_body_frame = "flu";
  bool use_camera_info = true;  ///< take the camera models from camera_info when it is valid
  /// An input stamped later than this node's clock by more than this is from the future: it is
  /// rejected, and it neither advances the stamp clock nor completes a tick [s]. Under load this
  /// process's reading of /clock lags the simulator's stamps by seconds; stamps creeping ahead
  /// within the tolerance can drag the stamp clock this far, and valid inputs are then too old
  /// for at most this long.
  double max_clock_lead_s = 5.0;
};

/// The one list of the wrapper's parameters; loaded with the core's (estimation::fieldList), and
/// config/estimator.yaml holds exactly the two lists' fields (a test checks it).
params::FieldList fieldList(EstimatorRosParams& params);

/// Why an IMU message gave no sample.
enum class ImuRefusal { kNoOrientation, kNotUnitQuaternion };

class EstimatorRos {
 public:
  /// Reads the parameters from `private_nh` (see config/estimator.yaml); throws
  /// std::invalid_argument naming the parameter when one is bad.
  EstimatorRos(ros::NodeHandle nh, ros::NodeHandle private_nh);

  EstimatorRos(const EstimatorRos&) = delete;
  EstimatorRos& operator=(const EstimatorRos&) = delete;

  /// Converts an IMU message to the core's sample (B relative to L, vectors in B). False (and
  /// `refusal` says why) when the message has no orientation or its quaternion is not a unit one.
  static bool toSample(const sensor_msgs::Imu& msg, const EstimatorRosParams& params,
                       estimation::ImuSample* sample, ImuRefusal* refusal = nullptr);
  /// The estimate as a message.
  static StateEstimate toMessage(const estimation::Estimate& estimate, const std::string& frame_id);

 private:
  void onImu(const sensor_msgs::Imu::ConstPtr& msg);
  void onSonar(const sensor_msgs::Range::ConstPtr& msg);
  void onLed(const LedDetection::ConstPtr& msg);
  void onH(const HSignDetection::ConstPtr& msg);
  void onFrontInfo(const sensor_msgs::CameraInfo::ConstPtr& msg);
  void onBottomInfo(const sensor_msgs::CameraInfo::ConstPtr& msg);
  void onTimer(const ros::TimerEvent& event);
  static void publishCount(ros::Publisher& publisher, std::uint64_t count);
  /// False for a stamp more than max_clock_lead_s ahead of this node's clock.
  bool stampUsable(const ros::Time& stamp) const;
  /// publish_on_detections: publishes once every detection stream has reached `stamp` (with
  /// one_camera_per_tick: once one has).
  void publishIfTickComplete(const ros::Time& stamp);
  /// clock_from_stamps: the time the filters see [s] (the newest plausible stamp; on the timer,
  /// ROS time if it is later). Called with mutex_ held.
  double filterClock() const;
  /// The time [s] the core is given with an input stamped `stamp_s` (see clock_from_stamps);
  /// called with mutex_ held.
  double inputClock(double stamp_s);
  /// Publishes the estimate at this node's clock `now_s`, stamped `stamp`, unless it has a
  /// non-finite field.
  void publishEstimate(double now_s, const ros::Time& stamp);
  /// Warns (throttled) about the rejections since the last call and publishes the counters.
  void reportRejections();

  EstimatorRosParams params_;
  std::mutex mutex_;  ///< the core is not thread-safe; nodelet callbacks may run in parallel
  std::unique_ptr<estimation::Estimator> estimator_;
  estimation::RejectionCounters reported_;
  std::uint64_t reported_clock_resets_ = 0;
  std::uint64_t imu_without_orientation_ = 0;
  std::uint64_t non_finite_outputs_ = 0;
  std::uint64_t implausible_outputs_ = 0;
  CallbackGuard guard_;
  bool counters_published_ = false;
  ros::WallTime last_report_;
  bool front_info_applied_ = false;
  bool bottom_info_applied_ = false;
  ros::Time last_led_stamp_, last_h_stamp_, last_published_tick_;  ///< publish_on_detections
  double stamp_clock_s_ = 0.0;        ///< clock_from_stamps: the newest plausible input stamp [s]
  double future_tolerance_s_ = 0.02;  ///< the core's future tolerance [s]

  ros::Publisher estimate_pub_, rejected_pub_, clock_resets_pub_, exceptions_pub_, implausible_pub_;
  // The inputs last, so that they are destroyed first: no callback runs on destroyed members.
  ros::Subscriber imu_sub_, sonar_sub_, led_sub_, h_sub_, front_info_sub_, bottom_info_sub_;
  ros::Timer timer_;
};

}  // namespace deck_landing
