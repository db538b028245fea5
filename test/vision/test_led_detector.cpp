// The red-LED detector on front-camera frames drawn with known ground truth
// (test/vision/pad_renderer.h): the accuracy bars of issue 4, distractor lights, partial views.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bad_input.h"
#include "deck_landing/vision/led_detector.h"
#include "pad_renderer.h"
#include "scenes.h"

using deck_landing::vision::LedDetector;
using deck_landing::vision::LedDetectorParams;
using deck_landing::vision::LedMode;
using deck_landing::vision::LedResult;
namespace vt = deck_landing::vision_test;

namespace {
double median(std::vector<double> values) {
  if (values.empty())
    return 1e9;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

LedDetector detectorIn(LedMode mode) {
  LedDetectorParams params;
  params.mode = mode;
  return LedDetector(params);
}

// The platform's true pixel: the image of the pad centre.
double errorPx(const LedResult& result, const vt::GroundTruth& truth) {
  return std::hypot(result.u_px - truth.h_centre_px.x(), result.v_px - truth.h_centre_px.y());
}

// Draws a front-camera frame 1-5 m from the pad with the LEDs in view.
vt::GroundTruth frontFrame(const vt::PadRenderer& renderer, std::mt19937_64& rng, int index,
                           int extra_lights, cv::Mat* image) {
  std::uniform_real_distribution<double> range(1.0, 5.0);
  while (true) {
    vt::Scene scene = vt::randomFrontScene(rng, index, range(rng));
    if (!renderer.project(scene).leds_in_view)
      continue;
    if (extra_lights > 0)
      vt::addRedLights(&scene, extra_lights, rng);
    return renderer.render(scene, image);
  }
}

struct Rates {
  int frames = 0, found = 0, matched = 0, right = 0;
  std::vector<double> errors_px;
};
Rates run(LedMode mode, int frames, int extra_lights, std::uint64_t seed) {
  vt::PadRenderer renderer;
  LedDetector detector = detectorIn(mode);
  std::mt19937_64 rng(seed);
  cv::Mat image;
  LedResult result;
  Rates rates;
  for (int i = 0; i < frames; ++i) {
    const vt::GroundTruth truth = frontFrame(renderer, rng, i, extra_lights, &image);
    ++rates.frames;
    if (!detector.detect(image, &result))
      continue;
    ++rates.found;
    rates.matched += result.pattern_matched ? 1 : 0;
    const double error = errorPx(result, truth);
    rates.errors_px.push_back(error);
    rates.right += error <= 3.0 ? 1 : 0;
  }
  return rates;
}
}  // namespace

TEST(LedDetector, ParamsNameTheBadField) {
  using P = LedDetectorParams;
  const std::vector<vt::BadParams<P>> bad = {
      vt::badParams("red_min", &P::red_min, 300),
      vt::badParams("green_max", &P::green_max, 0),
      vt::badParams("blue_max", &P::blue_max, 256),
      vt::badParams("min_blob_area_px", &P::min_blob_area_px, -1.0),
      vt::badParams("max_blob_area_px", &P::max_blob_area_px, 0.5),
      vt::badParams("max_blobs", &P::max_blobs, 3),
      // C(13, 4) = 715 groups a frame is too slow
      vt::badParams("max_blobs", &P::max_blobs, 13),
      vt::badParams("max_reprojection_error_px", &P::max_reprojection_error_px, std::nan("")),
      vt::badParams("max_range_m", &P::max_range_m, 0.1),
      vt::badParams("mode", &P::mode, static_cast<LedMode>(5)),
  };
  LedDetector detector;
  vt::expectRejectedByName(detector, bad);
}

TEST(LedDetector, RejectsEmptyAndWrongTypes) {
  LedDetector detector;
  vt::expectRejectsImageTypes(detector, {CV_8UC1, CV_8UC4, CV_16UC3});
}

TEST(LedDetector, NothingWithoutRedLights) {
  vt::PadRenderer renderer;
  std::mt19937_64 rng(3);
  cv::Mat image;
  LedResult result;
  for (LedMode mode : {LedMode::kPattern, LedMode::kPaper}) {
    LedDetector detector = detectorIn(mode);
    for (int i = 0; i < 30; ++i) {
      vt::Scene scene = vt::randomFrontScene(rng, i, 3.0);
      scene.draw_pad = false;
      renderer.render(scene, &image);
      EXPECT_FALSE(detector.detect(image, &result));
      EXPECT_TRUE(result.blobs.empty());
    }
  }
}

// Issue 4: from 1-5 m with the front camera, centroid error <= 2 px median.
TEST(LedDetector, AccuracyFrom1To5Metres) {
  const Rates pattern = run(LedMode::kPattern, 250, 0, 21);
  const Rates paper = run(LedMode::kPaper, 250, 0, 21);
  std::printf(
      "LED 1-5 m, pattern mode: found %d/%d, matched %d, centroid error median %.3f px, "
      "max %.3f px\n",
      pattern.found, pattern.frames, pattern.matched, median(pattern.errors_px),
      *std::max_element(pattern.errors_px.begin(), pattern.errors_px.end()));
  std::printf("LED 1-5 m, paper mode:   found %d/%d, centroid error median %.3f px\n", paper.found,
              paper.frames, median(paper.errors_px));
  EXPECT_GE(pattern.matched, 248);
  EXPECT_LE(median(pattern.errors_px), 2.0);
  EXPECT_GE(paper.found, 248);
  EXPECT_LE(median(paper.errors_px), 2.0);
}

// Issue 4: with two extra red lights in view, pattern mode keeps the right centroid (within 3 px)
// in >= 99% of frames while paper mode does not.
TEST(LedDetector, TwoExtraRedLights) {
  const Rates pattern = run(LedMode::kPattern, 250, 2, 22);
  const Rates paper = run(LedMode::kPaper, 250, 2, 22);
  const double pattern_rate = static_cast<double>(pattern.right) / pattern.frames;
  const double paper_rate = static_cast<double>(paper.right) / paper.frames;
  std::printf(
      "LED with two extra red lights: right centroid (<= 3 px) pattern mode %.4f, "
      "paper mode %.4f\n",
      pattern_rate, paper_rate);
  EXPECT_GE(pattern_rate, 0.99);
  EXPECT_LT(paper_rate, 0.5);
}

TEST(LedDetector, PartialViewFallsBack) {
  vt::PadRenderer renderer;
  LedDetector detector;
  std::mt19937_64 rng(4);
  cv::Mat image;
  LedResult result;
  int three_right = 0;
  for (int i = 0; i < 50; ++i) {
    vt::Scene scene;
    do {
      scene = vt::randomFrontScene(rng, i, 2.5);
    } while (!renderer.project(scene).leds_in_view);
    // Three LEDs: the farthest pair is the diagonal, whose midpoint is the centre.
    scene.leds_lit = {{true, true, true, true}};
    scene.leds_lit[i % 4] = false;
    const vt::GroundTruth truth = renderer.render(scene, &image);
    ASSERT_TRUE(detector.detect(image, &result));
    EXPECT_FALSE(result.pattern_matched);
    EXPECT_EQ(result.blobs.size(), 3u);
    three_right += errorPx(result, truth) <= 3.0 ? 1 : 0;
    // One LED: still an estimate, not a match.
    scene.leds_lit = {{false, false, false, false}};
    scene.leds_lit[i % 4] = true;
    renderer.render(scene, &image);
    ASSERT_TRUE(detector.detect(image, &result));
    EXPECT_FALSE(result.pattern_matched);
    EXPECT_EQ(result.blobs.size(), 1u);
  }
  EXPECT_GE(three_right, 48);
}

TEST(LedDetector, MatchedBlobsComeInPadOrder) {
  vt::PadRenderer renderer;
  vt::Scene scene;
  scene.camera = vt::Camera::kFront;
  scene.pad_centre_in_local_m = Eigen::Vector3d(0.8, 0.0, 1.5);
  scene.pad_yaw_rad = 0.4;
  cv::Mat image;
  const vt::GroundTruth truth = renderer.render(scene, &image);
  ASSERT_TRUE(truth.leds_in_view);
  LedDetector detector;
  LedResult result;
  ASSERT_TRUE(detector.detect(image, &result));
  ASSERT_TRUE(result.pattern_matched);
  ASSERT_EQ(result.blobs.size(), 4u);
  EXPECT_NEAR(result.range_m, std::hypot(0.8, 1.5), 0.15);  // |(0.8, 0, 1.5)|
  // The rectangle's two-fold symmetry leaves the order up to a half turn.
  double direct = 0.0, turned = 0.0;
  for (int j = 0; j < 4; ++j) {
    const cv::Point2d seen(result.blobs[j].u_px, result.blobs[j].v_px);
    direct += cv::norm(seen - cv::Point2d(truth.leds_px[j].x(), truth.leds_px[j].y()));
    turned += cv::norm(seen -
                       cv::Point2d(truth.leds_px[(j + 2) % 4].x(), truth.leds_px[(j + 2) % 4].y()));
  }
  EXPECT_LT(std::min(direct, turned), 4.0);
}

TEST(LedDetector, ReusesItsBuffers) {
  vt::PadRenderer renderer;
  std::mt19937_64 rng(6);
  cv::Mat image;
  LedDetector detector;
  LedResult result;
  frontFrame(renderer, rng, 0, 0, &image);
  detector.detect(image, &result);
  const uchar* mask = detector.redMask().data;
  for (int i = 1; i < 6; ++i) {
    frontFrame(renderer, rng, i, 2, &image);
    detector.detect(image, &result);
    EXPECT_EQ(detector.redMask().data, mask);
  }
}

// The red mask is the paper's rule pixel for pixel (R > red_min, G < green_max, B < blue_max),
// whatever the thresholds and the width (the SIMD loop's tail included), in paper mode (the
// whole-image mask) as in the tracked search's region.
TEST(LedDetector, RedMaskIsThePapersRuleForEveryPixel) {
  std::mt19937 rng(7);
  for (const cv::Size size : {cv::Size(640, 360), cv::Size(643, 359), cv::Size(17, 5)}) {
    cv::Mat image(size, CV_8UC3);
    cv::randu(image, 0, 256);
    for (const int red_min : {0, 150, 254}) {
      for (const int other_max : {1, 80, 255}) {
        LedDetectorParams params;
        params.mode = LedMode::kPaper;
        params.red_min = red_min;
        params.green_max = other_max;
        params.blue_max = 256 - other_max;
        LedDetector detector(params);
        LedResult result;
        detector.detect(image, &result);
        cv::Mat expected;
        cv::inRange(image, cv::Scalar(0, 0, red_min + 1),
                    cv::Scalar(params.blue_max - 1, params.green_max - 1, 255), expected);
        ASSERT_EQ(detector.redMask().size(), size);
        EXPECT_EQ(cv::countNonZero(detector.redMask() != expected), 0)
            << size << " red_min " << red_min << " green_max " << other_max;
      }
    }
  }
}
