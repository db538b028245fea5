#include "deck_landing/vision/h_sign_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "deck_landing/geometry/frames.h"

namespace deck_landing {
namespace vision {

namespace {
bool fail(std::string* why, const char* text) {
  if (why)
    *why = text;
  return false;
}

constexpr int kCorners = 12;  // vertices of LandingPad::hOutline()
// hOutline() indices of the H's four outer corners, used for the first homography guess.
constexpr int kOuterCorners[4] = {0, 1, 6, 7};

// Gray level at a sub-pixel position, bilinear; the nearest edge pixel outside the image.
double bilinear(const cv::Mat& gray, const cv::Point2f& p) {
  const float x = std::min(std::max(p.x, 0.0f), static_cast<float>(gray.cols - 1));
  const float y = std::min(std::max(p.y, 0.0f), static_cast<float>(gray.rows - 1));
  const int x0 = std::min(static_cast<int>(x), gray.cols - 2),
            y0 = std::min(static_cast<int>(y), gray.rows - 2);
  const float fx = x - x0, fy = y - y0;
  const uchar* r0 = gray.ptr<uchar>(y0);
  const uchar* r1 = gray.ptr<uchar>(y0 + 1);
  return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) +
         fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
}

// Otsu's threshold of the pixels on a `stride` grid: the level maximising the between-class
// variance of the histogram.
double otsuLevel(const cv::Mat& gray, int stride) {
  double histogram[256] = {0.0};
  for (int r = 0; r < gray.rows; r += stride) {
    const uchar* row = gray.ptr<uchar>(r);
    for (int c = 0; c < gray.cols; c += stride)
      histogram[row[c]] += 1.0;
  }
  double total = 0.0, sum = 0.0;
  for (int level = 0; level < 256; ++level) {
    total += histogram[level];
    sum += level * histogram[level];
  }
  double below = 0.0, below_sum = 0.0, best_variance = -1.0;
  int best_level = 0;
  for (int level = 0; level < 256; ++level) {
    below += histogram[level];
    below_sum += level * histogram[level];
    const double above = total - below;
    if (below <= 0.0 || above <= 0.0)
      continue;
    const double mean_below = below_sum / below, mean_above = (sum - below_sum) / above;
    const double variance = below * above * (mean_below - mean_above) * (mean_below - mean_above);
    if (variance > best_variance) {
      best_variance = variance;
      best_level = level;
    }
  }
  return best_level;  // pixels above this level are background, as cv::THRESH_OTSU
}

cv::Point2d apply(const cv::Matx33d& h, const cv::Point2f& p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}
}  // namespace

bool HSignDetectorParams::isValid(std::string* why) const {
  if (threshold_mode != ThresholdMode::kFixed && threshold_mode != ThresholdMode::kOtsu &&
      threshold_mode != ThresholdMode::kAdaptive)
    return fail(why, "threshold_mode must be fixed (0), otsu (1) or adaptive (2)");
  if (fixed_threshold < 1 || fixed_threshold > 255)
    return fail(why, "fixed_threshold must be in [1, 255]");
  if (adaptive_block_px < 3 || adaptive_block_px % 2 == 0)
    return fail(why, "adaptive_block_px must be odd and at least 3");
  if (!std::isfinite(adaptive_offset))
    return fail(why, "adaptive_offset must be finite");
  if (morph_kernel_px < 1 || morph_kernel_px > 31 || morph_kernel_px % 2 == 0)
    return fail(why, "morph_kernel_px must be odd and in [1, 31]");
  if (!std::isfinite(min_contour_area_px) || min_contour_area_px < 0.0)
    return fail(why, "min_contour_area_px must be finite and not negative");
  if (!(max_contour_area_fraction > 0.0 && max_contour_area_fraction <= 1.0))
    return fail(why, "max_contour_area_fraction must be in (0, 1]");
  if (!(match_threshold > 0.0) || !std::isfinite(match_threshold))
    return fail(why, "match_threshold must be finite and positive");
  if (!(max_corner_error_fraction > 0.0 && max_corner_error_fraction <= 1.0))
    return fail(why, "max_corner_error_fraction must be in (0, 1]");
  if (border_margin_px < 0)
    return fail(why, "border_margin_px must not be negative");
  return true;
}

HSignDetector::HSignDetector(const std::string& reference_path, const HSignDetectorParams& params,
                             const pad::LandingPad& pad)
    : pad_(pad) {
  setParams(params);
  const cv::Mat reference = cv::imread(reference_path, cv::IMREAD_GRAYSCALE);
  if (reference.empty()) {
    throw std::runtime_error("HSignDetector: cannot read the reference image '" + reference_path +
                             "' (missing or not an image)");
  }
  try {
    setReference(reference);
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(std::string(error.what()) + ": '" + reference_path + "'");
  }
}

HSignDetector::HSignDetector(const cv::Mat& reference, const HSignDetectorParams& params,
                             const pad::LandingPad& pad)
    : pad_(pad) {
  setParams(params);
  setReference(reference);
}

void HSignDetector::setParams(const HSignDetectorParams& params) {
  std::string why;
  if (!params.isValid(&why))
    throw std::invalid_argument("HSignDetector: " + why);
  if (!pad_.isValid(&why))
    throw std::invalid_argument("HSignDetector: pad: " + why);
  params_ = params;
  kernel_ = cv::getStructuringElement(cv::MORPH_RECT,
                                      cv::Size(params_.morph_kernel_px, params_.morph_kernel_px));
  outline_m_.clear();
  for (const Eigen::Vector2d& p : pad_.hOutline())
    outline_m_.emplace_back(p.x(), p.y());
}

void HSignDetector::setReference(const cv::Mat& reference) {
  if (reference.empty() || reference.depth() != CV_8U ||
      (reference.channels() != 1 && reference.channels() != 3)) {
    throw std::runtime_error("HSignDetector: the reference image must be a non-empty 8-bit image");
  }
  cv::Mat gray, binary;
  if (reference.channels() == 3) {
    cv::cvtColor(reference, gray, cv::COLOR_BGR2GRAY);
  } else {
    gray = reference;
  }
  cv::threshold(gray, binary, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(binary, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  double best_area = 0.0;
  for (const auto& contour : contours) {
    const double area = cv::contourArea(contour);
    if (area > best_area) {
      best_area = area;
      reference_contour_ = contour;
    }
  }
  if (best_area < 100.0)
    throw std::runtime_error("HSignDetector: the reference image holds no H");
}

bool HSignDetector::detect(const cv::Mat& image, HSignResult* result) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 3 && image.channels() != 1))
    throw std::invalid_argument("HSignDetector::detect: need a non-empty 8-bit BGR or gray image");
  result->found = false;
  result->contour.clear();
  result->corners.clear();

