// Deck motion models of the simulator (paper Secs. 3.1-3.2, Eq. 13, Figs. 6-9).
//
// A model is a pure function of time: poseAt(t) gives the pose of the deck frame in N. The deck
// frame has its origin at the H centre on the plate's top surface and its z axis along the plate's
// normal (up). Its x and y axes coincide with N's (x east, y north) when the deck is level and the
// pad angle delta is 0; a point (x_p, y_p) in pad coordinates (landing_pad.h: x_p along the H's
// bars) lies at (y_p, x_p, 0) in the deck frame, the same swap as C_L^N of Eq. 5, so with delta = 0
// the H's bars point north. delta (Eq. 24) turns the pad clockwise seen from above.
//
// ROS-free: Eigen and std only.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include "deck_landing/params/field_list.h"

namespace deck_sim {

/// Pose and velocity of the deck frame in N.
struct DeckState {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();            ///< deck frame in N [m]
  Eigen::Vector3d linear_velocity_mps = Eigen::Vector3d::Zero();     ///< of the H centre, in N
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();  ///< in N
};

/// One sinusoid: amplitude * sin(2 pi t / period + phase).
struct Sinusoid {
  double amplitude = 0.0;  ///< in the unit of the quantity it drives (m or rad)
  double period_s = 1.0;   ///< [s], > 0
  double phase_rad = 0.0;  ///< [rad]

  double valueAt(double t_s) const;
  /// True when finite and the period positive; otherwise `why` names the field (prefixed by
  /// `name`).
  bool isValid(const std::string& name, std::string* why) const;
};
/// Its fields, the amplitude named `amplitude_key` in `amplitude_unit` ("amplitude_m", "m").
deck_landing::params::FieldList fieldList(Sinusoid& params, const char* amplitude_key, const char* amplitude_unit);

/// Rotation of the deck frame about z_N that puts the pad's +x (the H's bars) at `pad_angle_rad`
/// clockwise from north.
Eigen::Matrix3d padYawRotation(double pad_angle_rad);

/// Position in the deck frame of a point given in pad coordinates (landing_pad.h) on the plate.
Eigen::Vector3d padPointInDeck(const Eigen::Vector2d& pad_point_m);

class DeckMotionModel {
 public:
  virtual ~DeckMotionModel() = default;
  /// The deck frame in N at time `t_s` [s].
  virtual Eigen::Isometry3d poseAt(double t_s) const = 0;
  /// Pose and velocities at `t_s`; the velocities by central differences of poseAt over 1 ms.
  DeckState stateAt(double t_s) const;
  /// Short name of the model ("stationary", "emulator", "ship").
  virtual std::string name() const = 0;
};

/// A deck that never moves: the H centre at `position_m` in N, level, pad angle `pad_angle_rad`.
class StationaryDeck : public DeckMotionModel {
 public:
  StationaryDeck(const Eigen::Vector3d& position_m, double pad_angle_rad);
  Eigen::Isometry3d poseAt(double t_s) const override;
  std::string name() const override { return "stationary"; }

 private:
  Eigen::Isometry3d pose_;
};

/// The paper's 3-servo deck emulator (Sec. 3.1, Figs. 6-8).
struct EmulatorParams {
  double plate_size_m = 0.60;     ///< side of the square plate [m]
  double triangle_side_m = 0.40;  ///< side of the servos' equilateral triangle [m]
  double arm_length_m = 0.07;     ///< l of Eq. 13 [m]
  double joint_offset_m = 0.01;   ///< d of Eq. 13 [m]
  /// Height set-point of each servo point [m]: h_i(t) = mean_height_m + sinusoid_i(t), turned into
  /// the servo angle alpha_i by inverting Eq. 13 and clamped to the servo's range [beta, pi/2].
  double mean_height_m = 0.03;
  std::array<Sinusoid, 3> servos{{{0.03, 4.0, 0.0}, {0.03, 5.0, 2.1}, {0.03, 6.0, 4.2}}};

  /// The heights the plate can reach: 0 (alpha = beta) to l - d (alpha = pi/2).
  double maxHeightM() const { return arm_length_m - joint_offset_m; }
  /// True when every field is finite and consistent; otherwise `why` names the field.
  bool isValid(std::string* why = nullptr) const;
};
/// The scalar fields with their units and bounds (isValid() checks them, how they relate, and
/// the servos), each named `prefix` + its key ("deck.emulator." in a scenario).
deck_landing::params::FieldList fieldList(EmulatorParams& params, const std::string& prefix = "");

class EmulatorDeck : public DeckMotionModel {
 public:
  /// `rest_position_m`: the H centre in N when all three servo points are at h = 0.
  EmulatorDeck(const EmulatorParams& params, const Eigen::Vector3d& rest_position_m,
               double pad_angle_rad);
  Eigen::Isometry3d poseAt(double t_s) const override;
  std::string name() const override { return "emulator"; }

  /// Servo angles alpha_i [rad] at `t_s`, each in [beta, pi/2].
  std::array<double, 3> servoAnglesAt(double t_s) const;
  /// Heights h_i = l sin(alpha_i) - d of the three servo points [m] (Eq. 13), in [0, l - d].
  std::array<double, 3> servoHeightsAt(double t_s) const;
  /// The three servo points in N at `t_s` [m]: the vertices of the triangle, raised by h_i.
  std::array<Eigen::Vector3d, 3> servoPointsAt(double t_s) const;
  /// Servo positions on the base, in the rest deck frame (z = 0) [m].
  const std::array<Eigen::Vector2d, 3>& servoBasePositions() const { return base_xy_; }

 private:
  EmulatorParams params_;
  Eigen::Vector3d rest_position_m_;
  Eigen::Matrix3d yaw_;
  std::array<Eigen::Vector2d, 3> base_xy_;
};

/// A full-scale ship deck: heave, roll and pitch as sums of sinusoids, and a forward speed.
struct ShipParams {
  std::vector<Sinusoid> heave;     ///< [m], along z_N
  std::vector<Sinusoid> roll;      ///< [rad], about the ship's forward axis (the pad's +x)
  std::vector<Sinusoid> pitch;     ///< [rad], about the ship's starboard axis (the pad's +y)
  double forward_speed_mps = 0.0;  ///< along the pad's +x, projected on the horizontal [m/s]
  double deck_length_m = 20.0;     ///< along the pad's +x [m]
  double deck_width_m = 10.0;      ///< along the pad's +y [m]

  bool isValid(std::string* why = nullptr) const;
};
/// The scalar fields with their units and bounds (isValid() checks them and the sinusoids), each
/// named `prefix` + its key ("deck.ship." in a scenario).
deck_landing::params::FieldList fieldList(ShipParams& params, const std::string& prefix = "");

class ShipDeck : public DeckMotionModel {
 public:
  /// `start_position_m`: the H centre in N at t = 0 without heave.
  ShipDeck(const ShipParams& params, const Eigen::Vector3d& start_position_m, double pad_angle_rad);
  Eigen::Isometry3d poseAt(double t_s) const override;
  std::string name() const override { return "ship"; }

 private:
  ShipParams params_;
  Eigen::Vector3d start_position_m_;
  Eigen::Matrix3d yaw_;
};

/// Tilt of the deck [rad]: angle between its normal and z_N.
double deckTiltRad(const Eigen::Isometry3d& deck_pose);

}  // namespace deck_sim
