// bench_vision: per-frame times of the H and LED detectors on 640x360 frames with known content
// (test/vision/pad_renderer.h), one thread, and on the same bottom-camera frames (a tag36h11 tag
// drawn on the plate beside the H) the times of AprilTag (libapriltag, tag36h11, default settings)
// and OpenCV ArUco (DICT_APRILTAG_36h11); then the H detector and AprilTag on the same frames
// scaled to 1920x1080. Prints one JSON object per line (see the brief's schema).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <opencv2/aruco.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "deck_landing/vision/h_sign_detector.h"
#include "deck_landing/vision/led_detector.h"
#include "pad_renderer.h"
#include "scenes.h"

namespace dv = deck_landing::vision;
namespace vt = deck_landing::vision_test;

namespace {
constexpr int kFrames = 60;
constexpr int kRepeats = 5;
constexpr double kTagSideM = 0.125;            // the tag bitmap with its white ring [m]
const Eigen::Vector2d kTagCentreM(0.0, 0.17);  // on the plate beside the H, pad (x, y) [m]

double median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

template <typename F>
double timeMs(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

void printFigure(const std::string& figure, double value, const std::string& unit,
                 const std::string& baseline, double baseline_value, const std::string& goal) {
  std::printf(
      "{\"figure\": \"%s\", \"value\": %.4f, \"unit\": \"%s\", \"baseline\": \"%s\", "
      "\"baseline_value\": %.4f, \"ratio\": %.4f, \"goal\": \"%s\"}\n",
      figure.c_str(), value, unit.c_str(), baseline.c_str(), baseline_value,
      baseline_value > 0.0 ? value / baseline_value : 0.0, goal.c_str());
}

// The tag36h11 bitmap of `id` from the library's own family, as plate ink on plate white.
cv::Mat tagBitmap(apriltag_family_t* family, int id) {
  image_u8_t* bitmap = apriltag_to_image(family, id);
  cv::Mat tag(bitmap->height, bitmap->width, CV_8UC1);
  for (int r = 0; r < bitmap->height; ++r)
    for (int c = 0; c < bitmap->width; ++c)
      tag.at<uchar>(r, c) = bitmap->buf[r * bitmap->stride + c] ? 230 : 25;
  image_u8_destroy(bitmap);
  // 20 pixels a cell, so that warping it with bilinear interpolation keeps the cells sharp.
  cv::Mat large, bgr;
  cv::resize(tag, large, cv::Size(), 20.0, 20.0, cv::INTER_NEAREST);
  cv::cvtColor(large, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

// Tag pixel (column, row) -> pad (x, y): columns along pad +y, rows along pad -x.
cv::Matx33d tagToPad(int size_px) {
  const double s = kTagSideM / size_px, half = 0.5 * (size_px - 1);
  return cv::Matx33d(0.0, -s, kTagCentreM.x() + half * s, s, 0.0, kTagCentreM.y() - half * s, 0.0,
                     0.0, 1.0);
}
// The same bottom frames at 1920x1080 (bilinear): the H and the tag three times larger.
struct Figures1080p {
  double h_ms = 0.0, apriltag_ms = 0.0, h_found_fraction = 0.0;
};
// Track, then search on a recorded flight (scenes.h bottomFlight()): the time of the frames the
// track finds the H in, and the mean over every frame (the full searches included), against a
// full-frame search of the same frames.
struct FlightFigures {
  double track_ms = 0.0, full_ms = 0.0, mean_ms = 0.0, full_mean_ms = 0.0, tracked_fraction = 0.0;
};
FlightFigures benchFlight(const std::string& reference) {
  constexpr int kFlightFrames = 150;
  vt::PadRenderer renderer;
  std::vector<cv::Mat> frames;
  for (const vt::Scene& scene : vt::bottomFlight(77, kFlightFrames, kFlightFrames / 2)) {
    frames.emplace_back();
    renderer.render(scene, &frames.back());
  }
  std::vector<double> track_ms, full_ms;
  double sum_ms = 0.0, full_sum_ms = 0.0;
  int tracked = 0;
  dv::HSignResult result;
  for (int repeat = 0; repeat < kRepeats; ++repeat) {
    dv::HSignDetector tracking(reference), full(reference);
    for (const cv::Mat& frame : frames) {
      const double ms = timeMs([&] { tracking.detect(frame, &result); });
      sum_ms += ms;
      if (tracking.lastSearch() == dv::HSignDetector::Search::kTracked) {
        track_ms.push_back(ms);
        tracked += repeat == 0;
      }
      full_ms.push_back(timeMs([&] { full.detectFullFrame(frame, &result); }));
      full_sum_ms += full_ms.back();
    }
  }
  const double n = static_cast<double>(kRepeats) * kFlightFrames;
  return {median(track_ms), median(full_ms), sum_ms / n, full_sum_ms / n,
          static_cast<double>(tracked) / kFlightFrames};
}

// Frames without the H, as a camera low over the deck streams them: each bottom frame's top-left
// third blown up to the frame's size (the plate, the ground, part of the H or an LED, no whole H).
// The mean time of a frame searched by detect() in a stream of them (every pass only every
// all_passes_every_frames_after_miss frames) against every pass on each (detectFullFrame).
struct MissFigures {
  double stream_ms = 0.0, full_ms = 0.0;
};
MissFigures benchMisses(const std::vector<cv::Mat>& bottom, const std::string& reference) {
  std::vector<cv::Mat> frames;
  for (const cv::Mat& frame : bottom) {
    frames.emplace_back();
    cv::resize(frame(cv::Rect(0, 0, frame.cols / 3, frame.rows / 3)), frames.back(), frame.size(),
               0, 0, cv::INTER_LINEAR);
  }
  dv::HSignDetector stream(reference), full(reference);
  dv::HSignResult result;
  std::vector<double> stream_ms, full_ms;
  for (int repeat = 0; repeat < kRepeats; ++repeat) {
    for (const cv::Mat& frame : frames) {
      const double full_frame_ms = timeMs([&] { full.detectFullFrame(frame, &result); });
      if (result.found)
        continue;  // a whole H after all: not a miss
      full_ms.push_back(full_frame_ms);
      stream_ms.push_back(timeMs([&] { stream.detect(frame, &result); }));
    }
  }
  const auto mean = [](const std::vector<double>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0) / std::max<size_t>(1, v.size());
  };
  return {mean(stream_ms), mean(full_ms)};
}

// The same for the LEDs on the front camera's recorded approach (scenes.h frontFlight()).
FlightFigures benchLedFlight() {
  constexpr int kFlightFrames = 150;
  vt::PadRenderer renderer;
  std::vector<cv::Mat> frames;
  for (const vt::Scene& scene : vt::frontFlight(78, kFlightFrames, kFlightFrames / 2)) {
    frames.emplace_back();
    renderer.render(scene, &frames.back());
  }
  std::vector<double> track_ms, full_ms;
  double sum_ms = 0.0, full_sum_ms = 0.0;
  int tracked = 0;
  dv::LedResult result;
  for (int repeat = 0; repeat < kRepeats; ++repeat) {
    dv::LedDetector tracking, full;
    for (const cv::Mat& frame : frames) {
      const double ms = timeMs([&] { tracking.detect(frame, &result); });
      sum_ms += ms;
      if (tracking.lastSearch() == dv::LedDetector::Search::kTracked) {
        track_ms.push_back(ms);
        tracked += repeat == 0;
      }
      full_ms.push_back(timeMs([&] { full.detectFullFrame(frame, &result); }));
      full_sum_ms += full_ms.back();
    }
  }
  const double n = static_cast<double>(kRepeats) * kFlightFrames;
  return {median(track_ms), median(full_ms), sum_ms / n, full_sum_ms / n,
          static_cast<double>(tracked) / kFlightFrames};
}

Figures1080p bench1080p(const std::vector<cv::Mat>& frames, dv::HSignDetector* h_detector,
                        apriltag_detector_t* apriltag) {
  std::vector<double> h_ms, apriltag_ms;
  int found_count = 0;
  dv::HSignResult result;
  cv::Mat large, gray;
  for (int repeat = 0; repeat < 2; ++repeat) {
    for (const cv::Mat& frame : frames) {
      cv::resize(frame, large, cv::Size(1920, 1080), 0, 0, cv::INTER_LINEAR);
      bool found = false;
      h_ms.push_back(timeMs([&] { found = h_detector->detectFullFrame(large, &result); }));
      found_count += found && repeat == 0;
      apriltag_ms.push_back(timeMs([&] {
        cv::cvtColor(large, gray, cv::COLOR_BGR2GRAY);
        image_u8_t image{gray.cols, gray.rows, static_cast<int32_t>(gray.step), gray.data};
        apriltag_detections_destroy(apriltag_detector_detect(apriltag, &image));
      }));
    }
  }
  return {median(h_ms), median(apriltag_ms),
          static_cast<double>(found_count) / static_cast<double>(frames.size())};
}

// Bottom-camera frames with the H and the tag both in view.
std::vector<cv::Mat> bottomFrames(const cv::Mat& tag, vt::PadRenderer* renderer,
                                  std::mt19937_64* rng) {
  const cv::Matx33d tag_to_pad = tagToPad(tag.cols);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<cv::Mat> bottom;
  while (static_cast<int>(bottom.size()) < kFrames) {
    vt::Scene scene = vt::randomBottomScene(*rng, static_cast<int>(bottom.size()));
    scene.pad_centre_in_local_m.z() = 0.7 + 0.8 * unit(*rng);
    scene.extras = [&](cv::Mat* image, const cv::Matx33d& pad_to_image) {
      cv::warpPerspective(tag, *image, pad_to_image * tag_to_pad, image->size(), cv::INTER_LINEAR,
                          cv::BORDER_TRANSPARENT);
    };
    const vt::GroundTruth truth = renderer->project(scene);
    bool tag_in_view = truth.valid;
    for (double sx : {-0.5, 0.5})
      for (double sy : {-0.5, 0.5}) {
        const cv::Point2d p = vt::padToPixel(truth.pad_to_image, kTagCentreM.x() + sx * kTagSideM,
                                             kTagCentreM.y() + sy * kTagSideM);
        tag_in_view = tag_in_view && p.x > 2 && p.y > 2 && p.x < 637 && p.y < 357;
      }
    if (!truth.h_in_view || !tag_in_view)
      continue;
    cv::Mat image;
    renderer->render(scene, &image);
    bottom.push_back(image);
  }
  return bottom;
}

// Front-camera frames 1-5 m from the pad, the LEDs in view.
std::vector<cv::Mat> frontFrames(vt::PadRenderer* renderer, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<cv::Mat> front;
  while (static_cast<int>(front.size()) < kFrames) {
    vt::Scene scene =
        vt::randomFrontScene(*rng, static_cast<int>(front.size()), 1.0 + 4.0 * unit(*rng));
    if (!renderer->project(scene).leds_in_view)
      continue;
    cv::Mat image;
    renderer->render(scene, &image);
    front.push_back(image);
  }
  return front;
}

// The 640x360 frames: the per-frame times of each detector (medians over kRepeats passes) and
// what each found in the first pass.
struct Figures640 {
  double h_ms = 0.0, apriltag_ms = 0.0, aruco_ms = 0.0, led_ms = 0.0, gray_ms = 0.0;
  int h_found = 0, apriltag_found = 0, aruco_found = 0, led_found = 0;
};
Figures640 bench640(const std::vector<cv::Mat>& bottom, const std::vector<cv::Mat>& front,
                    dv::HSignDetector* h_detector, apriltag_detector_t* apriltag) {
  dv::LedDetector led_detector;
  const cv::Ptr<cv::aruco::Dictionary> dictionary =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_APRILTAG_36h11);
  const cv::Ptr<cv::aruco::DetectorParameters> aruco_params =
      cv::aruco::DetectorParameters::create();
  std::vector<double> h_ms, apriltag_ms, aruco_ms, led_ms, gray_ms;
  Figures640 f;
  dv::HSignResult h_result;
  dv::LedResult led_result;
  cv::Mat gray;
  std::vector<std::vector<cv::Point2f>> aruco_corners;
  std::vector<int> aruco_ids;
  for (int repeat = 0; repeat < kRepeats; ++repeat) {
    for (const cv::Mat& frame : bottom) {
      bool found = false;
      // Unrelated frames: the full-frame search (tracking is measured on a flight below).
      h_ms.push_back(timeMs([&] { found = h_detector->detectFullFrame(frame, &h_result); }));
      f.h_found += found && repeat == 0;
      int tags = 0;
      apriltag_ms.push_back(timeMs([&] {
        cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
        image_u8_t image{gray.cols, gray.rows, static_cast<int32_t>(gray.step), gray.data};
        zarray_t* detections = apriltag_detector_detect(apriltag, &image);
        tags = zarray_size(detections);
        apriltag_detections_destroy(detections);
      }));
      f.apriltag_found += tags > 0 && repeat == 0;
      aruco_ms.push_back(timeMs([&] {
        cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
        cv::aruco::detectMarkers(gray, dictionary, aruco_corners, aruco_ids, aruco_params);
      }));
      f.aruco_found += !aruco_ids.empty() && repeat == 0;
      gray_ms.push_back(timeMs([&] { cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY); }));
    }
    for (const cv::Mat& frame : front) {
      bool found = false;
      // Unrelated frames: the whole-frame search (tracking is measured on an approach below).
      led_ms.push_back(timeMs([&] { found = led_detector.detectFullFrame(frame, &led_result); }));
      f.led_found += found && led_result.pattern_matched && repeat == 0;
    }
  }
  f.h_ms = median(h_ms);
  f.apriltag_ms = median(apriltag_ms);
  f.aruco_ms = median(aruco_ms);
  f.led_ms = median(led_ms);
  f.gray_ms = median(gray_ms);
  return f;
}

void printFigures(const Figures640& f, const Figures1080p& large, const FlightFigures& flight,
                  const FlightFigures& led_flight, const MissFigures& misses) {
  const double h = f.h_ms, at = f.apriltag_ms, ar = f.aruco_ms, led = f.led_ms, g = f.gray_ms;
  const std::string at_name = "apriltag tag36h11 (libapriltag, default settings), same frames";
  const std::string ar_name = "OpenCV ArUco DICT_APRILTAG_36h11, same frames";
  printFigure("h_detect_ms", h, "ms", at_name, at, "<= 0.5");
  const std::string full_name = "full-frame search (detectFullFrame), same flight frames";
  printFigure("h_track_ms", flight.track_ms, "ms", full_name, flight.full_ms, "<= 0.15");
  printFigure("h_flight_mean_ms", flight.mean_ms, "ms", full_name + ", mean", flight.full_mean_ms,
              "-");
  printFigure("bench_h_tracked_fraction", flight.tracked_fraction, "fraction", "-", 0.0, "-");
  printFigure("h_miss_ms", misses.stream_ms, "ms",
              "every pass on each frame without the H (detectFullFrame), same frames, mean",
              misses.full_ms, "-");
  printFigure("h_detect_ms_1080p", large.h_ms, "ms", at_name + ", 1920x1080", large.apriltag_ms,
              "<= 5");
  printFigure("bench_h_1080p_found_fraction", large.h_found_fraction, "fraction", "-", 0.0, "-");
  printFigure("h_vs_apriltag", h / at, "ratio", at_name, 1.0, "<= 0.3");
  printFigure("h_vs_aruco", h / ar, "ratio", ar_name, 1.0, "-");
  printFigure("apriltag_detect_ms", at, "ms", "cv::cvtColor BGR2GRAY 640x360", g, "-");
  printFigure("aruco_detect_ms", ar, "ms", "cv::cvtColor BGR2GRAY 640x360", g, "-");
  printFigure("led_detect_ms", led, "ms", "cv::cvtColor BGR2GRAY 640x360", g, "<= 0.25");
  const std::string led_full_name =
      "whole-frame LED search (detectFullFrame), same approach frames";
  printFigure("led_track_ms", led_flight.track_ms, "ms", led_full_name, led_flight.full_ms,
              "<= 0.25");
  printFigure("led_flight_mean_ms", led_flight.mean_ms, "ms", led_full_name + ", mean",
              led_flight.full_mean_ms, "-");
  printFigure("bench_led_tracked_fraction", led_flight.tracked_fraction, "fraction", "-", 0.0, "-");
  printFigure("bench_h_found_fraction", static_cast<double>(f.h_found) / kFrames, "fraction",
              "apriltag found fraction", static_cast<double>(f.apriltag_found) / kFrames, "-");
  printFigure("bench_aruco_found_fraction", static_cast<double>(f.aruco_found) / kFrames,
              "fraction", "apriltag found fraction",
              static_cast<double>(f.apriltag_found) / kFrames, "-");
  printFigure("bench_led_matched_fraction", static_cast<double>(f.led_found) / kFrames, "fraction",
              "-", 0.0, "-");
}
}  // namespace

int main() {
  cv::setNumThreads(1);
  apriltag_family_t* family = tag36h11_create();
  apriltag_detector_t* apriltag = apriltag_detector_create();  // default settings
  apriltag_detector_add_family(apriltag, family);
  const cv::Mat tag = tagBitmap(family, 0);

  // One renderer and one random stream for both sets, the bottom frames first.
  vt::PadRenderer renderer;
  std::mt19937_64 rng(2024);
  const std::vector<cv::Mat> bottom = bottomFrames(tag, &renderer, &rng);
  const std::vector<cv::Mat> front = frontFrames(&renderer, &rng);

  const std::string reference = std::string(DECK_LANDING_DATA_DIR) + "/h_reference.png";
  dv::HSignDetector h_detector(reference);
  const Figures640 small = bench640(bottom, front, &h_detector, apriltag);
  const Figures1080p large = bench1080p(bottom, &h_detector, apriltag);
  const FlightFigures flight = benchFlight(reference);
  const FlightFigures led_flight = benchLedFlight();
  const MissFigures misses = benchMisses(bottom, reference);
  apriltag_detector_destroy(apriltag);
  tag36h11_destroy(family);

  printFigures(small, large, flight, led_flight, misses);
  return 0;
}
