#include "deck_landing/vision/h_sign_detector.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace vision {

namespace {
using params::fail;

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
  // Counted in four integer histograms, one per column in turn: a flat plate puts run after run
  // of samples in one bin, and a single histogram would wait on each increment's store before
  // the next.
  constexpr int kLanes = 4;
  std::uint32_t counts[kLanes][256] = {};
  for (int r = 0; r < gray.rows; r += stride) {
    const uchar* row = gray.ptr<uchar>(r);
    int c = 0, lane = 0;
    for (; c + (kLanes - 1) * stride < gray.cols; c += kLanes * stride) {
      for (lane = 0; lane < kLanes; ++lane)
        ++counts[lane][row[c + lane * stride]];
    }
    for (lane = 0; c < gray.cols; c += stride, ++lane)
      ++counts[lane][row[c]];
  }
  double histogram[256];
  for (int level = 0; level < 256; ++level)
    histogram[level] = static_cast<double>(counts[0][level]) + counts[1][level] + counts[2][level] +
                       counts[3][level];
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

// The least-squares line through `points`, as cv::fitLine with DIST_L2 gives it: through their
// centroid, along the principal axis of their scatter. A region's 12 edges take 24 to 36 fits of
// 10-60 points each, and cv::fitLine's set-up per call cost several times the sums.
template <typename Point>
void fitLineL2(const std::vector<Point>& points, cv::Vec4f* line) {
  double sum_x = 0.0, sum_y = 0.0, sum_xx = 0.0, sum_yy = 0.0, sum_xy = 0.0;
  for (const Point& p : points) {
    const double x = p.x, y = p.y;
    sum_x += x;
    sum_y += y;
    sum_xx += x * x;
    sum_yy += y * y;
    sum_xy += x * y;
  }
  const double n = static_cast<double>(std::max<size_t>(1, points.size()));
  const double mean_x = sum_x / n, mean_y = sum_y / n;
  const double var_x = sum_xx / n - mean_x * mean_x, var_y = sum_yy / n - mean_y * mean_y;
  const double cov_xy = sum_xy / n - mean_x * mean_y;
  const double angle = 0.5 * std::atan2(2.0 * cov_xy, var_x - var_y);
  *line = cv::Vec4f(static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle)),
                    static_cast<float>(mean_x), static_cast<float>(mean_y));
}

// A least-squares line through `points`, fitted again without the points more than 1 px off it
// (a few passes of a robust M-estimator cost several times more for the same edge).
void fitEdgeLine(std::vector<cv::Point2f>& points, cv::Vec4f* line) {
  fitLineL2(points, line);
  const cv::Point2f direction((*line)[0], (*line)[1]), base((*line)[2], (*line)[3]);
  const auto kept = std::remove_if(points.begin(), points.end(), [&](const cv::Point2f& p) {
    return std::abs(direction.cross(p - base)) > 1.0f;
  });
  if (kept != points.end() && kept - points.begin() >= 3) {
    points.erase(kept, points.end());
    fitLineL2(points, line);
  }
}

// The points where the closed pixel chain `chain` turns (or turns back): repeats and the points
// inside straight runs, which lie between two points kept, are left out. The convex hull, and so
// cv::minAreaRect, is the same; the hull sorts every point it is given, and a region's chain has
// many times more points than turns.
void turningPoints(const std::vector<cv::Point>& chain, std::vector<cv::Point>* turns) {
  turns->clear();
  const int n = static_cast<int>(chain.size());
  for (int i = 0; i < n; ++i) {
    const cv::Point& here = chain[i];
    if (!turns->empty()) {
      const cv::Point in = here - turns->back(), out = chain[(i + 1) % n] - here;
      if (in == cv::Point() || (in.cross(out) == 0 && in.dot(out) > 0))
        continue;  // a repeat, or straight on
    }
    turns->push_back(here);
  }
}
}  // namespace

params::FieldList fieldList(HSignDetectorParams& p) {
  using params::Bounds;
  params::FieldList list = {
      params::enumeration(
          "threshold_mode", p.threshold_mode, Bounds::within(0, 2),
          "the first pass's binarisation: 0 fixed (the paper's), 1 otsu, 2 adaptive"),
      params::integer("fixed_threshold", p.fixed_threshold, "gray", Bounds::within(1, 255),
                      "fixed mode: gray levels below this are H"),
      params::integer("adaptive_block_px", p.adaptive_block_px, "px", Bounds::atLeast(3),
                      "adaptive mode: neighbourhood side, odd"),
      params::real("adaptive_offset", p.adaptive_offset, "gray", Bounds::finite(),
                   "adaptive mode: a pixel is H when darker than the local mean minus this"),
      params::integer("morph_kernel_px", p.morph_kernel_px, "px", Bounds::within(1, 31),
                      "side of the first pass's opening, odd; 1 disables it"),
      params::boolean("search_all_passes", p.search_all_passes,
                      "the other passes (light H, local thresholds, line removal) when the first "
                      "finds no H"),
      params::real("min_contour_area_px", p.min_contour_area_px, "px^2", Bounds::nonNegative(),
                   "smaller contours cannot be the H"),
      params::real("max_contour_area_fraction", p.max_contour_area_fraction, "-",
                   Bounds::aboveUpTo(0.0, 1.0), "nor larger ones than this fraction of the frame"),
      params::integer("border_margin_px", p.border_margin_px, "px", Bounds::nonNegative(),
                      "a candidate closer than this to the border is cut"),
  };
  params::append(list, fieldList(p.shape));
  return params::append(
      list,
      {
          params::boolean("track", p.track, "look around the last frames' H first"),
          params::integer("track_min_age_frames", p.track_min_age_frames, "frames",
                          Bounds::atLeast(1), "the region search once found this often in a row"),
          params::integer("track_full_search_every_frames", p.track_full_search_every_frames,
                          "frames", Bounds::atLeast(1), "a whole-frame search at least this often"),
          params::integer("all_passes_every_frames_after_miss",
                          p.all_passes_every_frames_after_miss, "frames", Bounds::atLeast(1),
                          "after a frame without the H, every pass only this often (1: always)"),
      });
}