  // gray_ is only written by cvtColor; a gray input is read in place.
  if (image.channels() == 3)
    cv::cvtColor(image, gray_, cv::COLOR_BGR2GRAY);
  const cv::Mat& gray = image.channels() == 3 ? gray_ : image;

  // Binarise: the H is dark on the white plate, so it becomes the foreground (255).
  switch (params_.threshold_mode) {
    case ThresholdMode::kFixed:
      cv::threshold(gray, binary_, params_.fixed_threshold - 1, 255, cv::THRESH_BINARY_INV);
      break;
    case ThresholdMode::kOtsu:
      // Otsu's level from every second pixel of every second row: the same level within a gray
      // step or so, at a fraction of OpenCV's full-frame histogram time.
      cv::threshold(gray, binary_, otsuLevel(gray, 2), 255, cv::THRESH_BINARY_INV);
      break;
    case ThresholdMode::kAdaptive:
      cv::adaptiveThreshold(gray, binary_, 255, cv::ADAPTIVE_THRESH_MEAN_C, cv::THRESH_BINARY_INV,
                            params_.adaptive_block_px, params_.adaptive_offset);
      break;
  }
  // De-noise: an opening removes dark specks. (Bright specks inside the H do not matter: each
  // candidate is re-extracted below at its own level.)
  if (params_.morph_kernel_px > 1)
    cv::morphologyEx(binary_, binary_, cv::MORPH_OPEN, kernel_);
  // Two levels: outer boundaries and their holes (the H has none).
  cv::findContours(binary_, contours_, hierarchy_, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);

