// Test support: seeded scene generators shared by the vision tests and the benchmark.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "pad_renderer.h"

namespace deck_landing {
namespace vision_test {

/// The three lighting levels of the accuracy tests (dim, nominal, bright) [gain].
constexpr double kLightingGains[3] = {0.45, 1.0, 1.35};

/// A bottom-camera scene: drone 0.3-2 m above the pad, pad tilted up to 20 degrees about any
/// horizontal axis, any yaw, the H somewhere in the image, lighting level `index % 3`, noise and
/// blur. The H may be partly out of view: check GroundTruth::h_in_view.
inline Scene randomBottomScene(std::mt19937_64& rng, int index) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scene scene;
  scene.camera = Camera::kBottom;
  scene.seed = rng();
  const double altitude_m = 0.3 + 1.7 * unit(rng);
  scene.drone.roll_rad = (unit(rng) - 0.5) * 0.06;
  scene.drone.pitch_rad = (unit(rng) - 0.5) * 0.06;
  scene.drone.yaw_rad = (unit(rng) - 0.5) * 2.0 * M_PI;
  // Offset in B, within most of the field of view, then into L by the yaw.
  const double forward = (unit(rng) - 0.5) * 2.0 * 0.2 * altitude_m;
  const double right = (unit(rng) - 0.5) * 2.0 * 0.38 * altitude_m;
  const double c = std::cos(scene.drone.yaw_rad), s = std::sin(scene.drone.yaw_rad);
  scene.pad_centre_in_local_m =
      Eigen::Vector3d(c * forward - s * right, s * forward + c * right, altitude_m);
  scene.pad_yaw_rad = (unit(rng) - 0.5) * 2.0 * M_PI;
  scene.pad_tilt_rad = unit(rng) * 20.0 * M_PI / 180.0;
  scene.pad_tilt_azimuth_rad = unit(rng) * 2.0 * M_PI;
  scene.gain = kLightingGains[index % 3];
  scene.blur_sigma_px = unit(rng) * 1.0;
  scene.noise_sigma = 3.0;
  return scene;
}

/// A front-camera scene: the pad 1-5 m from the lens (`range_m`), in view, any pad yaw, tilt up to
/// 10 degrees, small drone roll and pitch, lighting level `index % 3`, noise and blur.
inline Scene randomFrontScene(std::mt19937_64& rng, int index, double range_m) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scene scene;
  scene.camera = Camera::kFront;
  scene.seed = rng();
  scene.drone.roll_rad = (unit(rng) - 0.5) * 0.06;
  scene.drone.pitch_rad = (unit(rng) - 0.5) * 0.06;
  scene.drone.yaw_rad = (unit(rng) - 0.5) * 2.0 * M_PI;
  // Depression below the horizon within the camera's 45-105 degree span, bearing within +-11 deg.
  const double depression = (50.0 + 50.0 * unit(rng)) * M_PI / 180.0;
  const double bearing = scene.drone.yaw_rad + (unit(rng) - 0.5) * 2.0 * 11.0 * M_PI / 180.0;
  const double horizontal = range_m * std::cos(depression);
  scene.pad_centre_in_local_m =
      Eigen::Vector3d(horizontal * std::cos(bearing), horizontal * std::sin(bearing),
                      range_m * std::sin(depression));
  scene.pad_yaw_rad = (unit(rng) - 0.5) * 2.0 * M_PI;
  scene.pad_tilt_rad = unit(rng) * 10.0 * M_PI / 180.0;
  scene.pad_tilt_azimuth_rad = unit(rng) * 2.0 * M_PI;
  scene.gain = kLightingGains[index % 3];
  scene.blur_sigma_px = unit(rng) * 0.8;
  scene.noise_sigma = 3.0;
  return scene;
}

