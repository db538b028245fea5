#include "deck_landing/pad/landing_pad.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace pad {

namespace {
using params::fail;
}  // namespace

bool LandingPad::isValid(std::string* why) const {
  if (!params::positiveFinite(plate_size_m))
    return fail(why, "plate_size_m must be finite and positive");
  if (!params::positiveFinite(h_length_m))
    return fail(why, "h_length_m must be finite and positive");
  if (!params::positiveFinite(h_width_m))
    return fail(why, "h_width_m must be finite and positive");
  if (!params::positiveFinite(h_bar_width_m) || 2.0 * h_bar_width_m >= h_width_m)
    return fail(why, "h_bar_width_m must be positive and less than half of h_width_m");
  if (!params::positiveFinite(h_crossbar_height_m) || h_crossbar_height_m >= h_length_m)
    return fail(why, "h_crossbar_height_m must be positive and less than h_length_m");
  if (!std::isfinite(led_offset_m) || led_offset_m < 0.0)
    return fail(why, "led_offset_m must be finite and not negative");
  if (!params::positiveFinite(led_radius_m))
    return fail(why, "led_radius_m must be finite and positive");
  const double led_extent = 0.5 * std::max(h_length_m, h_width_m) + led_offset_m + led_radius_m;
  if (led_extent > 0.5 * plate_size_m)
    return fail(why, "plate_size_m is too small for the LEDs");
  return true;
}

std::vector<Eigen::Vector2d> LandingPad::hOutline() const {
  const double x = 0.5 * h_length_m, y = 0.5 * h_width_m;
  const double inner_y = y - h_bar_width_m, cross_x = 0.5 * h_crossbar_height_m;
  // Counter-clockwise in a drawing with x up and y right: down the left bar's outside, ...
  return {
      {-x, -y}, {x, -y}, {x, -inner_y}, {cross_x, -inner_y}, {cross_x, inner_y},   {x, inner_y},
      {x, y},   {-x, y}, {-x, inner_y}, {-cross_x, inner_y}, {-cross_x, -inner_y}, {-x, -inner_y}};
}

std::array<Eigen::Vector2d, 4> LandingPad::ledCentres() const {
  const double x = 0.5 * h_length_m + led_offset_m, y = 0.5 * h_width_m + led_offset_m;
  return {Eigen::Vector2d(x, y), Eigen::Vector2d(x, -y), Eigen::Vector2d(-x, -y),
          Eigen::Vector2d(-x, y)};
}

Eigen::Vector2d LandingPad::ledRectangleSize() const {
  return Eigen::Vector2d(h_length_m + 2.0 * led_offset_m, h_width_m + 2.0 * led_offset_m);
}

cv::Mat renderHReference(const LandingPad& pad, double pixels_per_metre, int margin_px) {
  const int width = static_cast<int>(std::lround(pad.h_width_m * pixels_per_metre)) + 2 * margin_px;
  const int height =
      static_cast<int>(std::lround(pad.h_length_m * pixels_per_metre)) + 2 * margin_px;
  cv::Mat image(height, width, CV_8UC1, cv::Scalar(255));
  // Image column grows with pad y, image row grows with -x (the H's axis points up).
  std::vector<cv::Point> polygon;
  for (const Eigen::Vector2d& corner : pad.hOutline()) {
    polygon.emplace_back(
        static_cast<int>(std::lround(0.5 * width + corner.y() * pixels_per_metre)),
        static_cast<int>(std::lround(0.5 * height - corner.x() * pixels_per_metre)));
  }
  cv::fillPoly(image, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(0), cv::LINE_8);
  return image;
}

}  // namespace pad
}  // namespace deck_landing