  const double max_area = params_.max_contour_area_fraction * image.cols * image.rows;
  const int margin = params_.border_margin_px;
  candidates_.clear();
  refined_count_ = 0;
  if (refined_.empty()) {
    refined_.resize(8);
    refined_levels_.resize(8);
  }
  for (int i = 0; i < static_cast<int>(contours_.size()); ++i) {
    if (hierarchy_[i][3] >= 0)
      continue;  // a hole, not an outer boundary
    const std::vector<cv::Point>& contour = contours_[i];
    const double area = cv::contourArea(contour);
    if (area < params_.min_contour_area_px || area > max_area)
      continue;
    // A candidate touching the border is cut: its centre and shape would be wrong.
    const cv::Rect box = cv::boundingRect(contour);
    if (box.x <= margin || box.y <= margin || box.x + box.width >= image.cols - margin ||
        box.y + box.height >= image.rows - margin)
      continue;
    // A region with large holes (a tag, a letter O, a frame) cannot be the H: skip it before the
    // finer look. The exact hole test is on the re-extracted contour.
    double hole_area = 0.0;
    for (int child = hierarchy_[i][2]; child >= 0; child = hierarchy_[child][0])
      hole_area += cv::contourArea(contours_[child]);
    if (hole_area > 0.1 * area)
      continue;
    // Re-extract the candidate at its own level, then compare it with the reference.
    std::vector<cv::Point>& refined = refined_[refined_count_];
    double level = 0.0;
    if (!refineCandidate(gray, contour, &refined, &level))
      continue;
    const double score = cv::matchShapes(refined, reference_contour_, cv::CONTOURS_MATCH_I1, 0.0);
    if (score >= params_.match_threshold)
      continue;
    candidates_.push_back({score, refined_count_});
    refined_levels_[refined_count_] = level;
    if (++refined_count_ == static_cast<int>(refined_.size())) {
      refined_.emplace_back();
      refined_levels_.push_back(0.0);
    }
  }
  // Smallest score wins, as the paper; a candidate must also fit an H by a homography.
  std::sort(candidates_.begin(), candidates_.end());
  for (const std::pair<double, int>& candidate : candidates_) {
    const std::vector<cv::Point>& contour = refined_[candidate.second];
    if (!fitHomography(gray, contour, refined_levels_[candidate.second], result))
      continue;
    result->found = true;
    result->match_score = candidate.first;
    result->contour_area_px2 = cv::contourArea(contour);
    result->contour.assign(contour.begin(), contour.end());
    result->rect = cv::minAreaRect(contour);
    // The rectangle's side closer to the H's axis is its length.
    cv::Point2f p[4];
    result->rect.points(p);
    const cv::Point2f side_a = p[1] - p[0], side_b = p[2] - p[1];
    const cv::Point2f axis(static_cast<float>(std::sin(result->angle_rad)),
                           static_cast<float>(std::cos(result->angle_rad)));
    const double along_a = std::abs(side_a.dot(axis)) / std::max(1e-9, cv::norm(side_a));
    const double along_b = std::abs(side_b.dot(axis)) / std::max(1e-9, cv::norm(side_b));
    result->rect_length_px = along_a >= along_b ? cv::norm(side_a) : cv::norm(side_b);
    result->rect_width_px = along_a >= along_b ? cv::norm(side_b) : cv::norm(side_a);
    return true;
  }
  return false;
}

