// The simulator's physics: a btDiscreteDynamicsWorld with the floor, the
// kinematic deck driven by a DeckMotionModel, and the drone, a rigid body whose AR.Drone-like inner
// loops (paper Sec. 2.1.1, Eqs. 1-4) turn attitude, yaw-rate and vertical-speed set-points into
// thrust and body rates. Touchdown, bouncing and resting on the moving deck come from Bullet's
// contacts; the sonar is a Bullet ray test.
//
// Frames: N (east-north-up, origin at the H centre at rest) is Bullet's world frame; B is the body
// frame (x forward, y right, z down, origin at the bottom camera's lens).
//
// ROS-free: Bullet, Eigen and std only. Time is passed in: step(dt) advances by dt seconds.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "deck_landing/geometry/frames.h"
#include "deck_sim/deck_motion.h"
#include "deck_landing/params/field_list.h"

class btBroadphaseInterface;
class btCollisionDispatcher;
class btCollisionShape;
class btDefaultCollisionConfiguration;
class btDefaultMotionState;
class btDiscreteDynamicsWorld;
class btRigidBody;
class btSequentialImpulseConstraintSolver;

namespace deck_sim {

/// The drone's physical parameters and inner loops, AR.Drone 2.0-like defaults (indoor hull).
struct DroneParams {
  double mass_kg = 0.42;                          ///< with the indoor hull [kg]
  Eigen::Vector3d body_size_m{0.45, 0.52, 0.12};  ///< collision box along x_B, y_B, z_B [m]
  double lens_above_bottom_m = 0.01;       ///< B's origin (bottom lens) above the box's bottom [m]
  double attitude_time_constant_s = 0.15;  ///< first-order roll/pitch response to u1, u2 [s]
  double yaw_rate_time_constant_s = 0.10;  ///< first-order yaw-rate response to u3 [s]
  double vertical_speed_time_constant_s = 0.25;  ///< vertical-speed loop on u4 [s]
  double max_tilt_rad = 0.21;            ///< saturation of u1 and u2 [rad] (ardrone: 12 deg)
  double max_yaw_rate_radps = 1.75;      ///< saturation of u3 [rad/s] (ardrone: 100 deg/s)
  double max_vertical_speed_mps = 1.0;   ///< saturation of u4 [m/s]
  double max_vertical_accel_mps2 = 4.0;  ///< the vertical loop's acceleration limit [m/s^2]
  double max_thrust_to_weight = 2.0;     ///< rotor thrust limit over the weight [-]
  double horizontal_drag_n_s_per_m =
      0.36;  ///< linear drag, horizontal [N s/m] (about 2.4 m/s at 12 deg)
  double vertical_drag_n_s_per_m = 0.5;  ///< linear drag, vertical [N s/m]
  double takeoff_height_m = 0.8;         ///< takeoff climbs until this height above the surface [m]
  double takeoff_speed_mps = 0.6;        ///< climb rate during takeoff [m/s]
  double land_speed_mps = 0.4;           ///< descent rate of the land command [m/s]
  double command_timeout_s = 0.5;        ///< watchdog: no command for this long -> hover [s]
  double friction = 0.9;                 ///< Bullet friction of the drone's hull [-]
  double restitution = 0.1;              ///< Bullet restitution of the drone's hull [-]
  /// The firmware's hover mode (ardrone_autonomy: an all-zero cmd_vel, the watchdog, takeoff and
  /// landing): the roll and pitch set-points come from a loop that drives the optical-flow
  /// velocity estimate (the truth over the surface below plus World::setFlowVelocityError) to
  /// zero, with integral action so that it also holds against a steady wind. false: hover is zero
  /// attitude (the drone drifts with the wind).
  bool hover_mode = false;
  double hover_velocity_time_constant_s = 0.3;  ///< the hover loop's velocity response [s]
  /// Its integral time [s]. In a steady wind w the drone settles downwind of where the hover
  /// began by drag * w * hover_velocity_time_constant_s * hover_integral_time_s / mass.
  double hover_integral_time_s = 1.0;

