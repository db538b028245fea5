// Plays a bag of the ardrone_autonomy driver's topics to the ground side (deck_landing/BagReplay
// nodelet), in the nodelet manager of the ground side so that the messages reach the bridge by
// pointer and in the order they are published.
//
// Order: the messages of all ~topics merged by header stamp (the driver stamps each with the
// time it reached the ground computer), a tie broken IMU, odometry, camera_info, image: the
// order in which a driver publishes one navdata packet and one frame. /clock follows the
// stamps (this node owns the clock of a replay: use_sim_time).
//
// Modes: lockstep (default) waits after each image until the ground side has published a
// state_estimate since (or ~answer_timeout_s of wall time), so that each estimate is computed
// from exactly the messages before it, as in the live lockstep run; paced plays at ~rate times
// the recorded speed. Before the first message it waits until every topic in the bag has a
// subscriber and state_estimate a publisher.
//
// Publishes ~done (std_msgs/UInt64, latched: the number of state_estimate messages it saw) when
// the bag is played out; with ~wait_for_listeners N it starts only once ~done has N subscribers
// (a recorder, which subscribes to it after everything else it records). Parameters:
// config/bag_replay.yaml; an unknown or bad one, a bag that cannot be read, or a topic of a type
// it does not play throws std::invalid_argument naming it.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <ros/ros.h>

#include "deck_landing/StateEstimate.h"

namespace deck_landing {

class BagReplay {
 public:
  BagReplay(ros::NodeHandle nh, ros::NodeHandle private_nh);
  ~BagReplay();
  BagReplay(const BagReplay&) = delete;
  BagReplay& operator=(const BagReplay&) = delete;

 private:
  void play();
  void onEstimate(const StateEstimate::ConstPtr& msg);

  ros::NodeHandle nh_, private_nh_;
  std::string bag_path_;
  std::vector<std::string> topics_;
  bool lockstep_ = true;
  double rate_ = 1.0;
  double answer_timeout_s_ = 2.0;
  int wait_for_listeners_ = 0;

  std::mutex mutex_;
  std::condition_variable answered_cv_;
  std::uint64_t estimates_ = 0;
  ros::Subscriber estimate_sub_;
  ros::Publisher clock_pub_, done_pub_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace deck_landing
