// The search over an area: when turning in place at the search's ceiling has not found the LEDs,
// the drone flies an expanding spiral about where it stands, looking outward, then comes back.
//
// The front camera sees the ground at most about one altitude ahead (its view's upper edge is
// 45 degrees down), so from the 3 m ceiling a platform farther than about 3 m is out of sight
// whichever way the drone turns. The spiral (Archimedean: its radius grows by ring_spacing_m per
// turn) is flown with the nose pointing away from its centre, so that each turn sweeps the ring
// the last one could not see; ring_spacing_m below the distance the camera sees well leaves no
// gap. Its first turn is in place, about the centre (the ground around it, out to the first
// ring). At radius_m the drone flies home to the centre, still turning, and the area is exhausted
// there (the mission's "search_area_exhausted").
//
// Positions come from FlowOdometry: the firmware's optical-flow velocity integrated in L (north,
// east) at the estimate's heading. It drifts with the flow's bias (a few cm/s), which shifts the
// pattern but leaves its shape; the drone has no other position without the platform in view.
//
// The pattern asks for a velocity over the ground (flown by control::VelocityHold) and a yaw rate.
//
// ROS-free: std and Eigen only.
#pragma once

#include <Eigen/Core>

#include <limits>
#include <string>

#include "deck_landing/control/pid.h"
#include "deck_landing/params/field_list.h"

namespace deck_landing {
namespace mission {

struct AreaSearchParams {
  /// The area: a disc of this radius about where the pattern begins [m] (0: no pattern, the
  /// search turns in place as long as it lasts).
  double radius_m = 8.0;
  /// The spiral's radius grows by this per turn [m], > 0: below the ~3 m the front camera sees
  /// ahead from the search's ceiling.
  double ring_spacing_m = 2.0;
  double speed_mps = 0.8;  ///< along the spiral and home, over the ground [m/s], > 0
  /// Velocity toward the pattern's point per metre off it [1/s], >= 0.
  double position_gain_per_s = 0.5;
  double heading_gain_per_s = 1.0;  ///< yaw rate per radian off the outward heading [1/s], >= 0
  double home_tolerance_m = 0.3;    ///< home within this: the area is exhausted [m], > 0

  /// True when every field is within its bounds (fieldList()); otherwise false and `why` names
  /// the field.
  bool isValid(std::string* why = nullptr) const;
};

/// The fields with their bounds by their ROS parameter names: `prefix`_radius_m, ...
/// (config/mission.yaml).
params::FieldList fieldList(AreaSearchParams& params, const std::string& prefix);

/// The drone's position over the ground from the flow velocity, in L (north, east) [m], from
/// wherever it was at the first sample.
class FlowOdometry {
 public:
  /// A flow velocity (level body frame: forward, right) [m/s] at heading yaw_rad (clockwise from
  /// north) [rad], stamped stamp_s [s]. Gaps longer than max_gap_s [s] (a lost flow) and
  /// non-finite input are not integrated; a stamp not later than the last is ignored.
  void update(double stamp_s, const Eigen::Vector2d& velocity_level_mps, double yaw_rad,
              double max_gap_s);
  const Eigen::Vector2d& positionInLocal() const { return position_local_m_; }
  /// The last velocity in L [m/s].
  const Eigen::Vector2d& velocityInLocal() const { return velocity_local_mps_; }
  /// True once a sample has been integrated.
  bool valid() const { return std::isfinite(last_stamp_s_); }
  void reset();

 private:
  Eigen::Vector2d position_local_m_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_local_mps_ = Eigen::Vector2d::Zero();
  double last_stamp_s_ = std::numeric_limits<double>::quiet_NaN();
};

/// What the pattern asks for at a step.
struct AreaSearchCommand {
  Eigen::Vector2d velocity_local_mps = Eigen::Vector2d::Zero();  ///< over the ground, in L [m/s]
  double yaw_rate_radps = 0.0;                                   ///< positive right [rad/s]
  double radius_m = 0.0;   ///< the spiral's radius reached so far [m]
  bool returning = false;  ///< the spiral is done: flying home
  bool exhausted = false;  ///< home again: the area is covered
};

class AreaSearch {
 public:
  /// Throws std::invalid_argument naming the field when `params` is not valid, or when
  /// max_yaw_rate_radps is not finite or 0. Its sign is the spiral's sense (positive: clockwise,
  /// to the right, as the search's turn); its size bounds the turn rate [rad/s].
  AreaSearch(const AreaSearchParams& params, double max_yaw_rate_radps);

  /// Begins a pattern about `centre_local_m` [m], first looking along heading yaw_rad [rad].
  void begin(const Eigen::Vector2d& centre_local_m, double yaw_rad);
  bool active() const { return active_; }
  /// Ends the pattern (the LEDs found, the search left).
  void stop() { active_ = false; }

  /// One step dt_s [s] after the last, at the drone's position [m] and heading [rad].
  /// Non-finite input holds still (zero velocity and yaw rate).
  AreaSearchCommand update(double dt_s, const Eigen::Vector2d& position_local_m, double yaw_rad);

 private:
  AreaSearchCommand flySpiral(double dt_s, const Eigen::Vector2d& position_local_m, double yaw_rad);
  AreaSearchCommand flyHome(const Eigen::Vector2d& position_local_m);
  /// The spiral's radius at its angle theta [m].
  double radiusAt(double theta_rad) const;

  AreaSearchParams params_;
  double max_turn_rate_radps_;  // > 0
  double sense_;                // +1 clockwise, -1 counter-clockwise
  bool active_ = false;
  bool returning_ = false;
  Eigen::Vector2d centre_local_m_ = Eigen::Vector2d::Zero();
  double start_theta_rad_ = 0.0;  // the heading the spiral began at [rad]
  double theta_rad_ = 0.0;        // the spiral's angle, unwrapped, growing with sense_ [rad]
};

}  // namespace mission
}  // namespace deck_landing