  bool isValid(std::string* why = nullptr) const;
};
/// The fields with their units and bounds (isValid() checks them, and how they relate), each
/// named `prefix` + its key ("drone." in a scenario).
deck_landing::params::FieldList fieldList(DroneParams& params, const std::string& prefix = "");

/// The four control channels (Eqs. 1-4); signs as in deck_landing/AttitudeCommand.msg.
struct AttitudeSetpoint {
  double roll_rad = 0.0;            ///< u1: positive rolls right, moves toward +y_B
  double pitch_rad = 0.0;           ///< u2: positive is nose up, moves toward -x_B
  double yaw_rate_radps = 0.0;      ///< u3: positive turns right (about z_B, down)
  double vertical_speed_mps = 0.0;  ///< u4: positive climbs
};

/// What happened to a command.
enum class CommandResult {
  kAccepted,   ///< within the limits, in effect
  kClamped,    ///< a channel was beyond its saturation and was clamped; in effect
  kRejected,   ///< a channel was NaN or inf: ignored, and the drone hovers (zero set-points)
  kNotFlying,  ///< valid, stored, but only acts while flying (like ardrone's cmd_vel)
  kLost,       ///< sent while the link was cut (faults.link_cuts): never reached the drone
};

/// ardrone_autonomy-like flight modes.
enum class FlightMode : std::uint8_t {
  kLanded,     ///< rotors off, resting (on the floor or the deck)
  kTakingOff,  ///< climbing at takeoff_speed_mps to takeoff_height_m
  kFlying,     ///< tracking the set-points (hover when the watchdog fires)
  kLanding,    ///< descending at land_speed_mps; rotors stop on contact
  kEmergency,  ///< rotors cut by reset; falls and rests until the next reset
};
const char* flightModeName(FlightMode mode);

/// Truth state of the drone.
struct DroneState {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();       ///< B in N [m]
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();       ///< of B's origin, in N
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();  ///< in N, over the last step
  Eigen::Vector3d angular_velocity_body_radps = Eigen::Vector3d::Zero();  ///< in B
  deck_landing::geometry::EulerAngles attitude;  ///< Eq. 6 angles of B relative to L
};

/// Where and how the drone starts.
struct DroneStart {
  Eigen::Vector3d position_m =
      Eigen::Vector3d(0.0, 0.0, 0.0);  ///< B's origin in N; z ignored when landed
  double yaw_rad = 0.0;                ///< Eq. 6 heading: from north, clockwise [rad]
  bool flying = false;  ///< true: hovering at position_m; false: resting on the floor below it
};

struct WorldParams {
  double floor_height_m = -0.15;  ///< the floor's z in N [m] (the emulator's base below the plate)
  double gravity_mps2 = 9.81;     ///< [m/s^2]
  Eigen::Vector2d deck_size_m{0.60,
                              0.60};  ///< collision box of the deck, along the pad's x and y [m]
  double deck_thickness_m = 0.02;     ///< [m]
  double deck_friction = 0.9;         ///< [-]

  bool isValid(std::string* why = nullptr) const;
};

/// The surface a ray or a contact touched.
enum class Surface : std::uint8_t { kNone, kFloor, kDeck };

class World {
 public:
  /// Throws std::invalid_argument naming a bad parameter.
  World(const WorldParams& world, const DroneParams& drone,
        std::shared_ptr<const DeckMotionModel> deck, const DroneStart& start);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// One physics step of `dt_s` seconds (the deck moves to its pose at time() + dt_s).
  void step(double dt_s);
  double timeS() const { return time_s_; }

  /// Sets the four channels (valid from now; the watchdog counts from now).
  CommandResult setCommand(const AttitudeSetpoint& setpoint);
  /// What setCommand(setpoint) would answer now, without setting anything.
  CommandResult checkCommand(const AttitudeSetpoint& setpoint) const;
  /// The set-point in effect after clamping (what the inner loops track while flying).
  const AttitudeSetpoint& commandInEffect() const { return command_; }
  /// Takeoff from kLanded; false (and nothing happens) in another mode.
  bool takeoff();
  /// Land from kTakingOff or kFlying; false otherwise.
  bool land();
  /// ardrone's reset: cuts the rotors (kEmergency) or, in kEmergency, clears it (kLanded).
  void toggleEmergency();
  FlightMode mode() const { return mode_; }
  bool rotorsOn() const;
  /// True when the last step ended with the watchdog holding the drone in hover.
  bool watchdogActive() const { return watchdog_active_; }

