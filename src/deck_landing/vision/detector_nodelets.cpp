// Nodelet shells around the detector wrappers: deck_landing/HSignDetector and
// deck_landing/LedDetector. A bad parameter or reference image is logged and fails the load.
#include <memory>
#include <stdexcept>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "deck_landing/vision/h_sign_detector_ros.h"
#include "deck_landing/vision/led_detector_ros.h"

namespace deck_landing {

class HSignDetectorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      impl_ = std::make_unique<vision::HSignDetectorRos>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& error) {
      NODELET_FATAL("%s", error.what());
      throw;
    }
  }
  std::unique_ptr<vision::HSignDetectorRos> impl_;
};

class LedDetectorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      impl_ = std::make_unique<vision::LedDetectorRos>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& error) {
      NODELET_FATAL("%s", error.what());
      throw;
    }
  }
  std::unique_ptr<vision::LedDetectorRos> impl_;
};

}  // namespace deck_landing

PLUGINLIB_EXPORT_CLASS(deck_landing::HSignDetectorNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(deck_landing::LedDetectorNodelet, nodelet::Nodelet)
