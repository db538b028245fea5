// fuzz_core: a seeded fuzzing harness for the ROS-free cores. For a set wall time it throws
// random and adversarial inputs at
//   - the estimator's add* calls (random sequences: hostile numbers, stamps back and forth, clock
//     jumps), checking that every estimate stays finite;
//   - the H-sign and LED detectors (random sizes, types and contents, bars and blobs), checking
//     that a detection is finite and inside the image;
//   - the scenario YAML parser (reference.yaml mutated: lines dropped, values swapped for hostile
//     ones, bytes flipped), checking that it either parses or throws std::exception.
// Any other outcome (a crash, a sanitizer report, a broken promise) stops it with the seed and the
// case number: `fuzz_core --seed S --case N` replays that one case. Run by `make fuzz SECONDS=N`;
// a short run is part of `make test`.
//
//   fuzz_core --seconds 10 [--seed 1] [--case N] --reference data/h_reference.png
//             --scenario config/scenarios/reference.yaml
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "deck_landing/estimation/estimator.h"
#include "deck_landing/vision/h_sign_detector.h"
#include "deck_landing/vision/led_detector.h"
#include "deck_sim/scenario.h"

namespace {

namespace est = deck_landing::estimation;
namespace vis = deck_landing::vision;

struct Options {
  double seconds = 10.0;
  unsigned seed = 1;
  long single_case = -1;  ///< replay this case only
  std::string reference_path;
  std::string scenario_path;
};

/// A promise broken: reported with the case that broke it.
struct Broken : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void require(bool ok, const std::string& what) {
  if (!ok)
    throw Broken(what);
}

/// Hostile and ordinary numbers, drawn from one seeded generator per case.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  std::mt19937_64& rng() { return rng_; }
  int integer(int low, int high) { return std::uniform_int_distribution<int>(low, high)(rng_); }
  double uniform(double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(rng_);
  }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  /// A value near `typical`, or one of the values that break code.
  double number(double typical) {
    static const double kHostile[] = {NAN,     INFINITY, -INFINITY, 1e308, -1e308, 0.0, -0.0,
                                      1e-320,  -1.0,     1e9,       -1e9,  2147483648.0, -458.0};
    if (chance(0.3))
      return kHostile[integer(0, sizeof(kHostile) / sizeof(kHostile[0]) - 1)];
    return typical * uniform(-3.0, 3.0);
  }

 private:
  std::mt19937_64 rng_;
};

bool allFinite(const est::Estimate& e) {
  const double values[] = {e.stamp_s,          e.x_l_m,         e.y_l_m,       e.z_l_m,
                           e.vx_l_mps,         e.vy_l_mps,      e.vz_l_mps,    e.roll_rad,
                           e.pitch_rad,        e.yaw_rad,       e.approach_heading_rad,
                           e.approach_distance_m, e.deck_heave_m, e.deck_heave_rate_mps,
                           e.drone_altitude_m, e.drone_climb_rate_mps};
  for (double v : values) {
    if (!std::isfinite(v))
      return false;
  }
  return e.covariance.allFinite();
}

// ---- the estimator

