#include "deck_landing/mission/area_search.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "deck_landing/geometry/frames.h"

namespace deck_landing {
namespace mission {
namespace {

/// The horizontal unit vector in L (north, east) of heading yaw (clockwise from north).
Eigen::Vector2d headingInLocal(double yaw_rad) {
  return Eigen::Vector2d(std::cos(yaw_rad), std::sin(yaw_rad));
}

Eigen::Vector2d boundedNorm(const Eigen::Vector2d& v, double max_norm) {
  const double norm = v.norm();
  return norm > max_norm ? Eigen::Vector2d(v * (max_norm / norm)) : v;
}

}  // namespace

params::FieldList fieldList(AreaSearchParams& p, const std::string& prefix) {
  using params::Bounds;
  using params::prefixed;
  using params::real;
  const Bounds positive = Bounds::positive();
  const Bounds non_negative = Bounds::nonNegative();
  return {
      real(prefixed(prefix, "radius_m"), p.radius_m, "m", non_negative,
           "the area's radius (0: turn in place)"),
      real(prefixed(prefix, "ring_spacing_m"), p.ring_spacing_m, "m", positive,
           "the spiral's growth per turn"),
      real(prefixed(prefix, "speed_mps"), p.speed_mps, "m/s", positive,
           "along the spiral and home"),
      real(prefixed(prefix, "position_gain_per_s"), p.position_gain_per_s, "1/s", non_negative,
           "velocity toward the pattern's point per metre off it"),
      real(prefixed(prefix, "heading_gain_per_s"), p.heading_gain_per_s, "1/s", non_negative,
           "yaw rate per radian off the outward heading"),
      real(prefixed(prefix, "home_tolerance_m"), p.home_tolerance_m, "m", positive,
           "home within this: the area is exhausted"),
  };
}

bool AreaSearchParams::isValid(std::string* why) const {
  AreaSearchParams copy = *this;  // the list points into the fields it checks
  return params::checkFields(fieldList(copy, ""), why);
}

void FlowOdometry::update(double stamp_s, const Eigen::Vector2d& velocity_level_mps, double yaw_rad,
                          double max_gap_s) {
  if (!std::isfinite(stamp_s) || !velocity_level_mps.allFinite() || !std::isfinite(yaw_rad))
    return;
  if (valid() && stamp_s <= last_stamp_s_)
    return;  // the same sample again, or one from the past
  const Eigen::Vector2d velocity_local = Eigen::Rotation2Dd(yaw_rad) * velocity_level_mps;
  const double dt_s = valid() ? stamp_s - last_stamp_s_ : 0.0;
  if (dt_s <= max_gap_s)  // trapezoid between the two samples
    position_local_m_ += 0.5 * (velocity_local + velocity_local_mps_) * dt_s;
  velocity_local_mps_ = velocity_local;
  last_stamp_s_ = stamp_s;
}

void FlowOdometry::reset() {
  position_local_m_.setZero();
  velocity_local_mps_.setZero();
  last_stamp_s_ = std::numeric_limits<double>::quiet_NaN();
}

AreaSearch::AreaSearch(const AreaSearchParams& params, double max_yaw_rate_radps)
    : params_(params),
      max_turn_rate_radps_(std::fabs(max_yaw_rate_radps)),
      sense_(max_yaw_rate_radps < 0.0 ? -1.0 : 1.0) {
  std::string why;
  if (!params.isValid(&why))
    throw std::invalid_argument("area search: " + why);
  if (!std::isfinite(max_yaw_rate_radps) || max_yaw_rate_radps == 0.0)
    throw std::invalid_argument("area search: the yaw rate must be a finite number other than 0");
}

void AreaSearch::begin(const Eigen::Vector2d& centre_local_m, double yaw_rad) {
  active_ = centre_local_m.allFinite() && std::isfinite(yaw_rad) && params_.radius_m > 0.0;
  returning_ = false;
  centre_local_m_ = centre_local_m;
  start_theta_rad_ = theta_rad_ = std::isfinite(yaw_rad) ? yaw_rad : 0.0;
}

double AreaSearch::radiusAt(double theta_rad) const {
  // The first turn in place, then the radius grows by ring_spacing_m per turn.
  const double turns_out = std::fabs(theta_rad - start_theta_rad_) / (2.0 * M_PI) - 1.0;
  return params_.ring_spacing_m * std::max(0.0, turns_out);
}

AreaSearchCommand AreaSearch::update(double dt_s, const Eigen::Vector2d& position_local_m,
                                     double yaw_rad) {
  if (!active_ || !std::isfinite(dt_s) || dt_s < 0.0 || !position_local_m.allFinite() ||
      !std::isfinite(yaw_rad)) {
    AreaSearchCommand hold;
    hold.radius_m = radiusAt(theta_rad_);
    hold.returning = returning_;
    return hold;
  }
  if (!returning_ && radiusAt(theta_rad_) >= params_.radius_m)
    returning_ = true;
  return returning_ ? flyHome(position_local_m) : flySpiral(dt_s, position_local_m, yaw_rad);
}

AreaSearchCommand AreaSearch::flySpiral(double dt_s, const Eigen::Vector2d& position_local_m,
                                        double yaw_rad) {
  // r = b (theta - theta_0 - 2 pi) with b = spacing / 2 pi after the turn in place; the speed
  // along it is sqrt(r^2 + b^2) dtheta/dt, held at speed_mps where the turn rate allows.
  const double b_m = params_.ring_spacing_m / (2.0 * M_PI);
  const double radius_m = radiusAt(theta_rad_);
  const double rate_radps =
      std::min(max_turn_rate_radps_, params_.speed_mps / std::hypot(radius_m, b_m));
  const Eigen::Vector2d outward = headingInLocal(theta_rad_);
  const Eigen::Vector2d along(-outward.y(), outward.x());  // d(outward)/dtheta
  const Eigen::Vector2d point = centre_local_m_ + radius_m * outward;
  const bool widening = std::fabs(theta_rad_ - start_theta_rad_) >= 2.0 * M_PI;
  const Eigen::Vector2d feedforward =
      sense_ * rate_radps * ((widening ? b_m : 0.0) * outward + radius_m * along);

  AreaSearchCommand command;
  command.velocity_local_mps =
      boundedNorm(feedforward + params_.position_gain_per_s * (point - position_local_m),
                  1.5 * params_.speed_mps);
  command.yaw_rate_radps = std::clamp(
      sense_ * rate_radps + params_.heading_gain_per_s * geometry::wrapAngle(theta_rad_ - yaw_rad),
      -2.0 * max_turn_rate_radps_, 2.0 * max_turn_rate_radps_);
  command.radius_m = radius_m;
  // The pattern's point waits for a drone that has fallen behind (a gust, a slow start): a
  // ring skipped would be a ring unseen.
  if ((point - position_local_m).norm() < 0.5 * params_.ring_spacing_m)
    theta_rad_ += sense_ * rate_radps * dt_s;
  return command;
}

AreaSearchCommand AreaSearch::flyHome(const Eigen::Vector2d& position_local_m) {
  AreaSearchCommand command;
  command.returning = true;
  command.radius_m = radiusAt(theta_rad_);
  const Eigen::Vector2d to_home = centre_local_m_ - position_local_m;
  const double distance_m = to_home.norm();
  if (distance_m <= params_.home_tolerance_m) {
    command.exhausted = true;
    active_ = false;
    return command;
  }
  command.velocity_local_mps =
      to_home / distance_m *
      std::min(params_.speed_mps, std::max(params_.position_gain_per_s * distance_m, 0.2));
  command.yaw_rate_radps = sense_ * max_turn_rate_radps_;  // still looking all around
  return command;
}

}  // namespace mission
}  // namespace deck_landing
