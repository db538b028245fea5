// ROS wrapper of the H-sign detector: bottom_camera/image_raw in, h_detection out for every frame
// (found or not), a lazy debug image, dynamic_reconfigure of the thresholds
// (cfg/HSignDetector.cfg).
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>

#include <dynamic_reconfigure/server.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <boost/thread/recursive_mutex.hpp>

#include "deck_landing/HSignDetectorConfig.h"
#include "deck_landing/vision/h_sign_detector.h"

namespace deck_landing {
namespace vision {

class HSignDetectorRos {
 public:
  /// Reads the parameters from `private_nh` (config/h_sign_detector.yaml) and the reference image
  /// `~reference_image`. Throws std::invalid_argument naming a bad parameter and
  /// std::runtime_error naming an unreadable reference image.
  HSignDetectorRos(ros::NodeHandle nh, ros::NodeHandle private_nh);

  HSignDetectorRos(const HSignDetectorRos&) = delete;
  HSignDetectorRos& operator=(const HSignDetectorRos&) = delete;

  /// Frames rejected so far as bad input (also published on ~bad_images).
  std::uint64_t badImageCount() const { return bad_images_; }

 private:
  void onImage(const sensor_msgs::ImageConstPtr& image);
  void onReconfigure(HSignDetectorConfig& config, std::uint32_t level);

  int width_px_ = 640;
  int height_px_ = 360;
  std::mutex detector_mutex_;  // the image and the reconfigure callbacks may run in two threads
  std::unique_ptr<HSignDetector> detector_;
  HSignResult result_;
  cv::Mat rgb_buffer_;

  image_transport::ImageTransport transport_;
  image_transport::Subscriber image_sub_;
  image_transport::Publisher debug_pub_;
  ros::Publisher detection_pub_;
  ros::Publisher bad_images_pub_;
  std::uint64_t bad_images_ = 0;

  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<HSignDetectorConfig>> reconfigure_;
};

}  // namespace vision
}  // namespace deck_landing
