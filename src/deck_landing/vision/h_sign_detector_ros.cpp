#include "deck_landing/vision/h_sign_detector_ros.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include <ros/package.h>

namespace deck_landing {
namespace vision {

HSignDetectorRos::HSignDetectorRos(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : DetectorRos(nh, private_nh, "h_sign_detector") {
  const HSignDetectorParams params = loadParams({"reference_image"});
  const std::string reference = private_nh.param(
      "reference_image", ros::package::getPath("deck_landing") + "/data/h_reference.png");
  std::unique_ptr<HSignDetector> detector;
  try {
    detector = std::make_unique<HSignDetector>(reference, params);
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(std::string("h_sign_detector: parameter ~reference_image: ") +
                             error.what());
  }
  ROS_INFO(
      "h_sign_detector: reference %s, threshold mode %d, all passes %s, shape residual %.3f, "
      "tracking %s, frames of %s until bottom_camera/camera_info gives the size",
      reference.c_str(), static_cast<int>(params.threshold_mode),
      params.search_all_passes ? "yes" : "no", params.shape.max_residual,
      params.track ? "on" : "off",
      widthPx() > 0 ? (std::to_string(widthPx()) + "x" + std::to_string(heightPx())).c_str()
                    : "any size");
  start(std::move(detector), "bottom_camera/image_raw", "h_detection", "bottom_camera/camera_info");
}

void HSignDetectorRos::fillDetection(const HSignResult& result, HSignDetection* detection) const {
  if (!result.found)
    return;
  detection->found = true;
  detection->u = result.u_px;
  detection->v = result.v_px;
  detection->angle = result.angle_rad;
  detection->match_score = result.match_score;
  detection->contour_area = result.contour_area_px2;
  detection->rect_length = result.rect_length_px;
  detection->rect_width = result.rect_width_px;
}

}  // namespace vision
}  // namespace deck_landing
