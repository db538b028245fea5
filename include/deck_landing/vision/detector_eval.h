// Evaluation of the H-sign detector on labelled images: the label file format (the columns of
// real-h-dev's labels.csv, see docs/vision.md), the per-image outcome and the per-source and overall
// figures (recall, precision, centre error median and 95th percentile, misses). Shared by the
// eval_detector tool and the tests. ROS-free: OpenCV and std only.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "deck_landing/vision/h_sign_detector.h"

namespace deck_landing {
namespace vision {

/// What a label says is in an image.
enum class HVisibility { kYes, kPartial, kNo };

/// One row of the label file.
struct HLabel {
  std::string file;        ///< image file name, relative to the image directory
  std::string source;      ///< where the image comes from (the source_repo column)
  HVisibility visibility = HVisibility::kNo;
  double centre_u_px = 0.0;  ///< H centre, column [px] (yes and partial)
  double centre_v_px = 0.0;  ///< H centre, row [px]
  double height_px = 0.0;    ///< length of the H's bars in the image [px]
  double angle_deg = 0.0;    ///< bar direction, clockwise from upright, (-90, 90] [deg]
  bool synthetic = false;    ///< not a photograph
};

/// Reads a label file with a header row naming at least file, source_repo, h_visible, center_u,
/// center_v and h_height_px (any order; fields may be double-quoted, "" inside quotes is a quote).
/// Throws std::runtime_error naming the file and the line on a missing column or a bad value.
std::vector<HLabel> readHLabels(const std::string& path);

/// The centre tolerance of a label: max(8 px, a quarter of the H's height) [px].
double centreTolerancePx(const HLabel& label);

/// What the detector did on one labelled image.
struct HOutcome {
  HLabel label;
  bool read = true;            ///< the image could be read
  bool found = false;          ///< the detector reported an H
  double centre_error_px = 0;  ///< distance of the reported centre from the label's [px]
  bool correct = false;        ///< found within the tolerance on a yes or partial image
  double time_ms = 0.0;        ///< detect() time [ms]
};

/// Figures over a set of outcomes.
struct HFigures {
  int images = 0, positives = 0, partials = 0, negatives = 0, unreadable = 0;
  int hits = 0;             ///< yes images found within the tolerance
  int partial_hits = 0;     ///< partial images found within the tolerance
  int false_positives = 0;  ///< found on a no image, or found away from the labelled H
  double recall = 0.0;      ///< hits / positives [-]
  double precision = 1.0;   ///< correct detections / all detections [-] (1 with none)
  double centre_median_px = 0.0;  ///< centre error over the yes images found [px]
  double centre_p95_px = 0.0;     ///< its 95th percentile (nearest rank) [px]
  double time_median_ms = 0.0;    ///< detect() time [ms]
  std::vector<std::string> misses;           ///< yes images not found within the tolerance
  std::vector<std::string> false_detections;  ///< files with a false positive
};

/// Runs `detector` on every labelled image in `image_dir`.
std::vector<HOutcome> evaluateH(HSignDetector* detector, const std::vector<HLabel>& labels,
                                const std::string& image_dir);

/// The figures of `outcomes`.
HFigures summarise(const std::vector<HOutcome>& outcomes);

/// The figures of each source, by source name.
std::map<std::string, HFigures> summariseBySource(const std::vector<HOutcome>& outcomes);

/// The value below which `fraction` of `values` lie (nearest rank); 0 when empty.
double percentile(std::vector<double> values, double fraction);

}  // namespace vision
}  // namespace deck_landing
