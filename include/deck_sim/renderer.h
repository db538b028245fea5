// The cameras' renderer: a planar deck under a pinhole camera is exactly a
// plane-induced homography, so each frame is the floor (or sea) texture warped with
// cv::warpPerspective into a preallocated 640x360 bgr8 buffer, the pad's shapes (plate, rim, H,
// LED discs, from the one pad description, deck_landing/pad/landing_pad.h) projected corner by
// corner and filled anti-aliased, then the LEDs' glow drawn in image space (so that they stay
// visible from the front camera at 5 m, as the real LEDs do), then exposure, blur and noise. The
// floor texture is drawn once; SceneTextures::pad() is the same pad as a texture (a reference and
// a benchmark's baseline).
//
// What a frame costs: the floor, grey, is warped at a quarter of the resolution and upsampled
// (it has no detail a detector needs) where the plate does not cover it; the blur is drawn at
// the floor's resolution over the floor and at the frame's only within the kernel's reach of
// what is not flat (the plate's edges, the H, the LEDs, the lights); the noise is one seeded bank
// added at a random offset and sign. Each frame's pixels depend only on its generator.
//
// Pixel convention: a pixel's centre is at its integer coordinates, as in the geometry headers'
// project(): the point projecting to (u, v) is drawn centred on pixel (u, v).
//
// ROS-free: OpenCV, Eigen and std only.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "deck_landing/geometry/bottom_camera.h"
#include "deck_landing/geometry/front_camera.h"
#include "deck_landing/pad/landing_pad.h"
#include "deck_landing/params/field_list.h"
#include "deck_sim/jpeg_codec.h"

namespace deck_sim {

enum class Background : std::uint8_t { kFloor, kSea };

/// What the cameras can see, fixed for a run.
struct SceneParams {
  deck_landing::pad::LandingPad pad;  ///< the plate, the H and the LEDs
  double floor_height_m = -0.15;      ///< the floor's (or sea's) z in N [m]
  Background background = Background::kFloor;
  /// A deck surface around the plate (a ship's deck), along the pad's x and y [m]; 0 for none.
  Eigen::Vector2d deck_surface_size_m = Eigen::Vector2d::Zero();
  double pad_texture_pixels_per_m = 1200.0;   ///< resolution of the pad texture [px/m]
  double floor_texture_pixels_per_m = 100.0;  ///< resolution of the floor texture [px/m]
  double floor_extent_m = 16.0;         ///< side of the textured floor square around N's origin [m]
  double led_core_min_radius_px = 2.0;  ///< an LED's saturated core is never smaller [px]
  double led_glow_sigma_px = 2.5;       ///< minimum spread of the glow around the core [px]
  double led_glow_strength = 0.85;      ///< peak opacity of the glow [0, 1]
  std::uint64_t texture_seed = 1;       ///< seeds the floor's and plate's grain

  bool isValid(std::string* why = nullptr) const;
};
/// The fields a scenario sets, with their units and bounds (isValid() checks them, the pad, the
/// floor and the deck surface), each named `prefix` + its key ("render." in a scenario).
deck_landing::params::FieldList fieldList(SceneParams& params, const std::string& prefix = "");

/// Per-frame image effects, and how the real camera differs from the model the estimator is given
/// (the camera_info): none of it by default.
struct ImageEffects {
  double noise_std = 2.0;      ///< additive Gaussian noise [grey levels]
  double blur_sigma_px = 0.0;  ///< Gaussian blur; 0 for none [px]
  double exposure_gain = 1.0;  ///< multiplies every channel [-]
  /// The true focal length is the model's times (1 + focal_error) [-].
  double focal_error = 0.0;
  /// The true principal point is the model's plus this (u, v) [px].
  Eigen::Vector2d principal_point_offset_px = Eigen::Vector2d::Zero();
  /// Radial distortion of the true lens (Brown: x_d = x (1 + k1 r^2 + k2 r^4), normalised
  /// coordinates, OpenCV's convention) [-].
  double distortion_k1 = 0.0, distortion_k2 = 0.0;
  /// The true optical frame turned from the model's by these angles about its x, y, z [rad].
  Eigen::Vector3d misalignment_rad = Eigen::Vector3d::Zero();
  /// The exposure: the image integrates the scene's motion over this time before the capture
  /// (motion blur) [s]; 0 for an instantaneous exposure.
  double exposure_s = 0.0;
  /// JPEG compression at this quality (1-100) as a stand-in for the drone's H.264 video (the JPEG
  /// fallback: block artefacts and ringing, not H.264's motion-compensated ones); 0 for none.
  int jpeg_quality = 0;
  /// The sensor's resolution over the frame's (a QVGA sensor streamed at 640x360: 0.5): the
  /// frame is averaged down to it, compressed there (jpeg_quality) and scaled back up [-].
  double sensor_scale = 1.0;

