#include "deck_landing/vision/h_shape.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace vision {

namespace {
using params::fail;

// hOutline()'s convex (true) and reflex (false) corners, from corner 0.
constexpr bool kHConvex[kHCorners] = {true, true,  true, false, false, true,
                                      true, true,  true, false, false, true};

double chordOffset(const cv::Point2d& prev, const cv::Point2d& here, const cv::Point2d& next) {
  const cv::Point2d chord = next - prev;
  const double length = cv::norm(chord);
  return length < 1e-9 ? cv::norm(here - prev) : std::abs(chord.cross(here - prev)) / length;
}

cv::Point2d mapPoint(const cv::Matx33d& h, const cv::Point2d& p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}
}  // namespace

params::FieldList fieldList(HShapeLimits& s) {
  using params::Bounds;
  return {
      params::real("min_bar_fraction", s.min_bar_fraction, "-", Bounds::nonNegative(),
                   "each bar's width over the H's width, least; below max_bar_fraction"),
      params::real("max_bar_fraction", s.max_bar_fraction, "-", Bounds::fromBelow(0.0, 0.5),
                   "each bar's width over the H's width, most"),
      params::real("min_crossbar_fraction", s.min_crossbar_fraction, "-", Bounds::nonNegative(),
                   "the crossbar's height over the H's height, least; below max_crossbar_fraction"),
      params::real("max_crossbar_fraction", s.max_crossbar_fraction, "-",
                   Bounds::fromBelow(0.0, 1.0), "the crossbar's height over the H's height, most"),
      params::real("max_crossbar_offset", s.max_crossbar_offset, "-", Bounds::fromBelow(0.0, 0.5),
                   "crossbar centre from the H's middle over its height"),
      params::real("max_bar_ratio", s.max_bar_ratio, "-", Bounds::atLeast(1.0),
                   "wider bar over narrower"),
      params::real("min_aspect", s.min_aspect, "-", Bounds::positive(),
                   "bar length over the H's width in the image, least; below max_aspect"),
      params::real("max_aspect", s.max_aspect, "-", Bounds::nonNegative(),
                   "bar length over the H's width in the image, most"),
      params::real("max_shape_residual", s.max_residual, "-", Bounds::aboveUpTo(0.0, 1.0),
                   "largest corner distance from the H model over the H's side, in its plane"),
      params::real("corner_noise_px", s.corner_noise_px, "px", Bounds::nonNegative(),
                   "corner noise allowed on top of max_shape_residual"),
  };
}

bool HShapeLimits::isValid(std::string* why) const {
  HShapeLimits limits = *this;
  if (!params::checkFields(fieldList(limits), why))
    return false;
  if (!(min_bar_fraction < max_bar_fraction))
    return fail(why, "min_bar_fraction must be below max_bar_fraction");
  if (!(min_crossbar_fraction < max_crossbar_fraction))
    return fail(why, "min_crossbar_fraction must be below max_crossbar_fraction");
  if (!(min_aspect < max_aspect))
    return fail(why, "min_aspect must be below max_aspect");
  return true;
}

bool twelveVertices(const std::vector<cv::Point>& contour, double tolerance_fraction,
                    std::vector<int>* vertex_index) {
  vertex_index->clear();
  if (contour.size() < static_cast<size_t>(kHCorners))
    return false;
  const double perimeter = cv::arcLength(contour, true);
  // approxPolyDP gives points, not indices, and may start anywhere on a closed curve: find each
  // vertex on the contour and sort the indices into the contour's order.
  std::vector<cv::Point> polygon;
  cv::approxPolyDP(contour, polygon, tolerance_fraction * perimeter, true);
  for (const cv::Point& vertex : polygon) {
    const auto at = std::find(contour.begin(), contour.end(), vertex);
    if (at == contour.end())
      return false;
    vertex_index->push_back(static_cast<int>(at - contour.begin()));
  }
  std::sort(vertex_index->begin(), vertex_index->end());
  vertex_index->erase(std::unique(vertex_index->begin(), vertex_index->end()), vertex_index->end());
  // Douglas-Peucker keeps its start point even on a straight edge, and blur rounds corners into
  // several vertices: drop the least significant until 12 are left.
  while (vertex_index->size() > static_cast<size_t>(kHCorners)) {
    const int m = static_cast<int>(vertex_index->size());
    int weakest = -1;
    double weakest_offset = 0.04 * perimeter;
    for (int k = 0; k < m; ++k) {
      const double offset = chordOffset(contour[(*vertex_index)[(k + m - 1) % m]],
                                        contour[(*vertex_index)[k]],
                                        contour[(*vertex_index)[(k + 1) % m]]);
      if (offset < weakest_offset) {
        weakest_offset = offset;
        weakest = k;
      }
    }
    if (weakest < 0)
      return false;  // more than 12 significant corners
    vertex_index->erase(vertex_index->begin() + weakest);
  }
  return vertex_index->size() == static_cast<size_t>(kHCorners);
}

