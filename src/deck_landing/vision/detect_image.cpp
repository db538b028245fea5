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

struct Options {
  std::string detector_name;  // "h" or "led"
  std::string mode = "pattern";
  std::string reference;
  std::vector<std::string> inputs;
  bool explain = false;
};

// Reads the command line into `options`: -1 to go on, else the exit status (0 after --help, 2 for
// a usage error, the usage printed).
int parseArguments(int argc, char** argv, Options* options) {
  options->reference =
      dv::tools::defaultReference(DECK_LANDING_SOURCE_DATA_DIR, DECK_LANDING_INSTALL_DATA_DIR);
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if ((arg == "--detector" || arg == "--reference" || arg == "--mode") && i + 1 < argc) {
      (arg == "--detector"    ? options->detector_name
       : arg == "--reference" ? options->reference
                              : options->mode) = argv[++i];
    } else if (arg == "--explain") {
      options->explain = true;
    } else if (arg == "-h" || arg == "--help") {
      usage();
      return 0;
    } else if (!arg.empty() && arg[0] == '-') {
      std::fprintf(stderr, "detect_image: unknown option '%s'\n", arg.c_str());
      usage();
      return 2;
    } else {
      options->inputs.push_back(arg);
    }
  }
  if ((options->detector_name != "h" && options->detector_name != "led") ||
      options->inputs.empty() || (options->mode != "pattern" && options->mode != "paper")) {
    usage();
    return 2;
  }
  return -1;
}

// The one detector the options ask for (the other null), and its result, kept from image to
// image; makeDetector() throws what the detector's constructor throws.
struct Detectors {
  std::unique_ptr<dv::HSignDetector> h;
  std::unique_ptr<dv::LedDetector> led;
  dv::HSignResult h_result;
  dv::LedResult led_result;
};
Detectors makeDetector(const Options& options) {
  Detectors detectors;
  if (options.detector_name == "h") {
    detectors.h = std::make_unique<dv::HSignDetector>(options.reference);
    if (options.explain)
      detectors.h->setTrace(
          [](const std::string& line) { std::fprintf(stderr, "  %s\n", line.c_str()); });
  } else {
    dv::LedDetectorParams params;
    params.mode = options.mode == "paper" ? dv::LedMode::kPaper : dv::LedMode::kPattern;
    detectors.led = std::make_unique<dv::LedDetector>(params);
  }
  return detectors;
}

// What one image gave, in the printed line's terms (angle NaN for the LEDs: null).
struct Detection {
  bool found = false;
  double u = 0.0, v = 0.0, angle = NAN, score = 0.0;
};
Detection detect(const cv::Mat& image, Detectors* detectors) {
  Detection d;
  if (detectors->h) {
    // Files are unrelated images, not a camera's stream: each is searched whole (no track).
    const dv::HSignResult& result = detectors->h_result;
    d.found = detectors->h->detectFullFrame(image, &detectors->h_result);
    d.u = result.u_px;
    d.v = result.v_px;
    d.angle = result.angle_rad;
    d.score = result.match_score;
  } else {
    const dv::LedResult& result = detectors->led_result;
    d.found = detectors->led->detectFullFrame(image, &detectors->led_result);
    d.u = result.u_px;
    d.v = result.v_px;
    d.score = result.score;
  }
  return d;
}

void printDetection(const std::string& file, const Detection& d, double time_ms) {
  std::printf(
      "{\"file\": %s, \"found\": %s, \"u\": %s, \"v\": %s, \"angle\": %s, \"score\": %s, "
      "\"time_ms\": %s}\n",
      jsonString(file).c_str(), d.found ? "true" : "false",
      d.found ? jsonNumber(d.u).c_str() : "null", d.found ? jsonNumber(d.v).c_str() : "null",
      d.found ? jsonNumber(d.angle).c_str() : "null",
      d.found ? jsonNumber(d.score).c_str() : "null", jsonNumber(time_ms).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  const int parsed = parseArguments(argc, argv, &options);
  if (parsed >= 0)
    return parsed;
  Detectors detectors;
  try {
    detectors = makeDetector(options);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "detect_image: %s\n", error.what());
    return 2;
  }

  int status = 0;
  for (const std::string& file : dv::tools::imageFiles(options.inputs)) {
    const cv::Mat image = cv::imread(file, cv::IMREAD_COLOR);
    if (image.empty()) {
      std::printf("{\"file\": %s, \"found\": false, \"error\": \"cannot read the image\"}\n",
                  jsonString(file).c_str());
      status = 1;
      continue;
    }
    if (options.explain)
      std::fprintf(stderr, "%s:\n", file.c_str());
    const auto start = std::chrono::steady_clock::now();
    const Detection detection = detect(image, &detectors);
    const double time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    printDetection(file, detection, time_ms);
  }
  std::fflush(stdout);
  return status;
}
