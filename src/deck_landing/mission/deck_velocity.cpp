#include "deck_landing/mission/deck_velocity.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace mission {

params::FieldList fieldList(DeckVelocityParams& p, const std::string& prefix) {
  using params::Bounds;
  using params::prefixed;
  using params::real;
  const Bounds positive = Bounds::positive();
  const Bounds non_negative = Bounds::nonNegative();
  return {
      real(prefixed(prefix, "feedforward_drag_per_s"), p.feedforward_drag_per_s, "1/s",
           non_negative, "drag per unit mass of the feedforward (0: none)"),
      real(prefixed(prefix, "time_constant_s"), p.time_constant_s, "s", positive,
           "the low-pass after the first samples' mean"),
      real(prefixed(prefix, "learn_beyond_m"), p.learn_beyond_m, "m", non_negative,
           "learns only while the platform is farther ahead"),
      real(prefixed(prefix, "settle_s"), p.settle_s, "s", non_negative,
           "an LED track younger is not learnt from"),
      real(prefixed(prefix, "min_learning_s"), p.min_learning_s, "s", non_negative,
           "the estimate counts once it has learnt this long"),
      real(prefixed(prefix, "max_speed_mps"), p.max_speed_mps, "m/s", positive,
           "a faster sample is not a deck's"),
  };
}

bool DeckVelocityParams::isValid(std::string* why) const {
  DeckVelocityParams copy = *this;  // the list points into the fields it checks
  return params::checkFields(fieldList(copy, ""), why);
}

DeckVelocityEstimate::DeckVelocityEstimate(const DeckVelocityParams& params) : params_(params) {
  params::requireValid(params, "deck velocity");
}

bool DeckVelocityEstimate::learn(const DeckVelocitySample& s) {
  const Eigen::Vector2d deck = s.drone_velocity_local_mps + s.relative_velocity_local_mps;
  if (!deck.allFinite() || !std::isfinite(s.platform_distance_m) ||
      s.platform_distance_m <= params_.learn_beyond_m || !(s.track_age_s >= params_.settle_s) ||
      deck.norm() > params_.max_speed_mps) {
    return false;
  }
  const double dt_s = (std::isfinite(s.dt_s) && s.dt_s > 0.0) ? s.dt_s : 0.0;
  if (!any_) {
    velocity_local_mps_ = deck;
    any_ = true;
    return true;
  }
  learnt_s_ += dt_s;
  // A running mean over the first time constant (each sample weighted by its dt), then a
  // first-order low-pass: the first estimate is as good as its samples, later ones forget.
  const double weight = std::min(1.0, dt_s / std::max(learnt_s_, params_.time_constant_s));
  velocity_local_mps_ += weight * (deck - velocity_local_mps_);
  return true;
}

bool DeckVelocityEstimate::valid() const {
  return any_ && learnt_s_ >= params_.min_learning_s;
}

Eigen::Vector2d DeckVelocityEstimate::feedforwardLeanInLocal(double gravity_mps2) const {
  if (!valid() || params_.feedforward_drag_per_s == 0.0)
    return Eigen::Vector2d::Zero();
  const double speed = velocity_local_mps_.norm();
  if (speed == 0.0)
    return Eigen::Vector2d::Zero();
  const double lean_rad = std::atan(params_.feedforward_drag_per_s * speed / gravity_mps2);
  return velocity_local_mps_ * (lean_rad / speed);
}

void DeckVelocityEstimate::reset() {
  velocity_local_mps_.setZero();
  learnt_s_ = 0.0;
  any_ = false;
}

}  // namespace mission
}  // namespace deck_landing
