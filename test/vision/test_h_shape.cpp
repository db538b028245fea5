// The H model's steps (vision/h_shape.h) on exact polygons: the 12 vertices of a drawn contour, the
// convex/reflex sequence and the labelling it gives, the proportions measured in the H's plane
// under perspective, the limits that reject what is not an H, and a pose that does not depend on
// the proportions.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "deck_landing/vision/h_shape.h"

namespace dv = deck_landing::vision;

namespace {
// An H in its own plane, hOutline() order: x along the bars, y across; `length` along x, `width`
// across, bars `bar` wide, crossbar `crossbar` high centred at x = `offset`.
std::vector<cv::Point2d> hPolygon(double length, double width, double bar, double crossbar,
                                  double offset = 0.0) {
  const double x = length / 2, y = width / 2, iy = y - bar;
  const double top = offset + crossbar / 2, bottom = offset - crossbar / 2;
  return {{-x, -y}, {x, -y},  {x, -iy},  {top, -iy},    {top, iy},        {x, iy},
          {x, y},   {-x, y},  {-x, iy},  {bottom, iy},  {bottom, -iy},    {-x, -iy}};
}

// Plane point (x, y) to pixel through `h`: u from y, v from -x (an upright H), then `h`.
cv::Point2f toImage(const cv::Matx33d& h, const cv::Point2d& p) {
  const cv::Vec3d q = h * cv::Vec3d(p.y, -p.x, 1.0);
  return cv::Point2f(static_cast<float>(q[0] / q[2]), static_cast<float>(q[1] / q[2]));
}

std::vector<cv::Point2f> project(const cv::Matx33d& h, const std::vector<cv::Point2d>& plane) {
  std::vector<cv::Point2f> image;
  for (const cv::Point2d& p : plane)
    image.push_back(toImage(h, p));
  return image;
}

// A perspective view: scale 4 px per unit, turned by `turn_rad`, centred at (320, 240), with
// perspective terms `px`, `py` [1/px].
cv::Matx33d view(double turn_rad, double px, double py) {
  const double c = std::cos(turn_rad), s = std::sin(turn_rad);
  const cv::Matx33d similarity(4 * c, -4 * s, 0, 4 * s, 4 * c, 0, 0, 0, 1);
  const cv::Matx33d perspective(1, 0, 0, 0, 1, 0, px, py, 1);
  const cv::Matx33d shift(1, 0, 320, 0, 1, 240, 0, 0, 1);
  return shift * perspective * similarity;
}

// The outline of `polygon` as findContours gives it on a filled drawing.
std::vector<cv::Point> drawnContour(const std::vector<cv::Point2f>& polygon) {
  cv::Mat canvas(480, 640, CV_8UC1, cv::Scalar(0));
  std::vector<cv::Point> points;
  for (const cv::Point2f& p : polygon)
    points.emplace_back(cvRound(p.x * 16), cvRound(p.y * 16));
  cv::fillPoly(canvas, std::vector<std::vector<cv::Point>>{points}, cv::Scalar(255), cv::LINE_8, 4);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(canvas, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  return contours.empty() ? std::vector<cv::Point>() : contours[0];
}

std::vector<cv::Point2f> rotated(std::vector<cv::Point2f> polygon, int by, bool reverse) {
  if (reverse)
    std::reverse(polygon.begin(), polygon.end());
  std::rotate(polygon.begin(), polygon.begin() + by, polygon.end());
  return polygon;
}

// Rectilinear letters and shapes with other corner sequences, in the same plane units.
const std::vector<cv::Point2d> kE = {{-10, -6}, {10, -6}, {10, 6},  {7, 6},  {7, -3},  {1.5, -3},
                                     {1.5, 4},  {-1.5, 4}, {-1.5, -3}, {-7, -3}, {-7, 6},
                                     {-10, 6}};
const std::vector<cv::Point2d> kPlus = {{-10, -2}, {-2, -2}, {-2, -10}, {2, -10}, {2, -2},
                                        {10, -2},  {10, 2},  {2, 2},    {2, 10},  {-2, 10},
                                        {-2, 2},   {-10, 2}};
const std::vector<cv::Point2d> kT = {{-10, -1.5}, {7, -1.5}, {7, -7}, {10, -7},
                                     {10, 7},     {7, 7},    {7, 1.5}, {-10, 1.5}};
}  // namespace

TEST(HShape, LimitsNameTheBadField) {
  EXPECT_TRUE(dv::HShapeLimits{}.isValid());
  dv::HShapeLimits limits;
  limits.max_aspect = NAN;
  std::string why;
  EXPECT_FALSE(limits.isValid(&why));
  EXPECT_NE(why.find("max_aspect"), std::string::npos) << why;
  limits = {};
  limits.min_bar_fraction = 0.5;
  EXPECT_FALSE(limits.isValid(&why));
  EXPECT_NE(why.find("min_bar_fraction"), std::string::npos) << why;
}

TEST(HShape, TwelveVerticesOfADrawnH) {
  for (const double turn : {0.0, 0.4, 1.3}) {
    const auto image = project(view(turn, 3e-4, -2e-4), hPolygon(30, 20, 5, 4));
    const std::vector<cv::Point> contour = drawnContour(image);
    std::vector<int> vertices;
    ASSERT_TRUE(dv::twelveVertices(contour, 0.005, &vertices)) << turn;
    // Each vertex is one of the H's corners, to the drawing's pixel.
    for (const int index : vertices) {
      double nearest = 1e9;
      for (const cv::Point2f& corner : image)
        nearest = std::min(nearest, cv::norm(cv::Point2f(contour[index]) - corner));
      EXPECT_LT(nearest, 3.0) << turn;
    }
  }
  // A rectangle has four.
  std::vector<int> vertices;
  EXPECT_FALSE(dv::twelveVertices(
      drawnContour(project(view(0.3, 0, 0), {{-10, -6}, {10, -6}, {10, 6}, {-10, 6}})), 0.005,
      &vertices));
}

TEST(HShape, LabelsAnHFromAnyStartEitherWay) {
  const auto image = project(view(0.7, 2e-4, 3e-4), hPolygon(30, 20, 5, 4));
  for (int by = 0; by < dv::kHCorners; ++by) {
    for (const bool reverse : {false, true}) {
      const std::vector<cv::Point2f> polygon = rotated(image, by, reverse);
      const int start = dv::labelHCorners(polygon);
      ASSERT_GE(start, 0) << by << " " << reverse;
      const std::vector<cv::Point2f> ordered = dv::inHOrder(polygon, start);
      // Corner 0 to 1 is an outer bar edge: as long as the H.
      EXPECT_NEAR(cv::norm(ordered[1] - ordered[0]), 120.0, 12.0);
      dv::HShape shape;
      ASSERT_TRUE(dv::measureH(ordered, &shape));
      EXPECT_LT(shape.residual, 1e-4);
    }
  }
}

TEST(HShape, OtherSequencesAreNoH) {
  for (const auto& letter : {kE, kPlus, kT}) {
    const auto image = project(view(0.2, 1e-4, 0), letter);
    for (int by = 0; by < static_cast<int>(image.size()); ++by)
      EXPECT_EQ(dv::labelHCorners(rotated(image, by, by % 2 == 1)), -1) << image.size();
  }
}

TEST(HShape, MeasuresProportionsUnderPerspective) {
  // Bars 15-35% of the width, crossbar 10-30% of the height, off the middle, seen obliquely.
  for (const double bar : {0.15, 0.25, 0.35}) {
    for (const double crossbar : {0.1, 0.3}) {
      const auto plane = hPolygon(36, 24, bar * 24, crossbar * 36, 0.1 * 36);
      const auto image = project(view(-0.9, 8e-4, -6e-4), plane);
      const int start = dv::labelHCorners(image);
      ASSERT_GE(start, 0);
      dv::HShape shape;
      ASSERT_TRUE(dv::measureH(dv::inHOrder(image, start), &shape));
      EXPECT_NEAR(shape.bar_fraction[0], bar, 1e-4);
      EXPECT_NEAR(shape.bar_fraction[1], bar, 1e-4);
      EXPECT_NEAR(shape.crossbar_fraction, crossbar, 1e-4);
      EXPECT_NEAR(std::abs(shape.crossbar_offset), 0.1, 1e-4);
      EXPECT_LT(shape.residual, 1e-4);
      EXPECT_TRUE(dv::withinLimits(shape, dv::HShapeLimits{}));
    }
  }
}

TEST(HShape, LimitsRejectWhatIsNoH) {
  const dv::HShapeLimits limits;
  const auto measure = [](const std::vector<cv::Point2d>& plane) {
    const auto image = project(view(0.5, 2e-4, 1e-4), plane);
    dv::HShape shape;
    const int start = dv::labelHCorners(image);
    EXPECT_GE(start, 0);
    if (start >= 0)
      EXPECT_TRUE(dv::measureH(dv::inHOrder(image, start), &shape));
    return shape;
  };
  std::string why;
  // An I-beam (a serif I): an H's corners, but its "bars" are the short serifs.
  EXPECT_FALSE(dv::withinLimits(measure(hPolygon(10, 30, 3, 4)), limits, &why));
  EXPECT_NE(why.find("length over width"), std::string::npos) << why;
  // Two thin rails and a rung: bars of 3% of the width.
  EXPECT_FALSE(dv::withinLimits(measure(hPolygon(30, 20, 0.6, 4)), limits, &why));
  EXPECT_NE(why.find("bar width"), std::string::npos) << why;
  // A crossbar at the top: an A-frame or a Pi.
  EXPECT_FALSE(dv::withinLimits(measure(hPolygon(30, 20, 5, 4, 12)), limits, &why));
  EXPECT_NE(why.find("middle"), std::string::npos) << why;
  // Two bars nearly touching: the crossbar half the height.
  EXPECT_FALSE(dv::withinLimits(measure(hPolygon(30, 20, 5, 16)), limits, &why));
  EXPECT_NE(why.find("crossbar height"), std::string::npos) << why;
  // A common H passes.
  EXPECT_TRUE(dv::withinLimits(measure(hPolygon(30, 20, 5, 4)), limits, &why)) << why;
}

TEST(HShape, PoseIsExactAndFreeOfTheProportions) {
  const cv::Matx33d h = view(0.6, 9e-4, 5e-4);
  const cv::Point2f centre = toImage(h, {0, 0});
  const cv::Point2f tip = toImage(h, {1, 0});  // along the bars from the centre
  const double gamma = std::atan2(tip.x - centre.x, tip.y - centre.y);
  for (const auto& plane : {hPolygon(30, 20, 5, 4), hPolygon(30, 26, 3, 9, -3),
                            hPolygon(36, 20, 7, 3, 4)}) {
    const auto image = project(h, plane);
    const int start = dv::labelHCorners(image);
    ASSERT_GE(start, 0);
    dv::HShape shape;
    ASSERT_TRUE(dv::measureH(dv::inHOrder(image, start), &shape));
    dv::HPose pose;
    ASSERT_TRUE(dv::hPose(shape, &pose));
    EXPECT_NEAR(pose.centre_px.x, centre.x, 1e-3);
    EXPECT_NEAR(pose.centre_px.y, centre.y, 1e-3);
    // Up to the half-turn.
    const double difference = std::remainder(pose.angle_rad - gamma, M_PI);
    EXPECT_NEAR(difference, 0.0, 1e-4);
    EXPECT_GT(pose.angle_rad, -M_PI / 2);
    EXPECT_LE(pose.angle_rad, M_PI / 2);
  }
}

TEST(HShape, IntersectsLines) {
  cv::Point2d crossing;
  ASSERT_TRUE(dv::intersectLines({0, 0}, {2, 2}, {0, 2}, {2, 0}, &crossing));
  EXPECT_NEAR(crossing.x, 1.0, 1e-12);
  EXPECT_NEAR(crossing.y, 1.0, 1e-12);
  EXPECT_FALSE(dv::intersectLines({0, 0}, {1, 0}, {0, 1}, {1, 1}, &crossing));
}

TEST(HShape, TwoNotchesTellAnHFromBlobs) {
  const cv::Matx33d h = view(0.8, 4e-4, -3e-4);
  const auto depth = [&](const std::vector<cv::Point2d>& plane) {
    return dv::secondNotchDepth(drawnContour(project(h, plane)));
  };
  EXPECT_GT(depth(hPolygon(30, 20, 5, 4)), 0.2);
  EXPECT_GT(depth(hPolygon(30, 18, 3, 9, 3)), 0.15);
  // A rectangle, a paving stone, a U: no notch or one.
  EXPECT_LT(depth({{-10, -6}, {10, -6}, {10, 6}, {-10, 6}}), 0.02);
  EXPECT_LT(depth({{-10, -6}, {0, -7}, {10, -6}, {9, 0}, {10, 6}, {-10, 6}}), 0.05);
  EXPECT_LT(depth({{-10, -6}, {10, -6}, {10, -2}, {-6, -2}, {-6, 2}, {10, 2}, {10, 6}, {-10, 6}}),
            0.05);
}
