#include "deck_landing/control/landing_law.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "deck_landing/geometry/frames.h"
#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace control {

params::FieldList fieldList(LandingParams& p) {
  using params::Bounds;
  using params::real;
  params::FieldList list = fieldList(p.x, "x");
  params::append(list, fieldList(p.y, "y"));
  params::append(list, fieldList(p.yaw, "yaw"));
  params::append(list, fieldList(p.altitude, "altitude"));
  return params::append(
      list,
      {
          real("descent_rate_mps", p.descent_rate_mps, "m/s", Bounds::positive(),
               "q of the planner z_d = c - q t"),
          real("deck_heading_rad", p.deck_heading_rad, "rad", Bounds::finite(),
               "delta of Eq. 24: the H's axis from north"),
          real("view_fraction", p.view_fraction, "-", Bounds::within(0.0, 1.0),
               "hovering, no lower than where the H centre is this fraction of "
               "the half field of view (0: off)"),
          real("view_half_tan_forward", p.view_half_tan_forward, "-", Bounds::aboveUpTo(0.0, 10.0),
               "tangent of the bottom camera's half field of view along x_B"),
          real("view_half_tan_right", p.view_half_tan_right, "-", Bounds::aboveUpTo(0.0, 10.0),
               "tangent of the bottom camera's half field of view along y_B"),
      });
}

bool LandingParams::isValid(std::string* why) const {
  LandingParams copy = *this;  // the list points into the fields it checks
  return params::checkFields(fieldList(copy), why);
}

LandingLaw::LandingLaw(const LandingParams& params) {
  setParams(params);
}

void LandingLaw::setParams(const LandingParams& params) {
  params::requireValid(params, "landing law");
  params_ = params;
  x_pid_.setGains(params.x);
  y_pid_.setGains(params.y);
  yaw_pid_.setGains(params.yaw);
  altitude_pid_.setGains(params.altitude);
}

void LandingLaw::reset() {
  x_pid_.reset();
  y_pid_.reset();
  yaw_pid_.reset();
  altitude_pid_.reset();
  descending_ = false;
  descend_start_s_ = 0.0;
}

LandingOutput LandingLaw::update(const LandingInput& in) {
  LandingOutput out;
  const double dt = (std::isfinite(in.dt_s) && in.dt_s > 0.0) ? in.dt_s : 0.0;
  const double hover_altitude =
      (std::isfinite(in.hover_altitude_m) && in.hover_altitude_m > 0.0) ? in.hover_altitude_m : 1.0;

  // Altitude planner (Sec. 5.3): z_d = c, or c - q t from the first descending step.
  if (in.descend && std::isfinite(in.time_s)) {
    if (!descending_) {
      descending_ = true;
      descend_start_s_ = in.time_s;
    }
    const double t = std::max(in.time_s - descend_start_s_, 0.0);
    out.altitude_setpoint_m = std::max(hover_altitude - params_.descent_rate_mps * t, 0.0);
  } else {
    descending_ = false;
    out.altitude_setpoint_m = hover_altitude;
  }

  const bool altitude_ok = in.altitude_valid && std::isfinite(in.altitude_m);
  const bool horizontal_ok = in.position_valid && in.yaw_valid && std::isfinite(in.x_l_m) &&
                             std::isfinite(in.y_l_m) && std::isfinite(in.yaw_rad);
  // L -> B with the yaw alone: the position to hold is horizontal.
  if (horizontal_ok) {
    const double c = std::cos(in.yaw_rad);
    const double s = std::sin(in.yaw_rad);
    out.x_b_m = c * in.x_l_m + s * in.y_l_m;
    out.y_b_m = -s * in.x_l_m + c * in.y_l_m;
  }
  if (!descending_ && horizontal_ok && altitude_ok && params_.view_fraction > 0.0) {
    const double view_floor_m =
        std::max(std::abs(out.x_b_m) / (params_.view_fraction * params_.view_half_tan_forward),
                 std::abs(out.y_b_m) / (params_.view_fraction * params_.view_half_tan_right));
    const double held_m = std::max(hover_altitude, std::min(view_floor_m, in.altitude_m));
    out.view_floor = held_m > out.altitude_setpoint_m;
    out.altitude_setpoint_m = std::max(out.altitude_setpoint_m, held_m);
  }
  if (altitude_ok) {
    out.command.vertical_speed_mps =
        altitude_pid_.update(out.altitude_setpoint_m - in.altitude_m, dt);
    out.land_requested =
        descending_ && std::isfinite(in.commit_height_m) && in.altitude_m <= in.commit_height_m;
  } else {
    altitude_pid_.reset();
  }

  if (!horizontal_ok) {
    x_pid_.reset();
    y_pid_.reset();
    yaw_pid_.reset();
    return out;
  }
  out.gamma_rad = geometry::wrapHalfTurn(in.yaw_rad - params_.deck_heading_rad);  // Eq. 24

  out.command.pitch_rad = x_pid_.update(-out.x_b_m, dt);
  out.command.roll_rad = -y_pid_.update(-out.y_b_m, dt);
  out.command.yaw_rate_radps = yaw_pid_.update(-out.gamma_rad, dt);
  return out;
}

}  // namespace control
}  // namespace deck_landing
