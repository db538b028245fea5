// The deck's velocity over the ground, and the lean that flies the drone along with it.
//
// A deck under way runs from a law that only closes on its position: the approach's distance PID
// and the landing's position PIDs find the lean to keep pace only through their error, so the
// drone follows at a steady lag (at 0.4 m/s the approach never reached l < 0). The deck's velocity
// is the drone's own over the ground plus the platform's relative to it:
//
//   v_deck = R(psi) v_flow + d/dt (x_l, y_l)
//
// with v_flow the firmware's optical-flow velocity (level body frame, R(psi) turns it into L) and
// the relative velocity the estimator's (vx_l, vy_l: the approach filter's from the LEDs, KF2's
// from the H). The flow is the velocity over the surface below, so the sum is the deck's only
// while the drone flies over the ground or the sea, not over the deck itself (there it is zero
// whatever the deck does): the estimate learns in the approach stage (the LEDs in view, the H not
// yet) while the platform is more than learn_beyond_m ahead, and is kept as it is after that (a
// ship keeps its speed for the seconds a landing takes). It is a running mean of those samples
// over its first time_constant_s of learning, a first-order low-pass after.
//
// Feedforward: with linear drag (dv/dt = g tan(theta) - c (v - w), c the drag per unit mass), a
// drone keeps pace with a deck at v_deck with the lean atan(c |v_deck| / g) toward it, on top of
// the lean that holds it still against the wind (the velocity hold's). The laws' PIDs then close
// on the position alone, and take up what the drag's model gets wrong.
//
// ROS-free: std and Eigen only.
#pragma once

#include <Eigen/Core>

#include <string>

#include "deck_landing/control/attitude_setpoint.h"
#include "deck_landing/control/pid.h"
#include "deck_landing/params/field_list.h"

namespace deck_landing {
namespace mission {

struct DeckVelocityParams {
  /// Drag per unit mass c of the feedforward [1/s], >= 0 (0: no feedforward). 0.58: tum_ardrone's
  /// identified AR.Drone (c1; config/envelopes/ardrone_real.yaml).
  double feedforward_drag_per_s = 0.58;
  /// The low-pass after the running mean of the first samples [s], > 0.
  double time_constant_s = 2.0;
  /// Learns only while the platform is farther ahead than this [m], >= 0: nearer, the drone may
  /// be over the deck, whose flow is relative to it.
  double learn_beyond_m = 1.0;
  /// Samples from an LED track younger than this are not learnt from [s], >= 0: a new track's
  /// relative velocity starts at zero and takes this long to find the platform's.
  double settle_s = 0.5;
  /// The estimate counts (feedforward) once it has learnt this long [s], >= 0.
  double min_learning_s = 1.0;
  /// A sample faster than this is not a deck's (a glitch of the flow or of the estimate) [m/s], >
  /// 0.
  double max_speed_mps = 5.0;

  /// True when every field is within its bounds (fieldList()); otherwise false and `why` names
  /// the field.
  bool isValid(std::string* why = nullptr) const;
};

/// The fields with their bounds by their ROS parameter names: `prefix`_feedforward_drag_per_s, ...
/// (config/mission.yaml).
params::FieldList fieldList(DeckVelocityParams& params, const std::string& prefix);

/// One sample of what the estimate learns from: all in L (north, east).
struct DeckVelocitySample {
  double dt_s = 0.0;  ///< since the last sample the estimate learnt from [s] (<= 0: the first)
  Eigen::Vector2d drone_velocity_local_mps = Eigen::Vector2d::Zero();     ///< flow, in L [m/s]
  Eigen::Vector2d relative_velocity_local_mps = Eigen::Vector2d::Zero();  ///< (vx_l, vy_l) [m/s]
  double platform_distance_m = 0.0;  ///< l: the platform's distance ahead [m]
  double track_age_s = 0.0;          ///< since the LEDs' track began [s]
};

class DeckVelocityEstimate {
 public:
  /// Throws std::invalid_argument naming the field when `params` is not valid.
  explicit DeckVelocityEstimate(const DeckVelocityParams& params = DeckVelocityParams());

  /// Learns from one sample; false (and nothing learnt) when it is not one to learn from: the
  /// platform within learn_beyond_m, a track younger than settle_s, non-finite or faster than
  /// max_speed_mps.
  bool learn(const DeckVelocitySample& sample);
  /// The deck's velocity over the ground in L [m/s] (zero before any sample).
  const Eigen::Vector2d& velocityInLocal() const { return velocity_local_mps_; }
  /// Learnt for at least min_learning_s.
  bool valid() const;
  /// The lean in L (north, east) [rad] that keeps pace with the deck in still air: zero when not
  /// valid or with feedforward_drag_per_s 0.
  Eigen::Vector2d feedforwardLeanInLocal(double gravity_mps2 = 9.81) const;
  /// Forgets what was learnt (a new flight).
  void reset();

 private:
  DeckVelocityParams params_;
  Eigen::Vector2d velocity_local_mps_ = Eigen::Vector2d::Zero();
  double learnt_s_ = 0.0;
  bool any_ = false;
};

}  // namespace mission
}  // namespace deck_landing
