#include "deck_landing/control/approach_law.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace control {

bool ApproachLaw::closeAcrossTrack(double heading_rad, double distance_m) const {
  // Ahead (l >= 0) and within a right angle of the nose: l tan(psi) is then the offset across the
  // track the drone flies along.
  if (distance_m < 0.0 || std::fabs(heading_rad) >= M_PI_2)
    return false;
  return std::fabs(distance_m * std::tan(heading_rad)) < params_.align_lateral_m;
}

params::FieldList fieldList(ApproachParams& p) {
  using params::Bounds;
  using params::real;
  params::FieldList list = fieldList(p.heading, "heading");
  params::append(list, fieldList(p.distance, "distance"));
  params::append(list, fieldList(p.altitude, "altitude"));
  return params::append(
      list, {
                real("align_threshold_rad", p.align_threshold_rad, "rad",
                     Bounds::aboveUpTo(0.0, M_PI), "pitch forward only while |psi| below"),
                real("align_hysteresis_rad", p.align_hysteresis_rad, "rad", Bounds::nonNegative(),
                     "re-align below the threshold less this"),
                real("align_lateral_m", p.align_lateral_m, "m", Bounds::nonNegative(),
                     "aligned too while the platform is less than this across the track"),
                real("min_forward_pitch_rad", p.min_forward_pitch_rad, "rad", Bounds::nonNegative(),
                     "|pitch| at least this while aligned"),
                real("descend_u_px", p.descend_u_px, "px", Bounds::nonNegative(),
                     "descend while the LED centroid's u is above"),
                real("descent_rate_mps", p.descent_rate_mps, "m/s", Bounds::nonNegative(),
                     "the altitude set-point's ramp"),
                real("min_altitude_m", p.min_altitude_m, "m", Bounds::positive(),
                     "the set-point never below"),
            });
}

bool ApproachParams::isValid(std::string* why) const {
  ApproachParams copy = *this;  // the list points into the fields it checks
  if (!params::checkFields(fieldList(copy), why))
    return false;
  if (align_hysteresis_rad >= align_threshold_rad)
    return params::fail(why, "align_hysteresis_rad must be below align_threshold_rad");
  if (min_forward_pitch_rad > distance.output_limit)
    return params::fail(why, "min_forward_pitch_rad must be at most distance_output_limit");
  return true;
}

ApproachLaw::ApproachLaw(const ApproachParams& params) {
  setParams(params);
}

void ApproachLaw::setParams(const ApproachParams& params) {
  params::requireValid(params, "approach law");
  params_ = params;
  heading_pid_.setGains(params.heading);
  distance_pid_.setGains(params.distance);
  altitude_pid_.setGains(params.altitude);
}

void ApproachLaw::reset() {
  heading_pid_.reset();
  distance_pid_.reset();
  altitude_pid_.reset();
  aligned_ = false;
  has_altitude_setpoint_ = false;
  altitude_setpoint_m_ = 0.0;
}

ApproachOutput ApproachLaw::update(const ApproachInput& in) {
  ApproachOutput out;
  const double dt = (std::isfinite(in.dt_s) && in.dt_s > 0.0) ? in.dt_s : 0.0;
  const bool approach_ok =
      in.approach_valid && std::isfinite(in.heading_rad) && std::isfinite(in.distance_m);
  const bool altitude_ok = in.altitude_valid && std::isfinite(in.altitude_m);

  // Altitude (Sec. 4.4.2): hold, or ramp down while the LEDs near the image border, to >= 1 m.
  if (altitude_ok) {
    if (!has_altitude_setpoint_) {
      altitude_setpoint_m_ = std::max(in.altitude_m, params_.min_altitude_m);
      has_altitude_setpoint_ = true;
    }
    const bool near_border =
        in.leds_found && std::isfinite(in.led_u_px) && in.led_u_px > params_.descend_u_px;
    if (near_border && altitude_setpoint_m_ > params_.min_altitude_m) {
      altitude_setpoint_m_ =
          std::max(altitude_setpoint_m_ - params_.descent_rate_mps * dt, params_.min_altitude_m);
      out.descending = true;
    }
    out.command.vertical_speed_mps = altitude_pid_.update(altitude_setpoint_m_ - in.altitude_m, dt);
    out.altitude_setpoint_m = altitude_setpoint_m_;
  } else {
    altitude_pid_.reset();  // no measurement: zero vertical speed holds (the inner loop's hold)
  }

  if (!approach_ok) {
    heading_pid_.reset();
    distance_pid_.reset();
    aligned_ = false;
    return out;
  }

  // Heading (Eq. 20 with s_d = 0): error -psi, so a platform on the left turns the drone left.
  out.command.yaw_rate_radps = heading_pid_.update(-in.heading_rad, dt);

  const double abs_heading = std::fabs(in.heading_rad);
  if (aligned_) {
    aligned_ = abs_heading < params_.align_threshold_rad;
  } else {
    aligned_ = abs_heading < params_.align_threshold_rad - params_.align_hysteresis_rad;
  }
  aligned_ = aligned_ || closeAcrossTrack(in.heading_rad, in.distance_m);
  out.aligned = aligned_;
  if (aligned_) {
    // Error -l: a platform ahead gives a negative (nose-down, forward) pitch; never backward, and
    // never so little that the drone stops short of l < 0.
    out.command.pitch_rad =
        std::min(distance_pid_.update(-in.distance_m, dt), -params_.min_forward_pitch_rad);
  } else {
    distance_pid_.reset();  // hold: no pitch while the heading is corrected
  }
  out.switch_to_bottom_camera = in.distance_m < 0.0;
  return out;
}

}  // namespace control
}  // namespace deck_landing
