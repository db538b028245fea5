// Track, then search (HSignDetectorParams::track): on a recorded flight (scenes.h bottomFlight(),
// drawn by pad_renderer from a seed), the tracking detector must give the detections a full-frame
// search gives, frame by frame; a lost track must fall back to the full frame in the same frame;
// a young track, a due full search, a new frame size and resetTrack() search the full frame; after
// a frame without the H every pass runs only every few frames.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "deck_landing/vision/h_sign_detector.h"
#include "pad_renderer.h"
#include "scenes.h"

namespace dv = deck_landing::vision;
namespace vt = deck_landing::vision_test;

namespace {
const std::string kReference = std::string(DECK_LANDING_DATA_DIR) + "/h_reference.png";
constexpr std::uint64_t kSeed = 1812;
constexpr int kFrames = 150;
constexpr int kJumpFrame = 97;
// The same detection: the tracked region's box is the predicted one, not the pass contour's, which
// moves the region's own Otsu level by a gray level or so and the pose by some hundredths of a
// pixel (0.030 px at most here), below the detector's error on such frames (0.16 px median).
constexpr double kSameCentrePx = 0.1, kSameAngleDeg = 0.1;

std::vector<cv::Mat> renderFlight(int jump_frame, std::vector<vt::GroundTruth>* truths) {
  vt::PadRenderer renderer;
  std::vector<cv::Mat> frames;
  for (const vt::Scene& scene : vt::bottomFlight(kSeed, kFrames, jump_frame)) {
    frames.emplace_back();
    truths->push_back(renderer.render(scene, &frames.back()));
  }
  return frames;
}

double angleDifferenceDeg(double a_rad, double b_rad) {
  return std::abs(std::remainder(a_rad - b_rad, M_PI)) * 180.0 / M_PI;
}

dv::HSignDetectorParams withTracking(bool track) {
  dv::HSignDetectorParams params;
  params.track = track;
  return params;
}
}  // namespace

TEST(HSignTracking, GivesTheFullSearchDetectionsOnARecordedFlight) {
  std::vector<vt::GroundTruth> truths;
  const std::vector<cv::Mat> frames = renderFlight(kJumpFrame, &truths);
  dv::HSignDetector tracking(kReference, withTracking(true));
  dv::HSignDetector full(kReference, withTracking(false));
  dv::HSignResult tracked, searched;
  int tracked_frames = 0, in_view = 0;
  std::string lost;
  double worst_centre_px = 0.0, worst_angle_deg = 0.0;
  for (int i = 0; i < kFrames; ++i) {
    const bool found = tracking.detect(frames[i], &tracked);
    ASSERT_EQ(found, full.detect(frames[i], &searched)) << "frame " << i;
    EXPECT_EQ(full.lastSearch(), dv::HSignDetector::Search::kFullFrame);
    tracked_frames += tracking.lastSearch() == dv::HSignDetector::Search::kTracked;
    if (tracking.lastSearch() == dv::HSignDetector::Search::kTrackLost)
      lost += " " + std::to_string(i);
    in_view += truths[i].h_in_view;
    if (!found)
      continue;
    const double centre = std::hypot(tracked.u_px - searched.u_px, tracked.v_px - searched.v_px);
    const double angle = angleDifferenceDeg(tracked.angle_rad, searched.angle_rad);
    worst_centre_px = std::max(worst_centre_px, centre);
    worst_angle_deg = std::max(worst_angle_deg, angle);
    EXPECT_LE(centre, kSameCentrePx) << "frame " << i;
    EXPECT_LE(angle, kSameAngleDeg) << "frame " << i;
    EXPECT_EQ(tracked.light_on_dark, searched.light_on_dark) << "frame " << i;
  }
  std::printf(
      "tracking: %d of %d frames tracked, lost in frames%s, H in view in %d; largest "
      "difference to the full search %.4f px, %.4f deg\n",
      tracked_frames, kFrames, lost.c_str(), in_view, worst_centre_px, worst_angle_deg);
  // Not a vacuous comparison: the H is in view nearly throughout, and most frames are tracked
  // (a full search every track_full_search_every_frames, after the jump and at the start).
  EXPECT_GE(in_view, kFrames * 9 / 10);
  EXPECT_GE(tracked_frames, kFrames * 3 / 4);
}

TEST(HSignTracking, ALostTrackFallsBackToTheFullFrameInTheSameFrame) {
  std::vector<vt::GroundTruth> truths;
  const std::vector<cv::Mat> frames = renderFlight(kJumpFrame, &truths);
  ASSERT_TRUE(truths[kJumpFrame].h_in_view);
  dv::HSignDetector tracking(kReference, withTracking(true));
  dv::HSignResult result;
  for (int i = 0; i < kJumpFrame; ++i)
    tracking.detect(frames[i], &result);
  ASSERT_TRUE(result.found);
  const cv::Point2d before(result.u_px, result.v_px);
  // The track was live on the frame before the jump; the jump's frame finds the H anyway.
  ASSERT_TRUE(tracking.detect(frames[kJumpFrame], &result));
  EXPECT_EQ(tracking.lastSearch(), dv::HSignDetector::Search::kTrackLost);
  const Eigen::Vector2d& truth = truths[kJumpFrame].h_centre_px;
  EXPECT_NEAR(result.u_px, truth.x(), 1.0);
  EXPECT_NEAR(result.v_px, truth.y(), 1.0);
  EXPECT_GT(cv::norm(cv::Point2d(result.u_px, result.v_px) - before), 20.0)
      << "the flight's jump must move the H out of the tracked region";
}

