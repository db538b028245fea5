// ROS wrapper: broadcasts the estimated frames N -> L and L -> B from StateEstimate, so rviz can
// show N, L and B (paper Sec. 2.2).
#pragma once

#include <cstdint>
#include <string>

#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>
#include <Eigen/Core>

#include "deck_landing/StateEstimate.h"
#include "deck_landing/ros/callback_guard.h"

namespace deck_landing {

class FrameBroadcasterRos {
 public:
  /// Reads parameters from `private_nh` (see config/frame_broadcaster.yaml) and subscribes to
  /// `state_estimate` in `nh`. Throws std::invalid_argument naming a bad parameter.
  FrameBroadcasterRos(ros::NodeHandle nh, ros::NodeHandle private_nh);

  FrameBroadcasterRos(const FrameBroadcasterRos&) = delete;
  FrameBroadcasterRos& operator=(const FrameBroadcasterRos&) = delete;

  /// Estimates rejected so far: a field NaN or inf, or physically implausible.
  std::uint64_t rejectedCount() const { return rejected_count_; }

 private:
  void onEstimate(const StateEstimate::ConstPtr& estimate);

  std::string inertial_frame_ = "N";
  std::string local_frame_ = "L";
  std::string body_frame_ = "B";
  Eigen::Vector3d h_centre_in_inertial_m_ = Eigen::Vector3d::Zero();

  ros::Publisher rejected_pub_;
  tf2_ros::TransformBroadcaster broadcaster_;
  std::uint64_t rejected_count_ = 0;
  CallbackGuard guard_{"frame_broadcaster"};  ///< contains an exception in the callback
  // tf holds one transform per frame and stamp: a second estimate of the same stamp (two camera
  // ticks' estimates at once) is not broadcast, which a listener would reject with a warning.
  ros::Time last_local_stamp_, last_body_stamp_;
  ros::Subscriber estimate_sub_;  // last, so destroyed first: no callback on destroyed members
};

}  // namespace deck_landing
