#include "deck_sim/renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include "deck_landing/params/validation.h"
#include "deck_sim/deck_motion.h"

namespace deck_sim {

namespace dp = deck_landing::params;
using dp::Bounds;
using dp::fail;
using dp::FieldList;

namespace {

// Points closer to the lens than this are clipped away (a quad crossing the near plane) [m].
constexpr double kNearPlaneM = 0.02;
// Sub-pixel bits for cv::fillConvexPoly.
constexpr int kShiftBits = 4;
constexpr double kShiftScale = 1 << kShiftBits;
// The noise bank is this much larger than a frame on each side, so a random offset varies the
// pattern.
constexpr int kNoiseMarginPx = 48;

const cv::Vec3b kLedCore(30, 30, 255);         // bgr: saturated red, passes R > 150, G < 80, B < 80
const cv::Scalar kPlateColour(236, 238, 240);  // bgr: the white plate
const cv::Scalar kRimColour(170, 170, 170);    // its rim
const cv::Scalar kHColour(28, 28, 28);         // the black H
constexpr int kDiscSides = 24;                 // an LED's disc as a polygon
const cv::Vec3d kLedGlow(50.0, 50.0, 255.0);
constexpr int kFloorGrey = 123;     // the lab floor's tiles
constexpr int kTileLineGrey = 100;  // and the lines between them
// The floor is drawn at a quarter of the frame's resolution and upsampled (it has no detail a
// detector needs, and its warp is what a frame costs most).
constexpr int kFloorScale = 4;
// Indices into the pad's shapes (CameraRenderer's constructor draws them in this order).
constexpr size_t kPlateRimShape = 0, kHShape = 2;

cv::Matx33d toCv(const Eigen::Matrix3d& m) {
  cv::Matx33d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      out(r, c) = m(r, c);
  return out;
}

// Sutherland-Hodgman against z >= kNearPlaneM, for a convex polygon in the camera frame.
// Into `out` (cleared first; its capacity is kept from frame to frame).
void clipNear(const std::vector<Eigen::Vector3d>& polygon, std::vector<Eigen::Vector3d>* out) {
  out->clear();
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector3d& a = polygon[i];
    const Eigen::Vector3d& b = polygon[(i + 1) % polygon.size()];
    const bool a_in = a.z() >= kNearPlaneM, b_in = b.z() >= kNearPlaneM;
    if (a_in)
      out->push_back(a);
    if (a_in != b_in)
      out->push_back(a + (b - a) * ((kNearPlaneM - a.z()) / (b.z() - a.z())));
  }
}

// Grey Gaussian grain of `std_dev` grey levels, smooth over `cell_px` (CV_8UC1 of `size`; one
// channel, as the textures' grain is the same in the three).
cv::Mat greyGrain(cv::RNG* rng, const cv::Size& size, int cell_px, double std_dev) {
  cv::Mat small(size.height / cell_px + 2, size.width / cell_px + 2, CV_8UC1), grey;
  rng->fill(small, cv::RNG::NORMAL, cv::Scalar(0), cv::Scalar(std_dev));
  if (cell_px > 1) {
    cv::resize(small, grey, size, 0, 0, cv::INTER_CUBIC);
  } else {
    grey = small(cv::Rect(0, 0, size.width, size.height));
  }
  return grey;
}

// The span [*left, *right] of row y (any real y) inside the convex polygon; false if the row misses
// it.
bool rowSpan(const std::vector<Eigen::Vector2d>& polygon, double y, double* left, double* right) {
  *left = std::numeric_limits<double>::infinity();
  *right = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    if (y < std::min(a.y(), b.y()) || y > std::max(a.y(), b.y()))
      continue;
    const double x =
        a.y() == b.y() ? a.x() : a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
    *left = std::min({*left, x, a.y() == b.y() ? std::min(a.x(), b.x()) : x});
    *right = std::max({*right, x, a.y() == b.y() ? std::max(a.x(), b.x()) : x});
  }
  return *left <= *right;
}

}  // namespace

FieldList fieldList(SceneParams& p, const std::string& prefix) {
  return {
      dp::choice<Background>(prefix + "background", p.background,
                             {{"floor", Background::kFloor}, {"sea", Background::kSea}},
                             "what lies around the deck"),
      dp::real(prefix + "pad_texture_pixels_per_m", p.pad_texture_pixels_per_m, "px/m",
               Bounds::aboveUpTo(0.0, 5000.0), "resolution of the pad texture"),
      dp::real(prefix + "floor_texture_pixels_per_m", p.floor_texture_pixels_per_m, "px/m",
               Bounds::aboveUpTo(0.0, 1000.0), "resolution of the floor texture"),
      dp::real(prefix + "floor_extent_m", p.floor_extent_m, "m", Bounds::positive(),
               "textured floor square around N's origin, at most 8000 texture pixels"),
      dp::real(prefix + "led_core_min_radius_px", p.led_core_min_radius_px, "px",
               Bounds::positive(), "an LED's saturated core is never smaller"),
      dp::real(prefix + "led_glow_sigma_px", p.led_glow_sigma_px, "px", Bounds::positive(),
               "minimum spread of the glow around the core"),
      dp::real(prefix + "led_glow_strength", p.led_glow_strength, "-", Bounds::within(0.0, 1.0),
               "peak opacity of the glow"),
      dp::unsignedInteger(prefix + "texture_seed", p.texture_seed,
                          "seeds the floor's and plate's grain"),
  };
}

bool SceneParams::isValid(std::string* why) const {
  std::string pad_why;
  if (!pad.isValid(&pad_why))
    return fail(why, "pad." + pad_why);
  if (!std::isfinite(floor_height_m) || floor_height_m > 0.0)
    return fail(why, "floor_height_m must be finite and not above the deck (<= 0)");
  if (!std::isfinite(deck_surface_size_m.x()) || !std::isfinite(deck_surface_size_m.y()) ||
      deck_surface_size_m.minCoeff() < 0.0)
    return fail(why, "deck_surface_size_m must be two sizes >= 0");
  SceneParams copy = *this;
  if (!dp::checkFields(fieldList(copy), why))
    return false;
  if (floor_extent_m * floor_texture_pixels_per_m > 8000.0)
    return fail(why, "floor_extent_m must be positive and at most 8000 texture pixels");
  return true;
}