void fuzzEstimator(Draw& d) {
  est::Estimator estimator{est::EstimatorParams()};
  double now_s = d.uniform(0.0, 1e4);
  const int steps = d.integer(50, 400);
  for (int i = 0; i < steps; ++i) {
    // Mostly forward in small steps, sometimes a jump back or far ahead, sometimes hostile.
    now_s += d.chance(0.9) ? d.uniform(0.0, 0.05) : d.number(100.0);
    const double stamp_s = d.chance(0.7) ? now_s - d.uniform(0.0, 0.1) : d.number(now_s);
    switch (d.integer(0, 4)) {
      case 0: {
        est::ImuSample s;
        s.stamp_s = stamp_s;
        s.roll_rad = d.chance(0.8) ? d.uniform(-0.3, 0.3) : d.number(1.0);
        s.pitch_rad = d.chance(0.8) ? d.uniform(-0.3, 0.3) : d.number(1.0);
        s.yaw_rad = d.chance(0.8) ? d.uniform(-M_PI, M_PI) : d.number(3.0);
        s.has_rates = d.chance(0.7);
        s.body_rates_radps = Eigen::Vector3d(d.number(0.5), d.number(0.5), d.number(0.5));
        s.has_specific_force = d.chance(0.7);
        s.specific_force_mps2 = Eigen::Vector3d(d.number(0.5), d.number(0.5), -9.81 + d.number(1.0));
        estimator.addImu(s, now_s);
        break;
      }
      case 1: {
        est::SonarSample s;
        s.stamp_s = stamp_s;
        s.range_m = d.chance(0.8) ? d.uniform(0.1, 3.0) : d.number(1.0);
        s.min_range_m = d.chance(0.5) ? NAN : d.number(0.1);
        s.max_range_m = d.chance(0.5) ? NAN : d.number(5.0);
        estimator.addSonar(s, now_s);
        break;
      }
      case 2: {
        est::LedDetectionSample s{stamp_s, d.chance(0.8), d.number(320.0), d.number(180.0)};
        estimator.addLedDetection(s, now_s);
        break;
      }
      case 3: {
        est::HDetectionSample s{stamp_s, d.chance(0.8), d.number(320.0), d.number(180.0),
                                d.number(1.0)};
        estimator.addHDetection(s, now_s);
        break;
      }
      default: {
        deck_landing::geometry::BottomCameraModel camera;
        camera.width_px = d.integer(-10, 20000);
        camera.height_px = d.integer(-10, 20000);
        camera.k_over_f = d.number(0.0015);
        camera.u0_px = d.number(320.0);
        camera.v0_px = d.number(180.0);
        estimator.setBottomCamera(camera);
        break;
      }
    }
    const est::Estimate e = estimator.advanceTo(now_s);
    require(allFinite(e), "estimator: a non-finite estimate");
  }
}

// ---- the detectors

cv::Mat randomImage(Draw& d) {
  static const int kTypes[] = {CV_8UC3, CV_8UC3, CV_8UC3, CV_8UC1, CV_8UC4, CV_16UC1, CV_32FC1};
  const int rows = d.chance(0.1) ? d.integer(0, 3) : d.integer(4, 720);
  const int cols = d.chance(0.1) ? d.integer(0, 3) : d.integer(4, 1280);
  cv::Mat image(rows, cols, kTypes[d.integer(0, 6)]);
  if (image.empty())
    return image;
  if (d.chance(0.3)) {
    cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(d.chance(0.5) ? 255 : 65535));
  } else {
    image.setTo(cv::Scalar::all(d.integer(0, 255)));
  }
  // Bars, blocks and blobs: the shapes the detectors look for, and their near misses.
  const int shapes = d.integer(0, 12);
  for (int i = 0; i < shapes; ++i) {
    const cv::Point a(d.integer(-50, cols + 50), d.integer(-50, rows + 50));
    const cv::Point b(d.integer(-50, cols + 50), d.integer(-50, rows + 50));
    const cv::Scalar colour(d.integer(0, 255), d.integer(0, 255), d.integer(0, 255));
    if (d.chance(0.5)) {
      cv::rectangle(image, a, b, colour, d.chance(0.5) ? cv::FILLED : d.integer(1, 20));
    } else if (d.chance(0.5)) {
      cv::circle(image, a, d.integer(1, 30), colour, cv::FILLED);
    } else {
      cv::line(image, a, b, colour, d.integer(1, 30));
    }
  }
  if (d.chance(0.2) && rows > 0 && cols > 0) {
    cv::Mat roi = image(cv::Rect(0, 0, cols, rows)).clone();  // a view, then a non-continuous one
    return d.chance(0.5) ? roi : roi.colRange(0, std::max(1, cols / 2));
  }
  return image;
}

void requireInside(bool found, double u_px, double v_px, const cv::Mat& image, const char* who) {
  if (!found)
    return;
  require(std::isfinite(u_px) && std::isfinite(v_px), std::string(who) + ": a non-finite centre");
  require(u_px >= -2.0 && u_px <= image.cols + 2.0 && v_px >= -2.0 && v_px <= image.rows + 2.0,
          std::string(who) + ": a detection outside the image");
}

void fuzzDetectors(Draw& d, vis::HSignDetector& h_detector, vis::LedDetector& led_detector) {
  const cv::Mat image = randomImage(d);
  // std::invalid_argument is the detectors' documented refusal of a wrong type or size; anything
  // else escaping is a failure (main reports it).
  try {
    vis::HSignResult h;
    h_detector.detect(image, &h);
    requireInside(h.found, h.u_px, h.v_px, image, "h detector");
    require(!h.found || std::isfinite(h.angle_rad), "h detector: a non-finite angle");
  } catch (const std::invalid_argument&) {
  }
  try {
    vis::LedResult leds;
    led_detector.detect(image, &leds);
    requireInside(leds.found, leds.u_px, leds.v_px, image, "led detector");
  } catch (const std::invalid_argument&) {
  }
}

