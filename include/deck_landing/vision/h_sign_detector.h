// The 'H'-sign detector of the landing stage (paper Sec. 5.1, Fig. 15): finds an H landing sign in
// a bottom-camera frame and reports its centre (u, v) and its bar direction gamma.
//
// The paper binarises at a fixed level, takes the contours and keeps the one cv::matchShapes finds
// closest to a reference H. That finds only the reference's H, dark on light, and loses it as soon
// as a seam crosses the plate. Here, per frame:
//   1. Binarisations (passes), the configured one first (the paper's fixed level, Otsu's level of
//      the frame by default, or an adaptive one; dark H on a light plate, as the configured pad):
//      the configured one is first run at half resolution (2x2 means: a quarter of the pixels to
//      binarise and trace, each candidate's region still taken from the full-resolution image),
//      then at full resolution for a small H;
//      when it finds no H, the same level for a light H on a dark pad, Otsu's level of the
//      smallest and of the largest of B, G, R (a white H on a green, blue or orange pad; a black
//      one on yellow), local-mean thresholds for uneven light, and Otsu's level with an opening
//      and a closing that cut off thin lines crossing the pad or bridge the gaps they cut into the
//      H. The first pass that finds an H ends the search, so the configured pad costs one pass.
//   2. Candidates: outer contours of a plausible size, clear of the image border (a cut H would be
//      misplaced: it is not reported), without large holes, as solid as an H (no rectangle).
//   3. Each candidate is re-extracted around itself at its own Otsu level (only ink and plate are
//      seen there), magnified when small, and must be an H by shape (vision/h_shape.h): 12 corners
//      whose convex/reflex sequence is an H's (perspective keeps it; E, F, T, U, X, + fail), and,
//      measured in the H's plane, bars, crossbar and outline within HShapeLimits. The corners are
//      sub-pixel: lines fitted to each edge's gray-level crossings, intersected.
//   4. (u, v) is where the diagonals of the H's outer quadrilateral cross, gamma the direction to
//      the vanishing point of the bars' outer edges: exact under perspective, and independent of
//      the H's proportions. Of several H's, the one closest to the model, and to the configured
//      pad's proportions (the prior), wins.
//   5. Track, then search (`track`): in a stream, the next frame is first searched only where the
//      last H moved to (its box, with the pass and region source that found it); the whole frame
//      when the track is young, every track_full_search_every_frames frames, or when the H is not
//      there (in the same frame).
//
// ROS-free: OpenCV, Eigen and std only.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "deck_landing/pad/landing_pad.h"
#include "deck_landing/params/field_list.h"
#include "deck_landing/vision/h_shape.h"
#include "deck_landing/vision/track.h"

namespace deck_landing {
namespace vision {

/// How the gray image is split into H (dark) and background (bright).
enum class ThresholdMode {
  kFixed = 0,     ///< the paper's fixed gray level (`fixed_threshold`)
  kOtsu = 1,      ///< Otsu's threshold of the whole frame (default)
  kAdaptive = 2,  ///< local mean minus `adaptive_offset` over `adaptive_block_px`
};

struct HSignDetectorParams {
  ThresholdMode threshold_mode = ThresholdMode::kOtsu;  ///< the first pass's binarisation
  int fixed_threshold = 100;      ///< kFixed: gray levels below this are H [0-255]
  int adaptive_block_px = 151;    ///< kAdaptive: neighbourhood side, odd, >= 3 [px]
  double adaptive_offset = 10.0;  ///< kAdaptive: a pixel is H when darker than mean - offset [gray]
  int morph_kernel_px = 3;        ///< side of the first pass's opening; 1 disables it [px]
  /// Search the other passes (light H, local thresholds, line removal) when the first finds no H.
  bool search_all_passes = true;
  double min_contour_area_px = 40.0;       ///< contours smaller than this cannot be the H [px^2]
  double max_contour_area_fraction = 0.5;  ///< nor larger than this fraction of the frame [0-1]
  int border_margin_px = 1;  ///< a candidate closer than this to the border is cut [px]
  HShapeLimits shape;        ///< what is still an H (vision/h_shape.h)
  /// Track, then search: look for the H first around where the last frames put it (the last
  /// pass's region extraction on the predicted box only), over the whole frame when that fails.
  bool track = true;
  /// The region search only once the H was found in this many frames in a row (its motion is
  /// known from the last two) [frames].
  int track_min_age_frames = 2;
  /// A full-frame search at least every this many frames while tracking: another, better H, or
  /// a pass that now sees the H better, is not missed for longer [frames].
  int track_full_search_every_frames = 10;
  /// After a frame without the H, detect() runs the passes beyond the first (search_all_passes)
  /// only on every this many frames, the first pass alone on the others: a frame without the H
  /// runs every pass, about twenty times a found H's cost, and a camera low over the deck or on
  /// it streams such frames. 1: every pass on every frame [frames].
  int all_passes_every_frames_after_miss = 4;

