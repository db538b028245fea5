#include "deck_landing/vision/led_detector_ros.h"

#include <stdexcept>
#include <string>

#include <cv_bridge/cv_bridge.h>
#include <std_msgs/UInt64.h>

#include "deck_landing/LedDetection.h"
#include "deck_landing/vision/ros_image.h"

namespace deck_landing {
namespace vision {

namespace {
LedDetectorParams paramsFromConfig(const LedDetectorConfig& c) {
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
  return p;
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
  std::string why;
  if (!p.isValid(&why))
    throw std::invalid_argument("led_detector: parameter ~" + why);
  return p;
}
}  // namespace

LedDetectorRos::LedDetectorRos(ros::NodeHandle nh, ros::NodeHandle private_nh) : transport_(nh) {
  const LedDetectorParams params = loadParams(private_nh);
  private_nh.param("image_width", width_px_, width_px_);
  private_nh.param("image_height", height_px_, height_px_);
  if (width_px_ < 0 || height_px_ < 0)
    throw std::invalid_argument(
        "led_detector: parameters ~image_width and ~image_height must "
        "not be negative [px] (0 accepts any size)");
  detector_ = std::make_unique<LedDetector>(params);
  ROS_INFO("led_detector: %s mode, red R > %d, G < %d, B < %d, %dx%d frames",
           params.mode == LedMode::kPaper ? "paper" : "pattern", params.red_min, params.green_max,
           params.blue_max, width_px_, height_px_);

  detection_pub_ = nh.advertise<LedDetection>("led_detection", 10);
  bad_images_pub_ = private_nh.advertise<std_msgs::UInt64>("bad_images", 1, true);
  debug_pub_ = transport_.advertise("led_detection/debug_image", 1);
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<LedDetectorConfig>>(
      reconfigure_mutex_, private_nh);
  reconfigure_->setCallback(boost::bind(&LedDetectorRos::onReconfigure, this,
                                        boost::placeholders::_1, boost::placeholders::_2));
  image_sub_ = transport_.subscribe("front_camera/image_raw", 1, &LedDetectorRos::onImage, this);
}

void LedDetectorRos::onReconfigure(LedDetectorConfig& config, std::uint32_t /*level*/) {
  const LedDetectorParams params = paramsFromConfig(config);
  std::string why;
  if (!params.isValid(&why)) {
    ROS_WARN("led_detector: reconfigure ignored: %s", why.c_str());
    return;
  }
  std::lock_guard<std::mutex> lock(detector_mutex_);
  detector_->setParams(params);
}

void LedDetectorRos::onImage(const sensor_msgs::ImageConstPtr& image) {
  LedDetection detection;
  detection.header = image->header;
  detection.found = false;
  const std::string problem = imageProblem(*image, width_px_, height_px_);
  if (!problem.empty()) {
    ++bad_images_;
    std_msgs::UInt64 count;
    count.data = bad_images_;
    bad_images_pub_.publish(count);
    ROS_WARN_THROTTLE(1.0, "led_detector: ignored a bad image: %s (%lu so far)", problem.c_str(),
                      static_cast<unsigned long>(bad_images_));
    {
      std::lock_guard<std::mutex> lock(detector_mutex_);
      detection.mode = detector_->params().mode == LedMode::kPaper ? LedDetection::MODE_PAPER
                                                                   : LedDetection::MODE_PATTERN;
    }
    detection_pub_.publish(detection);
    return;
  }
  const cv::Mat frame = bgrView(*image, &rgb_buffer_);
  try {
    std::lock_guard<std::mutex> lock(detector_mutex_);
    detector_->detect(frame, &result_);
  } catch (const cv::Exception& error) {
    // Not expected after the checks above; a frame OpenCV cannot handle must not stop the node.
    ++bad_images_;
    std_msgs::UInt64 count;
    count.data = bad_images_;
    bad_images_pub_.publish(count);
    ROS_WARN_THROTTLE(1.0, "led_detector: detection failed on a frame: %s", error.what());
    result_ = {};
  }
  detection.mode =
      result_.mode == LedMode::kPaper ? LedDetection::MODE_PAPER : LedDetection::MODE_PATTERN;
  detection.found = result_.found;
  detection.u = result_.u_px;
  detection.v = result_.v_px;
  detection.pattern_matched = result_.pattern_matched;
  detection.score = result_.score;
  detection.blobs.resize(result_.blobs.size());
  for (std::size_t i = 0; i < result_.blobs.size(); ++i) {
    detection.blobs[i].u = result_.blobs[i].u_px;
    detection.blobs[i].v = result_.blobs[i].v_px;
    detection.blobs[i].area = result_.blobs[i].area_px2;
  }
  detection_pub_.publish(detection);

  if (debug_pub_.getNumSubscribers() > 0) {
    cv_bridge::CvImage debug(image->header, "bgr8", frame.clone());
    LedDetector::drawResult(result_, &debug.image);
    debug_pub_.publish(debug.toImageMsg());
  }
}

}  // namespace vision
}  // namespace deck_landing
