// A scenario: everything one simulated trial needs (initial pose or the ranges to draw it from,
// deck model and its parameters, the drone, noise levels, faults, seed), read from one YAML file.
// config/scenarios/reference.yaml lists every key with its default and unit; a scenario file sets
// only the keys it changes. An unknown key, a wrong type or an out-of-range value throws
// ScenarioError whose message names the key (e.g. "deck.emulator.servos[1].period_s"). The keys,
// their bounds and units are one field list (deck_sim/scenario_fields.h), which the reading, the
// writing and validate() walk.
//
// ROS-free: yaml-cpp, Eigen and std only.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deck_landing/geometry/bottom_camera.h"
#include "deck_landing/geometry/front_camera.h"
#include "deck_landing/pad/landing_pad.h"
#include "deck_sim/deck_motion.h"
#include "deck_sim/faults.h"
#include "deck_sim/renderer.h"
#include "deck_sim/sea_state.h"
#include "deck_sim/sensors.h"
#include "deck_sim/world.h"

namespace deck_sim {

class ScenarioError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Where the drone starts: `position_m` plus a uniform draw in +-`position_spread_m`, and likewise
/// the yaw.
struct InitialConditions {
  Eigen::Vector3d position_m =
      Eigen::Vector3d(0.9, -2.0, 0.0);  ///< B's origin in N [m]; z only when flying
  Eigen::Vector3d position_spread_m = Eigen::Vector3d::Zero();  ///< half-widths of the draw [m]
  double yaw_rad = 0.0;         ///< Eq. 6 heading, clockwise from north [rad]
  double yaw_spread_rad = 0.0;  ///< half-width of the draw [rad]
  bool flying = false;  ///< true: hovering at position_m; false: on the floor or deck below it
};

enum class DeckModelType : std::uint8_t { kStationary, kEmulator, kShip };

struct DeckConfig {
  DeckModelType model = DeckModelType::kStationary;
  Eigen::Vector3d position_m =
      Eigen::Vector3d::Zero();    ///< H centre at rest (servos at h = 0) in N [m]
  double pad_angle_rad = 0.0;     ///< delta of Eq. 24: the H's bars from north, clockwise [rad]
  double floor_height_m = -0.15;  ///< the floor (or the sea) in N [m]
  EmulatorParams emulator;
  ShipParams ship;
  /// A sea state whose motion is added to the ship's own sinusoids (deck.ship.sea).
  SeaStateParams sea;
};

enum class TurbulenceModel : std::uint8_t { kNone, kDryden };

struct WindConfig {
  Eigen::Vector3d steady_mps = Eigen::Vector3d::Zero();  ///< in N [m/s]
  /// Continuous turbulence on top of the steady wind (deck_sim/wind.h); kNone for still air.
  TurbulenceModel turbulence = TurbulenceModel::kNone;
  /// W20, which sets the turbulence's intensity (sigma_w = 0.1 W20); 0: |steady_mps| [m/s].
  double turbulence_wind_speed_20ft_mps = 0.0;
  /// W20 in effect: the key, or the steady wind's speed when it is 0 [m/s].
  double turbulenceW20() const {
    return turbulence_wind_speed_20ft_mps > 0.0 ? turbulence_wind_speed_20ft_mps
                                                : steady_mps.norm();
  }
  // Discrete gusts (faults.gusts): MIL-F-8785C's 1-cosine shape, v = V_m (1 - cos(2 pi t / d)) / 2
  // = V_m sin^2(pi t / d) over a duration d, Poisson in time, horizontal in a random direction.
  double gust_rate_per_s = 0.0;                          ///< mean gusts per second (Poisson) [1/s]
  double gust_speed_mps = 1.0;   ///< peak speed of a gust, horizontal, random direction [m/s]
  double gust_duration_s = 2.0;  ///< a gust rises and falls as sin^2 over this time [s]
};

/// The commands' way to the drone (Wi-Fi) and the firmware's command tick. All zero: a command
/// takes effect at the next physics step, as it always did.
struct CommandLinkConfig {
  double latency_s = 0.0;  ///< mean delay from Simulation::command() to the drone [s]
  /// Standard deviation of the delay (normal, cut at zero; a command never overtakes an earlier
  /// one) [s].
  double latency_jitter_s = 0.0;
  /// The firmware picks up the newest command that has arrived this many times a second (the
  /// others are superseded); 0: each command at once [Hz].
  double rate_hz = 0.0;
  /// The firmware's communication watchdog: no command received for this long (a link cut, a dead
  /// ground node), and the drone gets the all-zero command, which it holds as hover; 0: it keeps
  /// the last command it got [s].
  double loss_hover_s = 0.0;
};

enum class Camera : std::uint8_t { kFront, kBottom };

/// A camera's view of the pad blocked for a while (a hand, a cloud of spray, the LEDs off): the
/// frames are still captured and published at the camera's rate, but show no pad (no plate, no H,
/// no LEDs), as if the pad were covered; the floor, the deck surface and distractors stay.
struct OcclusionWindow {
  Camera camera = Camera::kFront;
  double start_s = 0.0;     ///< simulated time the occlusion begins [s]
  double duration_s = 0.0;  ///< how long it lasts [s]
  /// True for a frame captured at `time_s` in [start_s, start_s + duration_s).
  bool covers(Camera which, double time_s) const {
    return which == camera && time_s >= start_s && time_s < start_s + duration_s;
  }
};

struct FaultConfig {
  double frame_drop_probability = 0.0;      ///< each camera frame is lost with this probability [-]
  double latency_s = 0.0;                   ///< frames are delivered this long after capture [s]
  /// Each frame waits a further exponential delay of this mean (Wi-Fi's tail); frames keep their
  /// order [s].
  double latency_jitter_s = 0.0;
  /// A frame shows the scene this much (std, normal) off its stamp: the capture clock's jitter [s].
  double frame_time_jitter_s = 0.0;
  std::vector<RedLight> distractor_lights;  ///< red lights that are not the pad's
  std::vector<OcclusionWindow> occlusions;  ///< windows in which a camera sees no pad
  std::vector<SensorFault> sensor_faults;   ///< off, stuck, garbage, delayed, intermittent
  std::vector<LinkCut> link_cuts;           ///< the drone-ground link down both ways
  std::vector<ClockJump> clock_jumps;       ///< the published clock stepping
  std::vector<NodeRestart> node_restarts;   ///< a ground nodelet killed and loaded again
};

struct Scenario {
  std::uint64_t seed = 1;          ///< seeds every random draw of the run
  double physics_rate_hz = 400.0;  ///< Bullet steps per second [Hz]
  double camera_rate_hz = 20.0;    ///< both cameras, and the control period [Hz]
  InitialConditions initial;
  DeckConfig deck;
  deck_landing::pad::LandingPad pad;
  DroneParams drone;
  OpticalFlowParams optical_flow;  ///< the hover mode's velocity estimate (drone.optical_flow)
  CommandLinkConfig command_link;  ///< drone.command_link
  ImuParams imu;
  SonarParams sonar;
  ImageEffects front_camera;
  ImageEffects bottom_camera;
  Eigen::Vector3d front_camera_lens_in_body_m = Eigen::Vector3d::Zero();  ///< [m]
  deck_landing::geometry::FrontCameraModel front_camera_model;
  deck_landing::geometry::BottomCameraModel bottom_camera_model;
  WindConfig wind;
  FaultConfig faults;
  SceneParams render;  ///< background and texture settings; pad and floor are filled from above

  /// Throws ScenarioError naming the first bad key.
  void validate() const;
  /// The scene the renderer needs (render with pad, floor and deck surface filled in).
  SceneParams sceneParams() const;
};

/// Parses a scenario from YAML text over the defaults. Throws ScenarioError naming the key. An
/// `include:` (a path or a list of paths, relative to `include_dir`, or to the working directory
/// when it is empty) is read as in loadScenario().
Scenario parseScenario(const std::string& yaml_text, const std::string& include_dir = "");
/// Reads and parses a file; the error names the file and the key.
///
/// `include: other.yaml` (or a list of files) reads those files first, in order, each path
/// relative to the including file's directory (or absolute), and lays this file's own keys over
/// them: maps merge key by key, anything else (a number, a list) replaces what the included file
/// set. Included files may include others; a cycle, a missing file, an unknown key or a wrong type
/// in an included file is an error naming that file.
Scenario loadScenario(const std::string& path);

/// The scenario as YAML with every key (the values in effect; parseScenario() reads it back).
std::string scenarioToYaml(const Scenario& scenario);

const char* deckModelName(DeckModelType model);

}  // namespace deck_sim
