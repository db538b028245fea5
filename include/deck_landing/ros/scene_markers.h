// The scene rviz draws around the frames: the landing pad (plate, H, LEDs) in the deck's frame and
// the drone's hull in the drone's frame, each with a label set off from the frame's origin, so that
// the labels of frames sharing an origin (N and the deck at rest, B and the true body) do not
// cover one another. The markers are frame-locked: published once (latched), rviz moves them with
// tf, so they follow the truth frames the simulator broadcasts.
#pragma once

#include <string>

#include <visualization_msgs/MarkerArray.h>
#include <Eigen/Core>

#include "deck_landing/pad/landing_pad.h"
#include "deck_sim/world.h"

namespace deck_landing {

struct SceneMarkerParams {
  std::string deck_frame = "deck";      ///< origin at the H centre, z along the plate's normal
  std::string drone_frame = "B_truth";  ///< x forward, y right, z down, origin at the lens
  pad::LandingPad pad;                  ///< the pad drawn on the plate
  // The simulator's deck and drone, as its defaults make them.
  double plate_thickness_m = deck_sim::WorldParams().deck_thickness_m;  ///< below the surface [m]
  Eigen::Vector3d drone_size_m = deck_sim::DroneParams().body_size_m;   ///< hull along x, y, z [m]
  /// The drone frame's origin (the bottom lens) above the hull's bottom [m].
  double lens_above_bottom_m = deck_sim::DroneParams().lens_above_bottom_m;
};

/// The pad and the drone as frame-locked markers (namespace "scene"), with their frames' names as
/// labels beside them.
visualization_msgs::MarkerArray sceneMarkers(const SceneMarkerParams& params);

}  // namespace deck_landing
