// ROS wrapper of the H-sign detector: bottom_camera/image_raw in, h_detection out for every frame
// (found or not), a lazy debug image, dynamic_reconfigure of the thresholds
// (cfg/HSignDetector.cfg). Frames of any size; once bottom_camera/camera_info arrives, frames of
// its size (a change of size or model mid-stream is followed). The plumbing is DetectorRos's.
#pragma once

#include <ros/ros.h>

#include "deck_landing/HSignDetection.h"
#include "deck_landing/HSignDetectorConfig.h"
#include "deck_landing/vision/detector_ros.h"
#include "deck_landing/vision/h_sign_detector.h"

namespace deck_landing {
namespace vision {

class HSignDetectorRos : public DetectorRos<HSignDetector, HSignDetectorConfig, HSignDetection> {
 public:
  /// Reads the parameters from `private_nh` (config/h_sign_detector.yaml) and the reference image
  /// `~reference_image`. Throws std::invalid_argument naming a bad parameter and
  /// std::runtime_error naming an unreadable reference image.
  HSignDetectorRos(ros::NodeHandle nh, ros::NodeHandle private_nh);

 private:
  void fillDetection(const HSignResult& result, HSignDetection* detection) const override;
};

}  // namespace vision
}  // namespace deck_landing