bool HSignDetectorParams::isValid(std::string* why) const {
  HSignDetectorParams p = *this;
  if (!params::checkFields(fieldList(p), why))
    return false;
  if (adaptive_block_px % 2 == 0)
    return fail(why, "adaptive_block_px must be odd");
  if (morph_kernel_px % 2 == 0)
    return fail(why, "morph_kernel_px must be odd");
  return shape.isValid(why);  // the relations between its fields
}

cv::Mat readGreyPng(const std::string& path, std::string* why) {
  // libpng's simplified API, not cv::imread: imgcodecs would load about a hundred libraries
  // (GDAL among them) into the flying process for one file read at start-up
  // (docs/building-and-testing.md, "Memory").
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    if (why)
      *why = image.message;
    return cv::Mat();
  }
  // A reference is a few hundred pixels a side; refuse a header that would allocate gigabytes.
  constexpr double kMaxPixels = 1 << 26;
  if (static_cast<double>(image.width) * image.height > kMaxPixels) {
    png_image_free(&image);
    if (why)
      *why = "larger than " + std::to_string(static_cast<long>(kMaxPixels)) + " pixels";
    return cv::Mat();
  }
  // Any PNG (grey, palette, colour, 16-bit) as 8-bit BGR, then OpenCV's luminance: the grey of
  // cv::imread's colour image (libpng's own grey conversion works in linear light instead).
  image.format = PNG_FORMAT_BGR;
  cv::Mat bgr(static_cast<int>(image.height), static_cast<int>(image.width), CV_8UC3);
  if (!png_image_finish_read(&image, nullptr, bgr.data, static_cast<png_int_32>(bgr.step[0]),
                             nullptr)) {
    if (why)
      *why = image.message;
    png_image_free(&image);
    return cv::Mat();
  }
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

