#include "deck_landing/vision/led_detector_ros.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "deck_landing/vision/param_loading_ros.h"

namespace deck_landing {
namespace vision {

namespace {
std::uint8_t modeField(LedMode mode) {
  return mode == LedMode::kPaper ? LedDetection::MODE_PAPER : LedDetection::MODE_PATTERN;
}
}  // namespace

LedDetectorRos::LedDetectorRos(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : DetectorRos(nh, private_nh, "led_detector") {
  const LedDetectorParams params = loadDetectorParams<LedDetectorParams>(
      private_nh, "led_detector", {"image_width", "image_height", "reject_frozen_frames"});
  tracking_ = params;
  loadImageSize();
  auto detector = std::make_unique<LedDetector>(params);
  ROS_INFO("led_detector: %s mode, red R > %d, G < %d, B < %d, tracking %s, %dx%d frames",
           params.mode == LedMode::kPaper ? "paper" : "pattern", params.red_min, params.green_max,
           params.blue_max, params.track ? "on" : "off", widthPx(), heightPx());
  start(std::move(detector), "front_camera/image_raw", "led_detection");
}

LedDetectorParams LedDetectorRos::paramsFromConfig(const LedDetectorConfig& c) const {
  LedDetectorParams p;
  p.mode = static_cast<LedMode>(c.mode);
  p.red_min = c.red_min;
  p.green_max = c.green_max;
  p.blue_max = c.blue_max;
  p.min_blob_area_px = c.min_blob_area_px;
  p.max_blob_area_px = c.max_blob_area_px;
  p.max_blobs = c.max_blobs;
  p.max_reprojection_error_px = c.max_reprojection_error_px;
  p.max_blob_area_ratio = c.max_blob_area_ratio;
  p.max_blob_size_fraction = c.max_blob_size_fraction;
  p.min_range_m = c.min_range_m;
  p.max_range_m = c.max_range_m;
  // Tracking is set at start-up only (not in cfg/LedDetector.cfg): kept as loaded.
  p.track = tracking_.track;
  p.track_min_age_frames = tracking_.track_min_age_frames;
  p.track_full_search_every_frames = tracking_.track_full_search_every_frames;
  return p;
}

void LedDetectorRos::fillDetection(const LedResult& result, LedDetection* detection) const {
  detection->mode = modeField(result.mode);
  detection->found = result.found;
  detection->u = result.u_px;
  detection->v = result.v_px;
  detection->pattern_matched = result.pattern_matched;
  detection->score = result.score;
  detection->blobs.resize(result.blobs.size());
  for (std::size_t i = 0; i < result.blobs.size(); ++i) {
    detection->blobs[i].u = result.blobs[i].u_px;
    detection->blobs[i].v = result.blobs[i].v_px;
    detection->blobs[i].area = result.blobs[i].area_px2;
  }
}

void LedDetectorRos::fillRejected(const LedDetectorParams& params, LedDetection* detection) const {
  detection->mode = modeField(params.mode);
}

}  // namespace vision
}  // namespace deck_landing