TEST(HSignTracking, SearchesTheFullFrameWhenYoungDueResizedOrReset) {
  std::vector<vt::GroundTruth> truths;
  const std::vector<cv::Mat> frames = renderFlight(-1, &truths);
  dv::HSignDetectorParams params = withTracking(true);
  params.track_min_age_frames = 2;
  params.track_full_search_every_frames = 4;
  dv::HSignDetector detector(kReference, params);
  dv::HSignResult result;
  using Search = dv::HSignDetector::Search;
  std::vector<Search> searches;
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(detector.detect(frames[i], &result)) << "frame " << i;
    searches.push_back(detector.lastSearch());
  }
  // Found in frames 0 and 1 by full searches (young), then tracked, a full search every 4th.
  const std::vector<Search> expected{Search::kFullFrame, Search::kFullFrame, Search::kTracked,
                                     Search::kTracked,   Search::kTracked,   Search::kFullFrame,
                                     Search::kTracked,   Search::kTracked,   Search::kTracked,
                                     Search::kFullFrame};
  EXPECT_EQ(searches, expected);
  detector.resetTrack();
  detector.detect(frames[10], &result);
  EXPECT_EQ(detector.lastSearch(), Search::kFullFrame);
  detector.detect(frames[11], &result);
  EXPECT_EQ(detector.lastSearch(), Search::kFullFrame);  // young again
  detector.detect(frames[12], &result);
  EXPECT_EQ(detector.lastSearch(), Search::kTracked);
  // Another frame size: the track's pixels mean nothing there.
  cv::Mat larger;
  cv::resize(frames[13], larger, cv::Size(), 1.5, 1.5, cv::INTER_LINEAR);
  EXPECT_TRUE(detector.detect(larger, &result));
  EXPECT_EQ(detector.lastSearch(), Search::kFullFrame);
  // A frame without the H ends the track.
  const cv::Mat empty(frames[14].size(), CV_8UC3, cv::Scalar(90, 90, 90));
  EXPECT_FALSE(detector.detect(empty, &result));
  detector.detect(frames[14], &result);
  EXPECT_EQ(detector.lastSearch(), Search::kFullFrame);
}

TEST(HSignTracking, OffSearchesEveryFrameWhole) {
  std::vector<vt::GroundTruth> truths;
  const std::vector<cv::Mat> frames = renderFlight(-1, &truths);
  dv::HSignDetector detector(kReference, withTracking(false));
  dv::HSignResult result;
  for (int i = 0; i < 6; ++i) {
    detector.detect(frames[i], &result);
    EXPECT_EQ(detector.lastSearch(), dv::HSignDetector::Search::kFullFrame);
  }
}

// After a frame without the H, every pass runs only every all_passes_every_frames_after_miss
// frames: the first pass alone on the others. A plainly seen H is found in its first frame back;
// one only a later pass sees (a light H on a dark plate), within that many frames.
TEST(HSignTracking, AfterAMissEveryPassRunsOnlyEveryFewFrames) {
  std::vector<vt::GroundTruth> truths;
  const std::vector<cv::Mat> frames = renderFlight(-1, &truths);
  dv::HSignDetector detector(kReference);
  const cv::Size size = frames[0].size();
  const int every = detector.params().all_passes_every_frames_after_miss;
  const int all_passes = static_cast<int>(detector.passes(size).size());
  const int first_pass = static_cast<int>(detector.passes(size, false).size());
  ASSERT_EQ(every, 4);
  ASSERT_LT(first_pass, all_passes);
  const cv::Mat empty(size, CV_8UC3, cv::Scalar(90, 90, 90));
  dv::HSignResult result;
  for (int i = 0; i < 2 * every + 1; ++i) {
    EXPECT_FALSE(detector.detect(empty, &result));
    EXPECT_EQ(detector.lastPassCount(), i % every == 0 ? all_passes : first_pass) << "frame " << i;
  }
  EXPECT_TRUE(detector.detect(frames[0], &result));  // the first pass sees a plain H at once

  cv::Mat light;
  cv::bitwise_not(frames[1], light);
  dv::HSignDetector probe(kReference);
  ASSERT_TRUE(probe.detectFullFrame(light, &result));
  ASSERT_GT(probe.lastPassCount(), first_pass);  // a later pass found it
  for (const int every_frames : {4, 1}) {
    dv::HSignDetectorParams params;
    params.all_passes_every_frames_after_miss = every_frames;
    dv::HSignDetector lost(kReference, params);
    EXPECT_FALSE(lost.detect(empty, &result));
    int frames_to_find = 0;
    while (frames_to_find < 10 && !lost.detect(light, &result))
      ++frames_to_find;
    EXPECT_EQ(frames_to_find + 1, every_frames) << "every " << every_frames;
  }
}
