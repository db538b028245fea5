// Checks and zero-copy wrapping of incoming camera images, shared by the detector wrappers.
#pragma once

#include <string>

#include <sensor_msgs/Image.h>
#include <opencv2/core.hpp>

namespace deck_landing {
namespace vision {

/// Why `image` cannot be used as a bgr8 or rgb8 frame of `width_px` x `height_px` (0 accepts any
/// size), or an empty string when it can: wrong encoding, empty or zero size, unexpected size, a
/// step shorter than a row, data shorter than step x height.
std::string imageProblem(const sensor_msgs::Image& image, int width_px, int height_px);

/// A CV_8UC3 BGR view of a frame that passed imageProblem(): the message's own data for bgr8 (no
/// copy; valid while `image` lives), or `buffer` converted from rgb8.
cv::Mat bgrView(const sensor_msgs::Image& image, cv::Mat* buffer);

/// A bgr8 image message of the CV_8UC3 image `bgr` (its pixels copied), with `header`. Written
/// here rather than taken from cv_bridge, which would load imgcodecs (and GDAL with it) into the
/// detectors' process for this one conversion (docs/building-and-testing.md, "Memory").
sensor_msgs::ImagePtr bgrImageMessage(const std_msgs::Header& header, const cv::Mat& bgr);

}  // namespace vision
}  // namespace deck_landing
