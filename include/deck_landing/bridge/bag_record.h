// Records topics to a bag from inside a nodelet manager (deck_landing/BagRecord nodelet): every
// message of every topic, in the order this process delivers them, however fast a lockstep run
// goes. rosbag record, a process of its own, drops what its 100-message queues cannot hold when
// the simulator outpaces it; here the messages arrive by pointer and nothing is dropped.
//
// Each message is written at its header stamp (the driver's receive time), which is the order
// deck_landing/BagReplay plays them in. The bag is written to ~bag.active and renamed to ~bag when
// closed: at the first message stamped at or after ~duration_s (0: at shut-down), after which
// ~done (std_msgs/Bool, latched) is true. Parameters: ~bag, ~duration_s, ~topics (a list of
// [topic, type] pairs; the types: sensor_msgs/Imu, nav_msgs/Odometry, sensor_msgs/Image,
// sensor_msgs/CameraInfo, deck_landing/StateEstimate); an unknown or bad one throws
// std::invalid_argument naming it.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <ros/ros.h>

namespace rosbag {
class Bag;
}

namespace deck_landing {

class BagRecord {
 public:
  BagRecord(ros::NodeHandle nh, ros::NodeHandle private_nh);
  ~BagRecord();
  BagRecord(const BagRecord&) = delete;
  BagRecord& operator=(const BagRecord&) = delete;

 private:
  template <typename Message>
  void subscribe(const std::string& topic);
  template <typename Message>
  void write(const std::string& topic, const boost::shared_ptr<const Message>& msg);
  void close();

  ros::NodeHandle nh_, private_nh_;
  std::string path_;
  double duration_s_ = 0.0;
  std::mutex mutex_;
  std::unique_ptr<rosbag::Bag> bag_;  // null once closed
  std::vector<ros::Subscriber> subscribers_;
  ros::Publisher done_pub_;
};

}  // namespace deck_landing
