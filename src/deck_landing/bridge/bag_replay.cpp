#include "deck_landing/bridge/bag_replay.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/UInt64.h>
#include <boost/make_shared.hpp>

#include "deck_landing/params/field_list.h"
#include "deck_landing/ros/field_loading_ros.h"

namespace deck_landing {

namespace {

// The types it plays, in the order a tie of stamps is broken.
const char* const kTypes[] = {"sensor_msgs/Imu", "nav_msgs/Odometry", "sensor_msgs/CameraInfo",
                              "sensor_msgs/Image"};

int typeRank(const std::string& type) {
  for (int i = 0; i < 4; ++i)
    if (type == kTypes[i])
      return i;
  return -1;
}

// One topic of the bag, read in its recorded order; `stamp` is the header stamp of `next`.
struct Stream {
  std::string topic;
  int rank = 0;
  std::unique_ptr<rosbag::View> view;
  rosbag::View::iterator next;
  ros::Time stamp;
  ros::Publisher publisher;
  bool atEnd() const { return next == view->end(); }
};

ros::Time headerStamp(const rosbag::MessageInstance& m, int rank) {
  switch (rank) {
    case 0:
      return m.instantiate<sensor_msgs::Imu>()->header.stamp;
    case 1:
      return m.instantiate<nav_msgs::Odometry>()->header.stamp;
    case 2:
      return m.instantiate<sensor_msgs::CameraInfo>()->header.stamp;
    default:
      return m.instantiate<sensor_msgs::Image>()->header.stamp;
  }
}

void publish(Stream& s) {
  // Shared pointers: a subscriber in this process gets the message at once, in order.
  switch (s.rank) {
    case 0:
      s.publisher.publish(s.next->instantiate<sensor_msgs::Imu>());
      break;
    case 1:
      s.publisher.publish(s.next->instantiate<nav_msgs::Odometry>());
      break;
    case 2:
      s.publisher.publish(s.next->instantiate<sensor_msgs::CameraInfo>());
      break;
    default:
      s.publisher.publish(s.next->instantiate<sensor_msgs::Image>());
      break;
  }
}

void advance(Stream& s) {
  ++s.next;
  if (!s.atEnd())
    s.stamp = headerStamp(*s.next, s.rank);
}

// One stream per topic of `topics` that `bag` holds, each at its first message, with its
// publisher in `nh`. Throws std::invalid_argument for a topic of a type it does not play.
std::vector<Stream> openStreams(rosbag::Bag& bag, const std::vector<std::string>& topics,
                                ros::NodeHandle& nh, const std::string& bag_path) {
  std::vector<Stream> streams;
  for (const std::string& topic : topics) {
    auto view = std::make_unique<rosbag::View>(bag, rosbag::TopicQuery(ros::names::resolve(topic)));
    if (view->size() == 0) {
      ROS_WARN("bag_replay: no %s in %s", topic.c_str(), bag_path.c_str());
      continue;
    }
    Stream s;
    s.topic = topic;
    s.rank = typeRank(view->begin()->getDataType());
    if (s.rank < 0)
      throw std::invalid_argument("bag_replay: " + topic + " is a " + view->begin()->getDataType() +
                                  ", not a type it plays");
    s.view = std::move(view);
    s.next = s.view->begin();
    s.stamp = headerStamp(*s.next, s.rank);
    switch (s.rank) {
      case 0:
        s.publisher = nh.advertise<sensor_msgs::Imu>(topic, 200);
        break;
      case 1:
        s.publisher = nh.advertise<nav_msgs::Odometry>(topic, 200);
        break;
      case 2:
        s.publisher = nh.advertise<sensor_msgs::CameraInfo>(topic, 10);
        break;
      default:
        s.publisher = nh.advertise<sensor_msgs::Image>(topic, 10);
        break;
    }
    streams.push_back(std::move(s));
  }
  return streams;
}

// The stream whose next message comes first: by stamp, a tie by rank; null when all are played.
Stream* earliest(std::vector<Stream>& streams) {
  Stream* best = nullptr;
  for (Stream& s : streams) {
    if (!s.atEnd() &&
        (!best || s.stamp < best->stamp || (s.stamp == best->stamp && s.rank < best->rank)))
      best = &s;
  }
  return best;
}

}  // namespace

BagReplay::BagReplay(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh), private_nh_(private_nh) {
  const params::FieldList list = {
      params::text("bag", bag_path_, "the bag to play"),
      params::choice<bool>("mode", lockstep_, {{"lockstep", true}, {"paced", false}},
                           "answered message by message, or paced by the recorded stamps"),
      params::real("rate", rate_, "-", params::Bounds::within(0.01, 100.0),
                   "paced: the recorded time's rate"),
      params::real("answer_timeout_s", answer_timeout_s_, "s", params::Bounds::within(0.01, 60.0),
                   "lockstep: go on without an answer after"),
      params::integer("wait_for_listeners", wait_for_listeners_, "-",
                      params::Bounds::within(0, 100), "subscribers to wait for before playing"),
  };
  field_loading::loadFields(private_nh_, "bag_replay", {&list}, {"topics"});
  topics_ = {"ardrone/imu",
             "ardrone/odometry",
             "ardrone/front/image_raw",
             "ardrone/front/camera_info",
             "ardrone/bottom/image_raw",
             "ardrone/bottom/camera_info"};
  if (private_nh_.hasParam("topics") && !private_nh_.getParam("topics", topics_))
    throw std::invalid_argument("parameter " + private_nh_.resolveName("topics") +
                                " must be a list of topic names");
  {
    // Fail at start-up on a bag that cannot be read; play() opens it again on its thread.
    rosbag::Bag bag;
    try {
      bag.open(bag_path_, rosbag::bagmode::Read);
    } catch (const rosbag::BagException& error) {
      throw std::invalid_argument("parameter " + private_nh_.resolveName("bag") + ": '" +
                                  bag_path_ + "' cannot be read: " + error.what());
    }
  }
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  done_pub_ = private_nh_.advertise<std_msgs::UInt64>("done", 1, true);
  estimate_sub_ = nh_.subscribe("state_estimate", 100, &BagReplay::onEstimate, this);
  thread_ = std::thread([this] {
    try {
      play();
    } catch (const std::exception& error) {
      ROS_ERROR("bag_replay: %s", error.what());
    }
  });
}

BagReplay::~BagReplay() {
  stop_ = true;
  answered_cv_.notify_all();
  if (thread_.joinable())
    thread_.join();
}

void BagReplay::onEstimate(const StateEstimate::ConstPtr&) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++estimates_;
  }
  answered_cv_.notify_all();
}

