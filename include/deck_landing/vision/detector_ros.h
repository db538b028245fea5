// The ROS plumbing the two detector wrappers (HSignDetectorRos, LedDetectorRos) share: the image
// size check (from the camera's camera_info when the wrapper subscribes to it, which also follows
// a size or model change mid-stream; else ~image_width / ~image_height, 0 for any size), one
// detection message for every frame, bad input (wrong
// encodings, empty or odd images, frames OpenCV rejects) counted on ~bad_images with a throttled
// warning and answered by a not-found detection, a frozen camera (~reject_frozen_frames, default
// true: a frame with the previous frame's pixels under a new stamp, vision/frozen_frame.h) counted
// on ~frozen_frames and answered likewise, the lazy debug image, and the detector's parameters:
// loaded strictly through the detector's one field list (fieldList(Params&), as the estimator's:
// ros/field_loading_ros.h) and retuned by dynamic_reconfigure through the same list. A wrapper
// derives from it, loads its parameters, builds its detector and calls start(); the per-detector
// parts are the hooks below.
//
// A class template (one instantiation per detector) rather than a plain base class: a throttled
// ROS warning keeps its state per call site, and each detector must keep its own, as before (a
// burst of bad front-camera frames must not silence the bottom camera's warning in a shared
// nodelet manager).
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include <dynamic_reconfigure/server.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <std_msgs/UInt64.h>
#include <boost/bind/bind.hpp>
#include <boost/make_shared.hpp>
#include <boost/thread/recursive_mutex.hpp>

#include "deck_landing/params/field_list.h"
#include "deck_landing/ros/callback_guard.h"
#include "deck_landing/ros/field_loading_ros.h"
#include "deck_landing/ros/reconfigure_fields.h"
#include "deck_landing/vision/frozen_frame.h"
#include "deck_landing/vision/ros_image.h"

namespace deck_landing {
namespace vision {

/// `Detector`: a core detector with Params and Result types, params(), setParams(), detect() and
/// a static drawResult(), and a fieldList(Params&) beside it; `Config`: its dynamic_reconfigure
/// config, whose parameters are fields of that list by name; `Detection`: the message published
/// for every frame (with `header` and `found`).
template <typename Detector, typename Config, typename Detection>
class DetectorRos {
 public:
  using Params = typename Detector::Params;
  using Result = typename Detector::Result;

  DetectorRos(const DetectorRos&) = delete;
  DetectorRos& operator=(const DetectorRos&) = delete;
  virtual ~DetectorRos() = default;

  /// Frames rejected so far as bad input (also published on ~bad_images).
  std::uint64_t badImageCount() const { return bad_images_; }

 protected:
  /// `name` starts every log line and error message, e.g. "h_sign_detector".
  DetectorRos(ros::NodeHandle nh, ros::NodeHandle private_nh, std::string name)
      : nh_(nh), private_nh_(private_nh), name_(std::move(name)), transport_(nh) {}

  /// The detector's parameters from the private namespace through fieldList(Params&), with the
  /// wrapper's own (wrapperFields()), all by field_loading::loadFields: a missing key keeps its
  /// default; a value of another type, out of its bounds or failing Params::isValid(), and any key
  /// that is neither a field nor one of `own_keys` (read by the derived wrapper), throws
  /// std::invalid_argument "<name>: parameter <key> ..." naming it.
  Params loadParams(const std::set<std::string>& own_keys = {}) {
    Params params;
    const params::FieldList list = fieldList(params);
    const params::FieldList wrapper = wrapperFields();
    field_loading::loadFields(private_nh_, name_, {&list, &wrapper}, own_keys);
    std::string why;
    if (!params.isValid(&why))  // the checks that relate fields
      field_loading::failOnProblem(private_nh_, name_, why);
    return params;
  }

  int widthPx() const { return width_px_; }
  int heightPx() const { return height_px_; }