HSignDetector::HSignDetector(const std::string& reference_path, const HSignDetectorParams& params,
                             const pad::LandingPad& pad)
    : pad_(pad) {
  setParams(params);
  std::string why;
  const cv::Mat reference = readGreyPng(reference_path, &why);
  if (reference.empty()) {
    throw std::runtime_error("HSignDetector: cannot read the reference image '" + reference_path +
                             "' (missing or not a PNG: " + why + ")");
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
  track_ = Track();  // found with other parameters: search the next frame whole
  frames_missed_ = 0;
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
  cv::HuMoments(cv::moments(reference_contour_), reference_hu_);
}

double HSignDetector::matchScore(const std::vector<cv::Point>& outline) const {
  // cv::matchShapes(outline, reference, CONTOURS_MATCH_I1), the reference's moments kept: the
  // sum of |1/m_a - 1/m_b| over the Hu invariants, m = sign(h) log10|h|, where both are above
  // its 1e-5.
  double hu[7];
  cv::HuMoments(cv::moments(outline), hu);
  double score = 0.0;
  for (int i = 0; i < 7; ++i) {
    const double a = std::abs(hu[i]), b = std::abs(reference_hu_[i]);
    if (a > 1e-5 && b > 1e-5) {
      score += std::abs(1.0 / ((hu[i] > 0 ? 1.0 : -1.0) * std::log10(a)) -
                        1.0 / ((reference_hu_[i] > 0 ? 1.0 : -1.0) * std::log10(b)));
    }
  }
  return score;
}

std::vector<HPass> HSignDetector::passes(const cv::Size& size, bool all) const {
  using Level = HPass::Level;
  std::vector<HPass> list;
  // The configured pass first at half resolution: all but a small H are found there for a
  // quarter of the binarisation and tracing. The 2x2 means blend a line one pixel wide into the
  // plate, as the full-resolution pass's opening cuts it off; a small H (its bars blurred away),
  // or one that a wider line joins to its surround, is left to the same pass at full resolution
  // next. (A local level's block is in pixels: that mode starts at full resolution.)
  constexpr int kHalfResolutionMinSidePx = 240;
  if (params_.threshold_mode != ThresholdMode::kAdaptive &&
      std::min(size.width, size.height) >= kHalfResolutionMinSidePx) {
    HPass half{Level::kConfigured, false, params_.morph_kernel_px};
    half.half_resolution = true;
    list.push_back(half);
  }
  list.push_back({Level::kConfigured, false, params_.morph_kernel_px});
  if (!params_.search_all_passes || !all)
    return list;
  // Thin lines (seams, ropes, markings) are a few pixels wide whatever the frame's size, the H's
  // strokes wider: a kernel of about 1/60 of the short side (7 px at 360 rows) separates them
  // for an H over about 60 px; smaller H's are found by the other passes.
  const int line_px = std::max(5, (std::min(size.width, size.height) / 60) | 1);
  const int denoise = params_.morph_kernel_px;
  list.push_back({Level::kConfigured, true, denoise});
  using Channel = HPass::Channel;
  list.push_back({Level::kOtsu, true, denoise, 0, false, Channel::kMinRgb});
  list.push_back({Level::kOtsu, false, denoise, 0, false, Channel::kMaxRgb});
  list.push_back({Level::kLocalWide, false, 3});
  list.push_back({Level::kLocalWide, true, 3});
  // A line of the H's polarity joins it to its ring (an opening cuts it off), one of the other
  // cuts it (a closing bridges it), both may cross it at once (both, the closing first). Alone,
  // each spares a small H the other would erase.
  for (const bool light : {false, true}) {
    list.push_back({Level::kOtsu, light, 0, line_px});
    list.push_back({Level::kOtsu, light, line_px, 0});
    list.push_back({Level::kOtsu, light, line_px, line_px, true});
  }
  // A small H's gaps are narrower than that kernel: a thin line across it needs a 5 px one.
  if (line_px > 5) {
    for (const bool light : {false, true})
      list.push_back({Level::kOtsu, light, 5, 5, true});
  }
  // A small or steeply foreshortened H's bars may be two pixels wide: every opening above
  // erases them.
  for (const bool light : {false, true})
    list.push_back({Level::kOtsu, light, 0});
  list.push_back({Level::kLocalNarrow, false, 3});
  list.push_back({Level::kLocalNarrow, true, 3});
  return list;
}

void HSignDetector::binarise(const cv::Mat& gray, const HPass& pass, cv::Mat* binary) {
  // 255 marks the polarity looked for: dark (THRESH_BINARY_INV) or light.
  const int type = pass.light ? cv::THRESH_BINARY : cv::THRESH_BINARY_INV;
  const int short_side = std::min(gray.cols, gray.rows);
  HPass::Level level = pass.level;
  if (level == HPass::Level::kConfigured) {
    if (params_.threshold_mode == ThresholdMode::kFixed) {
      cv::threshold(gray, *binary, params_.fixed_threshold - 1, 255, type);
    } else if (params_.threshold_mode == ThresholdMode::kAdaptive) {
      const double offset = pass.light ? -params_.adaptive_offset : params_.adaptive_offset;
      cv::adaptiveThreshold(gray, *binary, 255, cv::ADAPTIVE_THRESH_MEAN_C, type,
                            params_.adaptive_block_px, offset);
    } else {
      level = HPass::Level::kOtsu;
    }
  }
  if (level == HPass::Level::kOtsu) {
    cv::threshold(gray, *binary, otsu_level_, 255, type);
  } else if (level == HPass::Level::kLocalWide || level == HPass::Level::kLocalNarrow) {
    // Local means over a quarter and a sixteenth of the short side: the pad against its nearby
    // ground under uneven light; a small offset keeps flat areas out.
    const int divisor = level == HPass::Level::kLocalWide ? 4 : 16;
    const int block = std::max(15, (short_side / divisor) | 1);
    cv::adaptiveThreshold(gray, *binary, 255, cv::ADAPTIVE_THRESH_MEAN_C, type, block,
                          pass.light ? -6.0 : 6.0);
  }
  if (!pass.half_resolution)
    applyMorphology(pass, 1.0, binary);
}

void applyMorphology(const HPass& pass, double scale, cv::Mat* binary) {
  const auto apply = [&](int side_px, int operation) {
    const int side = static_cast<int>(std::lround(side_px * scale)) | 1;
    if (side_px > 1)
      cv::morphologyEx(*binary, *binary, operation,
                       cv::getStructuringElement(cv::MORPH_RECT, cv::Size(side, side)));
  };
  if (pass.close_first)
    apply(pass.close_px, cv::MORPH_CLOSE);
  apply(pass.open_px, cv::MORPH_OPEN);
  if (!pass.close_first)
    apply(pass.close_px, cv::MORPH_CLOSE);
}

namespace {
void checkImage(const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 3 && image.channels() != 1))
    throw std::invalid_argument("HSignDetector::detect: need a non-empty 8-bit BGR or gray image");
}

void clearResult(HSignResult* result) {
  result->found = false;
  result->u_px = result->v_px = result->angle_rad = 0.0;
  result->contour.clear();
  result->corners.clear();
}
}  // namespace

bool HSignDetector::detect(const cv::Mat& image, HSignResult* result) {
  checkImage(image);
  const bool may_track =
      track_.state.mayTrack(params_.track, params_.track_min_age_frames,
                            params_.track_full_search_every_frames, image.size());
  // Frames in a row without the H (a camera over the water, low over the deck, on it): the
  // first pass finds a plainly seen H, the others are tried every few frames.
  const bool all_passes = frames_missed_ % params_.all_passes_every_frames_after_miss == 0;
  last_search_ = searchWithTrack(
      may_track, [&] { return trackedSearch(image, result); }, [&] { track_ = Track(); },
      [&] { fullSearch(image, result, all_passes); },
      [&](bool full) { updateTrack(image.size(), full, *result); });
  frames_missed_ =
      result->found ? 0 : (frames_missed_ + 1) % params_.all_passes_every_frames_after_miss;
  return result->found;
}

bool HSignDetector::detectFullFrame(const cv::Mat& image, HSignResult* result) {
  checkImage(image);
  last_search_ = Search::kFullFrame;
  fullSearch(image, result);
  updateTrack(image.size(), true, *result);
  return result->found;
}

void HSignDetector::resetTrack() {
  track_ = Track();
  frames_missed_ = 0;
}