FieldList fieldList(ImageEffects& p, const std::string& prefix) {
  return {
      dp::real(prefix + "noise_std", p.noise_std, "grey levels", Bounds::within(0.0, 60.0),
               "additive Gaussian noise"),
      dp::real(prefix + "blur_sigma_px", p.blur_sigma_px, "px", Bounds::within(0.0, 10.0),
               "Gaussian blur; 0 for none"),
      dp::real(prefix + "exposure_gain", p.exposure_gain, "-", Bounds::aboveUpTo(0.0, 4.0),
               "multiplies every channel"),
  };
}

FieldList cameraErrorFieldList(ImageEffects& p, const std::string& prefix) {
  return {
      dp::real(prefix + "focal_error", p.focal_error, "-", Bounds::within(-0.2, 0.2),
               "the true focal length is the model's x (1 + this)"),
      dp::vector(prefix + "principal_point_offset_px", p.principal_point_offset_px.data(), 2, "px",
                 Bounds::within(-50.0, 50.0), "the true principal point minus the model's"),
      dp::real(prefix + "distortion_k1", p.distortion_k1, "-", Bounds::within(-1.0, 1.0),
               "radial distortion of the true lens, r^2 term"),
      dp::real(prefix + "distortion_k2", p.distortion_k2, "-", Bounds::within(-1.0, 1.0),
               "radial distortion of the true lens, r^4 term"),
      dp::vector(prefix + "misalignment_rad", p.misalignment_rad.data(), 3, "rad",
                 Bounds::within(-0.2, 0.2), "the true optical frame turned about its x, y, z"),
      dp::real(prefix + "exposure_s", p.exposure_s, "s", Bounds::within(0.0, 0.05),
               "motion blur over this exposure"),
      dp::real(prefix + "sensor_scale", p.sensor_scale, "-", Bounds::within(0.1, 1.0),
               "the sensor's resolution over the frame's"),
      dp::integer(prefix + "jpeg_quality", p.jpeg_quality, "-", Bounds::within(0, 100),
                  "JPEG at this quality (1-100); 0: none"),
  };
}

bool ImageEffects::isValid(std::string* why) const {
  ImageEffects copy = *this;
  return dp::checkFields(fieldList(copy), why) && dp::checkFields(cameraErrorFieldList(copy), why);
}

CameraView trueCameraView(const CameraView& model, const ImageEffects& effects) {
  CameraView view = model;
  view.intrinsics(0, 0) *= 1.0 + effects.focal_error;
  view.intrinsics(1, 1) *= 1.0 + effects.focal_error;
  view.intrinsics(0, 2) += effects.principal_point_offset_px.x();
  view.intrinsics(1, 2) += effects.principal_point_offset_px.y();
  const Eigen::Vector3d& a = effects.misalignment_rad;
  if (!a.isZero()) {
    view.optical_in_n.linear() =
        view.optical_in_n.linear() * Eigen::AngleAxisd(a.norm(), a.normalized()).toRotationMatrix();
  }
  return view;
}

cv::Mat motionBlurKernel(const Eigen::Vector2d& motion_px) {
  const double length = motion_px.norm();
  const int half = static_cast<int>(std::ceil(0.5 * length)) + 1;
  cv::Mat kernel = cv::Mat::zeros(2 * half + 1, 2 * half + 1, CV_32F);
  // The segment sampled densely, each sample spread bilinearly over its four pixels: a box of the
  // motion's length along its direction.
  const int samples = std::max(2, static_cast<int>(std::ceil(8.0 * length)));
  for (int i = 0; i < samples; ++i) {
    const Eigen::Vector2d p = motion_px * ((i + 0.5) / samples - 0.5);
    const double x = p.x() + half, y = p.y() + half;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    kernel.at<float>(y0, x0) += static_cast<float>((1 - fx) * (1 - fy));
    kernel.at<float>(y0, x0 + 1) += static_cast<float>(fx * (1 - fy));
    kernel.at<float>(y0 + 1, x0) += static_cast<float>((1 - fx) * fy);
    kernel.at<float>(y0 + 1, x0 + 1) += static_cast<float>(fx * fy);
  }
  return kernel / cv::sum(kernel)[0];
}

// ---------------------------------------------------------------------------------------------

CameraView bottomCameraView(const deck_landing::geometry::BottomCameraModel& camera,
                            const Eigen::Isometry3d& body_in_n) {
  CameraView view;
  view.intrinsics = camera.intrinsicMatrix();
  view.width_px = camera.width_px;
  view.height_px = camera.height_px;
  Eigen::Isometry3d optical_in_body = Eigen::Isometry3d::Identity();
  optical_in_body.linear() = deck_landing::geometry::BottomCameraModel::rotationOpticalToBody();
  view.optical_in_n = body_in_n * optical_in_body;
  return view;
}

CameraView frontCameraView(const deck_landing::geometry::FrontCameraModel& camera,
                           const Eigen::Isometry3d& body_in_n,
                           const Eigen::Vector3d& lens_in_body_m) {
  CameraView view;
  view.intrinsics = camera.intrinsicMatrix();
  view.width_px = camera.width_px;
  view.height_px = camera.height_px;
  Eigen::Isometry3d optical_in_body = Eigen::Isometry3d::Identity();
  optical_in_body.linear() = camera.rotationOpticalToBody();
  optical_in_body.translation() = lens_in_body_m;
  view.optical_in_n = body_in_n * optical_in_body;
  return view;
}