  /// Takes the detector, advertises `detection_topic`, its debug image and ~bad_images, starts
  /// the reconfigure server and subscribes to `image_topic` (and to `camera_info_topic` unless
  /// empty: from its first message on, frames must have its size). The wrapper's constructor
  /// calls it last: from here on the callbacks run, and they call the hooks.
  void start(std::unique_ptr<Detector> detector, const std::string& image_topic,
             const std::string& detection_topic, const std::string& camera_info_topic = "") {
    detector_ = std::move(detector);
    // Deep: a lockstep run outpaces a subscriber over TCP (a trial's recorder).
    detection_pub_ = nh_.advertise<Detection>(detection_topic, 2000);
    bad_images_pub_ = private_nh_.advertise<std_msgs::UInt64>("bad_images", 1, true);
    frozen_frames_pub_ = private_nh_.advertise<std_msgs::UInt64>("frozen_frames", 1, true);
    debug_pub_ = transport_.advertise(detection_topic + "/debug_image", 1);
    // The server starts from the parameters loaded (same names) and may retune them later.
    reconfigure_ =
        std::make_unique<dynamic_reconfigure::Server<Config>>(reconfigure_mutex_, private_nh_);
    reconfigure_->setCallback(boost::bind(&DetectorRos::onReconfigure, this,
                                          boost::placeholders::_1, boost::placeholders::_2));
    if (!camera_info_topic.empty())
      info_sub_ = nh_.subscribe<sensor_msgs::CameraInfo>(
          camera_info_topic, 5, [this](const sensor_msgs::CameraInfoConstPtr& info) {
            guard_.run("camera_info", [&] { onCameraInfo(info); });
          });
    // Inside guard_: an exception is counted and logged, never the end of the nodelet manager.
    image_sub_ = transport_.subscribe(image_topic, 1,
                                      boost::function<void(const sensor_msgs::ImageConstPtr&)>(
                                          [this](const sensor_msgs::ImageConstPtr& image) {
                                            guard_.run("image", [&] { onImage(image); });
                                          }));
  }

  /// The image size frames must have now [px] (0: any): camera_info's once one came.
  void expectedSize(int* width_px, int* height_px) const {
    std::lock_guard<std::mutex> lock(info_mutex_);
    *width_px = info_width_px_ > 0 ? info_width_px_ : width_px_;
    *height_px = info_height_px_ > 0 ? info_height_px_ : height_px_;
  }

  /// Hook: fills `detection` (header set, found false) from the result of a good frame.
  virtual void fillDetection(const Result& result, Detection* detection) const = 0;
  /// Hook: fills `detection` (header set, found false) for a frame rejected as bad input, from
  /// the parameters in effect. Nothing to add by default.
  virtual void fillRejected(const Params& /*params*/, Detection* /*detection*/) const {}

 private:
  // The wrapper's own parameters: the image size frames must have without a camera_info [px]
  // (0: any) and whether a frozen frame is rejected.
  params::FieldList wrapperFields() {
    const params::Bounds size = params::Bounds::within(0, 100000);
    return {params::integer("image_width", width_px_, "px", size, "frames' width (0: any)"),
            params::integer("image_height", height_px_, "px", size, "frames' height (0: any)"),
            params::boolean("reject_frozen_frames", reject_frozen_frames_,
                            "a frame with the last one's pixels under a new stamp is bad input")};
  }

  // The parameters in effect with the fields of `config` (the cfg's parameters, by name) from it;
  // the others (tracking, set at start-up only) as they are. Throws std::logic_error for a cfg
  // parameter that is no field, or of another type: the first call, from start(), fails the load.
  Params paramsFromConfig(const Config& config) {
    Params params;
    {
      std::lock_guard<std::mutex> lock(detector_mutex_);
      params = detector_->params();
    }
    reconfigure_fields::fieldsFromConfig(config, fieldList(params), name_);
    return params;
  }

  void onReconfigure(Config& config, std::uint32_t /*level*/) {
    const Params params = paramsFromConfig(config);
    std::string why;
    if (!params.isValid(&why)) {
      ROS_WARN("%s: reconfigure ignored: %s", name_.c_str(), why.c_str());
      return;
    }
    std::lock_guard<std::mutex> lock(detector_mutex_);
    detector_->setParams(params);
  }

  void countBadImage() {
    ++bad_images_;
    std_msgs::UInt64 count;
    count.data = bad_images_;
    bad_images_pub_.publish(count);
  }

  // A new camera model (another size, another K) is taken as it comes: the detector works at any
  // size; a camera_info without a size is ignored with a warning.
  void onCameraInfo(const sensor_msgs::CameraInfoConstPtr& info) {
    if (info->width == 0 || info->height == 0) {
      ROS_WARN_THROTTLE(5.0, "%s: ignored a camera_info without an image size", name_.c_str());
      return;
    }
    std::lock_guard<std::mutex> lock(info_mutex_);
    if (static_cast<int>(info->width) == info_width_px_ &&
        static_cast<int>(info->height) == info_height_px_ && info->K == info_k_)
      return;
    ROS_INFO("%s: camera model %ux%u, fx %.1f fy %.1f cx %.1f cy %.1f px%s", name_.c_str(),
             info->width, info->height, info->K[0], info->K[4], info->K[2], info->K[5],
             info_width_px_ > 0 ? " (changed)" : "");
    info_width_px_ = static_cast<int>(info->width);
    info_height_px_ = static_cast<int>(info->height);
    info_k_ = info->K;
  }

