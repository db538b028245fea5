#include "deck_landing/vision/h_sign_detector_ros.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include <ros/package.h>

#include "deck_landing/vision/param_loading_ros.h"

namespace deck_landing {
namespace vision {

HSignDetectorRos::HSignDetectorRos(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : DetectorRos(nh, private_nh, "h_sign_detector") {
  const HSignDetectorParams params = loadDetectorParams<HSignDetectorParams>(
      private_nh, "h_sign_detector",
      {"reference_image", "image_width", "image_height", "reject_frozen_frames"});
  tracking_ = params;
  loadImageSize();
  const std::string reference = private_nh.param(
      "reference_image", ros::package::getPath("deck_landing") + "/data/h_reference.png");
  std::unique_ptr<HSignDetector> detector;
  try {
    detector = std::make_unique<HSignDetector>(reference, params);
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(std::string("h_sign_detector: parameter ~reference_image: ") +
                             error.what());
  }
  ROS_INFO("h_sign_detector: reference %s, threshold mode %d, all passes %s, shape residual %.3f, "
           "tracking %s, frames of %s until bottom_camera/camera_info gives the size",
           reference.c_str(), static_cast<int>(params.threshold_mode),
           params.search_all_passes ? "yes" : "no", params.shape.max_residual,
           params.track ? "on" : "off",
           widthPx() > 0 ? (std::to_string(widthPx()) + "x" + std::to_string(heightPx())).c_str()
                         : "any size");
  start(std::move(detector), "bottom_camera/image_raw", "h_detection", "bottom_camera/camera_info");
}

HSignDetectorParams HSignDetectorRos::paramsFromConfig(const HSignDetectorConfig& c) const {
  HSignDetectorParams p;
  p.threshold_mode = static_cast<ThresholdMode>(c.threshold_mode);
  p.fixed_threshold = c.fixed_threshold;
  p.adaptive_block_px = c.adaptive_block_px;
  p.adaptive_offset = c.adaptive_offset;
  p.morph_kernel_px = c.morph_kernel_px;
  p.min_contour_area_px = c.min_contour_area_px;
  p.max_contour_area_fraction = c.max_contour_area_fraction;
  p.search_all_passes = c.search_all_passes;
  p.border_margin_px = c.border_margin_px;
  p.shape.min_bar_fraction = c.min_bar_fraction;
  p.shape.max_bar_fraction = c.max_bar_fraction;
  p.shape.min_crossbar_fraction = c.min_crossbar_fraction;
  p.shape.max_crossbar_fraction = c.max_crossbar_fraction;
  p.shape.max_crossbar_offset = c.max_crossbar_offset;
  p.shape.max_bar_ratio = c.max_bar_ratio;
  p.shape.min_aspect = c.min_aspect;
  p.shape.max_aspect = c.max_aspect;
  p.shape.max_residual = c.max_shape_residual;
  p.shape.corner_noise_px = c.corner_noise_px;
  // Tracking is set at start-up only (not in cfg/HSignDetector.cfg): kept as loaded.
  p.track = tracking_.track;
  p.track_min_age_frames = tracking_.track_min_age_frames;
  p.track_full_search_every_frames = tracking_.track_full_search_every_frames;
  return p;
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
