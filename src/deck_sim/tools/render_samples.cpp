// Writes sample frames of both cameras to a directory (default results/sim, made if missing), so
// that a person can check that they look plausible: the bottom camera over the tilted emulator
// deck at 1 m and 0.4 m, the front camera during the approach (1.5 m and 5 m from the pad), a ship
// deck at sea, and each of the real camera's effects (docs/simulator.md): a distorted,
// mis-calibrated front lens, motion blur, JPEG at low quality, the QVGA bottom sensor with
// ardrone_real's JPEG, and a ship's deck in a sea state.
//
//   render_samples [output_directory]
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <utility>

#include <opencv2/imgcodecs.hpp>

#include "deck_sim/deck_motion.h"
#include "deck_sim/renderer.h"
#include "deck_sim/sea_state.h"
#include "deck_sim/world.h"

namespace dg = deck_landing::geometry;
using namespace deck_sim;

namespace {
Eigen::Isometry3d bodyPose(const Eigen::Vector3d& position, double roll, double pitch, double yaw) {
  dg::EulerAngles a;
  a.roll_rad = roll;
  a.pitch_rad = pitch;
  a.yaw_rad = yaw;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = bodyToInertial(a);
  pose.translation() = position;
  return pose;
}

/// What every sample shares: the renderers, the deck, the camera models and one seeded generator
/// (drawn from in the order the samples are rendered).
struct Studio {
  explicit Studio(std::string directory) : dir(std::move(directory)) {}

  /// Writes `image` as <dir>/<name>.png and counts it.
  void save(const std::string& name) {
    const std::string path = dir + "/" + name + ".png";
    if (cv::imwrite(path, image)) {
      std::printf("%s\n", path.c_str());
      ++written;
    } else {
      std::fprintf(stderr, "render_samples: cannot write %s\n", path.c_str());
    }
  }