SceneTextures::SceneTextures(const SceneParams& params) : params_(params) {
  std::string why;
  if (!params_.isValid(&why))
    throw std::invalid_argument("scene." + why);
  cv::RNG grain(params_.texture_seed);

  // The pad: a white plate with a faint grain, the black H and the LEDs' unlit red discs. Column
  // grows with the pad's y, row with its -x (the H's bars point up in the texture), as in the
  // reference image.
  const deck_landing::pad::LandingPad& pad = params_.pad;
  const double ppm = params_.pad_texture_pixels_per_m;
  const int side = std::max(8, static_cast<int>(std::lround(pad.plate_size_m * ppm)));
  cv::Mat plate(side, side, CV_8UC3);
  plate.setTo(kPlateColour);
  cv::Mat plate_grain;
  cv::cvtColor(greyGrain(&grain, plate.size(), 8, 4.0), plate_grain, cv::COLOR_GRAY2BGR);
  cv::subtract(plate, plate_grain, plate);
  cv::rectangle(plate, cv::Rect(0, 0, side, side), kRimColour, 2);  // the plate's rim
  const double c = 0.5 * (side - 1);
  auto toTexture = [&](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(std::lround((c + p.y() * ppm) * kShiftScale)),
                     static_cast<int>(std::lround((c - p.x() * ppm) * kShiftScale)));
  };
  std::vector<cv::Point> outline;
  for (const Eigen::Vector2d& corner : pad.hOutline())
    outline.push_back(toTexture(corner));
  cv::fillPoly(plate, std::vector<std::vector<cv::Point>>{outline}, kHColour, cv::LINE_AA,
               kShiftBits);
  for (const Eigen::Vector2d& led : pad.ledCentres()) {
    cv::circle(
        plate, toTexture(led), static_cast<int>(std::lround(pad.led_radius_m * ppm * kShiftScale)),
        cv::Scalar(kLedCore[0], kLedCore[1], kLedCore[2]), cv::FILLED, cv::LINE_AA, kShiftBits);
  }
  pad_ = plate;

  // The floor: a lab floor of 0.5 m tiles with a blotchy grain, or a sea of waves. Its detail is
  // grey, so the texture is one channel of brightness and the frame gets the colour by adding
  // floorTint() to each channel: a third of the texture reads, and a grey upsampling.
  const double fppm = params_.floor_texture_pixels_per_m;
  const int fside = std::max(8, static_cast<int>(std::lround(params_.floor_extent_m * fppm)));
  floor_.create(fside, fside, CV_8UC1);
  cv::Mat blotch = greyGrain(&grain, floor_.size(), 16, 10.0);
  cv::Mat fine = greyGrain(&grain, floor_.size(), 1, 5.0);
  if (params_.background == Background::kFloor) {
    floor_.setTo(cv::Scalar(kFloorGrey));
    floor_tint_ = cv::Scalar::all(0);
    const int tile = std::max(2, static_cast<int>(std::lround(0.5 * fppm)));
    for (int k = 0; k < fside; k += tile) {
      cv::line(floor_, cv::Point(k, 0), cv::Point(k, fside - 1), cv::Scalar(kTileLineGrey), 1);
      cv::line(floor_, cv::Point(0, k), cv::Point(fside - 1, k), cv::Scalar(kTileLineGrey), 1);
    }
  } else {
    // The sea's blue (112, 74, 28) as its red channel's grey plus a tint on blue and green.
    floor_.setTo(cv::Scalar(28));
    floor_tint_ = cv::Scalar(112 - 28, 74 - 28, 0);
    cv::Mat waves(fside, fside, CV_8UC1);
    for (int r = 0; r < fside; ++r) {
      for (int col = 0; col < fside; ++col) {
        const double s = 12.0 * std::sin(0.11 * col + 0.05 * r) * std::sin(0.07 * r - 0.02 * col);
        waves.at<uchar>(r, col) = static_cast<uchar>(std::lround(std::max(0.0, s)));
      }
    }
    cv::add(floor_, waves, floor_);
  }
  cv::add(floor_, blotch, floor_);
  cv::subtract(floor_, fine, floor_);
  const double fc = 0.5 * (fside - 1);
  floor_to_plane_ << 1.0 / fppm, 0.0, -fc / fppm,  //
      0.0, -1.0 / fppm, fc / fppm,                 //
      0.0, 0.0, 1.0;
}

// ---------------------------------------------------------------------------------------------