void HSignDetector::updateTrack(const cv::Size& size, bool full, const HSignResult& result) {
  if (!result.found || result.corners.size() != static_cast<size_t>(kHCorners)) {
    track_.state.lose(full);
    return;
  }
  track_.state.keep(full, cv::Point2d(result.u_px, result.v_px), size);
  track_.corners_px = result.corners;
  if (full) {
    track_.pass = best_pass_;
    track_.source = best_source_;
  }
}

bool HSignDetector::trackedSearch(const cv::Mat& image, HSignResult* result) {
  // Only the region extractions that read nothing but the region repeat a full search exactly
  // there; an H a local pass found is searched for over the whole frame again.
  if (track_.source != RegionSource::kBoxOtsu && track_.source != RegionSource::kBoxOtsuNoLines)
    return false;
  // The box the pass would give: the last H's corners moved as the H moved in the last frame.
  const cv::Point2f motion(track_.state.motion());
  cv::Rect2f moved = cv::boundingRect(track_.corners_px);
  moved.x += motion.x;
  moved.y += motion.y;
  const cv::Rect box(
      cv::Point(static_cast<int>(std::floor(moved.x)), static_cast<int>(std::floor(moved.y))),
      cv::Point(static_cast<int>(std::ceil(moved.x + moved.width)),
                static_cast<int>(std::ceil(moved.y + moved.height))));
  const int margin = params_.border_margin_px;
  if (box.x <= margin || box.y <= margin || box.x + box.width >= image.cols - margin ||
      box.y + box.height >= image.rows - margin || std::min(box.width, box.height) < 4)
    return false;  // leaving the frame: the full search decides
  const HPass& pass = track_.pass;
  if (pass.channel != HPass::Channel::kGray && image.channels() != 3)
    return false;  // a gray frame has no colour
  tracking_ = true;
  const cv::Mat& source = channelRegion(image, pass.channel, regionAround(box, image.size()));
  current_box_ = box;
  double level = 0.0;
  const bool found = extractRegion(source, box, pass, track_.source, &level) &&
                     plausibleOutline(image.size()) && examineRegion(pass, level, result);
  tracking_ = false;
  if (!found)
    note(pass, "the tracked H is not where its motion puts it");
  return found;
}

cv::Rect HSignDetector::regionAround(const cv::Rect& box, const cv::Size& size) const {
  // A candidate's box is the binarisation's view of it, give or take the H's blurred edges: a
  // quarter of its size around it. A tracked box is the last frame's H moved, off by the
  // motion's error: an eighth (and the pixel work of a tracked frame is mostly this region's).
  const int divisor = tracking_ ? 8 : 4;
  const int pad_px = std::max(3, std::max(box.width, box.height) / divisor);
  return cv::Rect(box.x - pad_px, box.y - pad_px, box.width + 2 * pad_px, box.height + 2 * pad_px) &
         cv::Rect(0, 0, size.width, size.height);
}

const cv::Mat& HSignDetector::channelRegion(const cv::Mat& image, HPass::Channel channel,
                                            const cv::Rect& roi) {
  // The channel image over `roi` only, into the frame-sized buffer (the rest is stale): per
  // pixel the same values as channelImage().
  if (channel == HPass::Channel::kGray && image.channels() == 1)
    return image;
  cv::Mat& out = channel == HPass::Channel::kGray     ? gray_
                 : channel == HPass::Channel::kMinRgb ? min_rgb_
                                                      : max_rgb_;
  out.create(image.size(), CV_8UC1);
  cv::Mat target = out(roi);
  if (channel == HPass::Channel::kGray) {
    cv::cvtColor(image(roi), target, cv::COLOR_BGR2GRAY);
    return out;
  }
  cv::split(image(roi), planes_);
  const bool smallest = channel == HPass::Channel::kMinRgb;
  smallest ? cv::min(planes_[0], planes_[1], target) : cv::max(planes_[0], planes_[1], target);
  smallest ? cv::min(target, planes_[2], target) : cv::max(target, planes_[2], target);
  return out;
}

bool HSignDetector::plausibleOutline(const cv::Size& size) const {
  // The size limits plausibleCandidate() puts on a pass's contour, on the region's outline. (Its
  // solidity and notches, searchPass()'s cheap first look, would cost a quarter of a tracked
  // frame; the shape test after them is what decides.)
  const double area = outline_area_px2_ / (roi_scale_ * roi_scale_);
  return area >= params_.min_contour_area_px &&
         area <= params_.max_contour_area_fraction * size.width * size.height;
}