  /// True when every field is within its bounds (fieldList()), the two kernel sides are odd and
  /// the shape's limits are ordered; otherwise false and `why` names the field, by its parameter.
  bool isValid(std::string* why = nullptr) const;
};

/// The one list of the fields of `params`, by their parameters' names (config/h_sign_detector.yaml
/// and cfg/HSignDetector.cfg), with units and bounds: the nodelet loads and reconfigures through
/// it, isValid() applies its bounds, test_vision_config checks the YAML file against it.
params::FieldList fieldList(HSignDetectorParams& params);

/// What one frame gave. Angles follow msg/HSignDetection.msg.
struct HSignResult {
  bool found = false;
  double u_px = 0.0;  ///< H centre, column [px]
  double v_px = 0.0;  ///< H centre, row [px]
  /// gamma: angle from the image's v axis to the H's axis (its bars), positive toward +u, in
  /// (-pi/2, pi/2] [rad]. The H is symmetric: gamma + pi is equally valid.
  double angle_rad = 0.0;
  bool light_on_dark = false;        ///< the H is lighter than its surround
  double match_score = 0.0;          ///< matchShapes distance to the reference H (informative) [-]
  double contour_area_px2 = 0.0;     ///< area of the chosen contour [px^2]
  double rect_length_px = 0.0;       ///< minAreaRect side along the H's axis [px]
  double rect_width_px = 0.0;        ///< minAreaRect side across the H's axis [px]
  HShape shape;                      ///< the H's measured proportions
  cv::RotatedRect rect;              ///< the chosen contour's minimum-area rectangle [px]
  std::vector<cv::Point> contour;    ///< the chosen contour [px]
  std::vector<cv::Point2f> corners;  ///< its 12 refined corners, in hOutline() order [px]
};

/// One binarisation of the frame: which level, which polarity, which clean-up.
struct HPass {
  enum class Level { kConfigured, kOtsu, kLocalWide, kLocalNarrow } level = Level::kConfigured;
  bool light = false;  ///< look for a light H on a dark surround
  /// > 1: an opening of this side: removes specks, and thin lines of the H's polarity that
  /// would join it to its surround; else none [px].
  int open_px = 0;
  /// > 1: also a closing of this side: bridges thin lines of the other polarity that cut the H;
  /// else none [px].
  int close_px = 0;
  bool close_first = false;  ///< the closing before the opening
  /// Which image of a colour frame: luminance, or the smallest or largest of B, G, R (a white H
  /// on a green, blue or orange pad stands out in the smallest: the pad's colour is dark in one
  /// channel; a black H on a yellow one in the largest).
  enum class Channel { kGray, kMinRgb, kMaxRgb } channel = Channel::kGray;
  /// The candidates from the image at half resolution (2x2 means), without opening or closing;
  /// each region still re-extracted from the full-resolution image, with the pass's opening and
  /// closing. A quarter of the pixels to binarise and trace; a small H's bars are blurred away.
  bool half_resolution = false;
};

/// Applies `pass`'s opening and closing to `binary` in place, their sides times `scale`.
void applyMorphology(const HPass& pass, double scale, cv::Mat* binary);

/// The PNG file `path` (any: grey, palette, colour, 16-bit) as an 8-bit grey image, the luminance
/// cv::cvtColor computes; an empty image with `*why` set when it is missing or not a PNG.
cv::Mat readGreyPng(const std::string& path, std::string* why = nullptr);

class HSignDetector {
 public:
  /// Where a candidate's region is re-extracted from (examineCandidate() tries them in order).
  enum class RegionSource {
    kBoxOtsu,    ///< Otsu's level of the candidate's box
    kPassLevel,  ///< the pass's level (a local pass: between its H and surround means)
    kPassMask,   ///< a local pass's own binary image
    /// Otsu's level of the box, then a closing and an opening by a disc of a tenth of the box's
    /// shorter side: lines thinner than that (seams, ropes, markings) bridged or cut off
    /// whatever the frame's size; an H's strokes are wider.
    kBoxOtsuNoLines,
  };
  using Params = HSignDetectorParams;
  using Result = HSignResult;

