// The H-sign detector on frames drawn with known ground truth (test/vision/pad_renderer.h): the
// accuracy bars of issue 4 and the rejection of H-like clutter.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bad_input.h"
#include "deck_landing/vision/h_sign_detector.h"
#include "pad_renderer.h"
#include "scenes.h"

using deck_landing::vision::HSignDetector;
using deck_landing::vision::HSignDetectorParams;
using deck_landing::vision::HSignResult;
using deck_landing::vision::ThresholdMode;
namespace vt = deck_landing::vision_test;

namespace {
const std::string kReference = std::string(DECK_LANDING_DATA_DIR) + "/h_reference.png";

double median(std::vector<double> values) {
  if (values.empty())
    return 0.0;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

double angleErrorDeg(double a_rad, double b_rad) {
  return std::abs(deck_landing::geometry::wrapHalfTurn(a_rad - b_rad)) * 180.0 / M_PI;
}

// Runs `count` random bottom-camera frames with the H in view through `detector`.
struct AccuracyStats {
  int frames = 0, found = 0;
  std::vector<double> centre_errors_px, angle_errors_deg;
};
AccuracyStats runAccuracy(HSignDetector* detector, int count, std::uint64_t seed,
                          std::vector<int> lighting = {0, 1, 2}) {
  vt::PadRenderer renderer;
  std::mt19937_64 rng(seed);
  AccuracyStats stats;
  cv::Mat image;
  HSignResult result;
  int index = 0;
  while (stats.frames < count) {
    vt::Scene scene = vt::randomBottomScene(rng, lighting[index++ % lighting.size()]);
    if (!renderer.project(scene).h_in_view)
      continue;
    const vt::GroundTruth truth = renderer.render(scene, &image);
    ++stats.frames;
    if (!detector->detect(image, &result))
      continue;
    ++stats.found;
    stats.centre_errors_px.push_back(
        std::hypot(result.u_px - truth.h_centre_px.x(), result.v_px - truth.h_centre_px.y()));
    stats.angle_errors_deg.push_back(angleErrorDeg(result.angle_rad, truth.h_angle_rad));
  }
  return stats;
}
}  // namespace

TEST(HSignDetector, ReadsTheShippedReference) {
  const HSignDetector detector(kReference);
  // The shipped H has twelve corners; CHAIN_APPROX_SIMPLE keeps those and a few steps.
  EXPECT_GE(detector.referenceContour().size(), 12u);
}

TEST(HSignDetector, MissingReferenceThrowsNamingThePath) {
  const std::string path = "/nonexistent/dir/h_reference.png";
  try {
    HSignDetector detector(path);
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
}

TEST(HSignDetector, UnreadableReferenceThrowsNamingThePath) {
  const std::string path = testing::TempDir() + "not_an_image.png";
  std::FILE* file = std::fopen(path.c_str(), "w");
  ASSERT_NE(file, nullptr);
  std::fputs("this is not a PNG", file);
  std::fclose(file);
  try {
    HSignDetector detector(path);
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
  // A readable image without an H is refused too, also naming the path.
  const std::string blank = testing::TempDir() + "blank.png";
  ASSERT_TRUE(cv::imwrite(blank, cv::Mat(100, 100, CV_8UC1, cv::Scalar(255))));
  EXPECT_THROW(HSignDetector{blank}, std::runtime_error);
}

TEST(HSignDetector, ReferenceFromMemoryEqualsTheFile) {
  const cv::Mat reference = cv::imread(kReference, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(reference.empty());
  const HSignDetector from_mat(reference);
  const HSignDetector from_file(kReference);
  EXPECT_EQ(from_mat.referenceContour(), from_file.referenceContour());
}

TEST(HSignDetector, ReadGreyPngReadsWhatImreadReads) {
  // libpng's reading (no imgcodecs in the nodelets) against OpenCV's, on the shipped file and on
  // a colour PNG, whose grey is cv::cvtColor's luminance.
  std::string why;
  const cv::Mat shipped = deck_landing::vision::readGreyPng(kReference, &why);
  ASSERT_FALSE(shipped.empty()) << why;
  EXPECT_EQ(cv::norm(shipped, cv::imread(kReference, cv::IMREAD_GRAYSCALE), cv::NORM_INF), 0.0);
  cv::Mat colour(60, 80, CV_8UC3);
  cv::randu(colour, cv::Scalar::all(0), cv::Scalar::all(256));
  const std::string path = testing::TempDir() + "colour.png";
  ASSERT_TRUE(cv::imwrite(path, colour));
  const cv::Mat grey = deck_landing::vision::readGreyPng(path, &why);
  ASSERT_EQ(grey.size(), colour.size()) << why;
  cv::Mat expected;
  cv::cvtColor(cv::imread(path, cv::IMREAD_COLOR), expected, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::norm(grey, expected, cv::NORM_INF), 0.0);
  EXPECT_TRUE(deck_landing::vision::readGreyPng("/nonexistent/h.png", &why).empty());
  EXPECT_FALSE(why.empty());
  // A valid header of 100000 x 100000 px (and 16 bytes of pixels): refused before anything is
  // allocated.
  const unsigned char huge[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
      0x44, 0x52, 0x00, 0x01, 0x86, 0xa0, 0x00, 0x01, 0x86, 0xa0, 0x08, 0x00, 0x00, 0x00,
      0x00, 0x8d, 0x39, 0x54, 0x14, 0x00, 0x00, 0x00, 0x0b, 0x49, 0x44, 0x41, 0x54, 0x78,
      0x9c, 0x63, 0x60, 0x40, 0x05, 0x00, 0x00, 0x10, 0x00, 0x01, 0x39, 0xbd, 0x8f, 0x65,
      0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  const std::string huge_path = testing::TempDir() + "huge.png";
  std::FILE* file = std::fopen(huge_path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  std::fwrite(huge, 1, sizeof(huge), file);
  std::fclose(file);
  EXPECT_TRUE(deck_landing::vision::readGreyPng(huge_path, &why).empty());
  EXPECT_NE(why.find("larger than"), std::string::npos) << why;
}

TEST(HSignDetector, ParamsNameTheBadField) {
  using P = HSignDetectorParams;
  const std::vector<vt::BadParams<P>> bad = {
      vt::badParams("fixed_threshold", &P::fixed_threshold, 0),
      vt::badParams("adaptive_block_px", &P::adaptive_block_px, 4),
      vt::badParams("morph_kernel_px", &P::morph_kernel_px, 2),
      vt::badParams("min_contour_area_px", &P::min_contour_area_px, std::nan("")),
      vt::badParams("max_contour_area_fraction", &P::max_contour_area_fraction, 0.0),
      vt::badParams("threshold_mode", &P::threshold_mode, static_cast<ThresholdMode>(7)),
  };
  HSignDetector detector(kReference);
  vt::expectRejectedByName(detector, bad);
}

TEST(HSignDetector, RejectsEmptyAndWrongTypes) {
  HSignDetector detector(kReference);
  vt::expectRejectsImageTypes(detector, {CV_16UC1, CV_8UC4});
}

TEST(HSignDetector, LevelPadStraightBelow) {
  vt::PadRenderer renderer;
  vt::Scene scene;
  scene.pad_centre_in_local_m = Eigen::Vector3d(0.0, 0.0, 1.0);
  scene.pad_yaw_rad = 0.3;
  cv::Mat image;
  const vt::GroundTruth truth = renderer.render(scene, &image);
  HSignDetector detector(kReference);
  HSignResult result;
  ASSERT_TRUE(detector.detect(image, &result));
  EXPECT_NEAR(result.u_px, truth.h_centre_px.x(), 0.5);
  EXPECT_NEAR(result.v_px, truth.h_centre_px.y(), 0.5);
  EXPECT_LT(angleErrorDeg(result.angle_rad, truth.h_angle_rad), 0.5);
  EXPECT_LT(result.match_score, 0.5);  // the reference is this pad's H
  // At 1 m the H is 0.12 m / 0.00146 = 82 px long and 55 px wide.
  EXPECT_NEAR(result.rect_length_px, 0.12 / 0.00146, 3.0);
  EXPECT_NEAR(result.rect_width_px, 0.08 / 0.00146, 3.0);
  EXPECT_EQ(result.corners.size(), 12u);
  // Gray input gives the same answer.
  cv::Mat gray;
  cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  HSignResult from_gray;
  ASSERT_TRUE(detector.detect(gray, &from_gray));
  EXPECT_NEAR(from_gray.u_px, result.u_px, 1e-6);
}

TEST(HSignDetector, ReusesItsBuffers) {
  vt::PadRenderer renderer;
  std::mt19937_64 rng(5);
  cv::Mat image;
  HSignDetector detector(kReference);
  HSignResult result;
  renderer.render(vt::randomBottomScene(rng, 1), &image);
  detector.detect(image, &result);
  const uchar* binary = detector.binaryImage().data;
  for (int i = 0; i < 5; ++i) {
    renderer.render(vt::randomBottomScene(rng, i), &image);
    detector.detect(image, &result);
    EXPECT_EQ(detector.binaryImage().data, binary);
  }
}

// Issue 4: found in >= 99% of frames with the whole H in view; centre error median <= 1 px and max
// <= 3 px; angle error (mod 180 degrees) <= 1 degree.
TEST(HSignDetector, AccuracyOnRandomFrames) {
  HSignDetector detector(kReference);
  const AccuracyStats stats = runAccuracy(&detector, 400, 42);
  const double rate = static_cast<double>(stats.found) / stats.frames;
  const double centre_max =
      *std::max_element(stats.centre_errors_px.begin(), stats.centre_errors_px.end());
  const double angle_max =
      *std::max_element(stats.angle_errors_deg.begin(), stats.angle_errors_deg.end());
  std::printf(
      "H accuracy (otsu): found %d/%d = %.4f; centre error median %.3f px, max %.3f px; "
      "angle error median %.3f deg, max %.3f deg\n",
      stats.found, stats.frames, rate, median(stats.centre_errors_px), centre_max,
      median(stats.angle_errors_deg), angle_max);
  EXPECT_GE(rate, 0.99);
  EXPECT_LE(median(stats.centre_errors_px), 1.0);
  EXPECT_LE(centre_max, 3.0);
  EXPECT_LE(angle_max, 1.0);
}

// The paper's fixed threshold works at nominal lighting; adaptive works everywhere its block fits.
TEST(HSignDetector, OtherThresholdModes) {
  HSignDetectorParams fixed;
  fixed.threshold_mode = ThresholdMode::kFixed;
  fixed.fixed_threshold = 100;
  HSignDetector fixed_detector(kReference, fixed);
  const AccuracyStats fixed_stats = runAccuracy(&fixed_detector, 100, 7, {1});
  EXPECT_GE(fixed_stats.found, 97);
  HSignDetectorParams adaptive;
  adaptive.threshold_mode = ThresholdMode::kAdaptive;
  HSignDetector adaptive_detector(kReference, adaptive);
  const AccuracyStats adaptive_stats = runAccuracy(&adaptive_detector, 100, 8);
  EXPECT_GE(adaptive_stats.found, 95);
  std::printf("fixed threshold (nominal light): %d/100; adaptive: %d/100\n", fixed_stats.found,
              adaptive_stats.found);
}

namespace {
// Counts detections in `count` frames that `make` draws.
int detectionsIn(int count, std::uint64_t seed,
                 const std::function<bool(std::mt19937_64&, cv::Mat*)>& make) {
  HSignDetector detector(kReference);
  std::mt19937_64 rng(seed);
  cv::Mat image;
  HSignResult result;
  int detections = 0, drawn = 0;
  while (drawn < count) {
    if (!make(rng, &image))
      continue;
    ++drawn;
    if (detector.detect(image, &result)) {
      ++detections;
      cv::imwrite(testing::TempDir() + "false_h_" + std::to_string(detections) + ".png", image);
    }
  }
  return detections;
}

// A scene without the pad with something drawn on a white board.
vt::Scene clutterScene(std::mt19937_64& rng, int index) {
  vt::Scene scene = vt::randomBottomScene(rng, index);
  scene.draw_pad = false;
  return scene;
}

void whiteBoard(cv::Mat* image, cv::RNG& rng, cv::Rect* board) {
  *board = cv::Rect(rng.uniform(0, 200), rng.uniform(0, 100), rng.uniform(300, 440),
                    rng.uniform(200, 260));
  *board &= cv::Rect(0, 0, image->cols, image->rows);
  (*image)(*board).setTo(cv::Scalar(230, 230, 230));
}
}  // namespace

TEST(HSignDetector, NothingInBackgroundOnly) {
  vt::PadRenderer renderer;
  int index = 0;
  EXPECT_EQ(detectionsIn(100, 11,
                         [&](std::mt19937_64& rng, cv::Mat* image) {
                           vt::Scene scene = clutterScene(rng, index++);
                           // Red lights too: they are mid-gray blobs to the H detector.
                           if (index % 2 == 0)
                             vt::addRedLights(&scene, 3, rng);
                           renderer.render(scene, image);
                           return true;
                         }),
            0);
}

TEST(HSignDetector, NothingInLetters) {
  vt::PadRenderer renderer;
  const std::string letters = "ABCDEFGIJKLMNOPQRSTUVWXYZ";  // every letter but H
  int index = 0;
  EXPECT_EQ(
      detectionsIn(150, 12,
                   [&](std::mt19937_64& rng, cv::Mat* image) {
                     vt::Scene scene = clutterScene(rng, index++);
                     const std::uint64_t seed = rng();
                     scene.extras = [&, seed](cv::Mat* frame, const cv::Matx33d&) {
                       cv::RNG draw(seed);
                       cv::Rect board;
                       whiteBoard(frame, draw, &board);
                       cv::Mat glyphs(board.size(), CV_8UC3, cv::Scalar(230, 230, 230));
                       std::string text;
                       for (int k = draw.uniform(1, 4); k > 0; --k)
                         text += letters[draw.uniform(0, static_cast<int>(letters.size()))];
                       const int font =
                           draw.uniform(0, 2) ? cv::FONT_HERSHEY_DUPLEX : cv::FONT_HERSHEY_SIMPLEX;
                       const double scale = draw.uniform(1.5, 3.5);
                       cv::putText(glyphs, text, cv::Point(20, board.height * 3 / 4), font, scale,
                                   cv::Scalar(25, 25, 25), draw.uniform(6, 16), cv::LINE_AA);
                       const cv::Mat turn = cv::getRotationMatrix2D(
                           cv::Point2f(board.width / 2.0f, board.height / 2.0f),
                           draw.uniform(0.0, 360.0), 1.0);
                       cv::warpAffine(glyphs, (*frame)(board), turn, board.size(), cv::INTER_LINEAR,
                                      cv::BORDER_CONSTANT, cv::Scalar(230, 230, 230));
                     };
                     renderer.render(scene, image);
                     return true;
                   }),
      0);
}

TEST(HSignDetector, NothingInRectanglesAndBars) {
  vt::PadRenderer renderer;
  int index = 0;
  EXPECT_EQ(
      detectionsIn(
          150, 13,
          [&](std::mt19937_64& rng, cv::Mat* image) {
            vt::Scene scene = clutterScene(rng, index++);
            const std::uint64_t seed = rng();
            scene.extras = [seed](cv::Mat* frame, const cv::Matx33d&) {
              cv::RNG draw(seed);
              cv::Rect board;
              whiteBoard(frame, draw, &board);
              const cv::Point2f centre(board.x + board.width / 2.0f, board.y + board.height / 2.0f);
              const float angle = static_cast<float>(draw.uniform(0.0, 180.0));
              const float length = static_cast<float>(draw.uniform(40.0, 180.0));
              const float width = length * static_cast<float>(draw.uniform(0.3, 1.0));
              auto bar = [&](cv::Point2f at, cv::Size2f size) {
                cv::Point2f p[4];
                cv::RotatedRect(at, size, angle).points(p);
                vt::fillPixelPolygon(frame, std::vector<cv::Point2d>(p, p + 4),
                                     cv::Scalar(25, 25, 25));
              };
              const cv::Point2f across(std::cos(angle * static_cast<float>(CV_PI) / 180.0f),
                                       std::sin(angle * static_cast<float>(CV_PI) / 180.0f));
              switch (draw.uniform(0, 3)) {
                case 0:  // a solid rectangle, the H's aspect or another
                  bar(centre, cv::Size2f(width, length));
                  break;
                case 1:  // two bars without the crossbar: || is not an H
                  bar(centre - 0.4f * width * across, cv::Size2f(0.2f * width, length));
                  bar(centre + 0.4f * width * across, cv::Size2f(0.2f * width, length));
                  break;
                default:  // a T: a bar and half a crossbar
                  bar(centre, cv::Size2f(0.25f * width, length));
                  bar(centre + 0.3f * width * across, cv::Size2f(0.6f * width, 0.2f * length));
                  break;
              }
            };
            renderer.render(scene, image);
            return true;
          }),
      0);
}

TEST(HSignDetector, NothingWhenTheHIsCutByTheBorder) {
  vt::PadRenderer renderer;
  int index = 0;
  EXPECT_EQ(detectionsIn(100, 14,
                         [&](std::mt19937_64& rng, cv::Mat* image) {
                           vt::Scene scene = vt::randomBottomScene(rng, index++);
                           // Push the pad toward an image edge until the H is cut but still partly
                           // inside.
                           const double altitude = scene.pad_centre_in_local_m.z();
                           const double c = std::cos(scene.drone.yaw_rad),
                                        s = std::sin(scene.drone.yaw_rad);
                           std::uniform_real_distribution<double> unit(0.0, 1.0);
                           const bool sideways = unit(rng) < 0.5;
                           const double sign = unit(rng) < 0.5 ? -1.0 : 1.0;
                           const double forward = sideways ? 0.0 : sign * 0.263 * altitude;
                           const double right = sideways ? sign * 0.467 * altitude : 0.0;
                           scene.drone.roll_rad = scene.drone.pitch_rad = 0.0;
                           scene.pad_centre_in_local_m.x() = c * forward - s * right;
                           scene.pad_centre_in_local_m.y() = s * forward + c * right;
                           const vt::GroundTruth truth = renderer.project(scene);
                           if (truth.h_in_view)
                             return false;
                           renderer.render(scene, image);
                           return true;
                         }),
            0);
}

// Eq. 24: psi = gamma + delta. With the drone level, gamma is the drone's yaw minus the pad's set
// angle, up to the H's half-turn symmetry, independently of the renderer's ground truth.
TEST(HSignDetector, AngleFollowsEquation24) {
  vt::PadRenderer renderer;
  HSignDetector detector(kReference);
  HSignResult result;
  cv::Mat image;
  for (double yaw_deg : {-150.0, -60.0, 0.0, 35.0, 100.0}) {
    for (double delta_deg : {0.0, 20.0, -75.0}) {
      vt::Scene scene;
      scene.drone.yaw_rad = yaw_deg * M_PI / 180.0;
      scene.pad_yaw_rad = delta_deg * M_PI / 180.0;
      scene.pad_centre_in_local_m = Eigen::Vector3d(0.0, 0.0, 0.8);
      renderer.render(scene, &image);
      ASSERT_TRUE(detector.detect(image, &result)) << yaw_deg << " " << delta_deg;
      EXPECT_LT(angleErrorDeg(result.angle_rad, (yaw_deg - delta_deg) * M_PI / 180.0), 0.5)
          << "yaw " << yaw_deg << " delta " << delta_deg << " gamma " << result.angle_rad;
      EXPECT_GT(result.angle_rad, -M_PI / 2.0);
      EXPECT_LE(result.angle_rad, M_PI / 2.0);
    }
  }
}
