// Track, then search for the LEDs (LedDetectorParams::track): on a recorded approach (scenes.h
// frontFlight(), drawn by pad_renderer from a seed, three red lights that are no LEDs in view),
// the tracking detector gives the detections a whole-frame search gives, frame by frame; a lost
// track falls back to the whole frame in the same frame.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "deck_landing/vision/led_detector.h"
#include "pad_renderer.h"
#include "scenes.h"

namespace dv = deck_landing::vision;
namespace vt = deck_landing::vision_test;

namespace {
constexpr std::uint64_t kSeed = 4242;
constexpr int kFrames = 150;
constexpr int kJumpFrame = 90;

std::vector<cv::Mat> renderFlight(int jump_frame, std::vector<vt::GroundTruth>* truths) {
  vt::PadRenderer renderer;
  std::vector<cv::Mat> frames;
  for (const vt::Scene& scene : vt::frontFlight(kSeed, kFrames, jump_frame)) {
    frames.emplace_back();
    truths->push_back(renderer.render(scene, &frames.back()));
  }
  return frames;
}

dv::LedDetectorParams withTracking(bool track) {
  dv::LedDetectorParams params;
  params.track = track;
  return params;
}
}  // namespace

TEST(LedTracking, GivesTheFullSearchDetectionsOnARecordedApproach) {
  std::vector<vt::GroundTruth> truths;
  const std::vector<cv::Mat> frames = renderFlight(kJumpFrame, &truths);
  dv::LedDetector tracking(withTracking(true)), full(withTracking(false));
  dv::LedResult tracked, searched;
  int tracked_frames = 0, matched = 0;
  std::string lost;
  for (int i = 0; i < kFrames; ++i) {
    tracking.detect(frames[i], &tracked);
    full.detect(frames[i], &searched);
    EXPECT_EQ(full.lastSearch(), dv::LedDetector::Search::kFullFrame);
    tracked_frames += tracking.lastSearch() == dv::LedDetector::Search::kTracked;
    if (tracking.lastSearch() == dv::LedDetector::Search::kTrackLost)
      lost += " " + std::to_string(i);
    matched += searched.pattern_matched;
    // The same blobs give the same figures: whole-pixel masks, the same moments, the same pose.
    ASSERT_EQ(tracked.found, searched.found) << "frame " << i;
    ASSERT_EQ(tracked.pattern_matched, searched.pattern_matched) << "frame " << i;
    EXPECT_DOUBLE_EQ(tracked.u_px, searched.u_px) << "frame " << i;
    EXPECT_DOUBLE_EQ(tracked.v_px, searched.v_px) << "frame " << i;
    EXPECT_DOUBLE_EQ(tracked.range_m, searched.range_m) << "frame " << i;
    ASSERT_EQ(tracked.blobs.size(), searched.blobs.size()) << "frame " << i;
  }
  std::printf("LED tracking: %d of %d frames tracked, lost in frames%s, matched by the full "
              "search in %d\n",
              tracked_frames, kFrames, lost.c_str(), matched);
  EXPECT_GE(matched, kFrames * 9 / 10);
  EXPECT_GE(tracked_frames, kFrames * 3 / 4);
}

TEST(LedTracking, ALostTrackFallsBackToTheFullFrameInTheSameFrame) {
  std::vector<vt::GroundTruth> truths;
  const std::vector<cv::Mat> frames = renderFlight(kJumpFrame, &truths);
  ASSERT_TRUE(truths[kJumpFrame].leds_in_view);
  dv::LedDetector tracking(withTracking(true));
  dv::LedResult result;
  for (int i = 0; i < kJumpFrame; ++i)
    tracking.detect(frames[i], &result);
  ASSERT_TRUE(result.pattern_matched);
  const cv::Point2d before(result.u_px, result.v_px);
  ASSERT_TRUE(tracking.detect(frames[kJumpFrame], &result));
  EXPECT_EQ(tracking.lastSearch(), dv::LedDetector::Search::kTrackLost);
  EXPECT_TRUE(result.pattern_matched);
  EXPECT_GT(cv::norm(cv::Point2d(result.u_px, result.v_px) - before), 30.0)
      << "the approach's jump must move the LEDs out of the tracked region";
  // The LEDs found are the drawn ones.
  for (int j = 0; j < 4; ++j) {
    double nearest = 1e9;
    for (const dv::LedBlobResult& blob : result.blobs)
      nearest = std::min(nearest, std::hypot(blob.u_px - truths[kJumpFrame].leds_px[j].x(),
                                             blob.v_px - truths[kJumpFrame].leds_px[j].y()));
    EXPECT_LT(nearest, 1.5) << "LED " << j;
  }
}

TEST(LedTracking, YoungDueAndPaperModeSearchTheFullFrame) {
  std::vector<vt::GroundTruth> truths;
  const std::vector<cv::Mat> frames = renderFlight(-1, &truths);
  dv::LedDetectorParams params = withTracking(true);
  params.track_full_search_every_frames = 3;
  dv::LedDetector detector(params);
  dv::LedResult result;
  using Search = dv::LedDetector::Search;
  std::vector<Search> searches;
  for (int i = 0; i < 8; ++i) {
    detector.detect(frames[i], &result);
    searches.push_back(detector.lastSearch());
  }
  // Matched in frames 0 and 1 by full searches (young), then tracked, a full search every 3rd.
  const std::vector<Search> expected{Search::kFullFrame, Search::kFullFrame, Search::kTracked,
                                     Search::kTracked,   Search::kFullFrame, Search::kTracked,
                                     Search::kTracked,   Search::kFullFrame};
  EXPECT_EQ(searches, expected);
  params.mode = dv::LedMode::kPaper;  // the centroid of every red pixel needs the whole frame
  detector.setParams(params);
  for (int i = 8; i < 12; ++i) {
    detector.detect(frames[i], &result);
    EXPECT_EQ(detector.lastSearch(), Search::kFullFrame);
  }
}
