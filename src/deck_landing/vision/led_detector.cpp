#include "deck_landing/vision/led_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace vision {

namespace {
using params::fail;

double cross(const cv::Point2d& a, const cv::Point2d& b) {
  return a.x * b.y - a.y * b.x;
}

// Intersection of the lines a0-a1 and b0-b1; false when they are (nearly) parallel.
bool intersect(const cv::Point2d& a0, const cv::Point2d& a1, const cv::Point2d& b0,
               const cv::Point2d& b1, cv::Point2d* at) {
  const cv::Point2d da = a1 - a0, db = b1 - b0;
  const double denominator = cross(da, db);
  if (std::abs(denominator) < 1e-9)
    return false;
  *at = a0 + da * (cross(b0 - a0, db) / denominator);
  return true;
}

// The paper's red rule (Sec. 4.2), R > red_min, G < green_max and B < blue_max, as a 0/255 mask
// of the BGR image's size written into *mask (a region of a larger mask is written in place).
// The bounds are bytes (LedDetectorParams::isValid). cv::inRange on three channels took half of
// the whole LED search; OpenCV's SIMD intrinsics test the deinterleaved channels many pixels at a
// time, the same rule bit for bit.
void writeRedMask(const cv::Mat& bgr, int red_min, int green_max, int blue_max, cv::Mat* mask) {
  mask->create(bgr.size(), CV_8UC1);
  for (int row = 0; row < bgr.rows; ++row) {
    const uchar* pixel = bgr.ptr<uchar>(row);
    uchar* out = mask->ptr<uchar>(row);
    int col = 0;
#if CV_SIMD
    const cv::v_uint8 red_floor = cv::vx_setall_u8(static_cast<uchar>(red_min));
    const cv::v_uint8 green_ceiling = cv::vx_setall_u8(static_cast<uchar>(green_max));
    const cv::v_uint8 blue_ceiling = cv::vx_setall_u8(static_cast<uchar>(blue_max));
    const int lanes = cv::v_uint8::nlanes;
    for (; col + lanes <= bgr.cols; col += lanes) {
      cv::v_uint8 b, g, r;
      cv::v_load_deinterleave(pixel + 3 * col, b, g, r);
      cv::v_store(out + col, (r > red_floor) & (g < green_ceiling) & (b < blue_ceiling));
    }
#endif
    for (; col < bgr.cols; ++col) {
      const uchar* p = pixel + 3 * col;
      out[col] = (p[2] > red_min && p[1] < green_max && p[0] < blue_max) ? 255 : 0;
    }
  }
}
}  // namespace

params::FieldList fieldList(LedDetectorParams& p) {
  using params::Bounds;
  return {
      params::enumeration("mode", p.mode, Bounds::within(0, 1), "0 paper, 1 pattern"),
      params::integer("red_min", p.red_min, "-", Bounds::within(0, 254),
                      "a red pixel has R above this [0-255]"),
      params::integer("green_max", p.green_max, "-", Bounds::within(1, 255),
                      "and G below this [0-255]"),
      params::integer("blue_max", p.blue_max, "-", Bounds::within(1, 255),
                      "and B below this [0-255]"),
      params::real("min_blob_area_px", p.min_blob_area_px, "px^2", Bounds::nonNegative(),
                   "smaller red components are noise"),
      params::real("max_blob_area_px", p.max_blob_area_px, "px^2", Bounds::nonNegative(),
                   "larger red components are not an LED; not below min_blob_area_px"),
      params::integer("max_blobs", p.max_blobs, "-", Bounds::within(4, 12),
                      "pattern mode: the largest blobs grouped (C(n, 4) groups)"),
      params::real("max_reprojection_error_px", p.max_reprojection_error_px, "px",
                   Bounds::positive(),
                   "pattern mode: largest residual of the four blobs against the best pose"),
      params::real("max_blob_area_ratio", p.max_blob_area_ratio, "-", Bounds::atLeast(1.0),
                   "pattern mode: largest over smallest blob of a group"),
      params::real("max_blob_size_fraction", p.max_blob_size_fraction, "-",
                   Bounds::aboveUpTo(0.0, 1.0),
                   "pattern mode: blob diameter over the group's shortest side"),
      params::real("min_range_m", p.min_range_m, "m", Bounds::positive(),
                   "pattern mode: nearest plausible pad distance"),
      params::real("max_range_m", p.max_range_m, "m", Bounds::positive(),
                   "pattern mode: farthest plausible pad distance; above min_range_m"),
      params::boolean("track", p.track, "pattern mode: look around the last frames' LEDs first"),
      params::integer("track_min_age_frames", p.track_min_age_frames, "frames", Bounds::atLeast(1),
                      "the region search once matched this often in a row"),
      params::integer("track_full_search_every_frames", p.track_full_search_every_frames, "frames",
                      Bounds::atLeast(1), "a whole-frame search at least this often"),
  };
}