bool HSignDetector::fullSearch(const cv::Mat& image, HSignResult* result, bool all_passes) {
  clearResult(result);
  for (double& level : channel_otsu_)
    level = -1.0;
  examined_.clear();
  last_pass_count_ = 0;
  double best_score = 1e18;
  for (const HPass& pass : passes(image.size(), all_passes)) {
    if (pass.channel != HPass::Channel::kGray && image.channels() != 3)
      continue;  // a gray frame has no colour
    ++last_pass_count_;
    const cv::Mat& source = channelImage(image, pass.channel);
    // Otsu's level from every second pixel of every second row: the same level within a gray
    // step or so, at a fraction of OpenCV's full-frame histogram time.
    double& level = channel_otsu_[static_cast<int>(pass.channel)];
    if (level < 0.0)
      level = otsuLevel(source, 2);
    otsu_level_ = level;
    cv::Mat& binary = pass.half_resolution ? half_binary_ : binary_;
    binarise(pass.half_resolution ? halfResolution(source) : source, pass, &binary);
    // Two levels: outer boundaries and their holes. An H inside a ring's hole is again an outer
    // boundary.
    cv::findContours(binary, contours_, hierarchy_, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
    if (searchPass(source, pass, result, &best_score))
      break;  // the first pass to find an H ends the search
  }
  return result->found;
}

const cv::Mat& HSignDetector::halfResolution(const cv::Mat& source) {
  // The 2x2 means of the even part (an odd last column or row is at the border, where no
  // candidate is taken): a candidate's box maps back by a factor of 2 exactly.
  cv::resize(source(cv::Rect(0, 0, source.cols & ~1, source.rows & ~1)), half_,
             cv::Size(source.cols / 2, source.rows / 2), 0, 0, cv::INTER_AREA);
  return half_;
}

const cv::Mat& HSignDetector::channelImage(const cv::Mat& image, HPass::Channel channel) {
  const bool computed = channel_otsu_[static_cast<int>(channel)] >= 0.0;
  if (channel == HPass::Channel::kGray) {
    if (image.channels() == 1)
      return image;  // read in place
    if (!computed)
      cv::cvtColor(image, gray_, cv::COLOR_BGR2GRAY);
    return gray_;
  }
  cv::Mat& out = channel == HPass::Channel::kMinRgb ? min_rgb_ : max_rgb_;
  if (!computed) {
    cv::split(image, planes_);
    const auto pick = [&](const cv::Mat& a, const cv::Mat& b, cv::Mat& c) {
      channel == HPass::Channel::kMinRgb ? cv::min(a, b, c) : cv::max(a, b, c);
    };
    pick(planes_[0], planes_[1], out);
    pick(out, planes_[2], out);
  }
  return out;
}

bool HSignDetector::plausibleCandidate(int index, const cv::Size& size, double scale) const {
  // `size`: the pass's binary image; `scale`: its pixels per frame pixel.
  if (hierarchy_[index][3] >= 0)
    return false;  // a hole, not an outer boundary
  const std::vector<cv::Point>& contour = contours_[index];
  const double area = cv::contourArea(contour);
  if (area < params_.min_contour_area_px * scale * scale ||
      area > params_.max_contour_area_fraction * size.width * size.height)
    return false;
  // A candidate touching the border is cut: its centre and shape would be wrong.
  const cv::Rect box = cv::boundingRect(contour);
  const int margin = params_.border_margin_px;
  if (box.x <= margin || box.y <= margin || box.x + box.width >= size.width - margin ||
      box.y + box.height >= size.height - margin || std::min(box.width, box.height) < 4)
    return false;
  // A region with large holes (a tag, an O, a frame) is not the H.
  double hole_area = 0.0;
  for (int child = hierarchy_[index][2]; child >= 0; child = hierarchy_[child][0])
    hole_area += cv::contourArea(contours_[child]);
  return hole_area <= 0.2 * area;
}

bool HSignDetector::searchPass(const cv::Mat& gray, const HPass& pass, HSignResult* best,
                               double* best_score) {
  // Rank the plausible candidates by their notches and examine the most H-like first, at most
  // kMaxCandidates of them: a textured frame (paving, grass) holds thousands of blobs.
  constexpr int kMaxCandidates = 40;
  constexpr double kConfidentScore = 0.04;  // model residual plus the prior's distance [-]
  ranked_.clear();
  // The contours are in the pass's binary image: at half resolution, half the frame's pixels.
  const double scale = pass.half_resolution ? 0.5 : 1.0;
  const cv::Size binary_size(static_cast<int>(gray.cols * scale),
                             static_cast<int>(gray.rows * scale));
  for (int i = 0; i < static_cast<int>(contours_.size()); ++i) {
    if (!plausibleCandidate(i, binary_size, scale))
      continue;
    // An H fills 37-79% of its convex hull (bars 15-35% of its width, crossbar 10-30% of its
    // height): a solid blob or a thin line is none. And it has two deep notches.
    cv::convexHull(contours_[i], hull_);
    const double solidity = cv::contourArea(contours_[i]) / std::max(1.0, cv::contourArea(hull_));
    const double notch = solidity < 0.15 || solidity > 0.92 ? 0.0 : secondNotchDepth(contours_[i]);
    if (notch >= 0.12)
      ranked_.push_back({notch, i});
  }
  std::sort(ranked_.begin(), ranked_.end(), std::greater<>());
  if (ranked_.size() > static_cast<size_t>(kMaxCandidates))
    ranked_.resize(kMaxCandidates);
  bool found = false;
  for (const auto& [notch, i] : ranked_) {
    // The same region, seen by an earlier pass of the same image, polarity and clean-up, was
    // examined: the region is re-extracted with the pass's opening and closing, so another
    // clean-up of the same box is another look (a line both joining and cutting the H needs both).
    // (A box the half-resolution pass examined is examined again at full resolution: its box
    // was the half image's, doubled.)
    const cv::Rect pass_box = cv::boundingRect(contours_[i]);
    const int factor = pass.half_resolution ? 2 : 1;
    const cv::Rect box(pass_box.x * factor, pass_box.y * factor, pass_box.width * factor,
                       pass_box.height * factor);
    const int key = static_cast<int>(pass.light) + 2 * static_cast<int>(pass.channel) +
                    8 * (pass.open_px + 64 * (pass.close_px + 64 * pass.close_first)) +
                    (1 << 24) * static_cast<int>(pass.half_resolution);
    bool seen = false;
    for (const auto& [other_key, other] : examined_)
      seen = seen ||
             (other_key == key && (box & other).area() > 0.8 * std::max(box.area(), other.area()));
    if (seen)
      continue;
    examined_.push_back({key, box});
    if (!examineBox(gray, box, pass, &candidate_))
      continue;
    const double score = candidate_.shape.residual + priorScore(candidate_.shape);
    if (score < *best_score) {
      *best_score = score;
      best_pass_ = pass;
      best_source_ = candidate_source_;
      std::swap(*best, candidate_);  // the buffers change hands; nothing is copied
      found = true;
    }
    // A close fit of the configured pad's H ends the pass: the rest cannot do much better.
    if (score < kConfidentScore)
      break;
  }
  return found;
}

double HSignDetector::priorScore(const HShape& shape) const {
  // Distance of the measured proportions to the configured pad's, weighted below the model's
  // residual: the pad's own H wins among several H's, any H is still found.
  const double bar = pad_.h_bar_width_m / pad_.h_width_m;
  const double crossbar = pad_.h_crossbar_height_m / pad_.h_length_m;
  return 0.25 * (std::abs(shape.bar_fraction[0] - bar) + std::abs(shape.bar_fraction[1] - bar) +
                 std::abs(shape.crossbar_fraction - crossbar));
}

bool HSignDetector::globalLevel(const HPass& pass, double* level) const {
  // The gray level a pass splits the whole frame at, when it has one [gray].
  const bool configured = pass.level == HPass::Level::kConfigured;
  if (configured && params_.threshold_mode == ThresholdMode::kFixed) {
    *level = params_.fixed_threshold - 0.5;
    return true;
  }
  if (pass.level == HPass::Level::kOtsu ||
      (configured && params_.threshold_mode == ThresholdMode::kOtsu)) {
    *level = otsu_level_ + 0.5;
    return true;
  }
  return false;
}

double HSignDetector::regionLevel(const cv::Mat& gray, const cv::Rect& box,
                                  const cv::Rect2d& scaled, const HPass& pass,
                                  RegionSource source) {
  // The level from the candidate's own box: the margin may hold a ring or the ground beyond the
  // pad, which would pull the level toward them and merge the H with its ring. First Otsu's;
  // then the pass's own (a thin, blurred H is fainter than its surround is dark, and Otsu's
  // level there may break it), or, for a local pass, halfway between the means of what it took
  // for H and for surround. In the region's polarity (the H dark) [gray].
  if (source == RegionSource::kBoxOtsu || source == RegionSource::kBoxOtsuNoLines) {
    // (otsuLevel() is cv::THRESH_OTSU's level without its binary image, which the region's
    // threshold below writes again, and in a third of its time on a region.)
    const cv::Rect inner = cv::Rect(scaled) & cv::Rect(0, 0, roi_gray_.cols, roi_gray_.rows);
    return otsuLevel(roi_gray_(inner), 1);
  }
  double level = 0.0;
  if (!globalLevel(pass, &level)) {
    const cv::Scalar ink = cv::mean(gray(box), binary_(box));
    const cv::Scalar surround = cv::mean(gray(box), ~binary_(box));
    level = 0.5 * (ink[0] + surround[0]);
  }
  return pass.light ? 255.0 - level : level;
}

bool HSignDetector::extractRegion(const cv::Mat& gray, const cv::Rect& box, const HPass& pass,
                                  RegionSource source, double* level) {
  // Around the candidate only ink and plate are seen, so Otsu's level there sits in the middle of
  // the H's blurred edges. A small candidate is magnified (bilinear) to about 64 px first, so
  // that its 12 corners stand out from the pixel steps.
  roi_ = regionAround(box, gray.size());
  roi_scale_ = std::min(6.0, std::max(1.0, 64.0 / std::max(box.width, box.height)));
  // From here on the H is dark: a light one is inverted. roi_gray_ is only a header: onto
  // roi_buffer_, or onto the frame itself (read only).
  if (roi_scale_ > 1.0) {
    cv::resize(gray(roi_), roi_buffer_, cv::Size(), roi_scale_, roi_scale_, cv::INTER_LINEAR);
    if (pass.light)
      cv::bitwise_not(roi_buffer_, roi_buffer_);
    roi_gray_ = roi_buffer_;
  } else if (pass.light) {
    cv::bitwise_not(gray(roi_), roi_buffer_);
    roi_gray_ = roi_buffer_;
  } else {
    roi_gray_ = gray(roi_);
  }
  const cv::Rect2d scaled((box.x - roi_.x) * roi_scale_, (box.y - roi_.y) * roi_scale_,
                          box.width * roi_scale_, box.height * roi_scale_);
  *level = regionLevel(gray, box, scaled, pass, source);
  if (source == RegionSource::kPassMask) {
    // What a local pass saw itself, magnified (its level differs from place to place).
    cv::resize(binary_(roi_), roi_binary_, roi_gray_.size(), 0, 0, cv::INTER_LINEAR);
    cv::threshold(roi_binary_, roi_binary_, 127, 255, cv::THRESH_BINARY);
  } else if (source == RegionSource::kBoxOtsuNoLines) {
    // Lines of either polarity thinner than a tenth of the candidate's narrower side: a closing
    // bridges the gaps a line of the surround's colour cuts into the H, then an opening cuts off
    // the lines of the H's colour that join it to its surround. An H's strokes are at least 15%
    // of its width; a disc fits them at any angle, where a square would not.
    cv::threshold(roi_gray_, roi_binary_, *level, 255, cv::THRESH_BINARY_INV);
    const int side =
        std::max(3, static_cast<int>(std::lround(0.1 * std::min(scaled.width, scaled.height))) | 1);
    const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(side, side));
    cv::morphologyEx(roi_binary_, roi_binary_, cv::MORPH_CLOSE, disc);
    cv::morphologyEx(roi_binary_, roi_binary_, cv::MORPH_OPEN, disc);
  } else {
    cv::threshold(roi_gray_, roi_binary_, *level, 255, cv::THRESH_BINARY_INV);
    applyMorphology(pass, roi_scale_, &roi_binary_);
  }
  cv::findContours(roi_binary_, local_contours_, local_hierarchy_, cv::RETR_CCOMP,
                   cv::CHAIN_APPROX_NONE);
  // The region is the outer contour that covers the candidate's box best, and stays inside the
  // region (else it has merged with its surround at this level).
  int chosen = -1;
  double chosen_overlap = 0.5;
  for (int i = 0; i < static_cast<int>(local_contours_.size()); ++i) {
    if (local_hierarchy_[i][3] >= 0)
      continue;
    const cv::Rect2d own(cv::boundingRect(local_contours_[i]));
    const double overlap = (own & scaled).area() / std::max(own.area(), scaled.area());
    if (overlap > chosen_overlap) {
      chosen_overlap = overlap;
      chosen = i;
    }
  }
  if (chosen < 0)
    return false;
  const cv::Rect own = cv::boundingRect(local_contours_[chosen]);
  if (own.x <= 0 || own.y <= 0 || own.x + own.width >= roi_gray_.cols ||
      own.y + own.height >= roi_gray_.rows)
    return false;
  // The H is solid: holes no larger than the cracks of worn paint.
  const double area = cv::contourArea(local_contours_[chosen]);
  double hole_area = 0.0;
  for (int child = local_hierarchy_[chosen][2]; child >= 0; child = local_hierarchy_[child][0])
    hole_area += cv::contourArea(local_contours_[child]);
  if (hole_area > 0.15 * area)
    return false;
  outline_.swap(local_contours_[chosen]);
  outline_area_px2_ = area;
  return true;
}

