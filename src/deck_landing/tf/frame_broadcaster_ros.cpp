#include "deck_landing/tf/frame_broadcaster_ros.h"

#include <string>
#include <vector>

#include <geometry_msgs/TransformStamped.h>
#include <std_msgs/UInt64.h>
#include <Eigen/Geometry>

#include "deck_landing/geometry/frames.h"
#include "deck_landing/params/field_list.h"
#include "deck_landing/ros/field_loading_ros.h"
#include "deck_landing/ros/message_checks.h"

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

}  // namespace

FrameBroadcasterRos::FrameBroadcasterRos(ros::NodeHandle nh, ros::NodeHandle private_nh) {
  // config/frame_broadcaster.yaml; the defaults are the members'.
  const params::FieldList list = {
      params::text("inertial_frame", inertial_frame_, "the inertial, east-north-up frame"),
      params::text("local_frame", local_frame_, "the local frame, at the drone, north-east-down"),
      params::text("body_frame", body_frame_, "the body frame: x forward, y right, z down"),
      params::vector("h_centre_in_inertial", h_centre_in_inertial_m_.data(), 3, "m",
                     params::Bounds::finite(), "where the H centre is in N"),
  };
  field_loading::loadFields(private_nh, "frame_broadcaster", {&list});
  const Eigen::Vector3d& h_centre = h_centre_in_inertial_m_;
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
