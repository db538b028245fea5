// ROS wrapper of the LED detector: front_camera/image_raw in, led_detection out for every frame
// (found or not), a lazy debug image, dynamic_reconfigure of the thresholds (cfg/LedDetector.cfg).
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>

#include <dynamic_reconfigure/server.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <boost/thread/recursive_mutex.hpp>

#include "deck_landing/LedDetectorConfig.h"
#include "deck_landing/vision/led_detector.h"

namespace deck_landing {
namespace vision {

class LedDetectorRos {
 public:
  /// Reads the parameters from `private_nh` (config/led_detector.yaml). Throws
  /// std::invalid_argument naming a bad parameter.
  LedDetectorRos(ros::NodeHandle nh, ros::NodeHandle private_nh);

  LedDetectorRos(const LedDetectorRos&) = delete;
  LedDetectorRos& operator=(const LedDetectorRos&) = delete;

  /// Frames rejected so far as bad input (also published on ~bad_images).
  std::uint64_t badImageCount() const { return bad_images_; }

 private:
  void onImage(const sensor_msgs::ImageConstPtr& image);
  void onReconfigure(LedDetectorConfig& config, std::uint32_t level);

  int width_px_ = 640;
  int height_px_ = 360;
  std::mutex detector_mutex_;  // the image and the reconfigure callbacks may run in two threads
  std::unique_ptr<LedDetector> detector_;
  LedResult result_;
  cv::Mat rgb_buffer_;

  image_transport::ImageTransport transport_;
  image_transport::Subscriber image_sub_;
  image_transport::Publisher debug_pub_;
  ros::Publisher detection_pub_;
  ros::Publisher bad_images_pub_;
  std::uint64_t bad_images_ = 0;

  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<LedDetectorConfig>> reconfigure_;
};

}  // namespace vision
}  // namespace deck_landing