void HSignDetector::refineCorners(const std::vector<cv::Point>& outline,
                                  const std::vector<int>& vertices, double level) {
  // Each edge: a line through the middle of its contour points (the ends are rounded by blur),
  // then each point moved along the line's normal to where the gray profile crosses the
  // ink/plate level (the contour steps pixel by pixel along a slanted edge), and a fit again
  // without outliers (a line crossing the edge pulls single points away).
  const int n = static_cast<int>(outline.size());
  lines_.resize(kHCorners);
  for (int k = 0; k < kHCorners; ++k) {
    const int first = vertices[k];
    int count = vertices[(k + 1) % kHCorners] - first;
    if (count <= 0)
      count += n;
    const int trim = std::max(1, count / 5);
    edge_points_.clear();
    for (int j = trim; j <= count - trim; ++j)
      edge_points_.push_back(outline[(first + j) % n]);
    if (edge_points_.size() < 2)
      edge_points_.assign({outline[first], outline[(first + count) % n]});
    fitLineL2(edge_points_, &lines_[k]);
    const cv::Point2f direction(lines_[k][0], lines_[k][1]), base(lines_[k][2], lines_[k][3]);
    const cv::Point2f normal(-direction.y, direction.x);
    edge_subpixel_.clear();
    for (const cv::Point& point : edge_points_) {
      const cv::Point2f on_line = base + direction * (cv::Point2f(point) - base).dot(direction);
      double previous = bilinear(roi_gray_, on_line - 3.0f * normal) - level;
      for (int step = -5; step <= 6; ++step) {
        const float t = 0.5f * static_cast<float>(step);
        const double value = bilinear(roi_gray_, on_line + t * normal) - level;
        if ((previous < 0.0) != (value < 0.0)) {
          const double fraction = previous / (previous - value);
          edge_subpixel_.push_back(on_line +
                                   (t - 0.5f + static_cast<float>(0.5 * fraction)) * normal);
          break;
        }
        previous = value;
      }
    }
    if (edge_subpixel_.size() >= 3)
      fitEdgeLine(edge_subpixel_, &lines_[k]);
  }
  corners_.resize(kHCorners);
  for (int k = 0; k < kHCorners; ++k) {
    // Corner k joins edge k-1 and edge k.
    const cv::Vec4f& a = lines_[(k + kHCorners - 1) % kHCorners];
    const cv::Vec4f& b = lines_[k];
    cv::Point2d crossing;
    if (!intersectLines({a[2], a[3]}, {a[2] + a[0], a[3] + a[1]}, {b[2], b[3]},
                        {b[2] + b[0], b[3] + b[1]}, &crossing))
      crossing = cv::Point2d(outline[vertices[k]]);
    // A corner far from its contour vertex means two nearly parallel edges: keep the vertex.
    if (cv::norm(crossing - cv::Point2d(outline[vertices[k]])) > 4.0 * roi_scale_ + 3.0)
      crossing = cv::Point2d(outline[vertices[k]]);
    corners_[k] = cv::Point2f(crossing);
  }
}