bool LedDetectorParams::isValid(std::string* why) const {
  LedDetectorParams p = *this;
  if (!params::checkFields(fieldList(p), why))
    return false;
  if (!(max_blob_area_px >= min_blob_area_px))
    return fail(why, "max_blob_area_px must not be below min_blob_area_px");
  if (!(max_range_m > min_range_m))
    return fail(why, "max_range_m must be above min_range_m");
  return true;
}

LedDetector::LedDetector(const LedDetectorParams& params, const geometry::FrontCameraModel& camera,
                         const pad::LandingPad& pad)
    : camera_(camera), pad_(pad) {
  std::string why;
  if (!camera_.isValid(&why))
    throw std::invalid_argument("LedDetector: camera: " + why);
  if (!pad_.isValid(&why))
    throw std::invalid_argument("LedDetector: pad: " + why);
  setParams(params);
  const Eigen::Matrix3d k = camera_.intrinsicMatrix();
  camera_matrix_ =
      cv::Matx33d(k(0, 0), k(0, 1), k(0, 2), k(1, 0), k(1, 1), k(1, 2), k(2, 0), k(2, 1), k(2, 2));
  object_points_.resize(4);
  image_points_.resize(4);
  const auto leds = pad_.ledCentres();
  for (int i = 0; i < 4; ++i)
    leds_m_[i] = cv::Point2f(static_cast<float>(leds[i].x()), static_cast<float>(leds[i].y()));
  // A view of the plate's front (the only side groupError accepts) keeps the LEDs' orientation in
  // pad (x, y): a camera on the axis, looking along +z, images x as u and y as v. The image corners
  // come in convex order of positive orientation, so only the two assignments of the LEDs' own
  // orientation can fit; the two mirrored ones would fit a view from behind.
  const double orientation =
      cross(cv::Point2d(leds_m_[1] - leds_m_[0]), cv::Point2d(leds_m_[2] - leds_m_[1]));
  first_front_assignment_ = orientation > 0.0 ? 0 : 2;
}

void LedDetector::setParams(const LedDetectorParams& params) {
  std::string why;
  if (!params.isValid(&why))
    throw std::invalid_argument("LedDetector: " + why);
  params_ = params;
  track_ = Track();  // matched with other parameters: search the next frame whole
}

namespace {
void checkImage(const cv::Mat& image) {
  if (image.empty() || image.type() != CV_8UC3)
    throw std::invalid_argument("LedDetector::detect: need a non-empty 8-bit BGR image");
}
}  // namespace

bool LedDetector::detect(const cv::Mat& image, LedResult* result) {
  checkImage(image);
  // Only the pattern mode has four LEDs to track.
  const bool may_track = params_.mode == LedMode::kPattern &&
                         track_.state.mayTrack(params_.track, params_.track_min_age_frames,
                                               params_.track_full_search_every_frames,
                                               image.size());
  last_search_ = searchWithTrack(
      may_track, [&] { return trackedSearch(image, result); }, [&] { track_ = Track(); },
      [&] { fullSearch(image, result); },
      [&](bool full) { updateTrack(image.size(), full, *result); });
  return result->found;
}

bool LedDetector::detectFullFrame(const cv::Mat& image, LedResult* result) {
  checkImage(image);
  last_search_ = Search::kFullFrame;
  fullSearch(image, result);
  updateTrack(image.size(), true, *result);
  return result->found;
}

namespace {
void clearResult(LedMode mode, LedResult* result) {
  result->mode = mode;
  result->found = false;
  result->pattern_matched = false;
  result->u_px = result->v_px = result->score = result->range_m = 0.0;
  result->blobs.clear();
}
}  // namespace

void LedDetector::fullSearch(const cv::Mat& image, LedResult* result) {
  clearResult(params_.mode, result);
  writeRedMask(image, params_.red_min, params_.green_max, params_.blue_max, &mask_);
  findBlobs();
  if (params_.mode == LedMode::kPaper) {
    detectPaper(result);
  } else {
    detectPattern(result);
  }
}