CameraRenderer::CameraRenderer(std::shared_ptr<const SceneTextures> textures, int width_px,
                               int height_px, std::uint64_t noise_seed)
    : textures_(std::move(textures)),
      width_px_(width_px),
      height_px_(height_px),
      noise_seed_(noise_seed) {
  if (!textures_)
    throw std::invalid_argument("CameraRenderer: no textures");
  if (width_px_ <= 0 || height_px_ <= 0)
    throw std::invalid_argument("CameraRenderer: empty image");
  // The pad's shapes, in drawing order, in the pad's frame (x along the H's bars) [m].
  const SceneParams& sp = textures_->params();
  const deck_landing::pad::LandingPad& pad = sp.pad;
  auto square = [](double h) {
    return std::vector<Eigen::Vector2d>{Eigen::Vector2d(-h, -h), Eigen::Vector2d(h, -h),
                                        Eigen::Vector2d(h, h), Eigen::Vector2d(-h, h)};
  };
  const double half = 0.5 * pad.plate_size_m;
  const double rim_m = 2.0 / sp.pad_texture_pixels_per_m;  // the texture's two-pixel rim
  pad_shapes_.push_back({square(half), kRimColour});
  pad_shapes_.push_back({square(half - rim_m), kPlateColour});
  pad_shapes_.push_back({pad.hOutline(), kHColour});
  for (const Eigen::Vector2d& led : pad.ledCentres()) {
    PadShape disc{{}, cv::Scalar(kLedCore[0], kLedCore[1], kLedCore[2])};
    for (int k = 0; k < kDiscSides; ++k) {
      const double a = 2.0 * M_PI * k / kDiscSides;
      disc.corners_m.push_back(led + pad.led_radius_m * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    pad_shapes_.push_back(disc);
  }
  floor_reduced_.create((height_px_ + kFloorScale - 1) / kFloorScale,
                        (width_px_ + kFloorScale - 1) / kFloorScale, CV_8UC1);
  scratch_.create(height_px_, width_px_, CV_8UC1);
}

bool CameraRenderer::project(const CameraView& view, const Eigen::Vector3d& point_in_n_m,
                             Eigen::Vector2d* uv) {
  const Eigen::Vector3d p = view.optical_in_n.inverse() * point_in_n_m;
  if (!(p.z() > 0.0))
    return false;
  const Eigen::Vector3d h = view.intrinsics * p;
  *uv = h.head<2>() / h.z();
  return true;
}

void CameraRenderer::drawFloor(const CameraView& view, const cv::Rect& covered, cv::Mat* out) {
  // The floor plane z = floor_height in N: H = K [r1 r2 (z_f r3 + t)] (texture -> plane).
  const Eigen::Isometry3d n_in_camera = view.optical_in_n.inverse();
  const double z_f = textures_->params().floor_height_m;
  Eigen::Matrix3d plane_to_camera;
  plane_to_camera.col(0) = n_in_camera.linear().col(0);
  plane_to_camera.col(1) = n_in_camera.linear().col(1);
  plane_to_camera.col(2) = z_f * n_in_camera.linear().col(2) + n_in_camera.translation();
  // A reduced pixel (x, y) is full-size pixel (s_x x + (s_x - 1) / 2, s_y y + (s_y - 1) / 2)
  // for scales s (cv::resize's convention): kFloorScale in a frame of sides divisible by it.
  const double sx = static_cast<double>(out->cols) / floor_reduced_.cols;
  const double sy = static_cast<double>(out->rows) / floor_reduced_.rows;
  Eigen::Matrix3d reduce;
  reduce << 1.0 / sx, 0.0, -(sx - 1.0) / (2.0 * sx), 0.0, 1.0 / sy, -(sy - 1.0) / (2.0 * sy), 0.0,
      0.0, 1.0;
  const Eigen::Matrix3d h =
      reduce * view.intrinsics * plane_to_camera * textures_->floorTextureToPlane();
  const cv::Rect frame(0, 0, out->cols, out->rows);
  const bool aligned = out->cols % kFloorScale == 0 && out->rows % kFloorScale == 0;
  if (covered.empty() || !aligned) {
    drawFloorRegion(h, frame, frame, out);
    return;
  }
  // Only around `covered`, which the plate overwrites: the four bands of the frame outside it.
  // Each is upsampled from a reduced region one reduced pixel larger on every side and aligned to
  // the scale, so that every pixel of the band gets the same reduced neighbours, and the same
  // weights, as in the upsampling of a whole frame.
  const cv::Rect bands[] = {
      cv::Rect(0, 0, frame.width, covered.y),
      cv::Rect(0, covered.br().y, frame.width, frame.height - covered.br().y),
      cv::Rect(0, covered.y, covered.x, covered.height),
      cv::Rect(covered.br().x, covered.y, frame.width - covered.br().x, covered.height)};
  for (const cv::Rect& band : bands) {
    if (band.empty())
      continue;
    const int x0 = std::max(0, (band.x / kFloorScale - 1) * kFloorScale);
    const int y0 = std::max(0, (band.y / kFloorScale - 1) * kFloorScale);
    const int x1 =
        std::min(frame.width, ((band.br().x + kFloorScale - 1) / kFloorScale + 1) * kFloorScale);
    const int y1 =
        std::min(frame.height, ((band.br().y + kFloorScale - 1) / kFloorScale + 1) * kFloorScale);
    drawFloorRegion(h, cv::Rect(x0, y0, x1 - x0, y1 - y0), band, out);
  }
}

void CameraRenderer::drawFloorRegion(const Eigen::Matrix3d& texture_to_reduced,
                                     const cv::Rect& region, const cv::Rect& band, cv::Mat* out) {
  // The reduced pixels of `region` (aligned to the scale, or the whole frame), warped grey, then
  // upsampled grey and coloured into `band`.
  const cv::Rect reduced_roi(region.x / kFloorScale, region.y / kFloorScale,
                             (region.width + kFloorScale - 1) / kFloorScale,
                             (region.height + kFloorScale - 1) / kFloorScale);
  Eigen::Matrix3d shift = Eigen::Matrix3d::Identity();
  shift(0, 2) = -reduced_roi.x;
  shift(1, 2) = -reduced_roi.y;
  const bool sea = textures_->params().background == Background::kSea;
  // Beyond the textured square: the far floor's (or sea's) brightness.
  const cv::Scalar far_floor(sea ? 28 : kFloorGrey - 8);
  cv::Mat reduced = floor_reduced_(reduced_roi);
  cv::warpPerspective(textures_->floor(), reduced, toCv(shift * texture_to_reduced),
                      reduced_roi.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, far_floor);
  // The camera's blur, at the reduced resolution: the same blur after the upsampling, for a
  // fraction of the pixels (render() then blurs only around what is drawn over the floor).
  const double reduced_sigma = floor_blur_sigma_px_ / kFloorScale;
  if (reduced_sigma > 0.0) {
    const int radius = std::max(1, static_cast<int>(std::ceil(2.5 * reduced_sigma)));
    // Isolated: the reduced buffer around this region holds another frame's floor.
    cv::GaussianBlur(reduced, reduced, cv::Size(2 * radius + 1, 2 * radius + 1), reduced_sigma,
                     reduced_sigma, cv::BORDER_REFLECT_101 | cv::BORDER_ISOLATED);
  }
  cv::Mat upsampled = scratch_(cv::Rect(0, 0, region.width, region.height));
  cv::resize(reduced, upsampled, region.size(), 0, 0, cv::INTER_LINEAR);
  cv::Mat target = (*out)(band);
  cv::cvtColor(upsampled(band - region.tl()), target, cv::COLOR_GRAY2BGR);
  const cv::Scalar& tint = textures_->floorTint();
  if (tint != cv::Scalar::all(0))
    cv::add(target, tint, target);
}

cv::Rect CameraRenderer::coveredRect(const CameraView& view, const Eigen::Isometry3d& plane_pose,
                                     const Eigen::Vector2d& half_size_m) const {
  const Eigen::Isometry3d plane_in_camera = view.optical_in_n.inverse() * plane_pose;
  if (!((plane_in_camera.inverse().translation()).z() > 0.0))
    return cv::Rect();  // seen from below: not drawn
  const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
  std::vector<Eigen::Vector2d> polygon;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p =
        plane_in_camera * Eigen::Vector3d(sx[i] * half_size_m.x(), sy[i] * half_size_m.y(), 0.0);
    if (!(p.z() >= kNearPlaneM))
      return cv::Rect();  // crossing the near plane: drawn clipped, never assumed to cover
    const Eigen::Vector3d h = view.intrinsics * p;
    polygon.push_back(h.head<2>() / h.z());
  }
  // A filled quad (the pad's rim is part of the plate) covers all of its inside.
  // The largest rectangle found over a grid of rows: for a convex polygon, the span common to the
  // rows [ya, yb] is the intersection of the two end rows' spans. Two more pixels on every side
  // cover the anti-aliased edge of a filled quad.
  constexpr double kEdgePx = 2.0;
  constexpr int kRowStep = 8;
  std::vector<int> rows;
  for (int y = 0; y < height_px_ - 1; y += kRowStep)
    rows.push_back(y);
  rows.push_back(height_px_ - 1);
  std::vector<double> left(rows.size()), right(rows.size()), left_low(rows.size()),
      right_low(rows.size());
  std::vector<bool> top_ok(rows.size()), bottom_ok(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    top_ok[i] = rowSpan(polygon, rows[i] - kEdgePx, &left[i], &right[i]);
    bottom_ok[i] = rowSpan(polygon, rows[i] + kEdgePx, &left_low[i], &right_low[i]);
  }
  cv::Rect best;
  for (size_t a = 0; a < rows.size(); ++a) {
    if (!top_ok[a])
      continue;
    for (size_t b = a; b < rows.size(); ++b) {
      if (!bottom_ok[b])
        continue;
      const int x0 =
          std::max(0, static_cast<int>(std::ceil(std::max(left[a], left_low[b]) + kEdgePx)));
      const int x1 = std::min(
          width_px_ - 1, static_cast<int>(std::floor(std::min(right[a], right_low[b]) - kEdgePx)));
      if (x1 < x0)
        continue;
      const cv::Rect r(x0, rows[a], x1 - x0 + 1, rows[b] - rows[a] + 1);
      if (r.area() > best.area())
        best = r;
    }
  }
  return best;
}

void CameraRenderer::drawPlanarQuad(const CameraView& view, const Eigen::Isometry3d& plane_pose,
                                    const Eigen::Vector2d& half_size_m, const cv::Scalar& colour,
                                    cv::Mat* out) {
  const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
  shape_m_.clear();
  for (int i = 0; i < 4; ++i)
    shape_m_.emplace_back(sx[i] * half_size_m.x(), sy[i] * half_size_m.y());
  fillPlanarShape(view, plane_pose, shape_m_, false, colour, out);
}

cv::Rect CameraRenderer::fillPlanarShape(const CameraView& view,
                                         const Eigen::Isometry3d& plane_pose,
                                         const std::vector<Eigen::Vector2d>& shape_m,
                                         bool pad_points, const cv::Scalar& colour, cv::Mat* out) {
  const Eigen::Isometry3d plane_in_camera = view.optical_in_n.inverse() * plane_pose;
  // Seen from below (the camera under the plane), the plane shows its underside: not drawn.
  if (!((plane_in_camera.inverse().translation()).z() > 0.0))
    return cv::Rect();
  shape_camera_.clear();
  for (const Eigen::Vector2d& p : shape_m) {
    shape_camera_.push_back(plane_in_camera *
                            (pad_points ? padPointInDeck(p) : Eigen::Vector3d(p.x(), p.y(), 0.0)));
  }
  // Straight edges stay straight under a pinhole: the shape is its corners' projections, cut at
  // the near plane first where it crosses it.
  clipNear(shape_camera_, &shape_clipped_);
  const std::vector<Eigen::Vector3d>& clipped = shape_clipped_;
  if (clipped.size() < 3)
    return cv::Rect();
  std::vector<cv::Point>& polygon = shape_px_.front();
  polygon.clear();
  for (const Eigen::Vector3d& p : clipped) {
    const Eigen::Vector3d h = view.intrinsics * p;
    polygon.emplace_back(
        static_cast<int>(std::lround(std::clamp(h.x() / h.z(), -1e5, 1e5) * kShiftScale)),
        static_cast<int>(std::lround(std::clamp(h.y() / h.z(), -1e5, 1e5) * kShiftScale)));
  }
  cv::fillPoly(*out, shape_px_, colour, cv::LINE_AA, kShiftBits);
  // The pixels it changed: its sub-pixel bounding box, one more pixel for the anti-aliased edge.
  const cv::Rect box = cv::boundingRect(polygon);
  const cv::Rect px(static_cast<int>(std::floor(box.x / kShiftScale)) - 1,
                    static_cast<int>(std::floor(box.y / kShiftScale)) - 1,
                    static_cast<int>(std::ceil(box.width / kShiftScale)) + 3,
                    static_cast<int>(std::ceil(box.height / kShiftScale)) + 3);
  return px & cv::Rect(0, 0, out->cols, out->rows);
}

void CameraRenderer::drawPad(const CameraView& view, const Eigen::Isometry3d& deck_pose,
                             cv::Mat* out) {
  // The plate, its rim, the H and the LEDs' unlit discs as polygons, filled anti-aliased: the same
  // picture as the pad texture (SceneTextures::pad()) warped into the view, exact at any distance
  // and several times cheaper than resampling a texture over most of the frame.
  pad_boxes_.clear();
  for (const PadShape& shape : pad_shapes_)
    pad_boxes_.push_back(
        fillPlanarShape(view, deck_pose, shape.corners_m, true, shape.colour, out));
}

cv::Rect CameraRenderer::drawGlow(const CameraView& view, const Eigen::Vector3d& centre_n,
                                  double radius_m, const Eigen::Vector3d* surface_normal_n,
                                  cv::Mat* out) {
  const Eigen::Vector3d camera_n = view.optical_in_n.translation();
  // An LED on the plate lights the half-space above it only.
  if (surface_normal_n && !(surface_normal_n->dot(camera_n - centre_n) > 0.0))
    return cv::Rect();
  const Eigen::Vector3d p = view.optical_in_n.inverse() * centre_n;
  if (!(p.z() > kNearPlaneM))
    return cv::Rect();
  const Eigen::Vector3d h = view.intrinsics * p;
  const double u = h.x() / h.z(), v = h.y() / h.z();
  const SceneParams& sp = textures_->params();
  const double focal = 0.5 * (view.intrinsics(0, 0) + view.intrinsics(1, 1));
  const double core = std::max(sp.led_core_min_radius_px, focal * radius_m / p.z());
  const double sigma = std::max(sp.led_glow_sigma_px, 0.6 * core);
  const double reach = core + 3.0 * sigma;
  const int c0 = std::max(0, static_cast<int>(std::floor(u - reach)));
  const int c1 = std::min(out->cols - 1, static_cast<int>(std::ceil(u + reach)));
  const int r0 = std::max(0, static_cast<int>(std::floor(v - reach)));
  const int r1 = std::min(out->rows - 1, static_cast<int>(std::ceil(v + reach)));
  const double inv_two_sigma2 = 1.0 / (2.0 * sigma * sigma);
  // Beyond this distance the glow's opacity is under 0.01 and leaves the pixel as it is: no exp().
  const double faint = sp.led_glow_strength > 0.01
                           ? core + sigma * std::sqrt(2.0 * std::log(sp.led_glow_strength / 0.01))
                           : core;
  const double core2 = core * core, faint2 = faint * faint;
  for (int r = r0; r <= r1; ++r) {
    cv::Vec3b* row = out->ptr<cv::Vec3b>(r);
    const double dv2 = (r - v) * (r - v);
    for (int c = c0; c <= c1; ++c) {
      const double d2 = (c - u) * (c - u) + dv2;
      if (d2 <= core2) {
        row[c] = kLedCore;
        continue;
      }
      if (d2 >= faint2)
        continue;
      const double excess = std::sqrt(d2) - core;
      const double alpha = sp.led_glow_strength * std::exp(-excess * excess * inv_two_sigma2);
      if (alpha < 0.01)
        continue;
      for (int k = 0; k < 3; ++k) {
        row[c][k] = cv::saturate_cast<uchar>((1.0 - alpha) * row[c][k] + alpha * kLedGlow[k]);
      }
    }
  }
  return r1 < r0 || c1 < c0 ? cv::Rect() : cv::Rect(c0, r0, c1 - c0 + 1, r1 - r0 + 1);
}

void CameraRenderer::addNoise(double std_dev, std::mt19937_64* rng, cv::Mat* out) {
  if (std_dev <= 0.0)
    return;
  if (std_dev != noise_bank_std_) {
    // Drawn once per noise level: a frame adds the bank at a random offset, so noise costs one
    // saturating addition per byte instead of a Gaussian draw. One signed byte per sample (a
    // draw beyond +-127 grey levels, 2 sigma at the largest noise allowed, is cut there): the
    // bank is read once per frame and is about the size of the core's cache.
    cv::RNG bank_rng(noise_seed_);
    cv::Mat noise(height_px_ + 2 * kNoiseMarginPx, width_px_ + 2 * kNoiseMarginPx, CV_32FC3);
    bank_rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(std_dev));
    noise.convertTo(noise_bank_, CV_8SC3);  // rounds, and saturates to [-128, 127]
    cv::max(noise_bank_, cv::Scalar::all(-127), noise_bank_);
    noise_bank_std_ = std_dev;
  }
  // The bank's sign and a random offset into it (the negated bank is as Gaussian as the bank).
  const bool negated = (*rng)() % 2 == 1;
  const int dx = static_cast<int>((*rng)() % (2 * kNoiseMarginPx + 1));
  const int dy = static_cast<int>((*rng)() % (2 * kNoiseMarginPx + 1));
  const int row_bytes = out->cols * out->channels();
  for (int r = 0; r < out->rows; ++r) {
    uchar* o = out->ptr<uchar>(r);
    const schar* noise = noise_bank_.ptr<schar>(dy + r) + 3 * dx;
    if (negated) {
      for (int i = 0; i < row_bytes; ++i)
        o[i] = static_cast<uchar>(std::clamp(o[i] - noise[i], 0, 255));
    } else {
      for (int i = 0; i < row_bytes; ++i)
        o[i] = static_cast<uchar>(std::clamp(o[i] + noise[i], 0, 255));
    }
  }
}