double secondNotchDepth(const std::vector<cv::Point>& outline) {
  if (outline.size() < 8)
    return 0.0;
  std::vector<int> hull;
  cv::convexHull(outline, hull, false, false);
  if (hull.size() < 4)
    return 0.0;
  // convexityDefects wants the hull's indices in the contour's order.
  std::sort(hull.begin(), hull.end());
  std::vector<cv::Vec4i> defects;
  try {
    cv::convexityDefects(outline, hull, defects);
  } catch (const cv::Exception&) {
    return 0.0;  // a self-touching outline: no H
  }
  double deepest[2] = {0.0, 0.0};
  for (const cv::Vec4i& defect : defects) {
    const double depth = defect[3] / 256.0;  // fixed point, 8 fractional bits
    if (depth > deepest[0]) {
      deepest[1] = deepest[0];
      deepest[0] = depth;
    } else if (depth > deepest[1]) {
      deepest[1] = depth;
    }
  }
  const cv::Rect box = cv::boundingRect(outline);
  return deepest[1] / std::max(1, std::max(box.width, box.height));
}

std::vector<bool> convexCorners(const std::vector<cv::Point2f>& polygon) {
  const int m = static_cast<int>(polygon.size());
  double area = 0.0;  // twice the signed area: its sign is the polygon's turning direction
  for (int k = 0; k < m; ++k)
    area += static_cast<double>(polygon[k].cross(polygon[(k + 1) % m]));
  std::vector<bool> convex(m);
  for (int k = 0; k < m; ++k) {
    const cv::Point2f& prev = polygon[(k + m - 1) % m];
    const cv::Point2f& next = polygon[(k + 1) % m];
    const double turn = static_cast<double>((polygon[k] - prev).cross(next - polygon[k]));
    convex[k] = (turn > 0.0) == (area > 0.0);
  }
  return convex;
}

int labelHCorners(const std::vector<cv::Point2f>& polygon) {
  if (polygon.size() != static_cast<size_t>(kHCorners))
    return -1;
  const std::vector<bool> convex = convexCorners(polygon);
  int starts[2] = {-1, -1}, found = 0;
  for (int start = 0; start < kHCorners && found < 2; ++start) {
    bool matches = true;
    for (int k = 0; k < kHCorners && matches; ++k)
      matches = convex[(start + k) % kHCorners] == kHConvex[k];
    if (matches)
      starts[found++] = start;
  }
  if (found != 2)
    return -1;  // an H's sequence matches twice, half a turn apart
  const auto edge0 = [&](int start) {
    return cv::norm(polygon[(start + 1) % kHCorners] - polygon[start]);
  };
  return edge0(starts[0]) >= edge0(starts[1]) ? starts[0] : starts[1];
}

std::vector<cv::Point2f> inHOrder(const std::vector<cv::Point2f>& polygon, int start) {
  std::vector<cv::Point2f> ordered(polygon.size());
  for (size_t k = 0; k < polygon.size(); ++k)
    ordered[k] = polygon[(start + k) % polygon.size()];
  return ordered;
}

namespace {
// The H model in the square [-1, 1]^2 of its outer rectangle (x along the bars, y across), in
// hOutline() order: bar 0's inner edge at y = inner0, bar 1's at inner1, the crossbar between
// x = bottom and x = top.
std::vector<cv::Point2f> modelCorners(double inner0, double inner1, double top, double bottom) {
  const auto p = [](double x, double y) {
    return cv::Point2f(static_cast<float>(x), static_cast<float>(y));
  };
  return {p(-1, -1),    p(1, -1),     p(1, inner0),  p(top, inner0),    p(top, inner1),
          p(1, inner1), p(1, 1),      p(-1, 1),      p(-1, inner1),     p(bottom, inner1),
          p(bottom, inner0), p(-1, inner0)};
}

// The model's free parameters read off corners mapped into the square.
void readModel(const std::vector<cv::Point2d>& p, double* inner0, double* inner1, double* top,
               double* bottom) {
  *inner0 = (p[2].y + p[3].y + p[10].y + p[11].y) / 4.0;
  *inner1 = (p[4].y + p[5].y + p[8].y + p[9].y) / 4.0;
  *top = (p[3].x + p[4].x) / 2.0;
  *bottom = (p[9].x + p[10].x) / 2.0;
}

bool mapAll(const cv::Matx33d& h, const std::vector<cv::Point2f>& corners,
            std::vector<cv::Point2d>* mapped) {
  mapped->resize(corners.size());
  for (size_t k = 0; k < corners.size(); ++k) {
    (*mapped)[k] = mapPoint(h, corners[k]);
    if (!std::isfinite((*mapped)[k].x) || !std::isfinite((*mapped)[k].y))
      return false;
  }
  return true;
}
}  // namespace

