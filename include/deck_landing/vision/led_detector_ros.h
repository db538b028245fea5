// ROS wrapper of the LED detector: front_camera/image_raw in, led_detection out for every frame
// (found or not), a lazy debug image, dynamic_reconfigure of the thresholds (cfg/LedDetector.cfg).
// The plumbing is DetectorRos's.
#pragma once

#include <ros/ros.h>

#include "deck_landing/LedDetection.h"
#include "deck_landing/LedDetectorConfig.h"
#include "deck_landing/vision/detector_ros.h"
#include "deck_landing/vision/led_detector.h"

namespace deck_landing {
namespace vision {

class LedDetectorRos : public DetectorRos<LedDetector, LedDetectorConfig, LedDetection> {
 public:
  /// Reads the parameters from `private_nh` (config/led_detector.yaml). Throws
  /// std::invalid_argument naming a bad parameter.
  LedDetectorRos(ros::NodeHandle nh, ros::NodeHandle private_nh);

 private:
  void fillDetection(const LedResult& result, LedDetection* detection) const override;
  /// A rejected frame still says which mode the detector is in.
  void fillRejected(const LedDetectorParams& params, LedDetection* detection) const override;
};

}  // namespace vision
}  // namespace deck_landing