void CameraRenderer::prepareDistortion(const CameraView& view, const ImageEffects& effects,
                                       CameraView* render_view) {
  if (distort_map_x_.empty() || view.intrinsics != distort_intrinsics_ ||
      effects.distortion_k1 != distort_k1_ || effects.distortion_k2 != distort_k2_) {
    // Every pixel of the distorted image, undistorted to normalised coordinates.
    std::vector<cv::Point2f> pixels, normalised;
    for (int v = 0; v < height_px_; ++v)
      for (int u = 0; u < width_px_; ++u)
        pixels.emplace_back(static_cast<float>(u), static_cast<float>(v));
    cv::Mat k;
    cv::eigen2cv(view.intrinsics, k);
    const cv::Mat d =
        (cv::Mat_<double>(1, 4) << effects.distortion_k1, effects.distortion_k2, 0, 0);
    cv::undistortPoints(pixels, normalised, k, d);
    // The pinhole frame's focal, shrunk so that every pixel's source lies inside it.
    const double fx = view.intrinsics(0, 0), fy = view.intrinsics(1, 1);
    const double cx = view.intrinsics(0, 2), cy = view.intrinsics(1, 2);
    double scale = 1.0;
    for (const cv::Point2f& n : normalised) {
      const double su = fx * n.x, sv = fy * n.y;
      if (su > 0)
        scale = std::min(scale, (width_px_ - 1 - cx) / su);
      if (su < 0)
        scale = std::min(scale, -cx / su);
      if (sv > 0)
        scale = std::min(scale, (height_px_ - 1 - cy) / sv);
      if (sv < 0)
        scale = std::min(scale, -cy / sv);
    }
    distort_map_x_.create(height_px_, width_px_, CV_32F);
    distort_map_y_.create(height_px_, width_px_, CV_32F);
    for (int i = 0; i < static_cast<int>(normalised.size()); ++i) {
      distort_map_x_.at<float>(i / width_px_, i % width_px_) =
          static_cast<float>(cx + scale * fx * normalised[i].x);
      distort_map_y_.at<float>(i / width_px_, i % width_px_) =
          static_cast<float>(cy + scale * fy * normalised[i].y);
    }
    // Fixed-point maps: remap about twice as fast, to 1/32 px.
    cv::convertMaps(distort_map_x_.clone(), distort_map_y_.clone(), distort_map_x_, distort_map_y_,
                    CV_16SC2);
    distort_intrinsics_ = view.intrinsics;
    distort_k1_ = effects.distortion_k1;
    distort_k2_ = effects.distortion_k2;
    distort_scale_ = scale;
  }
  *render_view = view;
  render_view->intrinsics(0, 0) *= distort_scale_;
  render_view->intrinsics(1, 1) *= distort_scale_;
}

