// The pursuit of a deck that ran out of the front camera's view: where the LEDs were last seen,
// moved on at the deck's learnt velocity, is where the deck now is; the drone flies there, faster
// than the deck, looking toward it, until the LEDs are back in view or the pursuit has lasted
// duration_s (then the search turns in place, as the paper's).
//
// A deck under way runs from a drone that starts at rest: the approach's distance PID reaches its
// pitch limit at once and the drone gains speed slowly, while the view's far edge (one altitude
// ahead, nearer still as the drone pitches forward) is crossed within a second at 1 m/s. Turning in
// place where the deck was lost then finds nothing: the deck is several metres on.
//
// Positions are FlowOdometry's (area_search.h): the flow velocity integrated in L (north, east).
// The command is a velocity over the ground (flown by control::VelocityHold) and a yaw rate:
//
//   p_deck(t) = p_seen + v_deck (t - t_seen),   v = v_deck + k (p_deck(t) - p_drone),  |v| <= v_max
//
// ROS-free: std and Eigen only.
#pragma once

#include <Eigen/Core>

#include <limits>
#include <string>

#include "deck_landing/params/field_list.h"

namespace deck_landing {
namespace mission {

struct DeckPursuitParams {
  /// How long a pursuit lasts at most [s], >= 0 (0: no pursuit, the search turns in place).
  double duration_s = 6.0;
  double position_gain_per_s = 1.0;  ///< velocity toward the deck per metre off it [1/s], >= 0
  double max_speed_mps = 2.0;        ///< over the ground [m/s], > 0
  double heading_gain_per_s = 1.5;   ///< yaw rate per radian off the deck's bearing [1/s], >= 0
  /// Only an LED track that lasted this long is pursued [s], >= 0: a glimpse at the far edge of
  /// the view places the deck too poorly to fly to (the search's own pattern does better).
  double min_track_s = 0.5;
  /// Only a deck learnt to move at least this fast is pursued [m/s], >= 0: a still deck lost from
  /// view is found again by the turn in place where it was lost, and a pursuit toward it arrives
  /// fast and high (landing_real: the hover then lost the H until go_around_limit).
  double min_deck_speed_mps = 0.25;

  /// True when every field is within its bounds (fieldList()); otherwise false and `why` names
  /// the field.
  bool isValid(std::string* why = nullptr) const;
};

/// The fields with their bounds by their ROS parameter names: `prefix`_duration_s, ...
/// (config/mission.yaml).
params::FieldList fieldList(DeckPursuitParams& params, const std::string& prefix);

/// What the pursuit flies this step.
struct DeckPursuitCommand {
  Eigen::Vector2d velocity_local_mps = Eigen::Vector2d::Zero();  ///< over the ground, in L [m/s]
  double yaw_rate_radps = 0.0;                                   ///< [rad/s]
};

class DeckPursuit {
 public:
  /// Throws std::invalid_argument naming the field when `params` is not valid.
  explicit DeckPursuit(const DeckPursuitParams& params = DeckPursuitParams());

  /// Begins at `time_s`: the deck was at `deck_position_local_m` (FlowOdometry's frame) at
  /// `seen_s`, at the end of an LED track `track_s` long, moving at `deck_velocity_local_mps`
  /// (zero before any sample). Does nothing with non-finite input, a track shorter than
  /// min_track_s, a deck slower than min_deck_speed_mps or duration_s 0.
  void begin(double time_s, double seen_s, double track_s,
             const Eigen::Vector2d& deck_position_local_m,
             const Eigen::Vector2d& deck_velocity_local_mps);
  /// Ends it (the LEDs are back, or the search moves on).
  void end() { began_s_ = std::numeric_limits<double>::quiet_NaN(); }
  /// Begun, and at `time_s` not yet duration_s old.
  bool active(double time_s) const;
  /// The deck's predicted position at `time_s` in L [m].
  Eigen::Vector2d predictedDeckInLocal(double time_s) const;
  /// The command at `time_s` for a drone at `drone_position_local_m` heading `yaw_rad` [rad].
  DeckPursuitCommand update(double time_s, const Eigen::Vector2d& drone_position_local_m,
                            double yaw_rad) const;

 private:
  DeckPursuitParams params_;
  double began_s_ = std::numeric_limits<double>::quiet_NaN();
  double seen_s_ = 0.0;
  Eigen::Vector2d seen_local_m_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_local_mps_ = Eigen::Vector2d::Zero();
};

}  // namespace mission
}  // namespace deck_landing