  /// Reads the reference H from the PNG file `reference_path` (black H on white, as
  /// data/h_reference.png): it gives match_score. Throws std::runtime_error naming the path when
  /// the file is missing, unreadable or holds no H; std::invalid_argument when `params` or `pad`
  /// is invalid. `pad` is the prior: of several H's, the one of its proportions wins.
  HSignDetector(const std::string& reference_path, const HSignDetectorParams& params = {},
                const pad::LandingPad& pad = {});
  /// The same from an image in memory (8-bit gray or BGR).
  HSignDetector(const cv::Mat& reference, const HSignDetectorParams& params = {},
                const pad::LandingPad& pad = {});

  /// Replaces the parameters; throws std::invalid_argument naming a bad field (old ones kept).
  void setParams(const HSignDetectorParams& params);
  const HSignDetectorParams& params() const { return params_; }

  /// Detects the H in `image` (CV_8UC3 BGR or CV_8UC1 gray, any size), frames in their order:
  /// with `track`, around the H of the last frames first, else (or when it is not found there)
  /// over the whole frame. Returns result->found. Throws std::invalid_argument for an empty
  /// image or another type. Reuses internal buffers.
  bool detect(const cv::Mat& image, HSignResult* result);
  /// The same over the whole frame, whatever the track (it is updated).
  bool detectFullFrame(const cv::Mat& image, HSignResult* result);
  /// Forgets the track: the next frame is searched whole (a jump in time, another camera).
  void resetTrack();
  /// How the last detect() searched.
  using Search = SearchKind;
  Search lastSearch() const { return last_search_; }

  /// The passes a full search runs on a frame of `size`, in order: the first pass (at half and
  /// at full resolution) and, with `all` (and search_all_passes), the others.
  std::vector<HPass> passes(const cv::Size& size, bool all = true) const;

  /// Examines one candidate region (an outer contour of a pass's binary image of `gray`): true
  /// and `result` filled when it is an H. Public for the tests of the steps.
  bool examineCandidate(const cv::Mat& gray, const std::vector<cv::Point>& contour,
                        const HPass& pass, HSignResult* result);
  /// The same for a candidate's bounding box [px of `gray`].
  bool examineBox(const cv::Mat& gray, const cv::Rect& box, const HPass& pass, HSignResult* result);

  /// The reference H contour [px of the reference image].
  const std::vector<cv::Point>& referenceContour() const { return reference_contour_; }
  /// The last full-resolution pass's binary image (255 = H candidates) for debug displays.
  const cv::Mat& binaryImage() const { return binary_; }
  /// Passes the last detect() ran.
  int lastPassCount() const { return last_pass_count_; }
  /// Receives one line per candidate examined: the pass, the candidate's box and why it is no H
  /// (or that it is one). Empty (the default) costs nothing. For `detect_image --explain`.
  void setTrace(std::function<void(const std::string&)> trace) { trace_ = std::move(trace); }

  /// Draws `result` (contour, rectangle, centre and axis) onto the BGR image `canvas`.
  static void drawResult(const HSignResult& result, cv::Mat* canvas);