bool HSignDetector::refineCandidate(const cv::Mat& gray, const std::vector<cv::Point>& contour,
                                    std::vector<cv::Point>* refined, double* level) {
  // Around the candidate, only ink and plate are seen, so Otsu's level there sits in the middle of
  // the H's blurred edges. The frame's level also splits plate from background and so may sit
  // near the plate's white, fattening the H and merging it with the LEDs' glow.
  const cv::Rect box = cv::boundingRect(contour);
  const int pad_px = std::max(4, std::max(box.width, box.height) / 4);
  const cv::Rect roi =
      cv::Rect(box.x - pad_px, box.y - pad_px, box.width + 2 * pad_px, box.height + 2 * pad_px) &
      cv::Rect(0, 0, gray.cols, gray.rows);
  *level = cv::threshold(gray(roi), roi_binary_, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  cv::findContours(roi_binary_, local_contours_, local_hierarchy_, cv::RETR_CCOMP,
                   cv::CHAIN_APPROX_NONE, roi.tl());
  int largest = -1;
  double largest_area = 0.0;
  for (int i = 0; i < static_cast<int>(local_contours_.size()); ++i) {
    if (local_hierarchy_[i][3] >= 0)
      continue;
    const double area = cv::contourArea(local_contours_[i]);
    if (area > largest_area) {
      largest_area = area;
      largest = i;
    }
  }
  if (largest < 0 || largest_area < params_.min_contour_area_px)
    return false;
  // The H is solid: no hole larger than a speck (letters like A, B, D, O have one).
  double hole_area = 0.0;
  for (int child = local_hierarchy_[largest][2]; child >= 0; child = local_hierarchy_[child][0])
    hole_area += cv::contourArea(local_contours_[child]);
  if (hole_area > 0.02 * largest_area)
    return false;
  refined->assign(local_contours_[largest].begin(), local_contours_[largest].end());
  return true;
}

bool HSignDetector::fitHomography(const cv::Mat& gray, const std::vector<cv::Point>& contour,
                                  double level, HSignResult* result) {
  const std::vector<cv::Point>& outline = contour;
  const int n = static_cast<int>(outline.size());

  // The H's 12 corners: a fine polygon approximation, then the least significant vertices are
  // dropped while they sit near the line through their neighbours (Douglas-Peucker keeps its start
  // point on a closed curve even on a straight edge).
  const double perimeter = cv::arcLength(outline, true);
  cv::approxPolyDP(outline, polygon_, 0.008 * perimeter, true);
  while (static_cast<int>(polygon_.size()) > kCorners) {
    const int m = static_cast<int>(polygon_.size());
    int weakest = -1;
    double weakest_offset = 0.03 * perimeter;
    for (int k = 0; k < m; ++k) {
      const cv::Point2d prev(polygon_[(k + m - 1) % m]), next(polygon_[(k + 1) % m]);
      const cv::Point2d here(polygon_[k]);
      const cv::Point2d chord = next - prev;
      const double length = cv::norm(chord);
      const double offset =
          length < 1e-9 ? cv::norm(here - prev) : std::abs(chord.cross(here - prev)) / length;
      if (offset < weakest_offset) {
        weakest_offset = offset;
        weakest = k;
      }
    }
    if (weakest < 0)
      break;
    polygon_.erase(polygon_.begin() + weakest);
  }
  if (static_cast<int>(polygon_.size()) != kCorners)
    return false;

  // Sub-pixel corners: a line through the middle of each edge's contour points (their ends are
  // rounded by blur), intersected with the next edge's line.
  vertex_index_.assign(kCorners, -1);
  for (int k = 0; k < kCorners; ++k) {
    for (int i = 0; i < n; ++i) {
      if (outline[i] == polygon_[k]) {
        vertex_index_[k] = i;
        break;
      }
    }
    if (vertex_index_[k] < 0)
      return false;
  }
  lines_.resize(kCorners);
  for (int k = 0; k < kCorners; ++k) {
    const int first = vertex_index_[k];
    int count = vertex_index_[(k + 1) % kCorners] - first;
    if (count <= 0)
      count += n;
    const int trim = std::max(1, count / 5);
    edge_points_.clear();
    for (int j = trim; j <= count - trim; ++j)
      edge_points_.push_back(outline[(first + j) % n]);
    if (edge_points_.size() < 2) {
      edge_points_.assign({polygon_[k], polygon_[(k + 1) % kCorners]});
    }
    cv::fitLine(edge_points_, lines_[k], cv::DIST_L2, 0, 0.01, 0.01);
    // The contour's pixels step along a slanted edge; move each point along the line's normal to
    // where the gray profile crosses the ink/plate level, then fit again.
    const cv::Point2f direction(lines_[k][0], lines_[k][1]), base(lines_[k][2], lines_[k][3]);
    const cv::Point2f normal(-direction.y, direction.x);
    edge_subpixel_.clear();
    for (const cv::Point& point : edge_points_) {
      const cv::Point2f on_line = base + direction * (cv::Point2f(point) - base).dot(direction);
      double previous = bilinear(gray, on_line - 3.0f * normal) - level;
      for (int step = -5; step <= 6; ++step) {
        const float t = 0.5f * static_cast<float>(step);
        const double value = bilinear(gray, on_line + t * normal) - level;
        if ((previous < 0.0) != (value < 0.0)) {
          const double fraction = previous / (previous - value);
          edge_subpixel_.push_back(on_line +
                                   (t - 0.5f + static_cast<float>(0.5 * fraction)) * normal);
          break;
        }
        previous = value;
      }
    }
    if (edge_subpixel_.size() >= 2)
      cv::fitLine(edge_subpixel_, lines_[k], cv::DIST_L2, 0, 0.01, 0.01);
  }
  corners_.resize(kCorners);
  for (int k = 0; k < kCorners; ++k) {
    // Corner k joins edge k-1 and edge k: p1 + t d1 = p2 + s d2.
    const cv::Vec4f& a = lines_[(k + kCorners - 1) % kCorners];
    const cv::Vec4f& b = lines_[k];
    const double cross = a[0] * b[1] - a[1] * b[0];
    if (std::abs(cross) < 1e-3) {
      corners_[k] = cv::Point2f(polygon_[k]);
      continue;
    }
    const double t = ((b[2] - a[2]) * b[1] - (b[3] - a[3]) * b[0]) / cross;
    corners_[k] =
        cv::Point2f(static_cast<float>(a[2] + t * a[0]), static_cast<float>(a[3] + t * a[1]));
  }

  // Which vertex is outline corner 0: the H's two longest edges are its outer bar edges (outline
  // edges 0 and 6, 2.4 times longer than any other), so outline edge 0 is one of the two longest
  // polygon edges, run either way. Of these four assignments keep the one whose homography from
  // the four outer corners best places all twelve.
  int longest[2] = {-1, -1};
  double longest_length[2] = {-1.0, -1.0};
  for (int k = 0; k < kCorners; ++k) {
    const double length = cv::norm(corners_[(k + 1) % kCorners] - corners_[k]);
    if (length > longest_length[0]) {
      longest[1] = longest[0];
      longest_length[1] = longest_length[0];
      longest[0] = k;
      longest_length[0] = length;
    } else if (length > longest_length[1]) {
      longest[1] = k;
      longest_length[1] = length;
    }
  }
  cv::Point2f pad_quad[4], image_quad[4];
  for (int j = 0; j < 4; ++j)
    pad_quad[j] = outline_m_[kOuterCorners[j]];
  double best_error = 1e18;
  int best_start = 0, best_step = 1;
  for (int edge : longest) {
    for (int step : {1, -1}) {
      // Forward, outline vertex 0 is the edge's first vertex; backward, its second.
      const int start = step > 0 ? edge : (edge + 1) % kCorners;
      for (int j = 0; j < 4; ++j)
        image_quad[j] =
            corners_[((start + step * kOuterCorners[j]) % kCorners + kCorners) % kCorners];
      const cv::Matx33d h(cv::getPerspectiveTransform(pad_quad, image_quad));
      double error = 0.0;
      for (int k = 0; k < kCorners && error < best_error; ++k) {
        const cv::Point2f& seen = corners_[((start + step * k) % kCorners + kCorners) % kCorners];
        error = std::max(error, cv::norm(apply(h, outline_m_[k]) - cv::Point2d(seen)));
      }
      if (error < best_error) {
        best_error = error;
        best_start = start;
        best_step = step;
      }
    }
  }
  ordered_.resize(kCorners);
  for (int k = 0; k < kCorners; ++k)
    ordered_[k] = corners_[((best_start + best_step * k) % kCorners + kCorners) % kCorners];

  // A homography of a plane in front of the camera keeps every corner convex or reflex (or flips
  // them all, seen from behind): letters such as X or a plus sign have 12 corners in another order.
  int agree = 0;
  for (int k = 0; k < kCorners; ++k) {
    const int prev = (k + kCorners - 1) % kCorners, next = (k + 1) % kCorners;
    const double pad_turn =
        (outline_m_[k] - outline_m_[prev]).cross(outline_m_[next] - outline_m_[k]);
    const double image_turn = (ordered_[k] - ordered_[prev]).cross(ordered_[next] - ordered_[k]);
    agree += (pad_turn > 0.0) == (image_turn > 0.0) ? 1 : -1;
  }
  if (std::abs(agree) != kCorners)
    return false;

  // Least squares over all twelve corners, then the same test on its residuals.
  const cv::Mat h_mat = cv::findHomography(outline_m_, ordered_, 0);
  if (h_mat.empty())
    return false;
  const cv::Matx33d h(h_mat);
  const double diagonal = cv::norm(ordered_[0] - ordered_[6]);
  double max_error = 0.0;
  for (int k = 0; k < kCorners; ++k)
    max_error = std::max(max_error, cv::norm(apply(h, outline_m_[k]) - cv::Point2d(ordered_[k])));
  if (!(max_error <= params_.max_corner_error_fraction * diagonal))
    return false;

  // Centre: the image of the H centre. Axis: the image of the pad's x axis through it, that is the
  // line from the centre to the vanishing point of the two long outer edges (hOutline() edges 0
  // and 6), whose fitted lines are better determined than the homography's perspective terms.
  const cv::Point2d centre = apply(h, cv::Point2f(0.0f, 0.0f));
  cv::Vec3d edge_lines[2];
  for (int j = 0; j < 2; ++j) {
    const int outline_edge = 6 * j;
    const int polygon_edge =
        best_step > 0 ? (best_start + outline_edge) % kCorners
                      : ((best_start - outline_edge - 1) % kCorners + kCorners) % kCorners;
    const cv::Vec4f& line = lines_[polygon_edge];
    edge_lines[j] = cv::Vec3d(line[2], line[3], 1.0)
                        .cross(cv::Vec3d(line[2] + line[0], line[3] + line[1], 1.0));
  }
  const cv::Vec3d vanishing = edge_lines[0].cross(edge_lines[1]);
  cv::Point2d axis(vanishing[0] - vanishing[2] * centre.x, vanishing[1] - vanishing[2] * centre.y);
  if (!std::isfinite(centre.x) || !std::isfinite(centre.y) || cv::norm(axis) < 1e-6)
    return false;
  result->u_px = centre.x;
  result->v_px = centre.y;
  // gamma from the image's v axis toward +u (msg/HSignDetection.msg).
  result->angle_rad = geometry::wrapHalfTurn(std::atan2(axis.x, axis.y));
  result->corners.assign(ordered_.begin(), ordered_.end());
  return true;
}

void HSignDetector::drawResult(const HSignResult& result, cv::Mat* canvas) {
  if (!result.found || canvas == nullptr || canvas->empty())
    return;
  const std::vector<std::vector<cv::Point>> contours{result.contour};
  cv::drawContours(*canvas, contours, 0, cv::Scalar(0, 255, 0), 2);
  cv::Point2f p[4];
  result.rect.points(p);
  for (int j = 0; j < 4; ++j)
    cv::line(*canvas, p[j], p[(j + 1) % 4], cv::Scalar(255, 0, 0), 1);
  const cv::Point2d centre(result.u_px, result.v_px);
  const cv::Point2d axis(std::sin(result.angle_rad), std::cos(result.angle_rad));
  cv::line(*canvas, centre - 0.5 * result.rect_length_px * axis,
           centre + 0.5 * result.rect_length_px * axis, cv::Scalar(0, 255, 255), 1);
  cv::circle(*canvas, centre, 4, cv::Scalar(0, 0, 255), -1);
}

}  // namespace vision
}  // namespace deck_landing
