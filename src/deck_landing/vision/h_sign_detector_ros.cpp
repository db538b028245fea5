#include "deck_landing/vision/h_sign_detector_ros.h"

#include <stdexcept>
#include <string>

#include <cv_bridge/cv_bridge.h>
#include <ros/package.h>
#include <std_msgs/UInt64.h>

#include "deck_landing/HSignDetection.h"
#include "deck_landing/vision/ros_image.h"

namespace deck_landing {
namespace vision {

namespace {
HSignDetectorParams paramsFromConfig(const HSignDetectorConfig& c) {
  HSignDetectorParams p;
  p.threshold_mode = static_cast<ThresholdMode>(c.threshold_mode);
  p.fixed_threshold = c.fixed_threshold;
  p.adaptive_block_px = c.adaptive_block_px;
  p.adaptive_offset = c.adaptive_offset;
  p.morph_kernel_px = c.morph_kernel_px;
  p.min_contour_area_px = c.min_contour_area_px;
  p.max_contour_area_fraction = c.max_contour_area_fraction;
  p.match_threshold = c.match_threshold;
  p.max_corner_error_fraction = c.max_corner_error_fraction;
  p.border_margin_px = c.border_margin_px;
  return p;
}

HSignDetectorParams loadParams(ros::NodeHandle& nh) {
  HSignDetectorParams p;
  int mode = static_cast<int>(p.threshold_mode);
  nh.param("threshold_mode", mode, mode);
  p.threshold_mode = static_cast<ThresholdMode>(mode);
  nh.param("fixed_threshold", p.fixed_threshold, p.fixed_threshold);
  nh.param("adaptive_block_px", p.adaptive_block_px, p.adaptive_block_px);
  nh.param("adaptive_offset", p.adaptive_offset, p.adaptive_offset);
  nh.param("morph_kernel_px", p.morph_kernel_px, p.morph_kernel_px);
  nh.param("min_contour_area_px", p.min_contour_area_px, p.min_contour_area_px);
  nh.param("max_contour_area_fraction", p.max_contour_area_fraction, p.max_contour_area_fraction);
  nh.param("match_threshold", p.match_threshold, p.match_threshold);
  nh.param("max_corner_error_fraction", p.max_corner_error_fraction, p.max_corner_error_fraction);
  nh.param("border_margin_px", p.border_margin_px, p.border_margin_px);
  std::string why;
  if (!p.isValid(&why))
    throw std::invalid_argument("h_sign_detector: parameter ~" + why);
  return p;
}
}  // namespace

HSignDetectorRos::HSignDetectorRos(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : transport_(nh) {
  const HSignDetectorParams params = loadParams(private_nh);
  private_nh.param("image_width", width_px_, width_px_);
  private_nh.param("image_height", height_px_, height_px_);
  if (width_px_ < 0 || height_px_ < 0)
    throw std::invalid_argument(
        "h_sign_detector: parameters ~image_width and ~image_height must "
        "not be negative [px] (0 accepts any size)");
  const std::string reference = private_nh.param(
      "reference_image", ros::package::getPath("deck_landing") + "/data/h_reference.png");
  try {
    detector_ = std::make_unique<HSignDetector>(reference, params);
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(std::string("h_sign_detector: parameter ~reference_image: ") +
                             error.what());
  }
  ROS_INFO("h_sign_detector: reference %s, threshold mode %d, match threshold %.3f, %dx%d frames",
           reference.c_str(), static_cast<int>(params.threshold_mode), params.match_threshold,
           width_px_, height_px_);

  detection_pub_ = nh.advertise<HSignDetection>("h_detection", 10);
  bad_images_pub_ = private_nh.advertise<std_msgs::UInt64>("bad_images", 1, true);
  debug_pub_ = transport_.advertise("h_detection/debug_image", 1);
  // The server starts from the parameters loaded above (same names) and may retune them later.
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<HSignDetectorConfig>>(
      reconfigure_mutex_, private_nh);
  reconfigure_->setCallback(boost::bind(&HSignDetectorRos::onReconfigure, this,
                                        boost::placeholders::_1, boost::placeholders::_2));
  image_sub_ = transport_.subscribe("bottom_camera/image_raw", 1, &HSignDetectorRos::onImage, this);
}

void HSignDetectorRos::onReconfigure(HSignDetectorConfig& config, std::uint32_t /*level*/) {
  const HSignDetectorParams params = paramsFromConfig(config);
  std::string why;
  if (!params.isValid(&why)) {
    ROS_WARN("h_sign_detector: reconfigure ignored: %s", why.c_str());
    return;
  }
  std::lock_guard<std::mutex> lock(detector_mutex_);
  detector_->setParams(params);
}

void HSignDetectorRos::onImage(const sensor_msgs::ImageConstPtr& image) {
  HSignDetection detection;
  detection.header = image->header;
  detection.found = false;
  const std::string problem = imageProblem(*image, width_px_, height_px_);
  if (!problem.empty()) {
    ++bad_images_;
    std_msgs::UInt64 count;
    count.data = bad_images_;
    bad_images_pub_.publish(count);
    ROS_WARN_THROTTLE(1.0, "h_sign_detector: ignored a bad image: %s (%lu so far)", problem.c_str(),
                      static_cast<unsigned long>(bad_images_));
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
    ROS_WARN_THROTTLE(1.0, "h_sign_detector: detection failed on a frame: %s", error.what());
    result_ = {};
  }
  if (result_.found) {
    detection.found = true;
    detection.u = result_.u_px;
    detection.v = result_.v_px;
    detection.angle = result_.angle_rad;
    detection.match_score = result_.match_score;
    detection.contour_area = result_.contour_area_px2;
    detection.rect_length = result_.rect_length_px;
    detection.rect_width = result_.rect_width_px;
  }
  detection_pub_.publish(detection);

  // Lazy: the annotated copy costs nothing while nobody listens.
  if (debug_pub_.getNumSubscribers() > 0) {
    cv_bridge::CvImage debug(image->header, "bgr8", frame.clone());
    HSignDetector::drawResult(result_, &debug.image);
    debug_pub_.publish(debug.toImageMsg());
  }
}

}  // namespace vision
}  // namespace deck_landing