  /// Steady wind plus gusts, in N [m/s]; acts through the drag.
  void setWind(const Eigen::Vector3d& wind_mps) { wind_mps_ = wind_mps; }
  /// The optical-flow velocity estimate's error (bias and noise) in the level body frame (x
  /// forward, y right) [m/s]; what the hover mode holds at zero is the true velocity plus this.
  void setFlowVelocityError(const Eigen::Vector2d& error_mps) { flow_error_mps_ = error_mps; }
  /// The optical-flow velocity estimate over the surface below, level body frame (x along the
  /// heading, y to the right), error included [m/s]: what the hover mode holds at zero.
  Eigen::Vector2d flowVelocityEstimate() const;
  /// True when the last step's roll and pitch came from the hover mode's loop.
  bool hoverEngaged() const { return hover_engaged_; }

  DroneState droneState() const;
  DeckState deckState() const { return deck_->stateAt(time_s_); }
  const DeckMotionModel& deckModel() const { return *deck_; }
  /// The surface the drone touched in the last step (kNone when airborne).
  Surface contact() const { return contact_; }

  /// First hit of the ray from `origin_m` along `direction` (N, any length) within `max_range_m`,
  /// ignoring the drone. False when nothing was hit; otherwise the distance [m] and the surface.
  bool rayTest(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& direction,
               double max_range_m, double* distance_m, Surface* surface = nullptr) const;

  const DroneParams& droneParams() const { return drone_params_; }
  const WorldParams& worldParams() const { return world_params_; }

 private:
  /// The constructor's steps, in this order (the drone's rest height is found by a ray against the
  /// floor and the deck): a static floor plane, the kinematic deck box, the drone's dynamic box.
  void addFloor();
  void addDeck();
  void addDrone(const DroneStart& start);
  void applyInnerLoops(double dt_s);
  /// The hover mode's roll and pitch set-points [rad] from the flow velocity estimate.
  void hoverSetpoint(double dt_s, AttitudeSetpoint* sp);
  /// The horizontal velocity of the surface below the drone (the deck's, or zero), in N [m/s].
  Eigen::Vector2d surfaceVelocityBelow() const;
  void updateContact();
  void holdAtRest();
  double heightAboveSurface() const;

  WorldParams world_params_;
  DroneParams drone_params_;
  std::shared_ptr<const DeckMotionModel> deck_;

  std::unique_ptr<btDefaultCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics_;
  std::unique_ptr<btCollisionShape> floor_shape_, deck_shape_, drone_box_, drone_shape_;
  std::unique_ptr<btDefaultMotionState> floor_motion_, deck_motion_, drone_motion_;
  std::unique_ptr<btRigidBody> floor_body_, deck_body_, drone_body_;

  double time_s_ = 0.0;
  FlightMode mode_ = FlightMode::kLanded;
  AttitudeSetpoint command_;
  double command_time_s_ = -1e9;
  bool watchdog_active_ = true;
  // The inner loops' states: attitude set-points after the first-order response, and the yaw.
  double roll_state_rad_ = 0.0, pitch_state_rad_ = 0.0, yaw_rate_state_radps_ = 0.0;
  double yaw_target_rad_ = 0.0;
  Eigen::Vector3d wind_mps_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d flow_error_mps_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d hover_integral_m_ = Eigen::Vector2d::Zero();  // integrated flow, level body axes
  bool hover_engaged_ = false;
  Eigen::Vector3d last_velocity_mps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_mps2_ = Eigen::Vector3d::Zero();
  Surface contact_ = Surface::kNone;
};

/// R_NB = C_L^N C_B^L(phi, theta, psi): B in N from the Eq. 6 angles.
Eigen::Matrix3d bodyToInertial(const deck_landing::geometry::EulerAngles& angles);
/// The Eq. 6 angles of the rotation B -> N.
deck_landing::geometry::EulerAngles eulerFromBodyToInertial(
    const Eigen::Matrix3d& body_to_inertial);

}  // namespace deck_sim
