// The 'H'-sign detector of the landing stage (paper Sec. 5.1, Fig. 15): finds the pad's black H in
// a bottom-camera frame and reports its centre (u, v) and its axis angle gamma.
//
// Per frame, as the paper: gray -> binarise (fixed threshold as the paper; Otsu by default so that
// lighting changes do not break it) -> de-noise (opening) -> findContours -> drop contours
// too small to be the H -> matchShapes against the reference H (threshold 0.5; the smallest score
// wins) -> minAreaRect. Cheap additions reject H-like clutter and make the result exact:
//   - a candidate touching the image border is cut (its centre would be wrong) and is skipped;
//   - each candidate is re-extracted at its own Otsu level, where only ink and plate are seen (the
//     frame's level also splits plate from background and may fatten the H), and must have no
//     hole (A, B, D, O, ...);
//   - its 12 corners (lines fitted to the edges at sub-pixel gray-level crossings, intersected) must
//     map onto the pad's H outline by a homography that keeps every corner convex or reflex as in
//     the H, with a small residual (E, X, +, T, ... fail);
//   - (u, v) is the image of the H centre under that homography and gamma the direction of the
//     image of the H's axis: under a 20 degree tilt the rectangle's centre is several pixels off.
//
// ROS-free: OpenCV, Eigen and std only.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "deck_landing/pad/landing_pad.h"

namespace deck_landing {
namespace vision {

/// How the gray image is split into H (dark) and background (bright).
enum class ThresholdMode {
  kFixed = 0,     ///< the paper's fixed gray level (`fixed_threshold`)
  kOtsu = 1,      ///< Otsu's threshold of the whole frame (default)
  kAdaptive = 2,  ///< local mean minus `adaptive_offset` over `adaptive_block_px`
};

struct HSignDetectorParams {
  ThresholdMode threshold_mode = ThresholdMode::kOtsu;
  int fixed_threshold = 100;      ///< kFixed: gray levels below this are H [0-255]
  int adaptive_block_px = 151;    ///< kAdaptive: neighbourhood side, odd, >= 3 [px]
  double adaptive_offset = 10.0;  ///< kAdaptive: a pixel is H when darker than mean - offset [gray]
  int morph_kernel_px = 3;        ///< side of the opening's square kernel; 1 disables it [px]
  double min_contour_area_px = 150.0;      ///< contours smaller than this cannot be the H [px^2]
  double max_contour_area_fraction = 0.5;  ///< nor larger than this fraction of the frame [0-1]
  double match_threshold = 0.5;  ///< matchShapes (CONTOURS_MATCH_I1) distance for a match [-]
  double max_corner_error_fraction = 0.04;  ///< largest corner reprojection error of the H's
                                            ///< homography fit over the H's rectangle diagonal [-]
  int border_margin_px = 1;  ///< a candidate closer than this to the border is cut [px]

  /// True when every field is in range; otherwise false and `why` names the field.
  bool isValid(std::string* why = nullptr) const;
};

/// What one frame gave. Angles follow msg/HSignDetection.msg.
struct HSignResult {
  bool found = false;
  double u_px = 0.0;  ///< H centre, column [px]
  double v_px = 0.0;  ///< H centre, row [px]
  /// gamma: angle from the image's v axis to the H's axis (its bars), positive toward +u, in
  /// (-pi/2, pi/2] [rad]. The H is symmetric: gamma + pi is equally valid.
  double angle_rad = 0.0;
  double match_score = 0.0;          ///< matchShapes distance of the chosen contour [-]
  double contour_area_px2 = 0.0;     ///< area of the chosen contour [px^2]
  double rect_length_px = 0.0;       ///< minAreaRect side along the H's axis [px]
  double rect_width_px = 0.0;        ///< minAreaRect side across the H's axis [px]
  cv::RotatedRect rect;              ///< the chosen contour's minimum-area rectangle [px]
  std::vector<cv::Point> contour;    ///< the chosen contour [px]
  std::vector<cv::Point2f> corners;  ///< its 12 refined corners, in hOutline() order [px]
};

class HSignDetector {
 public:
  using Params = HSignDetectorParams;
  using Result = HSignResult;

  /// Extracts the reference contour from the image file `reference_path` (black H on white, as
  /// data/h_reference.png). Throws std::runtime_error naming the path when the file is missing,
  /// unreadable or holds no H; std::invalid_argument when `params` or `pad` is invalid.
  HSignDetector(const std::string& reference_path, const HSignDetectorParams& params = {},
                const pad::LandingPad& pad = {});
  /// The same from an image in memory (8-bit gray or BGR).
  HSignDetector(const cv::Mat& reference, const HSignDetectorParams& params = {},
                const pad::LandingPad& pad = {});

  /// Replaces the parameters; throws std::invalid_argument naming a bad field (old ones kept).
  void setParams(const HSignDetectorParams& params);
  const HSignDetectorParams& params() const { return params_; }

  /// Detects the H in `image` (CV_8UC3 BGR or CV_8UC1 gray, any size). Returns result->found.
  /// Throws std::invalid_argument for an empty image or another type. Reuses internal buffers:
  /// after the first frames of a size it allocates nothing but the result's vectors' growth.
  bool detect(const cv::Mat& image, HSignResult* result);

  /// The reference H contour [px of the reference image].
  const std::vector<cv::Point>& referenceContour() const { return reference_contour_; }
  /// The last frame's binary image (255 = dark, H candidates) for debug displays.
  const cv::Mat& binaryImage() const { return binary_; }

  /// Draws `result` (contour, rectangle, centre and axis) onto the BGR image `canvas`.
  static void drawResult(const HSignResult& result, cv::Mat* canvas);

 private:
  void setReference(const cv::Mat& reference);
  bool refineCandidate(const cv::Mat& gray, const std::vector<cv::Point>& contour,
                       std::vector<cv::Point>* refined, double* level);
  bool fitHomography(const cv::Mat& gray, const std::vector<cv::Point>& contour, double level,
                     HSignResult* result);

  HSignDetectorParams params_;
  pad::LandingPad pad_;
  std::vector<cv::Point> reference_contour_;
  std::vector<cv::Point2f> outline_m_;  // the pad's H outline, hOutline() order [m]

  // Per-frame buffers, kept so that a frame allocates nothing once sizes settle.
  cv::Mat gray_, binary_, kernel_;
  std::vector<std::vector<cv::Point>> contours_;
  std::vector<cv::Vec4i> hierarchy_;
  std::vector<std::pair<double, int>> candidates_;  // (match score, contour index)
  cv::Mat roi_binary_;
  std::vector<std::vector<cv::Point>> local_contours_;
  std::vector<cv::Vec4i> local_hierarchy_;
  std::vector<std::vector<cv::Point>> refined_;  // candidates re-extracted at their own level
  std::vector<double> refined_levels_;           // their Otsu levels [gray]
  int refined_count_ = 0;
  std::vector<cv::Point> polygon_;
  std::vector<int> vertex_index_;
  std::vector<cv::Vec4f> lines_;
  std::vector<cv::Point> edge_points_;
  std::vector<cv::Point2f> edge_subpixel_;
  std::vector<cv::Point2f> corners_;
  std::vector<cv::Point2f> ordered_;
};

}  // namespace vision
}  // namespace deck_landing