/// A recorded flight for the tracking tests and the benchmark: `frames` bottom-camera frames at
/// 30 Hz of a descent from 1.6 m to 0.5 m over a deck that rolls and pitches up to 8 degrees and
/// turns, the drone drifting around it; at frame `jump_frame` (none when negative) the pad is
/// suddenly elsewhere in the image (frames lost on the way): the track is lost. Sensor noise drawn per frame from `seed`.
inline std::vector<Scene> bottomFlight(std::uint64_t seed, int frames, int jump_frame) {
  std::vector<Scene> flight;
  for (int i = 0; i < frames; ++i) {
    const double t = i / 30.0;
    Scene scene;
    scene.camera = Camera::kBottom;
    scene.seed = seed + static_cast<std::uint64_t>(i);
    const double altitude_m = 1.6 - 1.1 * i / std::max(1, frames - 1);
    scene.drone.roll_rad = 0.02 * std::sin(1.3 * t);
    scene.drone.pitch_rad = 0.02 * std::cos(1.1 * t);
    scene.drone.yaw_rad = 0.25 * t;
    // The drift 2.5 s ahead from the jump on: elsewhere on the same path, still in view.
    const double drift_t = jump_frame >= 0 && i >= jump_frame ? t + 2.5 : t;
    const double forward = 0.12 * altitude_m * std::sin(0.9 * drift_t);
    const double right = 0.25 * altitude_m * std::sin(0.6 * drift_t + 1.0);
    const double c = std::cos(scene.drone.yaw_rad), s = std::sin(scene.drone.yaw_rad);
    scene.pad_centre_in_local_m =
        Eigen::Vector3d(c * forward - s * right, s * forward + c * right, altitude_m);
    scene.pad_yaw_rad = 0.4 - 0.1 * t;
    scene.pad_tilt_rad = 8.0 * M_PI / 180.0 * std::sin(0.7 * t);
    scene.pad_tilt_azimuth_rad = 0.3 * t;
    scene.gain = 0.9 + 0.1 * std::sin(0.5 * t);
    scene.blur_sigma_px = 0.6;
    scene.noise_sigma = 3.0;
    flight.push_back(scene);
  }
  return flight;
}

}  // namespace vision_test
}  // namespace deck_landing

namespace deck_landing {
namespace vision_test {

/// Adds `count` red lights (discs of 1.5-5 px radius, as bright as the LEDs) at random places in
/// the image, at least `clearance_px` from every LED so that they stay separate blobs.
inline void addRedLights(Scene* scene, int count, std::mt19937_64& rng,
                         double clearance_px = 25.0) {
  const std::uint64_t seed = rng();
  const pad::LandingPad pad;
  scene->lights = [seed, count, clearance_px, pad](cv::Mat* image,
                                                   const cv::Matx33d& pad_to_image) {
    std::mt19937_64 draw(seed);
    std::uniform_real_distribution<double> u(0.0, 640.0), v(0.0, 360.0), radius(1.5, 5.0);
    int placed = 0;
    for (int attempt = 0; placed < count && attempt < 1000; ++attempt) {
      const cv::Point2d at(u(draw), v(draw));
      bool clear = true;
      for (const Eigen::Vector2d& led : pad.ledCentres())
        clear = clear && cv::norm(padToPixel(pad_to_image, led.x(), led.y()) - at) > clearance_px;
      if (!clear)
        continue;
      const double r = radius(draw);
      std::vector<cv::Point2d> disc;
      for (int k = 0; k < 32; ++k)
        disc.emplace_back(at.x + r * std::cos(2.0 * M_PI * k / 32),
                          at.y + r * std::sin(2.0 * M_PI * k / 32));
      fillPixelPolygon(image, disc, cv::Scalar(40, 40, 250));
      ++placed;
    }
  };
}

/// The front camera's recorded flight: `frames` frames at 30 Hz of an approach from 5 m to 1.5 m,
/// the pad's bearing and depression swinging, the deck turning and rolling up to 6 degrees; three
/// red lights that are no LEDs stay in the image; at `jump_frame` (none when negative) the pad is
/// suddenly elsewhere (frames lost on the way).
inline std::vector<Scene> frontFlight(std::uint64_t seed, int frames, int jump_frame) {
  std::vector<Scene> flight;
  for (int i = 0; i < frames; ++i) {
    const double t = i / 30.0;
    const double swing_t = jump_frame >= 0 && i >= jump_frame ? t + 2.0 : t;
    Scene scene;
    scene.camera = Camera::kFront;
    scene.seed = seed + static_cast<std::uint64_t>(i);
    const double range_m = 5.0 - 3.5 * i / std::max(1, frames - 1);
    scene.drone.roll_rad = 0.02 * std::sin(1.3 * t);
    scene.drone.pitch_rad = 0.02 * std::cos(1.1 * t);
    scene.drone.yaw_rad = 0.1 * t;
    const double depression = (75.0 + 15.0 * std::sin(0.8 * swing_t)) * M_PI / 180.0;
    const double bearing = scene.drone.yaw_rad + 7.0 * M_PI / 180.0 * std::sin(0.6 * swing_t);
    const double horizontal = range_m * std::cos(depression);
    scene.pad_centre_in_local_m =
        Eigen::Vector3d(horizontal * std::cos(bearing), horizontal * std::sin(bearing),
                        range_m * std::sin(depression));
    scene.pad_yaw_rad = 0.3 * t;
    scene.pad_tilt_rad = 6.0 * M_PI / 180.0 * std::sin(0.7 * t);
    scene.pad_tilt_azimuth_rad = 0.3 * t;
    scene.blur_sigma_px = 0.5;
    scene.noise_sigma = 3.0;
    std::mt19937_64 lights(seed);  // the same lights in every frame
    addRedLights(&scene, 3, lights);
    flight.push_back(scene);
  }
  return flight;
}

}  // namespace vision_test
}  // namespace deck_landing
