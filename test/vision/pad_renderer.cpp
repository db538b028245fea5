#include "pad_renderer.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

namespace deck_landing {
namespace vision_test {

namespace {
constexpr int kShift = 4;  // fillPoly sub-pixel bits
constexpr double kScale = 1 << kShift;
const cv::Scalar kPlate(230, 230, 230);
const cv::Scalar kInk(25, 25, 25);
const cv::Scalar kLed(40, 40, 250);
const cv::Scalar kLedGlow(150, 150, 255);

bool inside(const cv::Point2d& p, int margin) {
  return p.x >= margin && p.y >= margin && p.x <= 640 - 1 - margin && p.y <= 360 - 1 - margin;
}

void drawBackground(cv::Mat* image, cv::RNG& rng) {
  // A deck-like grey with a few darker and lighter panels: dark regions the H detector must ignore.
  const double base = rng.uniform(60.0, 150.0);
  image->setTo(cv::Scalar(base, base * rng.uniform(0.9, 1.1), base * rng.uniform(0.9, 1.1)));
  const int panels = rng.uniform(3, 9);
  for (int i = 0; i < panels; ++i) {
    const cv::Point centre(rng.uniform(0, 640), rng.uniform(0, 360));
    const cv::Size2f size(static_cast<float>(rng.uniform(20, 300)),
                          static_cast<float>(rng.uniform(20, 200)));
    const cv::RotatedRect panel(centre, size, static_cast<float>(rng.uniform(0.0, 180.0)));
    cv::Point2f corners[4];
    panel.points(corners);
    std::vector<cv::Point2d> polygon(corners, corners + 4);
    const double grey = base + rng.uniform(-40.0, 40.0);
    fillPixelPolygon(image, polygon, cv::Scalar(grey, grey, grey));
  }
}
}  // namespace

cv::Point2d padToPixel(const cv::Matx33d& h, double x_m, double y_m) {
  const cv::Vec3d q = h * cv::Vec3d(x_m, y_m, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

void fillPixelPolygon(cv::Mat* image, const std::vector<cv::Point2d>& polygon_px,
                      const cv::Scalar& colour) {
  std::vector<cv::Point> points;
  for (const cv::Point2d& p : polygon_px) {
    // fillPoly's sub-pixel vertices address pixel centres; clamp far points to keep ints sane.
    points.emplace_back(static_cast<int>(std::lround(std::clamp(p.x, -1e4, 1e4) * kScale)),
                        static_cast<int>(std::lround(std::clamp(p.y, -1e4, 1e4) * kScale)));
  }
  cv::fillPoly(*image, std::vector<std::vector<cv::Point>>{points}, colour, cv::LINE_AA, kShift);
}

void fillPadPolygon(cv::Mat* image, const cv::Matx33d& pad_to_image,
                    const std::vector<Eigen::Vector2d>& polygon_m, const cv::Scalar& colour) {
  std::vector<cv::Point2d> polygon;
  for (const Eigen::Vector2d& p : polygon_m)
    polygon.push_back(padToPixel(pad_to_image, p.x(), p.y()));
  fillPixelPolygon(image, polygon, colour);
}

cv::Matx33d PadRenderer::homography(const Scene& scene, Eigen::Matrix3d* local_to_optical,
                                    Eigen::Matrix3d* pad_to_local) const {
  Eigen::Matrix3d k, optical_to_body;
  if (scene.camera == Camera::kBottom) {
    k = bottom_.intrinsicMatrix();
    optical_to_body = geometry::BottomCameraModel::rotationOpticalToBody();
  } else {
    k = front_.intrinsicMatrix();
    optical_to_body = front_.rotationOpticalToBody();
  }
  const Eigen::Matrix3d body_to_local = geometry::rotationBodyToLocal(scene.drone);
  *local_to_optical = optical_to_body.transpose() * body_to_local.transpose();
  // The plate: yawed about down, then tilted about a horizontal axis.
  const Eigen::Vector3d tilt_axis(std::cos(scene.pad_tilt_azimuth_rad),
                                  std::sin(scene.pad_tilt_azimuth_rad), 0.0);
  *pad_to_local = Eigen::AngleAxisd(scene.pad_tilt_rad, tilt_axis).toRotationMatrix() *
                  Eigen::AngleAxisd(scene.pad_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // Plane-induced homography: pixel ~ K R_L^opt [r1 r2 c] (x, y, 1).
  Eigen::Matrix3d plane;
  plane.col(0) = pad_to_local->col(0);
  plane.col(1) = pad_to_local->col(1);
  plane.col(2) = scene.pad_centre_in_local_m;
  const Eigen::Matrix3d h = k * (*local_to_optical) * plane;
  cv::Matx33d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      out(r, c) = h(r, c) / h(2, 2);
  return out;
}

GroundTruth PadRenderer::project(const Scene& scene) const {
  GroundTruth truth;
  Eigen::Matrix3d local_to_optical, pad_to_local;
  truth.pad_to_image = homography(scene, &local_to_optical, &pad_to_local);
  const double half = 0.5 * pad_.plate_size_m;
  truth.valid = true;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      const Eigen::Vector3d corner =
          scene.pad_centre_in_local_m + pad_to_local * Eigen::Vector3d(sx * half, sy * half, 0.0);
      if ((local_to_optical * corner).z() < 0.05)
        truth.valid = false;
    }
  }
  if (!truth.valid)
    return truth;
  const cv::Point2d centre = padToPixel(truth.pad_to_image, 0.0, 0.0);
  const cv::Point2d tip = padToPixel(truth.pad_to_image, 0.5 * pad_.h_length_m, 0.0);
  truth.h_centre_px = Eigen::Vector2d(centre.x, centre.y);
  truth.h_angle_rad = geometry::wrapHalfTurn(std::atan2(tip.x - centre.x, tip.y - centre.y));
  truth.h_in_view = true;
  for (const Eigen::Vector2d& p : pad_.hOutline())
    if (!inside(padToPixel(truth.pad_to_image, p.x(), p.y()), 3))
      truth.h_in_view = false;
  truth.leds_in_view = true;
  const auto leds = pad_.ledCentres();
  for (int i = 0; i < 4; ++i) {
    const cv::Point2d p = padToPixel(truth.pad_to_image, leds[i].x(), leds[i].y());
    truth.leds_px[i] = Eigen::Vector2d(p.x, p.y);
    if (!inside(p, 3))
      truth.leds_in_view = false;
  }
  return truth;
}

GroundTruth PadRenderer::render(const Scene& scene, cv::Mat* image) const {
  cv::RNG rng(scene.seed);
  image->create(360, 640, CV_8UC3);
  drawBackground(image, rng);
  GroundTruth truth = project(scene);
  const bool pad = scene.draw_pad && truth.valid;
  if (pad) {
    const double half = 0.5 * pad_.plate_size_m;
    fillPadPolygon(image, truth.pad_to_image,
                   {{-half, -half}, {half, -half}, {half, half}, {-half, half}}, kPlate);
    fillPadPolygon(image, truth.pad_to_image, pad_.hOutline(), kInk);
  }
  if (scene.extras)
    scene.extras(image, truth.pad_to_image);
  if (scene.gain != 1.0)
    image->convertTo(*image, CV_8UC3, scene.gain);
  if (pad) {
    // LEDs: a lit disc with a glow around it; a far LED blooms to at least min_led_radius_px.
    Eigen::Matrix3d local_to_optical, pad_to_local;
    homography(scene, &local_to_optical, &pad_to_local);
    const double focal_px =
        scene.camera == Camera::kBottom ? bottom_.focalLengthPx() : front_.focalLengthUPx();
    const auto leds = pad_.ledCentres();
    for (int i = 0; i < 4; ++i) {
      if (!scene.leds_lit[i])
        continue;
      const Eigen::Vector2d& led = leds[i];
      const Eigen::Vector3d in_local =
          scene.pad_centre_in_local_m + pad_to_local * Eigen::Vector3d(led.x(), led.y(), 0.0);
      const double depth_m = (local_to_optical * in_local).z();
      const double radius_m =
          std::max(pad_.led_radius_m, scene.min_led_radius_px * depth_m / focal_px);
      for (const auto& [scale, colour] :
           {std::make_pair(1.6, kLedGlow), std::make_pair(1.0, kLed)}) {
        std::vector<Eigen::Vector2d> disc;
        for (int k = 0; k < 32; ++k) {
          const double a = 2.0 * M_PI * k / 32.0;
          disc.emplace_back(led.x() + scale * radius_m * std::cos(a),
                            led.y() + scale * radius_m * std::sin(a));
        }
        fillPadPolygon(image, truth.pad_to_image, disc, colour);
      }
    }
  }
  if (scene.lights)
    scene.lights(image, truth.pad_to_image);
  if (scene.blur_sigma_px > 0.0)
    cv::GaussianBlur(*image, *image, cv::Size(0, 0), scene.blur_sigma_px);
  if (scene.noise_sigma > 0.0) {
    cv::Mat noise(image->size(), CV_16SC3);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, scene.noise_sigma);
    cv::Mat widened;
    image->convertTo(widened, CV_16SC3);
    widened += noise;
    widened.convertTo(*image, CV_8UC3);
  }
  return truth;
}

}  // namespace vision_test
}  // namespace deck_landing
