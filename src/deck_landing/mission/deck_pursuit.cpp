#include "deck_landing/mission/deck_pursuit.h"

#include <cmath>
#include <stdexcept>

#include "deck_landing/geometry/frames.h"
#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace mission {

params::FieldList fieldList(DeckPursuitParams& p, const std::string& prefix) {
  using params::Bounds;
  using params::prefixed;
  using params::real;
  const Bounds non_negative = Bounds::nonNegative();
  return {
      real(prefixed(prefix, "duration_s"), p.duration_s, "s", non_negative,
           "a pursuit lasts at most (0: none)"),
      real(prefixed(prefix, "position_gain_per_s"), p.position_gain_per_s, "1/s", non_negative,
           "velocity toward the deck per metre off it"),
      real(prefixed(prefix, "max_speed_mps"), p.max_speed_mps, "m/s", Bounds::positive(),
           "over the ground at most"),
      real(prefixed(prefix, "heading_gain_per_s"), p.heading_gain_per_s, "1/s", non_negative,
           "yaw rate per radian off the deck's bearing"),
      real(prefixed(prefix, "min_track_s"), p.min_track_s, "s", non_negative,
           "only an LED track that lasted this long is pursued"),
      real(prefixed(prefix, "min_deck_speed_mps"), p.min_deck_speed_mps, "m/s", non_negative,
           "only a deck learnt to move this fast is pursued"),
  };
}

bool DeckPursuitParams::isValid(std::string* why) const {
  DeckPursuitParams copy = *this;  // the list points into the fields it checks
  return params::checkFields(fieldList(copy, ""), why);
}

DeckPursuit::DeckPursuit(const DeckPursuitParams& params) : params_(params) {
  params::requireValid(params, "deck pursuit");
}

void DeckPursuit::begin(double time_s, double seen_s, double track_s,
                        const Eigen::Vector2d& deck_position_local_m,
                        const Eigen::Vector2d& deck_velocity_local_mps) {
  end();
  if (params_.duration_s <= 0.0 || !(track_s >= params_.min_track_s) ||
      !(deck_velocity_local_mps.norm() >= params_.min_deck_speed_mps) || !std::isfinite(time_s) ||
      !std::isfinite(seen_s) || !deck_position_local_m.allFinite() ||
      !deck_velocity_local_mps.allFinite()) {
    return;
  }
  began_s_ = time_s;
  seen_s_ = seen_s;
  seen_local_m_ = deck_position_local_m;
  velocity_local_mps_ = deck_velocity_local_mps;
}

bool DeckPursuit::active(double time_s) const {
  return std::isfinite(began_s_) && time_s - began_s_ < params_.duration_s;
}

Eigen::Vector2d DeckPursuit::predictedDeckInLocal(double time_s) const {
  return seen_local_m_ + velocity_local_mps_ * (time_s - seen_s_);
}

DeckPursuitCommand DeckPursuit::update(double time_s, const Eigen::Vector2d& drone_position_local_m,
                                       double yaw_rad) const {
  DeckPursuitCommand command;
  if (!active(time_s) || !drone_position_local_m.allFinite() || !std::isfinite(yaw_rad))
    return command;
  const Eigen::Vector2d to_deck = predictedDeckInLocal(time_s) - drone_position_local_m;
  Eigen::Vector2d velocity = velocity_local_mps_ + params_.position_gain_per_s * to_deck;
  if (velocity.norm() > params_.max_speed_mps)
    velocity *= params_.max_speed_mps / velocity.norm();
  command.velocity_local_mps = velocity;
  // Bearing clockwise from north: atan2(east, north).
  const double bearing_rad = std::atan2(to_deck.y(), to_deck.x());
  command.yaw_rate_radps = params_.heading_gain_per_s * geometry::wrapAngle(bearing_rad - yaw_rad);
  return command;
}

}  // namespace mission
}  // namespace deck_landing