void BagReplay::play() {
  rosbag::Bag bag;
  bag.open(bag_path_, rosbag::bagmode::Read);
  std::vector<Stream> streams = openStreams(bag, topics_, nh_, bag_path_);
  std::uint64_t played = 0, images = 0, unanswered = 0;
  // The clock from the first stamp on, before anybody gets a message.
  ros::Time clock;
  for (const Stream& s : streams)
    if (clock.isZero() || s.stamp < clock)
      clock = s.stamp;
  const auto wait_connected = [&] {
    while (!stop_ && ros::ok()) {
      const bool all =
          std::all_of(streams.begin(), streams.end(),
                      [](const Stream& s) { return s.publisher.getNumSubscribers() > 0; }) &&
          estimate_sub_.getNumPublishers() > 0 &&
          static_cast<int>(done_pub_.getNumSubscribers()) >= wait_for_listeners_;
      if (all)
        return true;
      rosgraph_msgs::Clock c;
      c.clock = clock;
      clock_pub_.publish(c);
      ROS_INFO_THROTTLE(5.0, "bag_replay: waiting for the ground side to subscribe");
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  };
  if (!wait_connected())
    return;
  ROS_INFO("bag_replay: playing %zu topics of %s, %s", streams.size(), bag_path_.c_str(),
           lockstep_ ? "in lockstep with the estimates" : "paced");
  const ros::WallTime wall_start = ros::WallTime::now();
  const ros::Time first = clock;
  while (!stop_ && ros::ok()) {
    Stream* best = earliest(streams);
    if (!best)
      break;
    if (!lockstep_) {
      const double due_s =
          (best->stamp - first).toSec() / rate_ - (ros::WallTime::now() - wall_start).toSec();
      if (due_s > 0.0)
        std::this_thread::sleep_for(std::chrono::duration<double>(due_s));
    }
    if (best->stamp > clock) {
      clock = best->stamp;
      rosgraph_msgs::Clock c;
      c.clock = clock;
      clock_pub_.publish(boost::make_shared<rosgraph_msgs::Clock>(c));
    }
    std::uint64_t before;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      before = estimates_;
    }
    publish(*best);
    ++played;
    const bool image = best->rank == 3;
    advance(*best);
    if (image && lockstep_) {
      ++images;
      std::unique_lock<std::mutex> lock(mutex_);
      if (!answered_cv_.wait_for(lock, std::chrono::duration<double>(answer_timeout_s_),
                                 [&] { return estimates_ > before || stop_; }))
        ++unanswered;
    }
  }
  ROS_INFO("bag_replay: played %llu messages (%llu images, %llu without an estimate in %.1f s)",
           static_cast<unsigned long long>(played), static_cast<unsigned long long>(images),
           static_cast<unsigned long long>(unanswered), answer_timeout_s_);
  std_msgs::UInt64 done;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done.data = estimates_;
  }
  done_pub_.publish(done);
}

}  // namespace deck_landing

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

namespace deck_landing {

// Nodelet shell around BagReplay.
class BagReplayNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      impl_ = std::make_unique<BagReplay>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& error) {
      NODELET_FATAL("%s", error.what());
      throw;
    }
  }
  std::unique_ptr<BagReplay> impl_;
};

}  // namespace deck_landing

PLUGINLIB_EXPORT_CLASS(deck_landing::BagReplayNodelet, nodelet::Nodelet)
