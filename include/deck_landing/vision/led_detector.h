// The red-LED detector of the approach stage (paper Sec. 4.2): finds the pad's four red LEDs in a
// front-camera frame and reports the platform's pixel (u, v).
//
// Paper mode: a pixel is red when R > 150, G < 80 and B < 80, and the platform is the centroid of
// all red pixels (any other red light in view pulls it away: the paper's stated limitation).
// Pattern mode (default): the red regions (outer contours of the red mask) are the blobs; of every
// group of four, the one whose plane-induced homography from the pad's LED rectangle
// (LandingPad::ledCentres()) under a pinhole camera with the front camera's intrinsics explains it
// best wins: the best pose of the rectangle (IPPE) reprojects the four blobs to within a pixel or
// two, at a plausible distance, and the blobs are small against the rectangle's sides. The platform
// is the intersection of the group's diagonals, the exact image of the rectangle's centre. With
// fewer than four blobs the detector says so and falls back to a partial estimate. In a stream
// (`track`, pattern mode) the red mask is first made only around the last frames' LEDs, the whole
// frame when the four are not matched there, the track is young or a full search is due.
//
// ROS-free: OpenCV, Eigen and std only.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "deck_landing/geometry/front_camera.h"
#include "deck_landing/pad/landing_pad.h"
#include "deck_landing/params/field_list.h"
#include "deck_landing/vision/track.h"

namespace deck_landing {
namespace vision {

enum class LedMode {
  kPaper = 0,    ///< centroid of all red pixels (msg/LedDetection.msg MODE_PAPER)
  kPattern = 1,  ///< the four-blob group that fits the pad's LED rectangle (MODE_PATTERN)
};

struct LedDetectorParams {
  LedMode mode = LedMode::kPattern;
  int red_min = 150;                 ///< a red pixel has R above this [0-255]
  int green_max = 80;                ///< and G below this [0-255]
  int blue_max = 80;                 ///< and B below this [0-255]
  double min_blob_area_px = 1.0;     ///< smaller red components are noise [px^2]
  double max_blob_area_px = 5000.0;  ///< larger red components are not an LED [px^2]
  int max_blobs = 10;  ///< pattern mode: the largest blobs grouped, 4-12 (C(n, 4) groups) [-]
  double max_reprojection_error_px = 1.0;  ///< pattern mode: largest residual of the four blobs
                                           ///< against the best rectangle pose (score 1) [px]
  double max_blob_area_ratio = 8.0;     ///< pattern mode: largest over smallest blob of a group [-]
  double max_blob_size_fraction = 0.6;  ///< pattern mode: blob diameter over shortest side [-]
  double min_range_m = 0.3;             ///< pattern mode: nearest plausible pad distance [m]
  double max_range_m = 15.0;            ///< pattern mode: farthest plausible pad distance [m]
  /// Pattern mode: track, then search: the red mask and its blobs first only around where the
  /// last frames put the LEDs, the whole frame when the four are not matched there.
  bool track = true;
  int track_min_age_frames = 2;  ///< the region search once matched this many frames in a row
  int track_full_search_every_frames = 10;  ///< a whole-frame search at least this often [frames]

  /// True when every field is within its bounds (fieldList()) and each most is not below its
  /// least; otherwise false and `why` names the field, by its parameter.
  bool isValid(std::string* why = nullptr) const;
};

/// The one list of the fields of `params`, by their parameters' names (config/led_detector.yaml
/// and cfg/LedDetector.cfg), with units and bounds: the nodelet loads and reconfigures through it,
/// isValid() applies its bounds, test_vision_config checks the YAML file against it.
params::FieldList fieldList(LedDetectorParams& params);

struct LedBlobResult {
  double u_px = 0.0;      ///< blob centre, column [px]
  double v_px = 0.0;      ///< blob centre, row [px]
  double area_px2 = 0.0;  ///< blob area [px^2]
};

/// What one frame gave; fields as msg/LedDetection.msg.
struct LedResult {
  LedMode mode = LedMode::kPattern;
  bool found = false;                ///< (u, v) is an estimate of the platform
  double u_px = 0.0;                 ///< platform, column [px]
  double v_px = 0.0;                 ///< platform, row [px]
  std::vector<LedBlobResult> blobs;  ///< pattern: the blobs used (in pad LED order when matched);
                                     ///< paper: the red regions
  bool pattern_matched = false;      ///< four blobs fit the LED rectangle
  double score = 0.0;                ///< pattern: reprojection error over max_reprojection_error_px
                                     ///< [0, 1], 1 for a partial fall-back;
                                     ///< paper: fraction of the image that is red [0, 1]
  double range_m = 0.0;  ///< pattern, matched: distance from the lens to the pad centre [m]
};

class LedDetector {
 public:
  using Params = LedDetectorParams;
  using Result = LedResult;

