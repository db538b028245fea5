// eval_detector: runs the H detector over a directory of labelled images and prints recall,
// precision, centre error median and 95th percentile, and the misses, overall and per source, as a
// table; --json FILE writes the same as JSON.
// Usage: eval_detector --detector h --labels LABELS.csv [--reference H.png] [--json FILE] DIR
// The label format is docs/vision.md's (the columns of real-h-dev's labels.csv). A yes image is a
// hit when the centre found is within max(8 px, a quarter of the H's height) of the label's; a
// detection anywhere else, or on a no image, is a false positive.
// Exit status: 0 when it ran, 1 when an image could not be read, 2 for a usage or label error.
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "deck_landing/vision/detector_eval.h"
#include "deck_landing/vision/h_sign_detector.h"
#include "tool_support.h"

namespace dv = deck_landing::vision;
using dv::tools::jsonNumber;
using dv::tools::jsonString;

namespace {
void usage() {
  std::fprintf(stderr,
               "usage: eval_detector --detector h --labels LABELS.csv [--reference H_IMAGE] "
               "[--json FILE] DIR\n"
               "  prints recall, precision, centre error median/p95 and misses, per source\n");
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names)
    text += (text.empty() ? "" : " ") + name;
  return text.empty() ? "-" : text;
}

void printRow(const std::string& name, const dv::HFigures& f) {
  std::printf("%-58s %4d %4d %4d %4d %6.3f %6.3f %4d %7.2f %7.2f  %s\n", name.c_str(), f.positives,
              f.hits, f.partials, f.negatives, f.recall, f.precision, f.false_positives,
              f.centre_median_px, f.centre_p95_px, joined(f.misses).c_str());
}

std::string jsonList(const std::vector<std::string>& names) {
  std::string text = "[";
  for (size_t i = 0; i < names.size(); ++i)
    text += (i ? ", " : "") + jsonString(names[i]);
  return text + "]";
}

std::string jsonFigures(const dv::HFigures& f) {
  return "{\"images\": " + std::to_string(f.images) +
         ", \"positives\": " + std::to_string(f.positives) +
         ", \"hits\": " + std::to_string(f.hits) +
         ", \"partials\": " + std::to_string(f.partials) +
         ", \"partial_hits\": " + std::to_string(f.partial_hits) +
         ", \"negatives\": " + std::to_string(f.negatives) +
         ", \"unreadable\": " + std::to_string(f.unreadable) +
         ", \"false_positives\": " + std::to_string(f.false_positives) +
         ", \"recall\": " + jsonNumber(f.recall) + ", \"precision\": " + jsonNumber(f.precision) +
         ", \"centre_error_median_px\": " + jsonNumber(f.centre_median_px) +
         ", \"centre_error_p95_px\": " + jsonNumber(f.centre_p95_px) +
         ", \"time_median_ms\": " + jsonNumber(f.time_median_ms) +
         ", \"misses\": " + jsonList(f.misses) +
         ", \"false_detections\": " + jsonList(f.false_detections) + "}";
}

bool writeJson(const std::string& path, const dv::HFigures& overall,
               const std::map<std::string, dv::HFigures>& by_source) {
  std::ofstream out(path);
  out << "{\"detector\": \"h\", \"overall\": " << jsonFigures(overall) << ", \"by_source\": {";
  bool first = true;
  for (const auto& [source, figures] : by_source) {
    out << (first ? "" : ", ") << jsonString(source) << ": " << jsonFigures(figures);
    first = false;
  }
  out << "}}\n";
  return static_cast<bool>(out);
}
}  // namespace

int main(int argc, char** argv) {
  std::string detector_name, labels_path, json_path, dir;
  std::string reference =
      dv::tools::defaultReference(DECK_LANDING_SOURCE_DATA_DIR, DECK_LANDING_INSTALL_DATA_DIR);
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if ((arg == "--detector" || arg == "--labels" || arg == "--json" || arg == "--reference") &&
        i + 1 < argc) {
      std::string& target = arg == "--detector" ? detector_name
                            : arg == "--labels" ? labels_path
                            : arg == "--json"   ? json_path
                                                : reference;
      target = argv[++i];
    } else if (arg == "-h" || arg == "--help") {
      usage();
      return 0;
    } else if (!arg.empty() && arg[0] != '-' && dir.empty()) {
      dir = arg;
    } else {
      std::fprintf(stderr, "eval_detector: unexpected argument '%s'\n", arg.c_str());
      usage();
      return 2;
    }
  }
  if (detector_name != "h" || labels_path.empty() || dir.empty()) {
    if (!detector_name.empty() && detector_name != "h")
      std::fprintf(stderr, "eval_detector: only --detector h has a label format\n");
    usage();
    return 2;
  }
  std::vector<dv::HLabel> labels;
  std::unique_ptr<dv::HSignDetector> detector;
  try {
    labels = dv::readHLabels(labels_path);
    detector = std::make_unique<dv::HSignDetector>(reference);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "eval_detector: %s\n", error.what());
    return 2;
  }
  const std::vector<dv::HOutcome> outcomes = dv::evaluateH(detector.get(), labels, dir);
  const dv::HFigures overall = dv::summarise(outcomes);
  const auto by_source = dv::summariseBySource(outcomes);
  std::printf("%-58s %4s %4s %4s %4s %6s %6s %4s %7s %7s  %s\n", "source", "yes", "hit", "part",
              "no", "recall", "prec", "fp", "med_px", "p95_px", "misses");
  for (const auto& [source, figures] : by_source)
    printRow(source, figures);
  printRow("ALL", overall);
  if (!overall.false_detections.empty())
    std::printf("false positives: %s\n", joined(overall.false_detections).c_str());
  std::printf("detect time median %.2f ms over %d images\n", overall.time_median_ms,
              overall.images - overall.unreadable);
  if (!json_path.empty() && !writeJson(json_path, overall, by_source)) {
    std::fprintf(stderr, "eval_detector: cannot write '%s'\n", json_path.c_str());
    return 2;
  }
  for (const dv::HOutcome& o : outcomes)
    if (!o.read)
      std::fprintf(stderr, "eval_detector: cannot read '%s/%s'\n", dir.c_str(), o.label.file.c_str());
  return overall.unreadable > 0 ? 1 : 0;
}