bool HSignDetector::examineCandidate(const cv::Mat& gray, const std::vector<cv::Point>& contour,
                                     const HPass& pass, HSignResult* result) {
  return examineBox(gray, cv::boundingRect(contour), pass, result);
}

bool HSignDetector::examineBox(const cv::Mat& gray, const cv::Rect& box, const HPass& pass,
                               HSignResult* result) {
  double level = 0.0;
  current_box_ = box;
  double global = 0.0;
  const bool local = !globalLevel(pass, &global);
  for (const RegionSource source : {RegionSource::kBoxOtsu, RegionSource::kPassLevel,
                                    RegionSource::kPassMask, RegionSource::kBoxOtsuNoLines}) {
    if (source == RegionSource::kPassMask && !local)
      continue;  // a global pass's mask is its level
    if (!extractRegion(gray, current_box_, pass, source, &level)) {
      note(pass, "no clean region at its level");
      continue;
    }
    if (examineRegion(pass, level, result)) {
      candidate_source_ = source;
      return true;
    }
  }
  return false;
}

bool HSignDetector::examineRegion(const HPass& pass, double level, HSignResult* result) {
  // The 12 corners at a fine, then coarser polygon tolerances (blur rounds a small H's corners
  // into several vertices each); the first set that makes an H wins.
  std::vector<int> previous;
  bool is_h = false;
  for (const double tolerance : {0.005, 0.012, 0.02, 0.03}) {
    if (!twelveVertices(outline_, tolerance, &vertex_index_)) {
      note(pass, "not 12 corners (" + std::to_string(vertex_index_.size()) + ")");
      continue;
    }
    if (vertex_index_ == previous)
      continue;
    previous = vertex_index_;
    is_h = examineCorners(pass, level);
    if (is_h)
      break;
  }
  if (!is_h || !hPose(shape_, &pose_))
    return false;
  note(pass, "an H");
  fillResult(pass, result);
  return true;
}

