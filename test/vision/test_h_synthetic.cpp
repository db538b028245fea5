// The H detector on the project's hard synthetic set (h_scene_generator.h: any common H design,
// surround, light, blur, noise, JPEG, lines across the plate, up to 40 degrees off nadir, 320x240
// to 1280x720), generated here from a seed. Issue 13's bars: >= 98% of the H's found (centre
// within max(8 px, a quarter of the H's height)), centre error median <= 1 px and 95th percentile
// <= 3 px, no detection on the negatives (E F T I U N X A L K, serif I, +, rectangles, markings).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "deck_landing/vision/detector_eval.h"
#include "deck_landing/vision/h_sign_detector.h"
#include "h_scene_generator.h"

namespace dv = deck_landing::vision;
namespace vt = deck_landing::vision_test;

namespace {
const std::string kReference = std::string(DECK_LANDING_DATA_DIR) + "/h_reference.png";
constexpr std::uint64_t kSeed = 20261216;
constexpr int kPositives = 300;
constexpr int kNegatives = 200;
// Issue 13's bars on this set (reached: 294/300 found, centre error median 0.19 px, p95 2.90 px).
constexpr double kGoalFoundRate = 0.98, kGoalMedianPx = 1.0, kGoalP95Px = 3.0;

double angleErrorDeg(double a_rad, double b_rad) {
  return std::abs(std::remainder(a_rad - b_rad, M_PI)) * 180.0 / M_PI;
}
}  // namespace

TEST(HSignDetectorSynthetic, FindsAnyCommonH) {
  dv::HSignDetector detector(kReference);
  cv::Mat image;
  dv::HSignResult result;
  std::vector<double> centre_errors, angle_errors;
  int hits = 0;
  std::string misses;
  for (int i = 0; i < kPositives; ++i) {
    const vt::HSceneTruth truth = vt::generateHScene(kSeed, i, false, &image);
    const bool found = detector.detectFullFrame(image, &result);  // unrelated scenes
    const double error =
        found ? std::hypot(result.u_px - truth.centre_px.x, result.v_px - truth.centre_px.y) : 0;
    if (found && error <= std::max(8.0, 0.25 * truth.height_px)) {
      ++hits;
      centre_errors.push_back(error);
      angle_errors.push_back(angleErrorDeg(result.angle_rad, truth.angle_rad));
      continue;
    }
    misses += "\n  " + std::to_string(i) + (found ? " (found " + std::to_string(error) + " px off)"
                                                  : std::string(" (not found)")) +
              ": " + truth.description;
    cv::imwrite(testing::TempDir() + "h_synthetic_miss_" + std::to_string(i) + ".png", image);
  }
  const double rate = static_cast<double>(hits) / kPositives;
  const double median = dv::percentile(centre_errors, 0.5);
  const double p95 = dv::percentile(centre_errors, 0.95);
  std::printf(
      "synthetic H: found %d/%d = %.3f; centre error median %.3f px, p95 %.3f px; angle error "
      "median %.2f deg, p95 %.2f deg%s\n",
      hits, kPositives, rate, median, p95, dv::percentile(angle_errors, 0.5),
      dv::percentile(angle_errors, 0.95), misses.c_str());
  EXPECT_GE(rate, kGoalFoundRate);
  EXPECT_LE(median, kGoalMedianPx);
  EXPECT_LE(p95, kGoalP95Px);
}

TEST(HSignDetectorSynthetic, NothingInTheNegatives) {
  dv::HSignDetector detector(kReference);
  cv::Mat image;
  dv::HSignResult result;
  int detections = 0;
  std::string found;
  for (int i = 0; i < kNegatives; ++i) {
    const vt::HSceneTruth truth = vt::generateHScene(kSeed, i, true, &image);
    if (!detector.detectFullFrame(image, &result))
      continue;
    ++detections;
    found += "\n  " + std::to_string(i) + ": " + truth.description;
    cv::imwrite(testing::TempDir() + "h_synthetic_false_" + std::to_string(i) + ".png", image);
  }
  std::printf("synthetic negatives: %d detections in %d%s\n", detections, kNegatives,
              found.c_str());
  EXPECT_EQ(detections, 0) << found;
}

// The generator itself: deterministic for a seed, and its truth on the drawn H.
TEST(HSceneGenerator, IsDeterministic) {
  cv::Mat a, b;
  const vt::HSceneTruth ta = vt::generateHScene(kSeed, 7, false, &a);
  const vt::HSceneTruth tb = vt::generateHScene(kSeed, 7, false, &b);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_EQ(ta.description, tb.description);
  EXPECT_TRUE(ta.has_h);
  EXPECT_GT(ta.centre_px.x, 0.0);
  EXPECT_LT(ta.centre_px.x, a.cols);
}