  std::string dir;
  int written = 0;
  SceneParams scene;
  std::shared_ptr<SceneTextures> textures = std::make_shared<SceneTextures>(scene);
  CameraRenderer bottom_renderer{textures, 640, 360, 1};
  CameraRenderer front_renderer{textures, 640, 360, 2};
  const EmulatorDeck deck{EmulatorParams(), Eigen::Vector3d::Zero(), 0.3};
  const dg::BottomCameraModel bottom;
  const dg::FrontCameraModel front;
  std::mt19937_64 rng{1};
  cv::Mat image;
};

/// A sea background around a ship's deck, and its renderer.
struct SeaScene {
  explicit SeaScene(const SceneParams& base) : params(base) {
    params.background = Background::kSea;
    params.floor_height_m = -3.0;
    params.deck_surface_size_m = Eigen::Vector2d(20.0, 10.0);
    textures = std::make_shared<SceneTextures>(params);
    renderer = std::make_unique<CameraRenderer>(textures, 640, 360, 3);
  }
  SceneParams params;
  std::shared_ptr<SceneTextures> textures;
  std::unique_ptr<CameraRenderer> renderer;
};

/// The emulator's tilted deck: the bottom camera at 1 m and 0.4 m, the front camera on the
/// approach (one frame with a red distractor), and a blurred, dark bottom frame.
void renderEmulatorSamples(Studio* s) {
  ImageEffects effects;
  const Eigen::Isometry3d tilted = s->deck.poseAt(2.0);
  s->bottom_renderer.render(
      bottomCameraView(s->bottom, bodyPose(Eigen::Vector3d(0.08, -0.05, 1.0), 0.03, -0.04, 0.5)),
      tilted, {}, effects, &s->rng, &s->image);
  s->save("bottom_1m_tilted_deck");
  s->bottom_renderer.render(
      bottomCameraView(s->bottom, bodyPose(Eigen::Vector3d(0.02, 0.03, 0.4), 0.0, 0.02, -0.2)),
      tilted, {}, effects, &s->rng, &s->image);
  s->save("bottom_0.4m");
  s->front_renderer.render(
      frontCameraView(s->front, bodyPose(Eigen::Vector3d(0.3, -1.5, 2.0), 0.0, 0.0, -0.1)), tilted,
      {}, effects, &s->rng, &s->image);
  s->save("front_approach_1.5m");
  RedLight distractor;
  distractor.position_m = Eigen::Vector3d(-1.2, 0.6, -0.15);
  s->front_renderer.render(
      frontCameraView(s->front, bodyPose(Eigen::Vector3d(0.0, -3.2, 3.8), 0.0, 0.0, 0.0)), tilted,
      {distractor}, effects, &s->rng, &s->image);
  s->save("front_5m_with_distractor");
  effects.blur_sigma_px = 1.2;
  effects.exposure_gain = 0.7;
  s->bottom_renderer.render(
      bottomCameraView(s->bottom, bodyPose(Eigen::Vector3d(-0.1, 0.1, 1.2), 0.08, 0.05, 1.2)),
      tilted, {}, effects, &s->rng, &s->image);
  s->save("bottom_1.2m_blur_dark");
}

/// A ship's deck at sea, rolling and pitching, seen by the front camera.
void renderShipSample(Studio* s, SeaScene* sea) {
  ShipParams ship_params;
  ship_params.roll = {{0.08, 9.0, 0.0}};
  ship_params.pitch = {{0.04, 7.0, 1.0}};
  const ShipDeck ship(ship_params, Eigen::Vector3d::Zero(), 0.0);
  sea->renderer->render(
      frontCameraView(s->front, bodyPose(Eigen::Vector3d(0.2, -0.9, 3.0), 0.0, 0.0, -0.2)),
      ship.poseAt(2.0), {}, ImageEffects(), &s->rng, &s->image);
  s->save("front_ship_at_sea");
}

/// The real camera's effects, one at a time (the pad at 1.5 m, the bottom camera at 0.8 m).
void renderCameraEffectSamples(Studio* s) {
  const Eigen::Isometry3d level_deck = s->deck.poseAt(0.0);
  const CameraView front_model =
      frontCameraView(s->front, bodyPose(Eigen::Vector3d(0.3, -1.5, 2.0), 0.0, 0.0, -0.1));
  ImageEffects lens;
  lens.focal_error = 0.03;
  lens.principal_point_offset_px = Eigen::Vector2d(4.0, -3.0);
  lens.distortion_k1 = -0.25;
  lens.distortion_k2 = 0.05;
  lens.misalignment_rad = Eigen::Vector3d(0.0087, -0.0087, 0.0);
  s->front_renderer.render(trueCameraView(front_model, lens), level_deck, {}, lens, &s->rng,
                           &s->image);
  s->save("front_distorted_miscalibrated");
  const CameraView bottom_model =
      bottomCameraView(s->bottom, bodyPose(Eigen::Vector3d(0.03, -0.02, 0.8), 0.0, 0.0, 0.3));
  CameraView blurred = bottom_model;
  blurred.motion_blur_px = Eigen::Vector2d(0.0, 8.0);  // 0.6 m/s for 10 ms at 0.8 m
  s->bottom_renderer.render(blurred, level_deck, {}, ImageEffects(), &s->rng, &s->image);
  s->save("bottom_motion_blur_8px");
  ImageEffects jpeg;
  jpeg.jpeg_quality = 15;
  s->bottom_renderer.render(bottom_model, level_deck, {}, jpeg, &s->rng, &s->image);
  s->save("bottom_jpeg_q15");
  ImageEffects qvga;
  qvga.noise_std = 4.0;
  qvga.blur_sigma_px = 0.8;
  qvga.sensor_scale = 0.5;
  qvga.jpeg_quality = 60;
  qvga.distortion_k1 = -0.08;
  s->bottom_renderer.render(trueCameraView(bottom_model, qvga), level_deck, {}, qvga, &s->rng,
                            &s->image);
  s->save("bottom_ardrone_real");
}

/// A ship's deck in sea state 5 (its motion drawn from a generator of its own).
void renderSeaStateSample(Studio* s, SeaScene* sea) {
  ShipParams sea_ship;
  SeaStateParams sea_state;
  sea_state.sea_state = 5;
  sea_state.wave_heading_rad = 1.0;
  std::mt19937_64 sea_rng(1);
  addSeaStateMotion(sea_state, 5.0, &sea_rng, &sea_ship);
  const ShipDeck rough(sea_ship, Eigen::Vector3d::Zero(), 0.0);
  sea->renderer->render(
      frontCameraView(s->front, bodyPose(Eigen::Vector3d(0.2, -0.9, 3.0), 0.0, 0.0, -0.2)),
      rough.poseAt(11.0), {}, ImageEffects(), &s->rng, &s->image);
  s->save("front_ship_sea_state_5");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string first = argc > 1 ? argv[1] : "";
  if (first == "-h" || first == "--help") {
    std::printf(
        "usage: render_samples [output_directory]   (default results/sim, made if missing)\n");
    return 0;
  }
  if (argc > 2 || (!first.empty() && first[0] == '-')) {
    std::fprintf(stderr, "usage: render_samples [output_directory]\n");
    return 2;
  }
  const std::string dir = first.empty() ? "results/sim" : first;
  std::error_code made;
  std::filesystem::create_directories(dir, made);
  if (made) {
    std::fprintf(stderr, "render_samples: cannot make %s: %s\n", dir.c_str(),
                 made.message().c_str());
    return 1;
  }
  Studio studio(dir);
  renderEmulatorSamples(&studio);
  SeaScene sea(studio.scene);
  renderShipSample(&studio, &sea);
  renderCameraEffectSamples(&studio);
  renderSeaStateSample(&studio, &sea);
  return studio.written == 11 ? 0 : 1;
}
