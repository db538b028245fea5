#include "deck_landing/vision/ros_image.h"

#include <sensor_msgs/image_encodings.h>
#include <boost/make_shared.hpp>
#include <opencv2/imgproc.hpp>

namespace deck_landing {
namespace vision {

std::string imageProblem(const sensor_msgs::Image& image, int width_px, int height_px) {
  namespace enc = sensor_msgs::image_encodings;
  if (image.encoding != enc::BGR8 && image.encoding != enc::RGB8)
    return "encoding '" + image.encoding + "' is not bgr8 or rgb8";
  if (image.width == 0 || image.height == 0)
    return "the image is empty (zero width or height)";
  if ((width_px > 0 && static_cast<int>(image.width) != width_px) ||
      (height_px > 0 && static_cast<int>(image.height) != height_px)) {
    return "size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
           " is not the expected " + std::to_string(width_px) + "x" + std::to_string(height_px);
  }
  if (image.step < 3ull * image.width)
    return "step " + std::to_string(image.step) + " is shorter than a row";
  if (image.data.size() < static_cast<std::size_t>(image.step) * image.height) {
    return "data holds " + std::to_string(image.data.size()) +
           " bytes, less than step x height = " +
           std::to_string(static_cast<std::size_t>(image.step) * image.height);
  }
  return "";
}

cv::Mat bgrView(const sensor_msgs::Image& image, cv::Mat* buffer) {
  // cv::Mat does not write through this view; the const_cast only satisfies its constructor.
  const cv::Mat view(static_cast<int>(image.height), static_cast<int>(image.width), CV_8UC3,
                     const_cast<std::uint8_t*>(image.data.data()), image.step);
  if (image.encoding == sensor_msgs::image_encodings::BGR8)
    return view;
  cv::cvtColor(view, *buffer, cv::COLOR_RGB2BGR);
  return *buffer;
}

sensor_msgs::ImagePtr bgrImageMessage(const std_msgs::Header& header, const cv::Mat& bgr) {
  CV_Assert(bgr.type() == CV_8UC3);
  auto message = boost::make_shared<sensor_msgs::Image>();
  message->header = header;
  message->height = static_cast<std::uint32_t>(bgr.rows);
  message->width = static_cast<std::uint32_t>(bgr.cols);
  message->encoding = sensor_msgs::image_encodings::BGR8;
  message->is_bigendian = 0;
  message->step = static_cast<std::uint32_t>(bgr.cols * 3);
  message->data.resize(static_cast<std::size_t>(message->step) * message->height);
  // Row by row: `bgr` may be a view with a longer step.
  cv::Mat packed(bgr.rows, bgr.cols, CV_8UC3, message->data.data(), message->step);
  bgr.copyTo(packed);
  return message;
}

}  // namespace vision
}  // namespace deck_landing