void CameraRenderer::compressJpeg(int quality, cv::Mat* out) {
  std::string why;
  // A rendered frame is always 8-bit BGR and the quality was validated: a failure is a bug.
  if (!jpeg_.roundTrip(*out, quality, out, &why))
    throw std::logic_error("CameraRenderer: " + why);
}

void CameraRenderer::render(const CameraView& view, const Eigen::Isometry3d& deck_pose,
                            const std::vector<RedLight>& distractors, const ImageEffects& effects,
                            std::mt19937_64* rng, cv::Mat* out, bool pad_visible) {
  out->create(height_px_, width_px_, CV_8UC3);
  // Where the blur is needed is known from the pinhole drawing of the pad over the floor (not
  // through a distortion, nor over a deck surface, which is blurred everywhere).
  blur_everywhere_ =
      effects.distorted() || textures_->params().deck_surface_size_m.minCoeff() > 0.0;
  blur_radius_px_ = effects.blur_sigma_px > 0.0 && !blur_everywhere_
                        ? static_cast<int>(std::ceil(2.5 * effects.blur_sigma_px))
                        : 0;
  floor_blur_sigma_px_ = blur_radius_px_ > 0 ? effects.blur_sigma_px : 0.0;
  if (effects.distorted()) {
    // A pinhole frame of the scene, then each distorted pixel looks up where its ray lands in it.
    CameraView pinhole_view;
    prepareDistortion(view, effects, &pinhole_view);
    pinhole_.create(height_px_, width_px_, CV_8UC3);
    drawScene(pinhole_view, deck_pose, distractors, pad_visible, &pinhole_);
    cv::remap(pinhole_, *out, distort_map_x_, distort_map_y_, cv::INTER_LINEAR,
              cv::BORDER_REPLICATE);
  } else {
    drawScene(view, deck_pose, distractors, pad_visible, out);
  }
  if (view.motion_blur_px.norm() >= 0.5)
    cv::filter2D(*out, *out, -1, motionBlurKernel(view.motion_blur_px), cv::Point(-1, -1), 0,
                 cv::BORDER_REPLICATE);

  if (effects.exposure_gain != 1.0)
    out->convertTo(*out, CV_8UC3, effects.exposure_gain);
  if (effects.blur_sigma_px > 0.0) {
    // A kernel to 2.5 sigma each side: the tail it cuts holds under 0.2% of the weight (less than
    // half a grey level), where OpenCV's default of 3 sigma costs 7 taps for 0.8 px instead of 5.
    const int radius = static_cast<int>(std::ceil(2.5 * effects.blur_sigma_px));
    const cv::Size kernel(2 * radius + 1, 2 * radius + 1);
    if (blur_radius_px_ > 0 && !blur_everywhere_) {
      // Only where the drawing is not flat (drawScene's blur_rois_), from a copy of the sharp
      // frame, as regions may overlap. Each region is blurred with the kernel's reach around it
      // as an isolated image: OpenCV blurs an isolated 8-bit image in fixed point, as it blurs a
      // whole frame, and three times faster than a region that reads beyond its edges (the
      // float path). The region's pixels read their true neighbours (the frame's edge reflected
      // as the whole frame's blur reflects it): they are the whole frame's blur, bit for bit.
      out->copyTo(sharp_);
      const cv::Rect frame(0, 0, out->cols, out->rows);
      for (const cv::Rect& roi : blur_rois_) {
        const cv::Rect source = cv::Rect(roi.x - radius, roi.y - radius, roi.width + 2 * radius,
                                         roi.height + 2 * radius) &
                                frame;
        cv::GaussianBlur(sharp_(source), blurred_, kernel, effects.blur_sigma_px,
                         effects.blur_sigma_px, cv::BORDER_REFLECT_101 | cv::BORDER_ISOLATED);
        blurred_(roi - source.tl()).copyTo((*out)(roi));
      }
    } else {
      cv::GaussianBlur(*out, *out, kernel, effects.blur_sigma_px);
    }
  }
  addNoise(effects.noise_std, rng, out);
  if (effects.sensor_scale < 1.0) {
    const cv::Size sensor(
        std::max(8, static_cast<int>(std::lround(width_px_ * effects.sensor_scale))),
        std::max(8, static_cast<int>(std::lround(height_px_ * effects.sensor_scale))));
    cv::resize(*out, sensor_, sensor, 0, 0, cv::INTER_AREA);
    if (effects.jpeg_quality > 0)
      compressJpeg(effects.jpeg_quality, &sensor_);
    cv::resize(sensor_, *out, out->size(), 0, 0, cv::INTER_LINEAR);
  } else if (effects.jpeg_quality > 0) {
    compressJpeg(effects.jpeg_quality, out);
  }
}

