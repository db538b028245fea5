// The whole simulated trial: the Bullet world, the deck's motion, the sensors and both cameras,
// stepped by the caller (time is passed in) and emitting every sensor reading as it falls due.
// This is what the deck_landing/Simulator nodelet wraps; it is usable without ROS (tests, benches).
//
// Schedule: physics at Scenario::physics_rate_hz; a camera frame from each camera every
// physics_rate / camera_rate steps (frames may be dropped or delayed by the scenario's faults), an
// IMU reading and a ground-truth sample every physics_rate / imu.rate_hz steps, a sonar reading
// every physics_rate / sonar.rate_hz steps. Samples are emitted at the end of the step they fall
// on, so the first camera frame has the stamp 1 / camera_rate_hz.
//
// Determinism: every random draw comes from generators seeded from Scenario::seed (one stream per
// subsystem, so that switching a noise on does not change another's draws): the same scenario and
// seed give bit-identical outputs. A camera frame's draws (its noise pattern) come from a generator
// seeded from the seed, the camera and the frame's sequence number, so that a frame is the same
// whether or not its camera rendered the frames before it, and an inactive camera draws nothing.
// The frame-drop draw is one per tick for both cameras (rng_faults_), made whether or not they
// are active.
//
// Lazy cameras: setCameraEnabled(camera, false) stops rendering that camera (the nodelet does it
// while nobody subscribes to its image). Its ticks still come out, in SensorOutputs::idle_frames
// (stamp and sequence, no image), so that camera_info keeps its rate; the IMU, the sonar, the
// truth and the other camera's frames are bit-identical either way.
//
// Rendering ahead: with a latency of at least one control period, a frame is rendered on a thread
// of its own (RenderQueue) between its capture and its release, so that the caller's next steps and
// whatever consumes the frames released before it run meanwhile. The pixels are the same either
// way; setRenderAhead(false) renders on the caller's thread at the capture.
//
// ROS-free.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "deck_sim/deck_motion.h"
#include "deck_sim/fault_injection.h"
#include "deck_sim/render_queue.h"
#include "deck_sim/renderer.h"
#include "deck_sim/scenario.h"
#include "deck_sim/sensor_outputs.h"
#include "deck_sim/sensors.h"
#include "deck_sim/wind.h"
#include "deck_sim/world.h"

namespace deck_sim {

struct SimulationCounters {
  std::uint64_t physics_steps = 0;
  std::uint64_t frames_rendered = 0;
  std::uint64_t frames_idle = 0;  ///< ticks of an inactive camera (not rendered)
  std::uint64_t frames_dropped = 0;
  std::uint64_t frames_occluded = 0;    ///< rendered without the pad (faults.occlusions)
  std::uint64_t commands_rejected = 0;  ///< NaN or inf in a channel
  std::uint64_t commands_clamped = 0;   ///< beyond a saturation
  std::uint64_t commands_lost = 0;      ///< sent during a link cut (faults.link_cuts)
  /// Times the firmware's watchdog (drone.command_link.loss_hover_s) set the hover command.
  std::uint64_t link_loss_hovers = 0;
  std::uint64_t gusts = 0;
};

class Simulation {
 public:
  /// Validates the scenario (throws ScenarioError naming the key) and draws the initial pose.
  explicit Simulation(const Scenario& scenario);
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Advances `steps` physics steps, appending what fell due to `out` (not cleared).
  void advanceSteps(std::int64_t steps, SensorOutputs* out);
  /// Advances by `duration_s`, rounded to whole physics steps.
  void advance(double duration_s, SensorOutputs* out);

  double timeS() const { return static_cast<double>(step_) * physics_step_s_; }
  std::int64_t stepIndex() const { return step_; }
  double physicsStepS() const { return physics_step_s_; }
  /// The camera period, which is also the control period [s].
  double cameraPeriodS() const { return camera_divider_ * physics_step_s_; }
  int stepsPerCameraFrame() const { return camera_divider_; }

  /// The four channels (clamped to the saturations; NaN/inf rejected; lost during a link cut).
  /// Counted in counters().
  /// With a drone.command_link, the command reaches the drone after its delay and at the
  /// firmware's next command tick; the result is what the drone will make of it.
  CommandResult command(const AttitudeSetpoint& setpoint);
  /// Takeoff and land reach the drone over the link too: false (and counted) during a link cut.
  bool takeoff() { return !commandLost() && world_->takeoff(); }
  bool land() { return !commandLost() && world_->land(); }
  void toggleEmergency() { world_->toggleEmergency(); }
  FlightMode flightMode() const { return world_->mode(); }

  DroneState droneTruth() const { return world_->droneState(); }
  DeckState deckTruth() const { return world_->deckState(); }
  const World& world() const { return *world_; }
  const Scenario& scenario() const { return scenario_; }
  /// The initial conditions actually drawn.
  const DroneStart& start() const { return start_; }
  const SimulationCounters& counters() const { return counters_; }
  const FaultCounters& faultCounters() const { return fault_injector_.counters(); }
  /// How far the published clock is ahead of simulated time at `time_s` (faults.clock_jumps) [s].
  double clockOffsetS(double time_s) const {
    return clockOffsetAt(scenario_.faults.clock_jumps, time_s);
  }
  /// The current wind, steady plus turbulence plus gust, in N [m/s].
  const Eigen::Vector3d& windMps() const { return wind_mps_; }