// ---- the scenario parser

std::string mutate(Draw& d, const std::string& text) {
  static const char* kValues[] = {"nan", ".inf", "-.inf", "1e308", "-1", "0", "[]", "{}", "[1, 2",
                                  "\"\"", "~", "yes", "9999999999999999999999", "- - -", "&a *a",
                                  "!!binary AAAA", "include: /dev/null"};
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  const int edits = d.integer(1, 8);
  for (int i = 0; i < edits && !lines.empty(); ++i) {
    std::string& line = lines[d.integer(0, static_cast<int>(lines.size()) - 1)];
    const std::size_t colon = line.find(':');
    switch (d.integer(0, 3)) {
      case 0:
        line.clear();
        break;
      case 1:
        if (colon != std::string::npos)
          line = line.substr(0, colon + 1) + " " + kValues[d.integer(0, 16)];
        break;
      case 2:
        if (!line.empty())
          line[d.integer(0, static_cast<int>(line.size()) - 1)] = static_cast<char>(d.integer(1, 255));
        break;
      default:
        line = "  " + line;  // indentation that changes the structure
        break;
    }
  }
  std::string out;
  for (const std::string& line : lines)
    out += line + "\n";
  return out;
}

void fuzzScenario(Draw& d, const std::string& reference_yaml) {
  const std::string text = mutate(d, reference_yaml);
  try {
    deck_sim::Scenario scenario = deck_sim::parseScenario(text);
    (void)scenario;
  } catch (const std::exception&) {
    // Refused with a message: what a bad file must do.
  }
}

// ---- the driver

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::invalid_argument("fuzz_core: cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Options parseOptions(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc)
        throw std::invalid_argument("fuzz_core: " + arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--seconds")
      o.seconds = std::stod(value());
    else if (arg == "--seed")
      o.seed = static_cast<unsigned>(std::stoul(value()));
    else if (arg == "--case")
      o.single_case = std::stol(value());
    else if (arg == "--reference")
      o.reference_path = value();
    else if (arg == "--scenario")
      o.scenario_path = value();
    else if (arg == "--help" || arg == "-h")
      throw std::invalid_argument(
          "usage: fuzz_core --reference H.png --scenario SCENARIO.yaml [--seconds S] [--seed N] "
          "[--case N]");
    else
      throw std::invalid_argument("fuzz_core: unknown argument " + arg);
  }
  if (o.reference_path.empty() || o.scenario_path.empty())
    throw std::invalid_argument("fuzz_core: --reference and --scenario are required");
  if (!(o.seconds >= 0.0))
    throw std::invalid_argument("fuzz_core: --seconds must be >= 0");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    options = parseOptions(argc, argv);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 2;
  }
  const std::string reference_yaml = readFile(options.scenario_path);
  vis::HSignDetector h_detector(options.reference_path);
  vis::LedDetector led_detector;
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  long cases = 0, first = options.single_case >= 0 ? options.single_case : 0;
  for (long n = first;; ++n) {
    if (options.single_case >= 0 ? n > options.single_case : elapsed_s() >= options.seconds)
      break;
    // One generator per case: a case replays alone from (seed, case).
    Draw draw(static_cast<std::uint64_t>(options.seed) * 1000003ULL + static_cast<std::uint64_t>(n));
    try {
      switch (n % 3) {
        case 0:
          fuzzEstimator(draw);
          break;
        case 1:
          fuzzDetectors(draw, h_detector, led_detector);
          break;
        default:
          fuzzScenario(draw, reference_yaml);
          break;
      }
    } catch (const std::exception& error) {  // a broken promise, or an exception that escaped
      std::fprintf(stderr, "fuzz_core: FAILED: %s; replay: fuzz_core --seed %u --case %ld\n",
                   error.what(), options.seed, n);
      return 1;
    }
    ++cases;
  }
  std::printf("fuzz_core: %ld cases in %.1f s (seed %u): no failure\n", cases, elapsed_s(),
              options.seed);
  return 0;
}
