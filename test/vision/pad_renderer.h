// Test support: draws the landing pad (white plate, black H, red LEDs) into a camera image by the
// plane-induced homography of the geometry headers' camera models, with the ground truth taken from
// the same projection (never from a detector). Lighting gain, blur and noise are applied last.
// Used by the vision tests and the benchmark until the simulator's renderer lands.
#pragma once

#include <array>
#include <cstdint>
#include <functional>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "deck_landing/geometry/bottom_camera.h"
#include "deck_landing/geometry/frames.h"
#include "deck_landing/geometry/front_camera.h"
#include "deck_landing/pad/landing_pad.h"

namespace deck_landing {
namespace vision_test {

enum class Camera { kBottom, kFront };

/// One frame to draw. The camera lens is the origin of L (north, east, down).
struct Scene {
  Camera camera = Camera::kBottom;
  geometry::EulerAngles drone;                           ///< attitude of B in L
  Eigen::Vector3d pad_centre_in_local_m{0.0, 0.0, 1.0};  ///< H centre in L [m]
  double pad_yaw_rad = 0.0;           ///< from north to the pad's +x, clockwise from above [rad]
  double pad_tilt_rad = 0.0;          ///< tilt of the plate from level [rad]
  double pad_tilt_azimuth_rad = 0.0;  ///< horizontal axis the plate tilts about, from north [rad]
  bool draw_pad = true;               ///< false: background only
  double gain = 1.0;                  ///< lighting: every value is multiplied by this [-]
  double blur_sigma_px = 0.0;         ///< Gaussian blur; 0 disables it [px]
  double noise_sigma = 0.0;           ///< Gaussian sensor noise [gray levels]
  double min_led_radius_px = 1.5;     ///< an LED's glow is never smaller than this [px]
  std::array<bool, 4> leds_lit{{true, true, true, true}};  ///< in LandingPad::ledCentres() order
  std::uint64_t seed = 1;                                  ///< background and noise
  /// Reflective extras (clutter, tags): drawn after the plate and before the lighting gain; gets
  /// the pad-to-image homography (pad metres -> pixels).
  std::function<void(cv::Mat* image, const cv::Matx33d& pad_to_image)> extras;
  /// Emitters (distractor red lights): drawn after the gain, like the LEDs, before blur and noise.
  std::function<void(cv::Mat* image, const cv::Matx33d& pad_to_image)> lights;
};

/// What the frame shows, from the projection.
struct GroundTruth {
  bool valid = false;                      ///< the whole plate is in front of the camera
  cv::Matx33d pad_to_image;                ///< homography, pad (x, y) [m] -> pixel
  Eigen::Vector2d h_centre_px{0, 0};       ///< image of the H centre [px]
  double h_angle_rad = 0.0;                ///< gamma of the projected H axis, (-pi/2, pi/2] [rad]
  bool h_in_view = false;                  ///< all 12 H corners at least 3 px inside the image
  std::array<Eigen::Vector2d, 4> leds_px;  ///< images of the LED centres [px]
  bool leds_in_view = false;               ///< all four LEDs at least 3 px inside the image
};

class PadRenderer {
 public:
  explicit PadRenderer(const pad::LandingPad& pad = {}) : pad_(pad) {}

  /// Draws `scene` into a new 640x360 BGR image and returns its ground truth.
  GroundTruth render(const Scene& scene, cv::Mat* image) const;

  /// The projection alone (no drawing).
  GroundTruth project(const Scene& scene) const;

  const pad::LandingPad& pad() const { return pad_; }
  const geometry::BottomCameraModel& bottomCamera() const { return bottom_; }
  const geometry::FrontCameraModel& frontCamera() const { return front_; }

 private:
  cv::Matx33d homography(const Scene& scene, Eigen::Matrix3d* local_to_optical,
                         Eigen::Matrix3d* pad_to_local) const;

  pad::LandingPad pad_;
  geometry::BottomCameraModel bottom_;
  geometry::FrontCameraModel front_;
};

/// Fills a polygon given in pad metres through `pad_to_image`, antialiased, sub-pixel vertices.
void fillPadPolygon(cv::Mat* image, const cv::Matx33d& pad_to_image,
                    const std::vector<Eigen::Vector2d>& polygon_m, const cv::Scalar& colour);

/// Fills a polygon given in pixels, antialiased, sub-pixel vertices.
void fillPixelPolygon(cv::Mat* image, const std::vector<cv::Point2d>& polygon_px,
                      const cv::Scalar& colour);

/// Pixel of pad point (x, y) [m].
cv::Point2d padToPixel(const cv::Matx33d& pad_to_image, double x_m, double y_m);

}  // namespace vision_test
}  // namespace deck_landing