 private:
  struct Track {
    TrackState state;
    std::vector<cv::Point2f> corners_px;  // the last H's 12 corners [px]
    HPass pass;                           // the pass and region source that found it
    RegionSource source = RegionSource::kBoxOtsu;
  };
  bool fullSearch(const cv::Mat& image, HSignResult* result, bool all_passes = true);
  bool trackedSearch(const cv::Mat& image, HSignResult* result);
  void updateTrack(const cv::Size& size, bool full, const HSignResult& result);
  cv::Rect regionAround(const cv::Rect& box, const cv::Size& size) const;
  const cv::Mat& channelRegion(const cv::Mat& image, HPass::Channel channel, const cv::Rect& roi);
  bool plausibleOutline(const cv::Size& size) const;
  double matchScore(const std::vector<cv::Point>& outline) const;
  void setReference(const cv::Mat& reference);
  void binarise(const cv::Mat& gray, const HPass& pass, cv::Mat* binary);
  const cv::Mat& halfResolution(const cv::Mat& source);
  bool plausibleCandidate(int index, const cv::Size& size, double scale) const;
  bool searchPass(const cv::Mat& gray, const HPass& pass, HSignResult* best, double* best_score);
  bool extractRegion(const cv::Mat& gray, const cv::Rect& box, const HPass& pass,
                     RegionSource source, double* level);
  bool examineRegion(const HPass& pass, double level, HSignResult* result);
  bool examineCorners(const HPass& pass, double level);
  bool globalLevel(const HPass& pass, double* level) const;
  double regionLevel(const cv::Mat& gray, const cv::Rect& box, const cv::Rect2d& scaled,
                     const HPass& pass, RegionSource source);
  void refineCorners(const std::vector<cv::Point>& outline, const std::vector<int>& vertices,
                     double level);
  void note(const HPass& pass, const std::string& what) const;
  double priorScore(const HShape& shape) const;
  void fillResult(const HPass& pass, HSignResult* result);

  HSignDetectorParams params_;
  pad::LandingPad pad_;
  std::vector<cv::Point> reference_contour_;
  double reference_hu_[7] = {0, 0, 0, 0, 0, 0, 0};  // its Hu moments (match_score)
  const cv::Mat& channelImage(const cv::Mat& image, HPass::Channel channel);
  double otsu_level_ = 0.0;                      // Otsu's level of the current pass's image [gray]
  double channel_otsu_[3] = {-1.0, -1.0, -1.0};  // of each channel image, < 0 before computed
  cv::Mat min_rgb_, max_rgb_;                    // the colour passes' images
  std::vector<cv::Mat> planes_;
  int last_pass_count_ = 0;
  Track track_;
  int frames_missed_ = 0;  // detect() calls in a row that found no H, modulo the every-pass period
  bool tracking_ = false;  // a tracked search is under way (its region is tighter)
  Search last_search_ = Search::kFullFrame;
  // What found the candidate being examined, and the best one of the frame.
  RegionSource candidate_source_ = RegionSource::kBoxOtsu, best_source_ = RegionSource::kBoxOtsu;
  HPass best_pass_;

  // Per-frame buffers, kept so that a frame allocates little once sizes settle.
  std::function<void(const std::string&)> trace_;
  cv::Rect current_box_;  // the candidate being examined [px]
  cv::Mat gray_, binary_;
  cv::Mat half_, half_binary_;  // a half-resolution pass's image and binary image
  std::vector<std::vector<cv::Point>> contours_;
  std::vector<cv::Vec4i> hierarchy_;
  std::vector<cv::Point> hull_;
  std::vector<std::pair<double, int>> ranked_;      // (notch depth, contour index) of a pass
  std::vector<std::pair<int, cv::Rect>> examined_;  // (image and polarity, box) already examined
  // The candidate being examined, in its region's (magnified) pixels.
  cv::Rect roi_;
  double roi_scale_ = 1.0;  // region pixels per image pixel
  cv::Mat roi_buffer_, roi_gray_, roi_binary_;
  std::vector<std::vector<cv::Point>> local_contours_;
  std::vector<cv::Vec4i> local_hierarchy_;
  std::vector<cv::Point> outline_;
  double outline_area_px2_ = 0.0;  // its area, taken once for the four tests that read it [px^2]
  std::vector<cv::Point> turns_;   // the result contour's turning points (its rectangle)
  std::vector<int> vertex_index_;
  std::vector<cv::Vec4f> lines_;
  std::vector<cv::Point> edge_points_;
  std::vector<cv::Point2f> edge_subpixel_;
  std::vector<cv::Point2f> corners_;
  std::vector<cv::Point2f> ordered_;
  HPose pose_;
  HShape shape_;
  HSignResult candidate_;  // the candidate being examined
};

}  // namespace vision
}  // namespace deck_landing
