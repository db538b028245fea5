// detect_image: runs the H or the LED detector on image files and prints one JSON line per image:
//   {"file": "...", "found": true, "u": 320.1, "v": 180.4, "angle": 0.12, "score": 0.05,
//    "time_ms": 0.8}
// Usage: detect_image --detector h|led [--reference H.png] [--mode pattern|paper] [--explain]
//        FILE_OR_DIR...
// --explain (H only): one line per candidate on stderr, saying why it is no H.
// A directory contributes its image files (png, jpg, jpeg, bmp, ppm, pgm, tif, tiff), sorted.
// Exit status: 0 when every image was read, 1 when one could not be, 2 for a usage error.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "deck_landing/vision/h_sign_detector.h"
#include "deck_landing/vision/led_detector.h"
#include "tool_support.h"

namespace dv = deck_landing::vision;
using deck_landing::vision::tools::jsonNumber;
using deck_landing::vision::tools::jsonString;

namespace {
void usage() {
  std::fprintf(stderr,
               "usage: detect_image --detector h|led [--reference H_IMAGE] [--mode pattern|paper] "
               "[--explain] FILE_OR_DIR...\n"
               "  prints one JSON line per image: file, found, u, v, angle, score, time_ms\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::string detector_name, mode = "pattern";
  std::string reference = dv::tools::defaultReference(DECK_LANDING_SOURCE_DATA_DIR,
                                                      DECK_LANDING_INSTALL_DATA_DIR);
  std::vector<std::string> inputs;
  bool explain = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if ((arg == "--detector" || arg == "--reference" || arg == "--mode") && i + 1 < argc) {
      (arg == "--detector" ? detector_name : arg == "--reference" ? reference : mode) = argv[++i];
    } else if (arg == "--explain") {
      explain = true;
    } else if (arg == "-h" || arg == "--help") {
      usage();
      return 0;
    } else if (!arg.empty() && arg[0] == '-') {
      std::fprintf(stderr, "detect_image: unknown option '%s'\n", arg.c_str());
      usage();
      return 2;
    } else {
      inputs.push_back(arg);
    }
  }
  if ((detector_name != "h" && detector_name != "led") || inputs.empty() ||
      (mode != "pattern" && mode != "paper")) {
    usage();
    return 2;
  }

  std::unique_ptr<dv::HSignDetector> h_detector;
  std::unique_ptr<dv::LedDetector> led_detector;
  try {
    if (detector_name == "h") {
      h_detector = std::make_unique<dv::HSignDetector>(reference);
      if (explain)
        h_detector->setTrace(
            [](const std::string& line) { std::fprintf(stderr, "  %s\n", line.c_str()); });
    } else {
      dv::LedDetectorParams params;
      params.mode = mode == "paper" ? dv::LedMode::kPaper : dv::LedMode::kPattern;
      led_detector = std::make_unique<dv::LedDetector>(params);
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "detect_image: %s\n", error.what());
    return 2;
  }

  const std::vector<std::string> files = dv::tools::imageFiles(inputs);

  int status = 0;
  dv::HSignResult h_result;
  dv::LedResult led_result;
  for (const std::string& file : files) {
    const cv::Mat image = cv::imread(file, cv::IMREAD_COLOR);
    if (image.empty()) {
      std::printf("{\"file\": %s, \"found\": false, \"error\": \"cannot read the image\"}\n",
                  jsonString(file).c_str());
      status = 1;
      continue;
    }
    if (explain)
      std::fprintf(stderr, "%s:\n", file.c_str());
    const auto start = std::chrono::steady_clock::now();
    bool found = false;
    double u = 0.0, v = 0.0, angle = NAN, score = 0.0;
    if (h_detector) {
      // Files are unrelated images, not a camera's stream: each is searched whole (no track).
      found = h_detector->detectFullFrame(image, &h_result);
      u = h_result.u_px;
      v = h_result.v_px;
      angle = h_result.angle_rad;
      score = h_result.match_score;
    } else {
      found = led_detector->detectFullFrame(image, &led_result);
      u = led_result.u_px;
      v = led_result.v_px;
      score = led_result.score;
    }
    const double time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "{\"file\": %s, \"found\": %s, \"u\": %s, \"v\": %s, \"angle\": %s, \"score\": %s, "
        "\"time_ms\": %s}\n",
        jsonString(file).c_str(), found ? "true" : "false", found ? jsonNumber(u).c_str() : "null",
        found ? jsonNumber(v).c_str() : "null", found ? jsonNumber(angle).c_str() : "null",
        found ? jsonNumber(score).c_str() : "null", jsonNumber(time_ms).c_str());
  }
  std::fflush(stdout);
  return status;
}