void CameraRenderer::drawScene(const CameraView& view, const Eigen::Isometry3d& deck_pose,
                               const std::vector<RedLight>& distractors, bool pad_visible,
                               cv::Mat* out) {
  const SceneParams& sp = textures_->params();
  // The deck frame's x is the pad's y (deck_motion.h): half sizes along the deck's x and y.
  const bool deck_surface = sp.deck_surface_size_m.minCoeff() > 0.0;
  const Eigen::Vector2d surface_half =
      0.5 * Eigen::Vector2d(sp.deck_surface_size_m.y(), sp.deck_surface_size_m.x());
  const double half_plate = 0.5 * sp.pad.plate_size_m;
  const Eigen::Vector2d plate_half(half_plate, half_plate);
  // What the deck certainly covers needs no floor underneath; what the plate covers, no deck
  // surface either (the larger of the two rectangles is kept: the floor is the costly part).
  const cv::Rect under_plate = pad_visible ? coveredRect(view, deck_pose, plate_half) : cv::Rect();
  const cv::Rect under_surface =
      deck_surface ? coveredRect(view, deck_pose, surface_half) : cv::Rect();
  const cv::Rect frame(0, 0, width_px_, height_px_);
  floor_drawn_ = under_plate != frame && under_surface != frame;
  if (floor_drawn_)
    drawFloor(view, under_surface.area() > under_plate.area() ? under_surface : under_plate, out);
  if (deck_surface && under_plate != frame) {
    drawPlanarQuad(view, deck_pose, surface_half, cv::Scalar(92, 96, 98), out);
  }
  // Each glow's pixels (holding its disc), kept apart: the union of four LEDs at the plate's
  // corners is the whole plate, which would then be blurred all over.
  led_glows_.clear();
  light_glows_.clear();
  if (pad_visible) {
    drawPad(view, deck_pose, out);
    const Eigen::Vector3d normal = deck_pose.linear().col(2);
    for (const Eigen::Vector2d& led : sp.pad.ledCentres()) {
      led_glows_.push_back(
          drawGlow(view, deck_pose * padPointInDeck(led), sp.pad.led_radius_m, &normal, out));
    }
  }
  for (const RedLight& light : distractors)
    light_glows_.push_back(drawGlow(view, light.position_m, light.radius_m, nullptr, out));
  if (blur_radius_px_ > 0)
    collectBlurRegions(view, deck_pose, pad_visible);
}

