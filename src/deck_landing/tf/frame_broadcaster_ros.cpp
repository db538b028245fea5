#include "deck_landing/tf/frame_broadcaster_ros.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <geometry_msgs/TransformStamped.h>
#include <std_msgs/UInt64.h>
#include <Eigen/Geometry>

#include "deck_landing/geometry/frames.h"
#include "deck_landing/ros/message_checks.h"
#include "deck_landing/ros/strict_params.h"

namespace deck_landing {

namespace {
geometry_msgs::Quaternion toMsg(const Eigen::Matrix3d& rotation) {
  const Eigen::Quaterniond q(rotation);
  geometry_msgs::Quaternion msg;
  msg.w = q.w();
  msg.x = q.x();
  msg.y = q.y();
  msg.z = q.z();
  return msg;
}

std::string frameParam(ros::NodeHandle& nh, const std::string& name, const std::string& fallback) {
  std::string value = fallback;
  strict_params::loadName(nh, name, &value);
  return value;
}

// Three finite numbers [m], or the fallback when absent.
std::vector<double> pointParam(ros::NodeHandle& nh, const std::string& name,
                               const std::vector<double>& fallback) {
  XmlRpc::XmlRpcValue raw;
  if (!nh.getParam(name, raw))
    return fallback;
  std::vector<double> point;
  const bool is_list = raw.getType() == XmlRpc::XmlRpcValue::TypeArray && raw.size() == 3;
  for (int i = 0; is_list && i < 3; ++i) {
    if (raw[i].getType() == XmlRpc::XmlRpcValue::TypeDouble)
      point.push_back(static_cast<double>(raw[i]));
    else if (raw[i].getType() == XmlRpc::XmlRpcValue::TypeInt)
      point.push_back(static_cast<int>(raw[i]));
  }
  if (point.size() != 3 ||
      !std::all_of(point.begin(), point.end(), [](double v) { return std::isfinite(v); })) {
    throw std::invalid_argument("parameter " + nh.resolveName(name) +
                                " must be three finite numbers [m]");
  }
  return point;
}
}  // namespace

FrameBroadcasterRos::FrameBroadcasterRos(ros::NodeHandle nh, ros::NodeHandle private_nh) {
  strict_params::rejectUnknown(
      private_nh, {"inertial_frame", "local_frame", "body_frame", "h_centre_in_inertial"},
      "config/frame_broadcaster.yaml");
  inertial_frame_ = frameParam(private_nh, "inertial_frame", "N");
  local_frame_ = frameParam(private_nh, "local_frame", "L");
  body_frame_ = frameParam(private_nh, "body_frame", "B");
  const std::vector<double> h_centre = pointParam(private_nh, "h_centre_in_inertial", {0, 0, 0});
  h_centre_in_inertial_m_ = Eigen::Vector3d(h_centre[0], h_centre[1], h_centre[2]);
  ROS_INFO("frame_broadcaster: %s -> %s -> %s, H centre in %s at (%.3f, %.3f, %.3f) m",
           inertial_frame_.c_str(), local_frame_.c_str(), body_frame_.c_str(),
           inertial_frame_.c_str(), h_centre[0], h_centre[1], h_centre[2]);

  rejected_pub_ = private_nh.advertise<std_msgs::UInt64>("rejected_estimates", 1, true);
  estimate_sub_ =
      subscribeGuarded(nh, guard_, "state_estimate", 10, &FrameBroadcasterRos::onEstimate, this);
}

void FrameBroadcasterRos::onEstimate(const StateEstimate::ConstPtr& estimate) {
  std::string why = "a NaN or inf field";
  if (!ros_checks::allFinite(*estimate) ||
      !ros_checks::plausible(*estimate, ros_checks::EstimateBounds(), &why)) {
    // Nothing impossible reaches /tf: rviz and every tf listener would take it as the pose.
    ++rejected_count_;
    std_msgs::UInt64 count;
    count.data = rejected_count_;
    rejected_pub_.publish(count);
    ROS_WARN_THROTTLE(1.0, "frame_broadcaster: ignored a state estimate (%s) (%lu so far)",
                      why.c_str(), static_cast<unsigned long>(rejected_count_));
    return;
  }
  const ros::Time stamp =
      estimate->header.stamp.isZero() ? ros::Time::now() : estimate->header.stamp;
  std::vector<geometry_msgs::TransformStamped> transforms;

  if (estimate->position_valid && estimate->altitude_valid && stamp != last_local_stamp_) {
    last_local_stamp_ = stamp;
    // N -> L: L's origin is the drone, its rotation the constant C_L^N of Eq. 5.
    const Eigen::Vector3d h_in_local(estimate->x_l, estimate->y_l, estimate->z_l);
    const Eigen::Vector3d drone_in_inertial =
        geometry::dronePositionInInertial(h_in_local, h_centre_in_inertial_m_);
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    t.header.frame_id = inertial_frame_;
    t.child_frame_id = local_frame_;
    t.transform.translation.x = drone_in_inertial.x();
    t.transform.translation.y = drone_in_inertial.y();
    t.transform.translation.z = drone_in_inertial.z();
    t.transform.rotation = toMsg(geometry::rotationLocalToInertial());
    transforms.push_back(t);
  }
  if (estimate->attitude_valid && stamp != last_body_stamp_) {
    last_body_stamp_ = stamp;
    // L -> B: C_B^L of Eq. 6. Without a yaw estimate the yaw is taken as 0 (x_B north).
    geometry::EulerAngles angles;
    angles.roll_rad = estimate->roll;
    angles.pitch_rad = estimate->pitch;
    angles.yaw_rad = estimate->yaw_valid ? estimate->yaw : 0.0;
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    t.header.frame_id = local_frame_;
    t.child_frame_id = body_frame_;
    t.transform.rotation = toMsg(geometry::rotationBodyToLocal(angles));
    transforms.push_back(t);
  }
  if (!transforms.empty())
    broadcaster_.sendTransform(transforms);
}

}  // namespace deck_landing