bool LedDetector::trackedSearch(const cv::Mat& image, LedResult* result) {
  // The last LEDs' box moved as they moved in the last frame, with a margin for the motion's
  // change and a quarter of the rectangle for its growth as the pad nears.
  const cv::Point2d motion = track_.state.motion();
  const cv::Rect2d& last = track_.leds_box_px;
  const double margin = 0.25 * std::max(last.width, last.height) + 2.0 * track_.blob_radius_px +
                        0.5 * cv::norm(motion) + 8.0;
  const cv::Rect roi =
      cv::Rect(cv::Point(static_cast<int>(std::floor(last.x + motion.x - margin)),
                         static_cast<int>(std::floor(last.y + motion.y - margin))),
               cv::Point(static_cast<int>(std::ceil(last.br().x + motion.x + margin)),
                         static_cast<int>(std::ceil(last.br().y + motion.y + margin)))) &
      cv::Rect(0, 0, image.cols, image.rows);
  if (roi.width < 4 || roi.height < 4)
    return false;
  clearResult(params_.mode, result);
  // The mask outside the region is empty (redMask() shows what was searched).
  mask_.create(image.size(), CV_8UC1);
  mask_.setTo(0);
  cv::Mat region = mask_(roi);
  writeRedMask(image(roi), params_.red_min, params_.green_max, params_.blue_max, &region);
  findBlobs(roi);
  if (static_cast<int>(blobs_.size()) < 4)
    return false;  // the partial fall-back is the full search's to give
  detectPattern(result);
  return result->pattern_matched;
}

void LedDetector::updateTrack(const cv::Size& size, bool full, const LedResult& result) {
  if (!result.pattern_matched || result.blobs.size() != 4) {
    track_.state.lose(full);
    return;
  }
  track_.state.keep(full, cv::Point2d(result.u_px, result.v_px), size);
  double x0 = result.blobs[0].u_px, y0 = result.blobs[0].v_px, x1 = x0, y1 = y0, largest = 0.0;
  for (const LedBlobResult& blob : result.blobs) {
    x0 = std::min(x0, blob.u_px), y0 = std::min(y0, blob.v_px);
    x1 = std::max(x1, blob.u_px), y1 = std::max(y1, blob.v_px);
    largest = std::max(largest, blob.area_px2);
  }
  track_.leds_box_px = cv::Rect2d(x0, y0, x1 - x0, y1 - y0);
  track_.blob_radius_px = std::sqrt(largest / M_PI);
}

void LedDetector::findBlobs(const cv::Rect& roi) {
  // Outer contours of the red regions, then each region's pixel moments inside its bounding box:
  // on a mostly empty mask this is several times faster than labelling every pixel.
  blobs_.clear();
  const bool whole = roi.area() == 0;
  const cv::Rect area = whole ? cv::Rect(0, 0, mask_.cols, mask_.rows) : roi;
  cv::findContours(mask_(area), contours_, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE,
                   area.tl());
  for (const std::vector<cv::Point>& contour : contours_) {
    const cv::Rect box = cv::boundingRect(contour);
    // A blob the region's edge cuts (inside the image) is not one of the tracked LEDs.
    if (!whole && ((box.x == area.x && area.x > 0) || (box.y == area.y && area.y > 0) ||
                   (box.br().x == area.br().x && area.br().x < mask_.cols) ||
                   (box.br().y == area.br().y && area.br().y < mask_.rows)))
      continue;
    const cv::Moments m = cv::moments(mask_(box), true);
    if (m.m00 < params_.min_blob_area_px || m.m00 > params_.max_blob_area_px || m.m00 <= 0.0)
      continue;
    blobs_.push_back({cv::Point2d(box.x + m.m10 / m.m00, box.y + m.m01 / m.m00), m.m00});
  }
  std::sort(blobs_.begin(), blobs_.end(),
            [](const Blob& a, const Blob& b) { return a.area > b.area; });
}

void LedDetector::detectPaper(LedResult* result) {
  // Sec. 4.2: the platform is the centroid of every red pixel.
  const cv::Moments moments = cv::moments(mask_, true);
  result->score = moments.m00 / (static_cast<double>(mask_.rows) * mask_.cols);
  for (const Blob& blob : blobs_)
    result->blobs.push_back({blob.centre.x, blob.centre.y, blob.area});
  if (moments.m00 < std::max(1.0, params_.min_blob_area_px))
    return;
  result->found = true;
  result->u_px = moments.m10 / moments.m00;
  result->v_px = moments.m01 / moments.m00;
}

