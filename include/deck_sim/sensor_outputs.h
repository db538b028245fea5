// What the simulation emits as it advances: camera frames, IMU and sonar readings, and the truth.
//
// ROS-free: OpenCV, Eigen and std only.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "deck_sim/scenario.h"
#include "deck_sim/sensors.h"
#include "deck_sim/world.h"

namespace deck_sim {

struct CameraFrame {
  Camera camera = Camera::kFront;
  double stamp_s = 0.0;        ///< capture time (what the image shows)
  std::uint64_t sequence = 0;  ///< counts this camera's captured frames, dropped ones included
  /// bgr8 640x360. Shares the simulator's buffer: valid until the buffer is reused, which happens
  /// only once nobody else holds a reference (cv::Mat reference counting). Empty in an idle frame.
  cv::Mat image;
};

/// The firmware's optical-flow velocity over the surface below, as an AR.Drone's navdata reports it
/// (vx, vy): in the level body frame (x along the heading, y to the right), with the flow's error
/// (drone.optical_flow). It travels with the navdata, at the sonar's rate.
struct FlowSample {
  double stamp_s = 0.0;
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();  ///< [m/s]
};

struct TruthSample {
  double stamp_s = 0.0;
  DroneState drone;
  DeckState deck;
  FlightMode mode = FlightMode::kLanded;
  Surface contact = Surface::kNone;  ///< what the drone touches
};

/// Everything that fell due during one advance() call, in time order within each list.
struct SensorOutputs {
  std::vector<ImuSample> imu;
  std::vector<SonarSample> sonar;
  std::vector<FlowSample> flow;
  std::vector<CameraFrame> frames;  ///< rendered frames of the active cameras
  /// Ticks of inactive cameras: what a frame would have been (camera, stamp, sequence; delayed
  /// and dropped like a frame), without an image. Nothing was rendered or drawn for them.
  std::vector<CameraFrame> idle_frames;
  std::vector<TruthSample> truth;
  void clear();
};

}  // namespace deck_sim
