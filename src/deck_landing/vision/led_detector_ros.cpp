#include "deck_landing/vision/led_detector_ros.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

namespace deck_landing {
namespace vision {

namespace {
std::uint8_t modeField(LedMode mode) {
  return mode == LedMode::kPaper ? LedDetection::MODE_PAPER : LedDetection::MODE_PATTERN;
}

LedDetectorParams loadParams(ros::NodeHandle& nh) {
  LedDetectorParams p;
  int mode = static_cast<int>(p.mode);
  nh.param("mode", mode, mode);
  p.mode = static_cast<LedMode>(mode);
  nh.param("red_min", p.red_min, p.red_min);
  nh.param("green_max", p.green_max, p.green_max);
  nh.param("blue_max", p.blue_max, p.blue_max);
  nh.param("min_blob_area_px", p.min_blob_area_px, p.min_blob_area_px);
  nh.param("max_blob_area_px", p.max_blob_area_px, p.max_blob_area_px);
  nh.param("max_blobs", p.max_blobs, p.max_blobs);
  nh.param("max_reprojection_error_px", p.max_reprojection_error_px, p.max_reprojection_error_px);
  nh.param("max_blob_area_ratio", p.max_blob_area_ratio, p.max_blob_area_ratio);
  nh.param("max_blob_size_fraction", p.max_blob_size_fraction, p.max_blob_size_fraction);
  nh.param("min_range_m", p.min_range_m, p.min_range_m);
  nh.param("max_range_m", p.max_range_m, p.max_range_m);
  nh.param("track", p.track, p.track);
  nh.param("track_min_age_frames", p.track_min_age_frames, p.track_min_age_frames);
  nh.param("track_full_search_every_frames", p.track_full_search_every_frames,
           p.track_full_search_every_frames);
  std::string why;
  if (!p.isValid(&why))
    throw std::invalid_argument("led_detector: parameter ~" + why);
  return p;
}
}  // namespace

LedDetectorRos::LedDetectorRos(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : DetectorRos(nh, private_nh, "led_detector") {
  const LedDetectorParams params = loadParams(private_nh);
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