namespace {
// The homography mapping `from` onto `to` that minimises the algebraic error (the direct linear
// transform, h33 = 1, on points centred and scaled to unit spread): what cv::findHomography's
// first step gives, without its iterative refinement, at a fraction of the time.
bool leastSquaresHomography(const std::vector<cv::Point2f>& from,
                            const std::vector<cv::Point2f>& to, cv::Mat* h) {
  const int n = static_cast<int>(from.size());
  cv::Point2d mean(0, 0);
  for (const cv::Point2f& p : from)
    mean += cv::Point2d(p);
  mean *= 1.0 / n;
  double spread = 0.0;
  for (const cv::Point2f& p : from)
    spread += cv::norm(cv::Point2d(p) - mean);
  const double scale = spread > 0.0 ? n / spread : 1.0;
  // The normal equations summed row by row and solved by Cholesky, as cv::solve's DECOMP_NORMAL
  // does, without its matrices on the heap (three fits a candidate, a tenth of a tracked frame).
  Eigen::Matrix<double, 8, 8> normal = Eigen::Matrix<double, 8, 8>::Zero();
  Eigen::Matrix<double, 8, 1> right = Eigen::Matrix<double, 8, 1>::Zero();
  for (int i = 0; i < n; ++i) {
    const double px = (from[i].x - mean.x) * scale, py = (from[i].y - mean.y) * scale;
    const double u = to[i].x, v = to[i].y;
    Eigen::Matrix<double, 8, 1> row_u, row_v;
    row_u << px, py, 1, 0, 0, 0, -u * px, -u * py;
    row_v << 0, 0, 0, px, py, 1, -v * px, -v * py;
    normal.selfadjointView<Eigen::Lower>().rankUpdate(row_u);
    normal.selfadjointView<Eigen::Lower>().rankUpdate(row_v);
    right += u * row_u + v * row_v;
  }
  const Eigen::LLT<Eigen::Matrix<double, 8, 8>, Eigen::Lower> cholesky(normal);
  if (cholesky.info() != Eigen::Success)
    return false;
  const Eigen::Matrix<double, 8, 1> x = cholesky.solve(right);
  const cv::Matx33d normalised(x(0), x(1), x(2), x(3), x(4), x(5), x(6), x(7), 1.0);
  const cv::Matx33d centring(scale, 0, -scale * mean.x, 0, scale, -scale * mean.y, 0, 0, 1);
  *h = cv::Mat(normalised * centring);
  return true;
}
}  // namespace

bool measureH(const std::vector<cv::Point2f>& corners, HShape* shape) {
  if (corners.size() != static_cast<size_t>(kHCorners))
    return false;
  // A first guess maps the outer quadrilateral (corners 0, 1, 6, 7) onto the square; then the
  // model's proportions and the homography are refitted in turn, by least squares over all 12
  // corners, so that blur-rounded bar ends (short edges, poorly fitted) weigh no more than the rest.
  const cv::Point2f image_quad[4] = {corners[0], corners[1], corners[6], corners[7]};
  const cv::Point2f square[4] = {{-1.0f, -1.0f}, {1.0f, -1.0f}, {1.0f, 1.0f}, {-1.0f, 1.0f}};
  cv::Mat h_mat = cv::getPerspectiveTransform(image_quad, square);
  if (h_mat.empty() || std::abs(cv::determinant(h_mat)) < 1e-12)
    return false;
  std::vector<cv::Point2d> p;
  std::vector<cv::Point2f> model;
  double inner0 = 0, inner1 = 0, top = 0, bottom = 0;
  for (int iteration = 0; iteration < 3; ++iteration) {
    if (!mapAll(cv::Matx33d(h_mat), corners, &p))
      return false;
    readModel(p, &inner0, &inner1, &top, &bottom);
    model = modelCorners(inner0, inner1, top, bottom);
    if (!leastSquaresHomography(corners, model, &h_mat))
      return false;
  }
  if (!mapAll(cv::Matx33d(h_mat), corners, &p))
    return false;
  double residual = 0.0;
  for (int k = 0; k < kHCorners; ++k)
    residual = std::max(residual, cv::norm(p[k] - cv::Point2d(model[k])));
  // The square's side is 2: halve to fractions of the H's size.
  shape->residual = 0.5 * residual;
  shape->bar_fraction[0] = 0.5 * (inner0 + 1.0);
  shape->bar_fraction[1] = 0.5 * (1.0 - inner1);
  shape->crossbar_fraction = 0.5 * (top - bottom);
  shape->crossbar_offset = 0.25 * (top + bottom);
  shape->image_to_plane = cv::Matx33d(h_mat);
  const double length = cv::norm(corners[1] - corners[0]) + cv::norm(corners[6] - corners[7]);
  const double width = cv::norm(corners[7] - corners[0]) + cv::norm(corners[6] - corners[1]);
  shape->aspect = width > 0.0 ? length / width : 0.0;
  shape->size_px = 0.25 * (length + width);
  return true;
}

