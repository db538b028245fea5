// Writes sample frames of both cameras to a directory (default results/sim), so that a person can
// check that they look plausible: the bottom camera over the tilted emulator deck at 1 m and 0.4 m,
// the front camera during the approach (1.5 m and 5 m from the pad), and a ship deck at sea.
//
//   render_samples [output_directory]
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "deck_sim/deck_motion.h"
#include "deck_sim/renderer.h"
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
}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "results/sim";
  std::error_code unmade;  // a folder that cannot be made shows below, as "cannot write"
  std::filesystem::create_directories(dir, unmade);
  SceneParams scene;
  auto textures = std::make_shared<SceneTextures>(scene);
  CameraRenderer bottom_renderer(textures, 640, 360, 1), front_renderer(textures, 640, 360, 2);
  const EmulatorDeck deck(EmulatorParams(), Eigen::Vector3d::Zero(), 0.3);
  const dg::BottomCameraModel bottom;
  const dg::FrontCameraModel front;
  std::mt19937_64 rng(1);
  ImageEffects effects;
  cv::Mat image;
  int written = 0;
  auto save = [&](const std::string& name) {
    const std::string path = dir + "/" + name + ".png";
    if (cv::imwrite(path, image)) {
      std::printf("%s\n", path.c_str());
      ++written;
    } else {
      std::fprintf(stderr, "render_samples: cannot write %s\n", path.c_str());
    }
  };
  const Eigen::Isometry3d tilted = deck.poseAt(2.0);
  bottom_renderer.render(
      bottomCameraView(bottom, bodyPose(Eigen::Vector3d(0.08, -0.05, 1.0), 0.03, -0.04, 0.5)),
      tilted, {}, effects, &rng, &image);
  save("bottom_1m_tilted_deck");
  bottom_renderer.render(
      bottomCameraView(bottom, bodyPose(Eigen::Vector3d(0.02, 0.03, 0.4), 0.0, 0.02, -0.2)), tilted,
      {}, effects, &rng, &image);
  save("bottom_0.4m");
  front_renderer.render(
      frontCameraView(front, bodyPose(Eigen::Vector3d(0.3, -1.5, 2.0), 0.0, 0.0, -0.1)), tilted, {},
      effects, &rng, &image);
  save("front_approach_1.5m");
  RedLight distractor;
  distractor.position_m = Eigen::Vector3d(-1.2, 0.6, -0.15);
  front_renderer.render(
      frontCameraView(front, bodyPose(Eigen::Vector3d(0.0, -3.2, 3.8), 0.0, 0.0, 0.0)), tilted,
      {distractor}, effects, &rng, &image);
  save("front_5m_with_distractor");
  effects.blur_sigma_px = 1.2;
  effects.exposure_gain = 0.7;
  bottom_renderer.render(
      bottomCameraView(bottom, bodyPose(Eigen::Vector3d(-0.1, 0.1, 1.2), 0.08, 0.05, 1.2)), tilted,
      {}, effects, &rng, &image);
  save("bottom_1.2m_blur_dark");

  SceneParams sea = scene;
  sea.background = Background::kSea;
  sea.floor_height_m = -3.0;
  sea.deck_surface_size_m = Eigen::Vector2d(20.0, 10.0);
  auto sea_textures = std::make_shared<SceneTextures>(sea);
  CameraRenderer ship_renderer(sea_textures, 640, 360, 3);
  ShipParams ship_params;
  ship_params.roll = {{0.08, 9.0, 0.0}};
  ship_params.pitch = {{0.04, 7.0, 1.0}};
  const ShipDeck ship(ship_params, Eigen::Vector3d::Zero(), 0.0);
  effects = ImageEffects();
  ship_renderer.render(
      frontCameraView(front, bodyPose(Eigen::Vector3d(0.2, -0.9, 3.0), 0.0, 0.0, -0.2)),
      ship.poseAt(2.0), {}, effects, &rng, &image);
  save("front_ship_at_sea");
  return written == 6 ? 0 : 1;
}