  /// A disabled camera renders nothing and draws nothing: its ticks come out as idle_frames (its
  /// sequence numbers and the shared frame-drop draw go on), so no other stream changes, and its
  /// next frame once enabled again is the one it would have rendered anyway. For lazy publishing;
  /// takes effect from the next tick.
  void setCameraEnabled(Camera camera, bool enabled);
  bool cameraEnabled(Camera camera) const {
    return camera == Camera::kFront ? front_enabled_ : bottom_enabled_;
  }

  /// The camera views for the drone's current pose (for tests and tools).
  /// Renders a delayed frame on a thread of its own between its capture and its release (the
  /// default); false renders every frame at its capture, on the caller's thread.
  void setRenderAhead(bool enabled) { render_ahead_ = enabled; }
  bool renderAhead() const { return render_ahead_; }

  CameraView frontView() const;
  CameraView bottomView() const;

 private:
  void updateWind();
  /// Hands the commands that have arrived (drone.command_link) to the drone.
  void deliverCommands();
  /// The drone's command, remembering when one last reached it (the firmware's watchdog).
  CommandResult setDroneCommand(const AttitudeSetpoint& setpoint);
  /// The firmware's communication watchdog: hover once no command has come for loss_hover_s.
  void watchCommandLink();
  /// True (and counted) when a command sent now is lost in a link cut.
  bool commandLost();
  /// The physics steps of advanceSteps(), writing straight into `out`.
  void stepInto(std::int64_t steps, SensorOutputs* out);
  void captureFrame(Camera camera, bool dropped, SensorOutputs* out);
  /// What the real camera sees now (its errors, the capture jitter, the exposure's motion), and
  /// the deck's pose at the moment it shows.
  void trueView(Camera camera, const ImageEffects& effects, CameraView* view,
                Eigen::Isometry3d* deck_pose) const;
  /// A rendered frame into out->frames, an idle one (no image) into out->idle_frames.
  static void emit(CameraFrame frame, SensorOutputs* out);

  Scenario scenario_;
  double physics_step_s_;
  int camera_divider_, imu_divider_, sonar_divider_;
  std::int64_t latency_steps_;
  std::int64_t step_ = 0;

  std::mt19937_64 rng_initial_, rng_imu_, rng_sonar_, rng_faults_, rng_wind_, rng_link_, rng_flow_,
      rng_turbulence_, rng_imu_bias_;
  std::unique_ptr<DrydenTurbulence> turbulence_;  // null in still air
  DroneStart start_;
  std::shared_ptr<const DeckMotionModel> deck_;
  std::unique_ptr<World> world_;
  std::unique_ptr<ImuModel> imu_;
  std::unique_ptr<SonarModel> sonar_;
  std::unique_ptr<OpticalFlowErrorModel> flow_;
  struct InFlightCommand {
    std::int64_t arrival_step;
    AttitudeSetpoint setpoint;
  };
  bool immediate_commands_ = true;  // no command link: command() sets the drone's at once
  std::deque<InFlightCommand> commands_in_flight_;
  std::int64_t last_arrival_step_ = 0;
  bool command_arrived_ = false;  // arrived_command_ waits for the firmware's tick
  AttitudeSetpoint arrived_command_;
  std::int64_t last_command_tick_ = -1;
  std::int64_t last_command_reached_step_ = 0;  // the watchdog's: when a command last arrived
  bool link_loss_hovering_ = false;             // the watchdog has set the hover command
  FaultInjector fault_injector_;
  SensorOutputs unfaulted_;  // one advance's readings before the fault injector (reused)
  std::shared_ptr<SceneTextures> textures_;
  std::unique_ptr<CameraRenderer> front_renderer_, bottom_renderer_;

  // A frame's buffer is reused once nobody holds it: the latency's frames and a consumer's.
  static constexpr int kPoolSize = 6;
  std::vector<cv::Mat> front_pool_, bottom_pool_;
  int front_slot_ = 0, bottom_slot_ = 0;
  bool front_enabled_ = true, bottom_enabled_ = true;
  std::uint64_t front_sequence_ = 0, bottom_sequence_ = 0;
  struct Pending {
    std::int64_t release_step;
    CameraFrame frame;
    std::uint64_t render_ticket;  ///< its job in render_queue_ (0: rendered already, or idle)
  };
  std::deque<Pending> pending_;
  bool render_ahead_ = true;
  std::int64_t last_release_step_ = 0;  // faults.latency_jitter_s keeps the frames in order
  std::uint64_t last_render_ticket_ = 0;  ///< the newest job submitted
  // Last: destroyed first, so that a job still queued finds its renderer and scenario alive.
  std::unique_ptr<RenderQueue> render_queue_;

  Eigen::Vector3d wind_mps_ = Eigen::Vector3d::Zero();
  double gust_start_s_ = -1.0;
  Eigen::Vector3d gust_direction_ = Eigen::Vector3d::UnitX();
  SimulationCounters counters_;
};

}  // namespace deck_sim
