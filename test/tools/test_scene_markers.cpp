// The scene markers: the pad's shapes from its one description, in the deck frame with the pad's
// x along the frame's y; the hull in the drone frame above the lens; every marker frame-locked.
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "deck_landing/ros/scene_markers.h"

namespace {

using visualization_msgs::Marker;

std::vector<Marker> ofType(const visualization_msgs::MarkerArray& array, int type,
                           const std::string& frame) {
  std::vector<Marker> found;
  for (const Marker& m : array.markers)
    if (m.type == type && m.header.frame_id == frame)
      found.push_back(m);
  return found;
}

}  // namespace

TEST(SceneMarkers, EveryMarkerIsFrameLockedWithAnIdOfItsOwn) {
  const auto array = deck_landing::sceneMarkers(deck_landing::SceneMarkerParams());
  std::set<int> ids;
  for (const Marker& m : array.markers) {
    EXPECT_TRUE(m.frame_locked) << m.id;
    EXPECT_TRUE(ids.insert(m.id).second) << "id " << m.id << " twice";
    EXPECT_NEAR(m.pose.orientation.w, 1.0, 1e-12);
  }
  EXPECT_EQ(ids.size(), 8u);  // plate, two bars, crossbar, LEDs, label; hull, label
}

TEST(SceneMarkers, ThePadIsTheLandingPadsOnTheDeckFrame) {
  deck_landing::SceneMarkerParams params;
  params.deck_frame = "my_deck";
  params.pad.plate_size_m = 0.8;
  const auto array = deck_landing::sceneMarkers(params);
  const auto cubes = ofType(array, Marker::CUBE, "my_deck");
  ASSERT_EQ(cubes.size(), 4u);
  const Marker& plate = cubes[0];
  EXPECT_DOUBLE_EQ(plate.scale.x, 0.8);
  EXPECT_DOUBLE_EQ(plate.scale.y, 0.8);
  EXPECT_NEAR(plate.pose.position.z + plate.scale.z / 2, 0.0, 1e-12);  // top surface at the H
  // The bars run along the pad's x, which is the deck frame's y.
  const deck_landing::pad::LandingPad& pad = params.pad;
  for (int bar = 1; bar <= 2; ++bar) {
    EXPECT_DOUBLE_EQ(cubes[bar].scale.y, pad.h_length_m);
    EXPECT_DOUBLE_EQ(cubes[bar].scale.x, pad.h_bar_width_m);
    EXPECT_NEAR(std::fabs(cubes[bar].pose.position.x), (pad.h_width_m - pad.h_bar_width_m) / 2,
                1e-12);
    EXPECT_NEAR(cubes[bar].pose.position.y, 0.0, 1e-12);
  }
  EXPECT_DOUBLE_EQ(cubes[3].scale.y, pad.h_crossbar_height_m);
  const auto leds = ofType(array, Marker::SPHERE_LIST, "my_deck");
  ASSERT_EQ(leds.size(), 1u);
  ASSERT_EQ(leds[0].points.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(leds[0].points[i].x, pad.ledCentres()[i].y(), 1e-12);
    EXPECT_NEAR(leds[0].points[i].y, pad.ledCentres()[i].x(), 1e-12);
  }
}

TEST(SceneMarkers, TheHullSitsAboveTheLensAndTheLabelsAreSetOff) {
  deck_landing::SceneMarkerParams params;
  params.drone_frame = "truth";
  params.drone_size_m = Eigen::Vector3d(0.4, 0.5, 0.1);
  params.lens_above_bottom_m = 0.02;
  const auto array = deck_landing::sceneMarkers(params);
  const auto hull = ofType(array, Marker::CUBE, "truth");
  ASSERT_EQ(hull.size(), 1u);
  EXPECT_NEAR(hull[0].pose.position.z, -0.03, 1e-12);  // z down: 3 cm above the lens
  EXPECT_DOUBLE_EQ(hull[0].scale.y, 0.5);
  for (const std::string frame : {"truth", "deck"}) {
    const auto labels = ofType(array, Marker::TEXT_VIEW_FACING, frame);
    ASSERT_EQ(labels.size(), 1u) << frame;
    EXPECT_EQ(labels[0].text, frame);
    const auto& p = labels[0].pose.position;
    EXPECT_GT(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z), 0.1) << frame << ": on its origin";
  }
}