  /// Throws std::invalid_argument naming a bad field of `params`, `camera` or `pad`.
  explicit LedDetector(const LedDetectorParams& params = {},
                       const geometry::FrontCameraModel& camera = {},
                       const pad::LandingPad& pad = {});

  /// Replaces the parameters; throws std::invalid_argument naming a bad field (old ones kept).
  void setParams(const LedDetectorParams& params);
  const LedDetectorParams& params() const { return params_; }

  /// Detects the LEDs in the CV_8UC3 BGR `image`, frames in their order (with `track`, around
  /// the last frames' LEDs first). Returns result->found. Throws std::invalid_argument for an
  /// empty image or another type. Reuses internal buffers.
  bool detect(const cv::Mat& image, LedResult* result);
  /// The same over the whole frame, whatever the track (it is updated).
  bool detectFullFrame(const cv::Mat& image, LedResult* result);
  /// Forgets the track: the next frame is searched whole.
  void resetTrack() { track_ = Track(); }
  /// How the last detect() searched.
  using Search = SearchKind;
  Search lastSearch() const { return last_search_; }

  /// The last frame's red mask (255 = red) for debug displays.
  const cv::Mat& redMask() const { return mask_; }

  /// Draws `result` (blobs, the matched quadrilateral, the platform) onto the BGR `canvas`.
  static void drawResult(const LedResult& result, cv::Mat* canvas);

 private:
  struct Blob {
    cv::Point2d centre;
    double area = 0.0;
  };
  struct Track {
    TrackState state;
    cv::Rect2d leds_box_px;  // around the four LED blobs' centres [px]
    double blob_radius_px = 0.0;  // of the largest of them [px]
  };
  void fullSearch(const cv::Mat& image, LedResult* result);
  bool trackedSearch(const cv::Mat& image, LedResult* result);
  void updateTrack(const cv::Size& size, bool full, const LedResult& result);
  /// The blobs of mask_ within `roi` (the whole mask by default); blobs touching `roi`'s edge
  /// inside the image are cut by it and left out.
  void findBlobs(const cv::Rect& roi = cv::Rect());
  void detectPaper(LedResult* result);
  void detectPattern(LedResult* result);
  /// Shape error of four blobs in cyclic order against the LED rectangle (pinhole test); a
  /// negative value when the group is implausible. `shift` < 2 maps image corner i to LED
  /// (i + shift) % 4, `shift` >= 2 to LED (shift - i) % 4.
  double groupError(const cv::Point2d (&corners)[4], const double (&areas)[4], int* shift,
                    double* range_m) const;
  void detectPartial(int n, LedResult* result) const;
  bool convexOrder(const int (&group)[4], int (&order)[4]) const;
  bool bestGroup(int n, int (&best)[4], int* shift, double* error, double* range_m) const;

  LedDetectorParams params_;
  geometry::FrontCameraModel camera_;
  pad::LandingPad pad_;
  cv::Matx33d camera_matrix_;
  cv::Point2f leds_m_[4];  // LandingPad::ledCentres() [m]
  // groupError's corner assignments s and s + 1 that a view of the plate's front can give: 0 or 2.
  int first_front_assignment_ = 0;

  // Per-frame buffers, kept so that a frame allocates nothing once sizes settle.
  cv::Mat mask_;
  std::vector<std::vector<cv::Point>> contours_;
  std::vector<Blob> blobs_;
  Track track_;
  Search last_search_ = Search::kFullFrame;
  // Mutable scratch of the const pinhole test.
  mutable std::vector<cv::Point3f> object_points_;
  mutable std::vector<cv::Point2f> image_points_, projected_;
  mutable cv::Mat rvec_, tvec_;
};

}  // namespace vision
}  // namespace deck_landing
