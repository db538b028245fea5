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

bool ApproachParams::isValid(std::string* why) const {
  if (!validGains({{"heading", heading}, {"distance", distance}, {"altitude", altitude}}, why))
    return false;
  if (!std::isfinite(align_threshold_rad) || align_threshold_rad <= 0.0 ||
      align_threshold_rad > M_PI) {
    return params::fail(why, "align_threshold_rad must be in (0, pi]");
  }
  if (!params::nonNegativeFinite(align_hysteresis_rad) ||
      align_hysteresis_rad >= align_threshold_rad) {
    return params::fail(why, "align_hysteresis_rad must be >= 0 and below align_threshold_rad");
  }
  if (!params::nonNegativeFinite(align_lateral_m))
    return params::fail(why, "align_lateral_m must be a finite number >= 0");
  if (!params::nonNegativeFinite(min_forward_pitch_rad) ||
      min_forward_pitch_rad > distance.output_limit) {
    return params::fail(why,
                        "min_forward_pitch_rad must be >= 0 and at most distance_output_limit");
  }
  if (!params::nonNegativeFinite(descend_u_px))
    return params::fail(why, "descend_u_px must be a finite number >= 0");
  if (!params::nonNegativeFinite(descent_rate_mps)) {
    return params::fail(why, "descent_rate_mps must be a finite number >= 0");
  }
  if (!params::positiveFinite(min_altitude_m)) {
    return params::fail(why, "min_altitude_m must be a finite number > 0");
  }
  return true;
}

void visitFields(ApproachParams& p, const params::RealFieldVisitor& visit) {
  visitFields(p.heading, "heading", visit);
  visitFields(p.distance, "distance", visit);
  visitFields(p.altitude, "altitude", visit);
  visit("align_threshold_rad", p.align_threshold_rad);
  visit("align_hysteresis_rad", p.align_hysteresis_rad);
  visit("align_lateral_m", p.align_lateral_m);
  visit("min_forward_pitch_rad", p.min_forward_pitch_rad);
  visit("descend_u_px", p.descend_u_px);
  visit("descent_rate_mps", p.descent_rate_mps);
  visit("min_altitude_m", p.min_altitude_m);
}

ApproachLaw::ApproachLaw(const ApproachParams& params) {
  setParams(params);
}

void ApproachLaw::setParams(const ApproachParams& params) {
  requireValid(params, "approach law");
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