  bool distorted() const { return distortion_k1 != 0.0 || distortion_k2 != 0.0; }
  bool isValid(std::string* why = nullptr) const;
};
/// The frame's noise, blur and gain, each named `prefix` + its key ("cameras.front." in a
/// scenario); isValid() checks both lists.
deck_landing::params::FieldList fieldList(ImageEffects& params, const std::string& prefix = "");
/// The real camera's errors and the frame's effects beyond noise, blur and gain.
deck_landing::params::FieldList cameraErrorFieldList(ImageEffects& params,
                                                     const std::string& prefix = "");

/// A red light that is not the pad's (a distractor, paper Sec. 4.2's limitation).
struct RedLight {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< in N
  double radius_m = 0.01;                                ///< of the lit disc
};
/// Its fields (a scenario's faults.distractor_lights item).
deck_landing::params::FieldList fieldList(RedLight& light);

/// A pinhole camera for one frame.
struct CameraView {
  Eigen::Matrix3d intrinsics = Eigen::Matrix3d::Identity();        ///< K
  Eigen::Isometry3d optical_in_n = Eigen::Isometry3d::Identity();  ///< REP-103 optical frame in N
  int width_px = 640;
  int height_px = 360;
  /// How far the image moved during the exposure (end minus start) [px]: drawn as a line blur.
  Eigen::Vector2d motion_blur_px = Eigen::Vector2d::Zero();
};

/// The intrinsics and optical frame of the real camera: `model` changed by `effects`'s focal
/// error, principal-point offset and misalignment.
CameraView trueCameraView(const CameraView& model, const ImageEffects& effects);

/// The normalised line kernel of a blur along `motion_px` (CV_32F, odd square side).
cv::Mat motionBlurKernel(const Eigen::Vector2d& motion_px);

/// The bottom camera's view with the drone (B) at `body_in_n`: lens at B's origin.
CameraView bottomCameraView(const deck_landing::geometry::BottomCameraModel& camera,
                            const Eigen::Isometry3d& body_in_n);
/// The front camera's view; its lens sits at `lens_in_body_m` in B (the geometry headers assume
/// B's origin, the default).
CameraView frontCameraView(const deck_landing::geometry::FrontCameraModel& camera,
                           const Eigen::Isometry3d& body_in_n,
                           const Eigen::Vector3d& lens_in_body_m = Eigen::Vector3d::Zero());

/// The textures, drawn once and shared by the cameras' renderers.
class SceneTextures {
 public:
  /// Throws std::invalid_argument naming a bad parameter.
  explicit SceneTextures(const SceneParams& params);
  const SceneParams& params() const { return params_; }
  /// bgr8, the plate seen from above: the pad the renderer draws as polygons, as a texture (a
  /// reference picture, and bench_sim's baseline warp).
  const cv::Mat& pad() const { return pad_; }
  /// The floor's brightness (CV_8UC1); its colour in bgr8 is this plus floorTint() per channel.
  const cv::Mat& floor() const { return floor_; }
  /// What the floor adds to its brightness in each channel (b, g, r) [grey levels, >= 0].
  const cv::Scalar& floorTint() const { return floor_tint_; }
  /// Texture pixel (column, row, 1) -> floor point (x_N, y_N, 1) [m].
  const Eigen::Matrix3d& floorTextureToPlane() const { return floor_to_plane_; }

 private:
  SceneParams params_;
  cv::Mat pad_;
  cv::Mat floor_;
  cv::Scalar floor_tint_;
  Eigen::Matrix3d floor_to_plane_;
};

/// Renders one camera's frames into buffers it owns; allocates nothing per frame (the buffers are
/// made by the constructor, or on the first frame of a new size).
class CameraRenderer {
 public:
  CameraRenderer(std::shared_ptr<const SceneTextures> textures, int width_px, int height_px,
                 std::uint64_t noise_seed);

  /// Draws the scene seen by `view` with the deck at `deck_pose` (deck frame in N, deck_motion.h)
  /// into `out` (made 640x360 bgr8 if it is not already). `rng` picks the noise pattern.
  /// `pad_visible` false leaves the pad out (plate, H and LEDs: the occlusion fault); the deck
  /// surface around it, the floor and the distractors are drawn as usual.
  void render(const CameraView& view, const Eigen::Isometry3d& deck_pose,
              const std::vector<RedLight>& distractors, const ImageEffects& effects,
              std::mt19937_64* rng, cv::Mat* out, bool pad_visible = true);

  /// Whether the last frame needed the floor (false when the plate or the deck surface filled it).
  bool lastFrameDrewFloor() const { return floor_drawn_; }

  /// Where `point_in_n_m` projects in `view`; false when it is behind the camera.
  static bool project(const CameraView& view, const Eigen::Vector3d& point_in_n_m,
                      Eigen::Vector2d* uv);