bool withinLimits(const HShape& shape, const HShapeLimits& limits, std::string* why) {
  const double allowed =
      limits.max_residual + limits.corner_noise_px / std::max(1.0, shape.size_px);
  if (!(shape.residual <= allowed))
    return fail(why, "corners too far from the H model");
  for (const double bar : shape.bar_fraction)
    if (!(bar >= limits.min_bar_fraction && bar <= limits.max_bar_fraction))
      return fail(why, "bar width out of range");
  const double wide = std::max(shape.bar_fraction[0], shape.bar_fraction[1]);
  const double narrow = std::min(shape.bar_fraction[0], shape.bar_fraction[1]);
  if (!(wide <= limits.max_bar_ratio * narrow))
    return fail(why, "bars of unequal width");
  if (!(shape.crossbar_fraction >= limits.min_crossbar_fraction &&
        shape.crossbar_fraction <= limits.max_crossbar_fraction))
    return fail(why, "crossbar height out of range");
  if (!(std::abs(shape.crossbar_offset) <= limits.max_crossbar_offset))
    return fail(why, "crossbar too far from the middle");
  if (!(shape.aspect >= limits.min_aspect && shape.aspect <= limits.max_aspect))
    return fail(why, "length over width out of range");
  return true;
}

bool intersectLines(const cv::Point2d& a, const cv::Point2d& b, const cv::Point2d& c,
                    const cv::Point2d& d, cv::Point2d* crossing) {
  const cv::Point2d r = b - a, s = d - c;
  const double denominator = r.cross(s);
  if (std::abs(denominator) < 1e-12 * std::max(1.0, cv::norm(r) * cv::norm(s)))
    return false;
  *crossing = a + r * ((c - a).cross(s) / denominator);
  return true;
}

namespace {
// gamma of the line from pose->centre_px to `vanishing` (homogeneous), oriented along `toward`.
bool poseFromVanishing(const cv::Vec3d& vanishing, const cv::Point2d& toward, HPose* pose) {
  const cv::Point2d centre = pose->centre_px;
  cv::Point2d axis(vanishing[0] - vanishing[2] * centre.x, vanishing[1] - vanishing[2] * centre.y);
  if (axis.dot(toward) < 0.0)
    axis = -axis;
  if (!std::isfinite(centre.x) || !std::isfinite(centre.y) || !(cv::norm(axis) > 1e-12))
    return false;
  // gamma from the image's v axis toward +u, folded into (-pi/2, pi/2] (the H's half-turn).
  double gamma = std::atan2(axis.x, axis.y);
  if (gamma <= -M_PI / 2.0)
    gamma += M_PI;
  else if (gamma > M_PI / 2.0)
    gamma -= M_PI;
  pose->angle_rad = gamma;
  return true;
}
}  // namespace

bool hPose(const HShape& shape, HPose* pose) {
  // The model's homography, inverted: the centre of the square and the image of its x axis (the
  // vanishing point of the bars' direction, in homogeneous coordinates).
  const cv::Matx33d to_image = shape.image_to_plane.inv();
  const cv::Vec3d centre = to_image * cv::Vec3d(0.0, 0.0, 1.0);
  const cv::Vec3d vanishing = to_image * cv::Vec3d(1.0, 0.0, 0.0);
  const cv::Vec3d tip = to_image * cv::Vec3d(1.0, 0.0, 1.0);
  if (!(std::abs(centre[2]) > 1e-12) || !(std::abs(tip[2]) > 1e-12))
    return false;
  pose->centre_px = cv::Point2d(centre[0] / centre[2], centre[1] / centre[2]);
  const cv::Point2d end(tip[0] / tip[2], tip[1] / tip[2]);
  const auto image = [&](double x, double y) {
    const cv::Vec3d q = to_image * cv::Vec3d(x, y, 1.0);
    return cv::Point2d(q[0] / q[2], q[1] / q[2]);
  };
  pose->length_px = cv::norm(image(1.0, 0.0) - image(-1.0, 0.0));
  pose->width_px = cv::norm(image(0.0, 1.0) - image(0.0, -1.0));
  return poseFromVanishing(vanishing, end - pose->centre_px, pose);
}

}  // namespace vision
}  // namespace deck_landing