void CameraRenderer::collectBlurRegions(const CameraView& view, const Eigen::Isometry3d& deck_pose,
                                        bool pad_visible) {
  // The pixels within the kernel's reach of a pixel that is not flat: the plate's edges and rim,
  // the H, the LEDs, the distractors. The floor has been blurred at its own resolution (drawFloor)
  // and the inside of the plate is flat but for the H and the LEDs.
  const cv::Rect frame(0, 0, width_px_, height_px_);
  const int reach = blur_radius_px_ + 1;
  auto grown = [&](const cv::Rect& r) {
    return r.empty()
               ? r
               : cv::Rect(r.x - reach, r.y - reach, r.width + 2 * reach, r.height + 2 * reach) &
                     frame;
  };
  blur_rois_.clear();
  if (pad_visible && pad_boxes_.size() == pad_shapes_.size()) {
    const cv::Rect pad = grown(pad_boxes_[kPlateRimShape]);
    // The plate inside its rim, less the reach: flat.
    const SceneParams& sp = textures_->params();
    const double inner_half = 0.5 * sp.pad.plate_size_m - 2.0 / sp.pad_texture_pixels_per_m;
    cv::Rect flat = coveredRect(view, deck_pose, Eigen::Vector2d(inner_half, inner_half));
    if (!flat.empty())
      flat =
          cv::Rect(flat.x + reach, flat.y + reach, flat.width - 2 * reach, flat.height - 2 * reach);
    if (flat.width <= 0 || flat.height <= 0 || (flat & pad) != flat) {
      blur_rois_.push_back(pad);
    } else {
      const cv::Rect bands[] = {
          cv::Rect(pad.x, pad.y, pad.width, flat.y - pad.y),
          cv::Rect(pad.x, flat.br().y, pad.width, pad.br().y - flat.br().y),
          cv::Rect(pad.x, flat.y, flat.x - pad.x, flat.height),
          cv::Rect(flat.br().x, flat.y, pad.br().x - flat.br().x, flat.height)};
      for (const cv::Rect& band : bands) {
        if (!band.empty())
          blur_rois_.push_back(band);
      }
      blur_rois_.push_back(grown(pad_boxes_[kHShape]) & flat);
      for (const cv::Rect& glow : led_glows_)
        blur_rois_.push_back(grown(glow) & flat);
    }
  }
  for (const cv::Rect& glow : light_glows_)
    blur_rois_.push_back(grown(glow));
  blur_rois_.erase(std::remove_if(blur_rois_.begin(), blur_rois_.end(),
                                  [](const cv::Rect& r) { return r.empty(); }),
                   blur_rois_.end());
}

FieldList fieldList(RedLight& p) {
  return {
      dp::vector("position_m", p.position_m.data(), 3, "m", Bounds::finite(),
                 "the light's centre in N"),
      dp::real("radius_m", p.radius_m, "m", Bounds::aboveUpTo(0.0, 1.0), "of the lit disc"),
  };
}

}  // namespace deck_sim