double LedDetector::groupError(const cv::Point2d (&corners)[4], const double (&areas)[4],
                               int* shift, double* range_m) const {
  // Plausible as LEDs: similar sizes, small against the rectangle.
  const double largest = *std::max_element(areas, areas + 4);
  const double smallest = *std::min_element(areas, areas + 4);
  if (largest > params_.max_blob_area_ratio * smallest)
    return -1.0;
  double shortest = 1e18;
  for (int i = 0; i < 4; ++i)
    shortest = std::min(shortest, cv::norm(corners[(i + 1) % 4] - corners[i]));
  if (2.0 * std::sqrt(largest / M_PI) > params_.max_blob_size_fraction * shortest)
    return -1.0;

  // Pinhole test: the pose of the LED rectangle that best explains the four blobs (IPPE, exact for
  // a planar target) must reproject them to within max_reprojection_error_px. Of the eight corner
  // assignments, rotations by a half turn are the same test; a mirrored order is a
  // rectangle seen from behind, and is not tried (first_front_assignment_).
  double best = -1.0;
  for (int i = 0; i < 4; ++i)
    image_points_[i] = cv::Point2f(corners[i]);
  for (int s = first_front_assignment_; s < first_front_assignment_ + 2; ++s) {
    // s = 0, 1: image corner i is LED (i + s) % 4; s = 2, 3: LED (s - i) % 4 (mirrored order).
    for (int i = 0; i < 4; ++i) {
      const cv::Point2f& led = leds_m_[s < 2 ? (i + s) % 4 : (s - i + 4) % 4];
      object_points_[i] = cv::Point3f(led.x, led.y, 0.0f);
    }
    if (!cv::solvePnP(object_points_, image_points_, camera_matrix_, cv::noArray(), rvec_, tvec_,
                      false, cv::SOLVEPNP_IPPE))
      continue;
    // A mirrored order fits a rectangle seen from behind: the lens must be above the plate, on the
    // side opposite the pad's z axis (x cross y points down into the plate).
    cv::Matx33d rotation;
    cv::Rodrigues(rvec_, rotation);
    const cv::Vec3d t(tvec_.at<double>(0), tvec_.at<double>(1), tvec_.at<double>(2));
    if (rotation(0, 2) * t[0] + rotation(1, 2) * t[1] + rotation(2, 2) * t[2] <= 0.0)
      continue;
    const double range = cv::norm(tvec_);
    if (!std::isfinite(range) || range < params_.min_range_m || range > params_.max_range_m)
      continue;
    cv::projectPoints(object_points_, rvec_, tvec_, camera_matrix_, cv::noArray(), projected_);
    double error = 0.0;
    for (int i = 0; i < 4; ++i)
      error = std::max(error, cv::norm(projected_[i] - image_points_[i]));
    if (best < 0.0 || error < best) {
      best = error;
      *shift = s;
      *range_m = range;
    }
  }
  return best;
}

void LedDetector::detectPattern(LedResult* result) {
  const int n = std::min(static_cast<int>(blobs_.size()), params_.max_blobs);
  if (n == 0)
    return;
  if (n < 4) {
    detectPartial(n, result);
    return;
  }
  int best[4];
  int best_shift = 0;
  double best_error = 0.0, best_range = 0.0;
  if (!bestGroup(n, best, &best_shift, &best_error, &best_range)) {
    // Four or more red blobs but no group fits: nothing to trust. Report the blobs seen.
    for (int i = 0; i < n; ++i)
      result->blobs.push_back({blobs_[i].centre.x, blobs_[i].centre.y, blobs_[i].area});
    return;
  }
  // The diagonals of a rectangle meet at its centre, and a homography keeps incidence.
  cv::Point2d centre;
  if (!intersect(blobs_[best[0]].centre, blobs_[best[2]].centre, blobs_[best[1]].centre,
                 blobs_[best[3]].centre, &centre))
    return;
  result->found = true;
  result->pattern_matched = true;
  result->u_px = centre.x;
  result->v_px = centre.y;
  result->score = best_error / params_.max_reprojection_error_px;
  result->range_m = best_range;
  // In LandingPad::ledCentres() order: LED j is image corner (j - shift) mod 4, or (shift - j)
  // mod 4 for a mirrored order.
  for (int j = 0; j < 4; ++j) {
    const int corner = best_shift < 2 ? (j - best_shift + 4) % 4 : (best_shift - j + 4) % 4;
    const Blob& blob = blobs_[best[corner]];
    result->blobs.push_back({blob.centre.x, blob.centre.y, blob.area});
  }
}

