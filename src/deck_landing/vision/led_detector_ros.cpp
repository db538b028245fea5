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
}  // namespace

LedDetectorRos::LedDetectorRos(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : DetectorRos(nh, private_nh, "led_detector") {
  const LedDetectorParams params = loadParams();
  auto detector = std::make_unique<LedDetector>(params);
  ROS_INFO("led_detector: %s mode, red R > %d, G < %d, B < %d, tracking %s, %dx%d frames",
           params.mode == LedMode::kPaper ? "paper" : "pattern", params.red_min, params.green_max,
           params.blue_max, params.track ? "on" : "off", widthPx(), heightPx());
  start(std::move(detector), "front_camera/image_raw", "led_detection");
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
