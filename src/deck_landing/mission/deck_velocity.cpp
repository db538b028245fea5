#include "deck_landing/mission/deck_velocity.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace mission {

bool DeckVelocityParams::isValid(std::string* why) const {
  if (!params::nonNegativeFinite(feedforward_drag_per_s))
    return params::fail(why, "feedforward_drag_per_s must be a finite number >= 0");
  if (!params::positiveFinite(time_constant_s))
    return params::fail(why, "time_constant_s must be a finite number > 0");
  if (!params::nonNegativeFinite(learn_beyond_m))
    return params::fail(why, "learn_beyond_m must be a finite number >= 0");
  if (!params::nonNegativeFinite(settle_s))
    return params::fail(why, "settle_s must be a finite number >= 0");
  if (!params::nonNegativeFinite(min_learning_s))
    return params::fail(why, "min_learning_s must be a finite number >= 0");
  if (!params::positiveFinite(max_speed_mps))
    return params::fail(why, "max_speed_mps must be a finite number > 0");
  return true;
}

void visitFields(DeckVelocityParams& p, const std::string& prefix,
                 const params::RealFieldVisitor& visit) {
  visit(prefix + "_feedforward_drag_per_s", p.feedforward_drag_per_s);
  visit(prefix + "_time_constant_s", p.time_constant_s);
  visit(prefix + "_learn_beyond_m", p.learn_beyond_m);
  visit(prefix + "_settle_s", p.settle_s);
  visit(prefix + "_min_learning_s", p.min_learning_s);
  visit(prefix + "_max_speed_mps", p.max_speed_mps);
}

DeckVelocityEstimate::DeckVelocityEstimate(const DeckVelocityParams& params) : params_(params) {
  std::string why;
  if (!params.isValid(&why))
    throw std::invalid_argument("deck velocity: " + why);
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