  void onImage(const sensor_msgs::ImageConstPtr& image) {
    Detection detection;
    detection.header = image->header;
    detection.found = false;
    int width_px = 0, height_px = 0;
    expectedSize(&width_px, &height_px);
    const std::string problem = imageProblem(*image, width_px, height_px);
    if (!problem.empty()) {
      countBadImage();
      ROS_WARN_THROTTLE(1.0, "%s: ignored a bad image: %s (%lu so far)", name_.c_str(),
                        problem.c_str(), static_cast<unsigned long>(bad_images_));
      {
        std::lock_guard<std::mutex> lock(detector_mutex_);
        fillRejected(detector_->params(), &detection);
      }
      // Shared: delivered in this process at once, in order (the simulator's publish() says why).
      detection_pub_.publish(boost::make_shared<Detection>(detection));
      return;
    }
    if (reject_frozen_frames_ &&
        frozen_check_.frozen(image->data.data(), image->data.size(),
                             static_cast<int>(image->height), static_cast<int>(image->width),
                             image->header.stamp.toSec())) {
      ++frozen_frames_;
      std_msgs::UInt64 count;
      count.data = frozen_frames_;
      frozen_frames_pub_.publish(count);
      ROS_WARN_THROTTLE(1.0,
                        "%s: ignored a frozen frame: the previous frame's pixels under a new stamp "
                        "(a stuck camera; %lu so far)",
                        name_.c_str(), static_cast<unsigned long>(frozen_frames_));
      {
        std::lock_guard<std::mutex> lock(detector_mutex_);
        fillRejected(detector_->params(), &detection);
      }
      detection_pub_.publish(boost::make_shared<Detection>(detection));
      return;
    }
    const cv::Mat frame = bgrView(*image, &rgb_buffer_);
    try {
      std::lock_guard<std::mutex> lock(detector_mutex_);
      detector_->detect(frame, &result_);
    } catch (const cv::Exception& error) {
      // Not expected after the checks above; a frame OpenCV cannot handle must not stop the node.
      countBadImage();
      ROS_WARN_THROTTLE(1.0, "%s: detection failed on a frame: %s", name_.c_str(), error.what());
      result_ = {};
    }
    fillDetection(result_, &detection);
    detection_pub_.publish(boost::make_shared<Detection>(detection));

    // Lazy: the annotated copy costs nothing while nobody listens.
    if (debug_pub_.getNumSubscribers() > 0) {
      cv::Mat debug = frame.clone();
      Detector::drawResult(result_, &debug);
      debug_pub_.publish(bgrImageMessage(image->header, debug));
    }
  }

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  std::string name_;
  CallbackGuard guard_{"detector"};
  int width_px_ = 640;
  int height_px_ = 360;
  std::mutex detector_mutex_;  // the image and the reconfigure callbacks may run in two threads
  std::unique_ptr<Detector> detector_;
  Result result_;
  cv::Mat rgb_buffer_;

  image_transport::ImageTransport transport_;
  mutable std::mutex info_mutex_;               // camera_info and images may arrive on two threads
  int info_width_px_ = 0, info_height_px_ = 0;  // the last camera_info's size [px], 0 before one
  boost::array<double, 9> info_k_{};            // and its intrinsic matrix [px]
  image_transport::Publisher debug_pub_;
  ros::Publisher detection_pub_;
  ros::Publisher bad_images_pub_;
  std::uint64_t bad_images_ = 0;
  bool reject_frozen_frames_ = true;
  FrozenFrameCheck frozen_check_;
  ros::Publisher frozen_frames_pub_;
  std::uint64_t frozen_frames_ = 0;

  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<Config>> reconfigure_;
  // The inputs last, so that they are destroyed first: an image callback on another thread must
  // not run while the members it uses are destroyed (a nodelet unloaded, a restart).
  image_transport::Subscriber image_sub_;
  ros::Subscriber info_sub_;
};

}  // namespace vision
}  // namespace deck_landing