bool HSignDetector::examineCorners(const HPass& pass, double level) {
  // The order of convex and reflex corners on the contour's own vertices first: refining the
  // corners (line fits along every edge) costs far more.
  corners_.clear();
  for (const int index : vertex_index_)
    corners_.emplace_back(outline_[index]);
  if (labelHCorners(corners_) < 0) {
    note(pass, "12 corners, not in an H's convex/reflex order");
    return false;
  }
  refineCorners(outline_, vertex_index_, level);
  const int start = labelHCorners(corners_);
  if (start < 0) {
    note(pass, "12 corners, not in an H's convex/reflex order");
    return false;
  }
  ordered_ = inHOrder(corners_, start);
  std::string why;
  const bool measured = measureH(ordered_, &shape_);
  shape_.size_px /= roi_scale_;  // the region is magnified; the corners' noise is the frame's
  if (!measured || !withinLimits(shape_, params_.shape, &why)) {
    char numbers[160];
    std::snprintf(numbers, sizeof(numbers),
                  " (residual %.3f, bars %.3f %.3f, crossbar %.3f at %.3f, aspect %.2f)",
                  shape_.residual, shape_.bar_fraction[0], shape_.bar_fraction[1],
                  shape_.crossbar_fraction, shape_.crossbar_offset, shape_.aspect);
    note(pass, (why.empty() ? std::string("degenerate corners") : why) + numbers);
    return false;
  }
  // The polygon must cover the region: a ragged blob whose 12 strongest vertices happen to
  // alternate like an H's does not.
  const double region_area = outline_area_px2_;
  const double polygon_area = std::abs(cv::contourArea(ordered_));
  if (!(polygon_area > 0.8 * region_area && polygon_area < 1.25 * region_area)) {
    note(pass, "the 12 corners do not cover the region");
    return false;
  }
  return true;
}

void HSignDetector::note(const HPass& pass, const std::string& what) const {
  if (!trace_)
    return;
  static const char* const kLevels[] = {"configured", "otsu", "local wide", "local narrow"};
  static const char* const kChannels[] = {"gray", "min rgb", "max rgb"};
  char text[192];
  std::snprintf(text, sizeof(text), "%s %s %s open %d close %d%s%s: candidate %d,%d %dx%d: ",
                kChannels[static_cast<int>(pass.channel)], kLevels[static_cast<int>(pass.level)],
                pass.light ? "light" : "dark", pass.open_px, pass.close_px,
                pass.close_first ? " (close first)" : "",
                pass.half_resolution ? " (half resolution)" : "", current_box_.x, current_box_.y,
                current_box_.width, current_box_.height);
  trace_(text + what);
}

void HSignDetector::fillResult(const HPass& pass, HSignResult* result) {
  // Region pixels back to image pixels: the pixel centres of both grids line up under
  // cv::resize's INTER_LINEAR, (x + 0.5) / scale - 0.5.
  const double s = roi_scale_;
  const auto toImage = [&](const cv::Point2d& p) {
    return cv::Point2d((p.x + 0.5) / s - 0.5 + roi_.x, (p.y + 0.5) / s - 0.5 + roi_.y);
  };
  // Reset field by field: the vectors keep their capacity from frame to frame.
  result->contour.clear();
  result->corners.clear();
  result->found = true;
  const cv::Point2d centre = toImage(pose_.centre_px);
  result->u_px = centre.x;
  result->v_px = centre.y;
  result->angle_rad = pose_.angle_rad;
  result->light_on_dark = pass.light;
  result->shape = shape_;
  result->match_score = matchScore(outline_);
  result->contour_area_px2 = outline_area_px2_ / (s * s);
  result->contour.reserve(outline_.size());
  if (s == 1.0) {
    for (const cv::Point& p : outline_)
      result->contour.push_back(p + roi_.tl());  // the same pixels, moved by the region's corner
  } else {
    for (const cv::Point& p : outline_) {
      const cv::Point2d q = toImage(p);
      result->contour.emplace_back(static_cast<int>(std::lround(q.x)),
                                   static_cast<int>(std::lround(q.y)));
    }
  }
  for (const cv::Point2f& p : ordered_)
    result->corners.emplace_back(toImage(p));
  turningPoints(result->contour, &turns_);
  result->rect = cv::minAreaRect(turns_);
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
