#include "deck_landing/bridge/bag_record.h"

#include <cstdio>
#include <stdexcept>

#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/Bool.h>
#include <pluginlib/class_list_macros.hpp>

#include "deck_landing/StateEstimate.h"
#include "deck_landing/params/field_list.h"
#include "deck_landing/ros/field_loading_ros.h"

namespace deck_landing {

BagRecord::BagRecord(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh), private_nh_(private_nh) {
  const params::FieldList list = {
      params::text("bag", path_, "the bag to write"),
      params::real("duration_s", duration_s_, "s", params::Bounds::within(0.0, 1e6),
                   "stop recording after (0: at shutdown)"),
  };
  field_loading::loadFields(private_nh_, "bag_record", {&list}, {"topics"});
  XmlRpc::XmlRpcValue topics;
  const std::string bad_topics =
      "parameter " + private_nh_.resolveName("topics") + " must be a list of [topic, type] pairs";
  if (!private_nh_.getParam("topics", topics) ||
      topics.getType() != XmlRpc::XmlRpcValue::TypeArray || topics.size() == 0)
    throw std::invalid_argument(bad_topics);
  bag_ = std::make_unique<rosbag::Bag>();
  try {
    bag_->open(path_ + ".active", rosbag::bagmode::Write);
  } catch (const rosbag::BagException& error) {
    throw std::invalid_argument("parameter " + private_nh_.resolveName("bag") + ": '" + path_ +
                                ".active' cannot be written: " + error.what());
  }
  for (int i = 0; i < topics.size(); ++i) {
    XmlRpc::XmlRpcValue& entry = topics[i];
    if (entry.getType() != XmlRpc::XmlRpcValue::TypeArray || entry.size() != 2 ||
        entry[0].getType() != XmlRpc::XmlRpcValue::TypeString ||
        entry[1].getType() != XmlRpc::XmlRpcValue::TypeString)
      throw std::invalid_argument(bad_topics);
    const std::string topic = static_cast<std::string>(entry[0]);
    const std::string type = static_cast<std::string>(entry[1]);
    if (type == "sensor_msgs/Imu")
      subscribe<sensor_msgs::Imu>(topic);
    else if (type == "nav_msgs/Odometry")
      subscribe<nav_msgs::Odometry>(topic);
    else if (type == "sensor_msgs/Image")
      subscribe<sensor_msgs::Image>(topic);
    else if (type == "sensor_msgs/CameraInfo")
      subscribe<sensor_msgs::CameraInfo>(topic);
    else if (type == "deck_landing/StateEstimate")
      subscribe<StateEstimate>(topic);
    else
      throw std::invalid_argument("parameter " + private_nh_.resolveName("topics") + ": " + topic +
                                  "'s type '" + type + "' is not one it records");
  }
  // Advertised once subscribed: a simulated driver holding for it then knows nothing is lost.
  done_pub_ = private_nh_.advertise<std_msgs::Bool>("done", 1, true);
  std_msgs::Bool done;
  done.data = false;
  done_pub_.publish(done);
  ROS_INFO("bag_record: %zu topics to %s%s", subscribers_.size(), path_.c_str(),
           duration_s_ > 0.0 ? (" until " + std::to_string(duration_s_) + " s").c_str() : "");
}

BagRecord::~BagRecord() {
  close();
}

template <typename Message>
void BagRecord::subscribe(const std::string& topic) {
  // The queue holds what a burst of a lockstep run delivers before the worker writes it.
  subscribers_.push_back(nh_.subscribe<Message>(
      topic, 100000,
      [this, topic](const boost::shared_ptr<const Message>& msg) { write(topic, msg); }));
}

template <typename Message>
void BagRecord::write(const std::string& topic, const boost::shared_ptr<const Message>& msg) {
  const ros::Time stamp = msg->header.stamp;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!bag_)
      return;
    if (duration_s_ <= 0.0 || stamp.toSec() < duration_s_) {
      // The bag's time must be valid; an unstamped message is written at the bag's start.
      bag_->write(nh_.resolveName(topic), stamp.isZero() ? ros::TIME_MIN : stamp, *msg);
      return;
    }
  }
  close();
}

void BagRecord::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!bag_)
    return;
  bag_->close();
  bag_.reset();
  if (std::rename((path_ + ".active").c_str(), path_.c_str()) != 0)
    ROS_ERROR("bag_record: could not rename %s.active to %s", path_.c_str(), path_.c_str());
  else
    ROS_INFO("bag_record: wrote %s", path_.c_str());
  std_msgs::Bool done;
  done.data = true;
  done_pub_.publish(done);
}

// Nodelet shell around BagRecord.
class BagRecordNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      impl_ = std::make_unique<BagRecord>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& error) {
      NODELET_FATAL("%s", error.what());
      throw;
    }
  }
  std::unique_ptr<BagRecord> impl_;
};

}  // namespace deck_landing

PLUGINLIB_EXPORT_CLASS(deck_landing::BagRecordNodelet, nodelet::Nodelet)