 private:
  /// The floor, everywhere but inside `covered` (which the deck overwrites; empty for nowhere).
  void drawFloor(const CameraView& view, const cv::Rect& covered, cv::Mat* out);
  /// The floor through `texture_to_reduced` (texture pixel -> reduced frame pixel) into `band` of
  /// `out`, upsampled from the reduced pixels of `region` (which holds `band`).
  void drawFloorRegion(const Eigen::Matrix3d& texture_to_reduced, const cv::Rect& region,
                       const cv::Rect& band, cv::Mat* out);
  /// An axis-aligned rectangle of pixels that drawPlanarQuad (or drawPad, for the plate) certainly
  /// overwrites for that quad (empty when none is found, or the quad crosses the near plane or
  /// faces away).
  cv::Rect coveredRect(const CameraView& view, const Eigen::Isometry3d& plane_pose,
                       const Eigen::Vector2d& half_size_m) const;
  /// A filled quad of `colour` on the plane z = 0 of `plane_pose`, centred, `half_size_m` along x,
  /// y.
  void drawPlanarQuad(const CameraView& view, const Eigen::Isometry3d& plane_pose,
                      const Eigen::Vector2d& half_size_m, const cv::Scalar& colour, cv::Mat* out);
  /// The polygon `shape_m` on the plane of `plane_pose` (its (x, y) [m], or pad points, x along
  /// the H's bars, when `pad_points`), cut at the near plane, filled anti-aliased.
  /// Returns the pixels it may have changed (empty for none).
  cv::Rect fillPlanarShape(const CameraView& view, const Eigen::Isometry3d& plane_pose,
                           const std::vector<Eigen::Vector2d>& shape_m, bool pad_points,
                           const cv::Scalar& colour, cv::Mat* out);
  /// The plate, its rim, the H and the LEDs' unlit discs, as polygons.
  void drawPad(const CameraView& view, const Eigen::Isometry3d& deck_pose, cv::Mat* out);
  /// Returns the pixels it changed (empty for none).
  cv::Rect drawGlow(const CameraView& view, const Eigen::Vector3d& centre_n, double radius_m,
                    const Eigen::Vector3d* surface_normal_n, cv::Mat* out);
  /// blur_rois_ for the frame just drawn: what is within the blur's reach of a pixel that is
  /// not flat (the floor aside, blurred at its own resolution); blur_everywhere_ when unknown.
  void collectBlurRegions(const CameraView& view, const Eigen::Isometry3d& deck_pose,
                          bool pad_visible);
  void addNoise(double std_dev, std::mt19937_64* rng, cv::Mat* out);
  /// The scene's pixels (floor, deck, pad, lights) seen through `view`'s pinhole into `out`.
  void drawScene(const CameraView& view, const Eigen::Isometry3d& deck_pose,
                 const std::vector<RedLight>& distractors, bool pad_visible, cv::Mat* out);
  /// The maps from the distorted image to a pinhole image of `*render_view` (its focal shrunk so
  /// that the whole distorted view fits), made once per distortion and intrinsics.
  void prepareDistortion(const CameraView& view, const ImageEffects& effects,
                         CameraView* render_view);
  void compressJpeg(int quality, cv::Mat* out);

  std::shared_ptr<const SceneTextures> textures_;
  int width_px_, height_px_;
  cv::Mat floor_reduced_;  // the floor's brightness at a quarter of the resolution
  cv::Mat scratch_;        // its upsampled bands (CV_8UC1)
  struct PadShape {
    std::vector<Eigen::Vector2d> corners_m;  // in the pad's frame [m]
    cv::Scalar colour;
  };
  std::vector<PadShape> pad_shapes_;  // plate, plate inside its rim, H, LED discs
  std::vector<cv::Rect> pad_boxes_;   // the pixels each pad shape changed in the last frame
  // The blur of the frame being drawn: its radius [px] when only the regions drawScene collects
  // need it (0: everywhere or nowhere), the sigma the floor gets at its own resolution [px].
  int blur_radius_px_ = 0;
  double floor_blur_sigma_px_ = 0.0;
  std::vector<cv::Rect> blur_rois_;
  std::vector<cv::Rect> led_glows_, light_glows_;  // the pixels each glow changed
  bool blur_everywhere_ = true;
  cv::Mat sharp_;                         // the frame before its blur
  cv::Mat blurred_;                       // one region of it blurred
  std::vector<Eigen::Vector2d> shape_m_;  // a quad being drawn, on its plane [m]
  std::vector<Eigen::Vector3d> shape_camera_, shape_clipped_;  // in the camera frame, cut
  std::vector<std::vector<cv::Point>> shape_px_ = std::vector<std::vector<cv::Point>>(1);
  cv::Mat noise_bank_;  // CV_8SC3 Gaussian noise, larger than a frame
  double noise_bank_std_ = -1.0;
  bool floor_drawn_ = true;
  std::uint64_t noise_seed_;
  // Distortion: the pinhole frame, the remap into the distorted one, what they were made for.
  cv::Mat pinhole_, distort_map_x_, distort_map_y_;
  Eigen::Matrix3d distort_intrinsics_ = Eigen::Matrix3d::Zero();
  double distort_k1_ = 0.0, distort_k2_ = 0.0, distort_scale_ = 1.0;
  JpegCodec jpeg_;
  cv::Mat sensor_;
};

}  // namespace deck_sim