void LedDetector::detectPartial(int n, LedResult* result) const {
  // With two or three corners of the rectangle the farthest pair is most likely a diagonal,
  // whose midpoint is the centre; with one, the blob itself.
  cv::Point2d a = blobs_[0].centre, b = blobs_[0].centre;
  double farthest = -1.0;
  for (int i = 0; i < n; ++i) {
    result->blobs.push_back({blobs_[i].centre.x, blobs_[i].centre.y, blobs_[i].area});
    for (int j = i + 1; j < n; ++j) {
      const double d = cv::norm(blobs_[i].centre - blobs_[j].centre);
      if (d > farthest) {
        farthest = d;
        a = blobs_[i].centre;
        b = blobs_[j].centre;
      }
    }
  }
  result->found = true;
  result->u_px = 0.5 * (a.x + b.x);
  result->v_px = 0.5 * (a.y + b.y);
  result->score = 1.0;
}

bool LedDetector::convexOrder(const int (&group)[4], int (&order)[4]) const {
  // Cyclic order around the group's mean, then a strictly convex quadrilateral.
  cv::Point2d mean(0.0, 0.0);
  for (int i : group)
    mean += blobs_[i].centre * 0.25;
  double angles[4];
  int index[4] = {0, 1, 2, 3};
  for (int i = 0; i < 4; ++i) {
    const cv::Point2d r = blobs_[group[i]].centre - mean;
    angles[i] = std::atan2(r.y, r.x);
  }
  std::sort(index, index + 4, [&](int x, int y) { return angles[x] < angles[y]; });
  for (int i = 0; i < 4; ++i)
    order[i] = group[index[i]];
  for (int i = 0; i < 4; ++i) {
    const cv::Point2d& p0 = blobs_[order[i]].centre;
    const cv::Point2d& p1 = blobs_[order[(i + 1) % 4]].centre;
    const cv::Point2d& p2 = blobs_[order[(i + 2) % 4]].centre;
    if (!(cross(p1 - p0, p2 - p1) > 0.0))
      return false;
  }
  return true;
}

bool LedDetector::bestGroup(int n, int (&best)[4], int* shift, double* error,
                            double* range_m) const {
  // Every four of the n largest blobs, in convex order, through the pinhole test (groupError):
  // the group that reprojects best under max_reprojection_error_px.
  double best_error = params_.max_reprojection_error_px;
  bool found = false;
  cv::Point2d corners[4];
  double areas[4];
  int order[4];
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      for (int c = b + 1; c < n; ++c) {
        for (int d = c + 1; d < n; ++d) {
          const int group[4] = {a, b, c, d};
          if (!convexOrder(group, order))
            continue;
          for (int i = 0; i < 4; ++i) {
            corners[i] = blobs_[order[i]].centre;
            areas[i] = blobs_[order[i]].area;
          }
          int group_shift = 0;
          double range = 0.0;
          const double group_error = groupError(corners, areas, &group_shift, &range);
          if (group_error >= 0.0 && group_error < best_error) {
            best_error = group_error;
            std::copy(order, order + 4, best);
            *shift = group_shift;
            *range_m = range;
            found = true;
          }
        }
      }
    }
  }
  *error = best_error;
  return found;
}

void LedDetector::drawResult(const LedResult& result, cv::Mat* canvas) {
  if (canvas == nullptr || canvas->empty())
    return;
  for (const LedBlobResult& blob : result.blobs) {
    const double radius = std::max(3.0, std::sqrt(blob.area_px2 / M_PI) + 2.0);
    cv::circle(*canvas, cv::Point2d(blob.u_px, blob.v_px), static_cast<int>(radius),
               cv::Scalar(0, 255, 255), 1);
  }
  if (result.pattern_matched && result.blobs.size() == 4) {
    for (int i = 0; i < 4; ++i) {
      cv::line(*canvas, cv::Point2d(result.blobs[i].u_px, result.blobs[i].v_px),
               cv::Point2d(result.blobs[(i + 1) % 4].u_px, result.blobs[(i + 1) % 4].v_px),
               cv::Scalar(0, 255, 0), 1);
    }
  }
  if (result.found) {
    cv::drawMarker(*canvas, cv::Point2d(result.u_px, result.v_px),
                   result.pattern_matched ? cv::Scalar(0, 255, 0) : cv::Scalar(0, 165, 255),
                   cv::MARKER_CROSS, 12, 2);
  }
}

}  // namespace vision
}  // namespace deck_landing
