// The pad description and the shipped reference image agree.
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "deck_landing/pad/landing_pad.h"

namespace dp = deck_landing::pad;

TEST(LandingPad, DefaultIsValidAndSymmetric) {
  const dp::LandingPad pad;
  EXPECT_TRUE(pad.isValid());
  const auto outline = pad.hOutline();
  ASSERT_EQ(outline.size(), 12u);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const auto& p : outline)
    sum += p;
  EXPECT_LT(sum.norm(), 1e-12);  // symmetric about the H centre
  // Shoelace area: two bars plus the crossbar, positive for counter-clockwise (x up, y right is
  // a left-handed drawing, so the signed area in (x, y) is negative).
  double twice_area = 0.0;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const auto& a = outline[i];
    const auto& b = outline[(i + 1) % outline.size()];
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  const double expected = 2 * pad.h_bar_width_m * pad.h_length_m +
                          (pad.h_width_m - 2 * pad.h_bar_width_m) * pad.h_crossbar_height_m;
  EXPECT_NEAR(std::fabs(twice_area) / 2, expected, 1e-12);
  for (const auto& led : pad.ledCentres()) {
    EXPECT_NEAR(std::fabs(led.x()), pad.h_length_m / 2 + pad.led_offset_m, 1e-12);
    EXPECT_NEAR(std::fabs(led.y()), pad.h_width_m / 2 + pad.led_offset_m, 1e-12);
  }
}

TEST(LandingPad, ValidationNamesTheField) {
  dp::LandingPad pad;
  std::string why;
  pad.h_bar_width_m = 0.05;
  EXPECT_FALSE(pad.isValid(&why));
  EXPECT_NE(why.find("h_bar_width_m"), std::string::npos);
  pad = dp::LandingPad();
  pad.plate_size_m = 0.1;
  EXPECT_FALSE(pad.isValid(&why));
  EXPECT_NE(why.find("plate_size_m"), std::string::npos);
  pad = dp::LandingPad();
  pad.led_radius_m = NAN;
  EXPECT_FALSE(pad.isValid(&why));
}

TEST(LandingPad, RenderedReferenceHasTheHsArea) {
  const dp::LandingPad pad;
  const double ppm = 2000.0;
  const cv::Mat image = dp::renderHReference(pad, ppm, 20);
  const double black = image.total() - cv::countNonZero(image);
  const double expected = (2 * pad.h_bar_width_m * pad.h_length_m +
                           (pad.h_width_m - 2 * pad.h_bar_width_m) * pad.h_crossbar_height_m) *
                          ppm * ppm;
  EXPECT_NEAR(black / expected, 1.0, 0.03);
  EXPECT_GT(image.rows, image.cols);  // the H's axis is vertical in the image
}

TEST(LandingPad, ShippedReferenceImageIsTheDescribedH) {
  const std::string path = std::string(DECK_LANDING_DATA_DIR) + "/h_reference.png";
  const cv::Mat shipped = cv::imread(path, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(shipped.empty()) << "cannot read " << path;
  const cv::Mat rendered = dp::renderHReference(dp::LandingPad(), 2000.0, 20);
  ASSERT_EQ(shipped.size(), rendered.size()) << "regenerate it with make_h_reference";
  EXPECT_EQ(cv::norm(shipped, rendered, cv::NORM_L1), 0.0) << "regenerate it with make_h_reference";
}
