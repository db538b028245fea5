#include "deck_landing/mission/state_machine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "deck_landing/params/field_list.h"
#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace mission {

namespace {
constexpr double kNever = -std::numeric_limits<double>::infinity();
const double kUnset = std::numeric_limits<double>::quiet_NaN();

using params::fail;

CommandSource controllerOf(Phase phase) {
  switch (phase) {
    case Phase::kApproach:
      return CommandSource::kApproach;
    case Phase::kHover:
    case Phase::kLand:
      return CommandSource::kLanding;
    default:
      return CommandSource::kMission;
  }
}
}  // namespace

const char* phaseName(Phase phase) {
  switch (phase) {
    case Phase::kIdle:
      return "idle";
    case Phase::kTakeoff:
      return "takeoff";
    case Phase::kClimb:
      return "climb";
    case Phase::kSearch:
      return "search";
    case Phase::kApproach:
      return "approach";
    case Phase::kHover:
      return "hover";
    case Phase::kLand:
      return "land";
    case Phase::kGoAround:
      return "go_around";
    case Phase::kLanded:
      return "landed";
    case Phase::kAborted:
      return "aborted";
  }
  return "unknown";
}

const char* cameraName(Camera camera) {
  return camera == Camera::kFront ? "front" : "bottom";
}

namespace {
// The mission's own fields with their bounds (the nested parts' lists are theirs, appended after).
params::FieldList ownFields(MissionParams& p) {
  using params::Bounds;
  using params::real;
  const Bounds positive = Bounds::positive();
  const Bounds non_negative = Bounds::nonNegative();
  return {
      real("search_altitude_m", p.search_altitude_m, "m", positive, "search at"),
      real("hover_altitude_m", p.hover_altitude_m, "m", positive, "hover at"),
      real("commit_height_m", p.commit_height_m, "m", positive, "commit the landing at"),
      real("altitude_tolerance_m", p.altitude_tolerance_m, "m", positive, "at an altitude within"),
      real("takeoff_altitude_m", p.takeoff_altitude_m, "m", positive, "airborne above"),
      real("takeoff_timeout_s", p.takeoff_timeout_s, "s", positive, "airborne by"),
      real("search_yaw_rate_radps", p.search_yaw_rate_radps, "rad/s", Bounds::finite(),
           "search's yaw rate, not 0"),
      real("search_timeout_s", p.search_timeout_s, "s", non_negative, "search for at most"),
      real("search_climb_step_m", p.search_climb_step_m, "m", non_negative, "climb per turn"),
      real("max_search_altitude_m", p.max_search_altitude_m, "m", Bounds::finite(),
           "search no higher"),
      real("leds_lost_timeout_s", p.leds_lost_timeout_s, "s", positive, "LEDs lost after"),
      real("h_lost_timeout_s", p.h_lost_timeout_s, "s", positive, "H lost after"),
      real("hover_tolerance_m", p.hover_tolerance_m, "m", positive, "settled within"),
      real("hover_settle_s", p.hover_settle_s, "s", non_negative, "settled for"),
      real("land_drift_m", p.land_drift_m, "m", positive, "drifted beyond"),
      real("reacquire_timeout_s", p.reacquire_timeout_s, "s", positive, "H not reacquired by"),
      real("land_in_place_speed_mps", p.land_in_place_speed_mps, "m/s", positive,
           "a landing in place's descent"),
      real("stale_timeout_s", p.stale_timeout_s, "s", positive, "estimate stale after"),
      real("detection_timeout_s", p.detection_timeout_s, "s", positive, "detection stale after"),
      real("future_tolerance_s", p.future_tolerance_s, "s", positive, "stamps ahead within"),
      real("min_plausible_altitude_m", p.min_plausible_altitude_m, "m", Bounds::finite(),
           "no altitude below"),
      real("max_plausible_altitude_m", p.max_plausible_altitude_m, "m", Bounds::finite(),
           "no altitude above"),
      real("takeoff_repeat_s", p.takeoff_repeat_s, "s", positive, "takeoff repeated every"),
      real("land_repeat_s", p.land_repeat_s, "s", positive, "land repeated every"),
      real("land_call_height_m", p.land_call_height_m, "m", positive, "land called at"),
      real("land_call_timeout_s", p.land_call_timeout_s, "s", positive, "land called by"),
      real("land_call_min_lean_rad", p.land_call_min_lean_rad, "rad", non_negative,
           "fly down below the commit with at least this lean"),
      real("touchdown_height_m", p.touchdown_height_m, "m", positive, "touched down below"),
      real("touchdown_timeout_s", p.touchdown_timeout_s, "s", positive, "touched down by"),
      real("altitude_lost_timeout_s", p.altitude_lost_timeout_s, "s", non_negative,
           "altitude lost after (0: never)"),
      real("max_tilt_rad", p.limits.max_tilt_rad, "rad", positive, "|roll|, |pitch| at most"),
      real("max_yaw_rate_radps", p.limits.max_yaw_rate_radps, "rad/s", positive,
           "|yaw rate| at most"),
      real("max_vertical_speed_mps", p.limits.max_vertical_speed_mps, "m/s", positive,
           "|vertical speed| at most"),
      real("flow_timeout_s", p.flow_timeout_s, "s", positive, "flow velocity stale after"),
      params::integer("max_go_arounds", p.max_go_arounds, "-", Bounds::within(0, 1000),
                      "go-arounds allowed in one mission"),
      params::choice<SafeEnd>("safe_end", p.safe_end,
                              {{"hover", SafeEnd::kHover}, {"land", SafeEnd::kLandInPlace}},
                              "after too many go-arounds: hover, or land where it is"),
  };
}

// The checks that relate fields to each other; each message starts with the field it names.
bool relationsHold(const MissionParams& p, std::string* why) {
  if (p.search_yaw_rate_radps == 0.0)
    return fail(why, "search_yaw_rate_radps must be a finite number other than 0");
  if (p.min_plausible_altitude_m > 0.0 || p.max_plausible_altitude_m <= p.search_altitude_m ||
      p.max_plausible_altitude_m < p.max_search_altitude_m) {
    return fail(why,
                "min_plausible_altitude_m must be <= 0 and max_plausible_altitude_m above "
                "max_search_altitude_m (both finite)");
  }
  if (p.commit_height_m >= p.hover_altitude_m)
    return fail(why, "commit_height_m must be below hover_altitude_m");
  if (p.land_drift_m <= p.hover_tolerance_m)
    return fail(why, "land_drift_m must be above hover_tolerance_m");
  if (p.land_call_height_m > p.commit_height_m)
    return fail(why, "land_call_height_m must be at or below commit_height_m");
  if (p.touchdown_height_m >= p.land_call_height_m)
    return fail(why, "touchdown_height_m must be below land_call_height_m");
  if (p.max_search_altitude_m < p.search_altitude_m)
    return fail(why, "max_search_altitude_m must be a finite number >= search_altitude_m");
  if (p.takeoff_altitude_m >= p.search_altitude_m)
    return fail(why, "takeoff_altitude_m must be below search_altitude_m");
  return true;
}
}  // namespace

params::FieldList fieldList(MissionParams& p) {
  params::FieldList list = ownFields(p);
  params::append(list, control::fieldList(p.altitude_hold, "altitude_hold"));
  params::append(list, control::fieldList(p.velocity_hold, "velocity_hold"));
  params::append(list, fieldList(p.area_search, "area_search"));
  params::append(list, fieldList(p.deck_pursuit, "deck_pursuit"));
  return params::append(list, fieldList(p.deck_velocity, "deck_velocity"));
}

bool MissionParams::isValid(std::string* why) const {
  MissionParams copy = *this;  // the list points into the fields it checks
  return params::checkFields(fieldList(copy), why) && relationsHold(*this, why);
}

MissionStateMachine::MissionStateMachine(const MissionParams& params)
    : params_(params),
      velocity_hold_(params.velocity_hold),
      area_search_(params.area_search, params.search_yaw_rate_radps),
      deck_pursuit_(params.deck_pursuit),
      deck_velocity_(params.deck_velocity) {
  std::string why;
  if (!params.isValid(&why))
    throw std::invalid_argument("mission: " + why);
  altitude_hold_.setGains(params.altitude_hold);
}

bool MissionStateMachine::inFlight() const {
  return phase_ != Phase::kIdle && phase_ != Phase::kLanded;
}

void MissionStateMachine::enter(Phase phase, const std::string& reason, double time_s) {
  if (controllerOf(phase) != controllerOf(phase_) || phase == Phase::kApproach) {
    reset_controller_ = true;
  }
  if (phase_ == Phase::kSearch && phase != Phase::kSearch) {
    searched_s_ += std::max(0.0, time_s - phase_entry_s_);
  }
  switch (phase) {
    case Phase::kIdle:
    case Phase::kTakeoff:
    case Phase::kClimb:
    case Phase::kSearch:
    case Phase::kApproach:
      camera_ = Camera::kFront;
      break;
    case Phase::kHover:
    case Phase::kLand:
    case Phase::kGoAround:
    case Phase::kLanded:
      camera_ = Camera::kBottom;
      break;
    case Phase::kAborted:
      break;  // hover (or land) where it is, looking where it looked
  }
  area_search_.stop();
  deck_pursuit_.end();
  // The LEDs lost in the approach: the deck is where it was seen last, moved on since (followed
  // from the approach's start to that sighting: a glimpse is not pursued).
  if (phase == Phase::kSearch && phase_ == Phase::kApproach && odometry_.valid() &&
      std::isfinite(last_deck_fix_s_)) {
    deck_pursuit_.begin(time_s, last_deck_fix_s_, last_deck_fix_s_ - phase_entry_s_,
                        last_deck_local_m_, deck_velocity_.velocityInLocal());
  }
  area_exhausted_ = false;
  hold_target_local_mps_.setZero();
  phase_ = phase;
  reason_ = reason;
  phase_entry_s_ = time_s;
  changed_ = true;
  altitude_hold_.reset();
  settled_since_s_ = kUnset;
  at_altitude_since_s_ = kUnset;
  committed_ = false;
  land_called_ = false;
  safe_end_active_ = false;
  last_takeoff_sent_s_ = kNever;
  last_land_sent_s_ = kNever;
}

bool MissionStateMachine::requestStart(double time_s, std::string* why) {
  if (phase_ != Phase::kIdle) {
    return fail(why, std::string("a mission is already under way (phase ") + phaseName(phase_) +
                         "); reset it first");
  }
  go_arounds_ = 0;
  searched_s_ = 0.0;
  velocity_hold_.reset();  // a new flight: what the last one learnt of the wind is gone
  odometry_.reset();
  last_deck_fix_s_ = -std::numeric_limits<double>::infinity();
  deck_velocity_.reset();  // a new flight: the deck may have changed its speed
  deck_velocity_stamp_s_ = -std::numeric_limits<double>::infinity();
  approach_track_since_s_ = std::numeric_limits<double>::quiet_NaN();
  held_velocity_ = holding_velocity_ = false;
  enter(Phase::kTakeoff, "start_requested", time_s);
  return true;
}

bool MissionStateMachine::requestAbort(double time_s, std::string* why) {
  if (phase_ == Phase::kIdle || phase_ == Phase::kLanded || phase_ == Phase::kAborted) {
    return fail(why,
                std::string("no mission in flight to abort (phase ") + phaseName(phase_) + ")");
  }
  enter(Phase::kAborted, "abort_requested", time_s);
  return true;
}

void MissionStateMachine::requestReset(double time_s) {
  enter(Phase::kIdle, "reset_requested", time_s);
  go_arounds_ = 0;
  last_leds_seen_s_ = kNever;
  last_h_seen_s_ = kNever;
}

bool MissionStateMachine::fresh(const DetectionSample& sample, double time_s) const {
  return sample.found && recent(sample.stamp_s, time_s, params_.detection_timeout_s);
}

bool MissionStateMachine::recent(double stamp_s, double time_s, double timeout_s) const {
  const double age_s = time_s - stamp_s;  // NaN when either is not finite: not recent
  return age_s <= timeout_s && age_s >= -params_.future_tolerance_s;
}

bool MissionStateMachine::altitudePlausible(const EstimateSample& estimate) const {
  return estimate.altitude_valid && estimate.altitude_m >= params_.min_plausible_altitude_m &&
         estimate.altitude_m <= params_.max_plausible_altitude_m;  // false for NaN
}

double MissionStateMachine::unseenFor(double last_seen_s, double time_s) const {
  // A target not seen since the phase began counts from the phase's start.
  return time_s - std::max(last_seen_s, phase_entry_s_);
}

bool MissionStateMachine::altitudeLost(bool altitude_ok, double time_s) {
  const bool watched = inFlight() && phase_ != Phase::kTakeoff && phase_ != Phase::kAborted &&
                       !committed_ && params_.altitude_lost_timeout_s > 0.0;
  if (!watched || altitude_ok) {
    altitude_lost_since_s_ = kUnset;
    return false;
  }
  if (std::isnan(altitude_lost_since_s_))
    altitude_lost_since_s_ = time_s;
  return time_s - altitude_lost_since_s_ >= params_.altitude_lost_timeout_s;
}

void MissionStateMachine::goAroundOrSafeEnd(double time_s) {
  if (go_arounds_ >= static_cast<unsigned>(params_.max_go_arounds)) {
    enter(Phase::kAborted, "go_around_limit", time_s);
    safe_end_active_ = true;
    return;
  }
  ++go_arounds_;
  enter(Phase::kGoAround, "h_lost", time_s);
}

MissionStateMachine::Situation MissionStateMachine::situation(const MissionInput& in,
                                                              bool estimate_fresh) const {
  Situation now;
  now.time_s = in.time_s;
  now.estimate_fresh = estimate_fresh;
  now.altitude_ok = estimate_fresh && altitudePlausible(in.estimate);
  now.altitude_m = in.estimate.altitude_m;
  now.below_commit = now.altitude_ok && now.altitude_m <= params_.commit_height_m;
  now.h_fresh = fresh(in.h, in.time_s);
  now.position_fresh = estimate_fresh && in.estimate.position_valid;
  now.time_in_phase_s = in.time_s - phase_entry_s_;
  return now;
}

void MissionStateMachine::commit(const std::string& reason, double time_s) {
  committed_ = true;
  committed_s_ = time_s;
  reason_ = reason;
  changed_ = true;
}

void MissionStateMachine::transition(const MissionInput& in, bool estimate_fresh) {
  const Situation now = situation(in, estimate_fresh);
  const double t = now.time_s;
  if (altitudeLost(now.altitude_ok, t)) {
    enter(Phase::kAborted, "altitude_lost", t);  // hover: a landing in place needs the altitude
    return;
  }
  switch (phase_) {
    case Phase::kIdle:
    case Phase::kLanded:
      break;
    case Phase::kTakeoff:
      if (now.altitude_ok && now.altitude_m >= params_.takeoff_altitude_m) {
        enter(Phase::kClimb, "airborne", t);
      } else if (now.time_in_phase_s > params_.takeoff_timeout_s) {
        enter(Phase::kAborted, "takeoff_timeout", t);
      }
      break;
    case Phase::kClimb:
      if (now.altitude_ok &&
          now.altitude_m >= params_.search_altitude_m - params_.altitude_tolerance_m) {
        enter(Phase::kSearch, "search_altitude_reached", t);
      }
      break;
    case Phase::kSearch:
      if (fresh(in.leds, t) && estimate_fresh && in.estimate.approach_valid) {
        enter(Phase::kApproach, "leds_found", t);
      } else if (area_exhausted_) {
        enter(Phase::kAborted, "search_area_exhausted", t);
        safe_end_active_ = true;
      } else if (params_.search_timeout_s > 0.0 && now.time_in_phase_s > params_.search_timeout_s) {
        enter(Phase::kAborted, "search_timeout", t);
      }
      break;
    case Phase::kApproach:
      if (now.h_fresh && now.position_fresh) {
        enter(Phase::kHover, "h_found", t);
      } else if (unseenFor(last_leds_seen_s_, t) > params_.leds_lost_timeout_s) {
        enter(Phase::kSearch, "leds_lost", t);
      }
      break;
    case Phase::kHover:
      transitionFromHover(in, now);
      break;
    case Phase::kLand:
      transitionFromLand(in, now);
      break;
    case Phase::kGoAround:
      transitionFromGoAround(now);
      break;
    case Phase::kAborted:
      if (safe_end_active_ && params_.safe_end == SafeEnd::kLandInPlace && !committed_ &&
          now.below_commit) {
        commit("land_in_place_committed", t);
      }
      break;
  }
}

void MissionStateMachine::transitionFromHover(const MissionInput& in, const Situation& now) {
  const double t = now.time_s;
  if (unseenFor(last_h_seen_s_, t) > params_.h_lost_timeout_s) {
    if (now.below_commit) {
      enter(Phase::kLand, "h_lost_below_commit_height", t);
      commit("h_lost_below_commit_height", t);
    } else {
      goAroundOrSafeEnd(t);
    }
    return;
  }
  const bool settled = now.h_fresh && now.position_fresh &&
                       std::isfinite(in.estimate.horizontal_offset_m) &&
                       in.estimate.horizontal_offset_m <= params_.hover_tolerance_m;
  if (!settled) {
    settled_since_s_ = kUnset;
    return;
  }
  if (std::isnan(settled_since_s_))
    settled_since_s_ = t;
  if (t - settled_since_s_ >= params_.hover_settle_s)
    enter(Phase::kLand, "hover_settled", t);
}

void MissionStateMachine::transitionFromLand(const MissionInput& in, const Situation& now) {
  const double t = now.time_s;
  if (committed_) {
    if (!land_called_)
      return;  // flying down to the land call (commandForPhase)
    if (now.altitude_ok && now.altitude_m <= params_.touchdown_height_m) {
      enter(Phase::kLanded, "touchdown", t);
    } else if (t - land_called_s_ >= params_.touchdown_timeout_s) {
      enter(Phase::kLanded, "touchdown_timeout", t);
    }
    return;
  }
  if (now.below_commit) {
    commit("land_committed", t);
  } else if (unseenFor(last_h_seen_s_, t) > params_.h_lost_timeout_s) {
    goAroundOrSafeEnd(t);  // never land blind above the commit height
  } else if (now.h_fresh && now.position_fresh &&
             in.estimate.horizontal_offset_m > params_.land_drift_m) {
    enter(Phase::kHover, "drifted", t);  // re-settle rather than land off the H
  }
}

void MissionStateMachine::transitionFromGoAround(const Situation& now) {
  const double t = now.time_s;
  const bool at_altitude =
      now.altitude_ok && now.altitude_m >= params_.hover_altitude_m - params_.altitude_tolerance_m;
  if (at_altitude && now.h_fresh) {
    enter(Phase::kHover, "h_reacquired", t);
    return;
  }
  if (at_altitude && std::isnan(at_altitude_since_s_))
    at_altitude_since_s_ = t;
  if (!std::isnan(at_altitude_since_s_) && t - at_altitude_since_s_ >= params_.reacquire_timeout_s)
    enter(Phase::kSearch, "h_not_reacquired", t);
}

double MissionStateMachine::altitudeHold(double target_m, const MissionInput& in,
                                         bool estimate_fresh) {
  if (!estimate_fresh || !altitudePlausible(in.estimate)) {
    altitude_hold_.reset();
    return 0.0;
  }
  const double dt = std::isnan(last_step_s_) ? 0.0 : in.time_s - last_step_s_;
  return altitude_hold_.update(target_m - in.estimate.altitude_m, dt);
}

double MissionStateMachine::searchAltitude(double time_in_search_s) const {
  const double turn_s = 2.0 * M_PI / std::fabs(params_.search_yaw_rate_radps);
  const double turns = std::floor((searched_s_ + std::max(0.0, time_in_search_s)) / turn_s);
  return std::min(params_.max_search_altitude_m,
                  params_.search_altitude_m + turns * params_.search_climb_step_m);
}

bool MissionStateMachine::velocityHoldOn() const {
  return params_.velocity_hold.kp_rad_per_mps > 0.0 || params_.velocity_hold.ki_rad_per_m > 0.0;
}

bool MissionStateMachine::canFlyPattern(const MissionInput& in, bool estimate_fresh) const {
  return velocityHoldOn() && params_.area_search.radius_m > 0.0 && estimate_fresh &&
         in.estimate.attitude_valid && odometry_.valid() &&
         recent(in.flow.stamp_s, in.time_s, params_.flow_timeout_s);
}

void MissionStateMachine::searchCommand(const MissionInput& in, bool estimate_fresh,
                                        MissionOutput* out) {
  const double t = in.time_s;
  const double time_in_search_s = t - phase_entry_s_;
  const double altitude_m = searchAltitude(time_in_search_s);
  out->command.yaw_rate_radps = params_.search_yaw_rate_radps;
  out->command.vertical_speed_mps = altitudeHold(altitude_m, in, estimate_fresh);
  out->altitude_target_m = altitude_m;
  hold_target_local_mps_.setZero();
  if (deck_pursuit_.active(t) && canFlyPattern(in, estimate_fresh)) {
    const DeckPursuitCommand pursuit =
        deck_pursuit_.update(t, odometry_.positionInLocal(), in.estimate.yaw_rad);
    out->command.yaw_rate_radps = pursuit.yaw_rate_radps;
    // At the ceiling: the view's far edge lies one altitude ahead.
    out->command.vertical_speed_mps =
        altitudeHold(params_.max_search_altitude_m, in, estimate_fresh);
    out->altitude_target_m = params_.max_search_altitude_m;
    hold_target_local_mps_ = pursuit.velocity_local_mps;
    return;
  }
  // The pattern once the paper's turn in place has not found the LEDs; every search after that
  // flies it from where it starts (its own first turn is in place too). The search climbs on,
  // a step per turn, while it flies it.
  const double turn_s = 2.0 * M_PI / std::fabs(params_.search_yaw_rate_radps);
  const bool due = searched_s_ + time_in_search_s >= turn_s;
  if (!due || !canFlyPattern(in, estimate_fresh))
    return;  // turn in place; a pattern under way waits where it is
  if (!area_search_.active())
    area_search_.begin(odometry_.positionInLocal(), in.estimate.yaw_rad);
  const double dt_s = std::isnan(last_step_s_) ? 0.0 : std::max(0.0, t - last_step_s_);
  const AreaSearchCommand pattern =
      area_search_.update(dt_s, odometry_.positionInLocal(), in.estimate.yaw_rad);
  out->command.yaw_rate_radps = pattern.yaw_rate_radps;
  hold_target_local_mps_ = pattern.velocity_local_mps;
  area_exhausted_ = pattern.exhausted;
}

void MissionStateMachine::sendLandIfDue(double time_s, MissionOutput* out) {
  if (!land_called_) {
    land_called_ = true;
    land_called_s_ = time_s;
  }
  if (time_s - last_land_sent_s_ >= params_.land_repeat_s) {
    out->send_land = true;
    last_land_sent_s_ = time_s;
  }
}

bool MissionStateMachine::fliesDownToLandCall(const MissionInput& in, bool estimate_fresh) const {
  // Never on an estimate that could not steer, and never for longer than a landing may take.
  return committed_ && !land_called_ && estimate_fresh && altitudePlausible(in.estimate) &&
         in.estimate.position_valid && in.estimate.altitude_m > params_.land_call_height_m &&
         in.time_s - committed_s_ < params_.land_call_timeout_s &&
         feedforwardLeanRad() >= params_.land_call_min_lean_rad;
}

// The phase's own command: a source (approach or landing controller) or the mission's setpoint.
void MissionStateMachine::commandForPhase(const MissionInput& in, bool estimate_fresh,
                                          MissionOutput* out) {
  const double t = in.time_s;
  switch (phase_) {
    case Phase::kIdle:
    case Phase::kLanded:
      break;
    case Phase::kTakeoff:
      if (t - last_takeoff_sent_s_ >= params_.takeoff_repeat_s) {
        out->send_takeoff = true;
        last_takeoff_sent_s_ = t;
      }
      break;
    case Phase::kClimb:
      out->command.vertical_speed_mps = altitudeHold(params_.search_altitude_m, in, estimate_fresh);
      out->altitude_target_m = params_.search_altitude_m;
      break;
    case Phase::kSearch:
      searchCommand(in, estimate_fresh, out);
      break;
    case Phase::kApproach:
      out->source = CommandSource::kApproach;
      break;
    case Phase::kHover:
      out->source = CommandSource::kLanding;
      break;
    case Phase::kLand:
      if (committed_ && !fliesDownToLandCall(in, estimate_fresh)) {
        sendLandIfDue(t, out);
      } else {
        out->source = CommandSource::kLanding;
        out->descend = true;
      }
      break;
    case Phase::kGoAround:
      out->command.vertical_speed_mps = altitudeHold(params_.hover_altitude_m, in, estimate_fresh);
      out->altitude_target_m = params_.hover_altitude_m;
      break;
    case Phase::kAborted:
      if (safe_end_active_ && params_.safe_end == SafeEnd::kLandInPlace) {
        if (committed_) {
          sendLandIfDue(t, out);
        } else {
          out->command.vertical_speed_mps = -params_.land_in_place_speed_mps;
        }
      }
      break;
  }
}

control::AttitudeSetpoint MissionStateMachine::windFeedforward() const {
  if (!held_velocity_)
    return control::AttitudeSetpoint();
  return control::leanInLocalToSetpoint(velocity_hold_.windLeanInLocal(), last_yaw_rad_);
}

double MissionStateMachine::feedforwardLeanRad() const {
  Eigen::Vector2d lean = deck_velocity_.feedforwardLeanInLocal();
  if (held_velocity_)
    lean += velocity_hold_.windLeanInLocal();
  return lean.norm();
}

control::AttitudeSetpoint MissionStateMachine::deckFeedforward() const {
  const bool controllers_fly = phase_ == Phase::kApproach || phase_ == Phase::kHover ||
                               (phase_ == Phase::kLand && !land_called_);
  if (!controllers_fly)
    return control::AttitudeSetpoint();
  return control::leanInLocalToSetpoint(deck_velocity_.feedforwardLeanInLocal(), last_yaw_rad_);
}

void MissionStateMachine::learnDeckVelocity(const MissionInput& in, bool estimate_fresh) {
  const EstimateSample& e = in.estimate;
  if (estimate_fresh && !e.approach_stage)
    approach_track_since_s_ = std::numeric_limits<double>::quiet_NaN();  // the track has ended
  else if (estimate_fresh && std::isnan(approach_track_since_s_))
    approach_track_since_s_ = e.stamp_s;
  // One sample per estimate, of the approach stage only (the flow is then over the ground), with
  // a flow of its time.
  if (!estimate_fresh || !e.approach_stage || !e.attitude_valid ||
      !(e.stamp_s > deck_velocity_stamp_s_) ||
      !recent(in.flow.stamp_s, in.time_s, params_.flow_timeout_s)) {
    return;
  }
  DeckVelocitySample sample;
  sample.dt_s = std::isfinite(deck_velocity_stamp_s_)
                    ? std::min(e.stamp_s - deck_velocity_stamp_s_, params_.flow_timeout_s)
                    : 0.0;
  sample.drone_velocity_local_mps =
      Eigen::Rotation2Dd(e.yaw_rad) * Eigen::Vector2d(in.flow.forward_mps, in.flow.right_mps);
  sample.relative_velocity_local_mps =
      Eigen::Vector2d(e.relative_velocity_north_mps, e.relative_velocity_east_mps);
  sample.platform_distance_m = e.approach_distance_m;
  sample.track_age_s = e.stamp_s - approach_track_since_s_;
  if (deck_velocity_.learn(sample))
    deck_velocity_stamp_s_ = e.stamp_s;
}

void MissionStateMachine::fixDeckPosition(const MissionInput& in, bool estimate_fresh) {
  const EstimateSample& e = in.estimate;
  // Only with the LEDs in view: the approach filter runs on for a while after they are gone.
  if (!estimate_fresh || !fresh(in.leds, in.time_s) || !e.approach_stage || !e.approach_valid ||
      !odometry_.valid() || !std::isfinite(e.approach_distance_m) ||
      !std::isfinite(e.approach_heading_rad) || !(e.stamp_s > last_deck_fix_s_)) {
    return;
  }
  // Bearing clockwise from north: psi is positive to the left of x_B.
  const double bearing_rad = e.yaw_rad - e.approach_heading_rad;
  last_deck_local_m_ =
      odometry_.positionInLocal() +
      e.approach_distance_m * Eigen::Vector2d(std::cos(bearing_rad), std::sin(bearing_rad));
  last_deck_fix_s_ = e.stamp_s;
}

void MissionStateMachine::holdVelocity(const MissionInput& in, MissionOutput* out) {
  const double t = in.time_s;
  if (recent(in.estimate.stamp_s, t, params_.stale_timeout_s) && in.estimate.attitude_valid) {
    last_yaw_rad_ = in.estimate.yaw_rad;
    velocity_hold_.followHeading(last_yaw_rad_);
  }
  // The hover command is the firmware's own hold; the takeoff is the firmware's too.
  const bool own_command_in_flight =
      out->source == CommandSource::kMission && !out->estimate_stale && inFlight() &&
      phase_ != Phase::kTakeoff && !control::isHoverCommand(out->command);
  if (!velocityHoldOn() || !own_command_in_flight ||
      !recent(in.flow.stamp_s, t, params_.flow_timeout_s) || !in.estimate.attitude_valid) {
    holding_velocity_ = false;
    return;
  }
  if (!holding_velocity_) {
    holding_velocity_ = held_velocity_ = true;  // from the lean the last hold left
    last_hold_s_ = t;
    // A go-around begins over the deck: holding still over a deck under way is flying along with
    // it, and the lean that takes would be learnt as wind and fed forward on top of the deck's
    // own (the drone then hovered 15-30 cm ahead of the H at 1 m/s).
    velocity_hold_.startHold(Eigen::Vector2d(in.flow.forward_mps, in.flow.right_mps),
                             /*over_ground=*/phase_ != Phase::kGoAround);
  }
  const double dt_s = std::clamp(t - last_hold_s_, 0.0, params_.flow_timeout_s);
  last_hold_s_ = t;
  const control::AttitudeSetpoint lean =
      velocity_hold_.update(dt_s, Eigen::Vector2d(in.flow.forward_mps, in.flow.right_mps),
                            in.estimate.yaw_rad, hold_target_local_mps_);
  out->command.roll_rad = lean.roll_rad;
  out->command.pitch_rad = lean.pitch_rad;
}

bool MissionStateMachine::controllerFinished(CommandSource source, const MissionInput& in) {
  const Situation now =
      situation(in, recent(in.estimate.stamp_s, in.time_s, params_.stale_timeout_s));
  if (source == CommandSource::kApproach && phase_ == Phase::kApproach) {
    enter(Phase::kHover, "switch_to_bottom_camera", now.time_s);
  } else if (source == CommandSource::kLanding && phase_ == Phase::kLand && !committed_ &&
             now.h_fresh && now.estimate_fresh) {
    commit("land_requested", now.time_s);  // the mission never lands blind above the commit
  } else {
    return false;
  }
  changed_ = false;  // the caller announces it
  return true;
}

MissionOutput MissionStateMachine::step(const MissionInput& in) {
  const double t = in.time_s;
  if (fresh(in.leds, t))
    last_leds_seen_s_ = std::max(last_leds_seen_s_, in.leds.stamp_s);
  if (fresh(in.h, t))
    last_h_seen_s_ = std::max(last_h_seen_s_, in.h.stamp_s);
  const bool estimate_fresh = recent(in.estimate.stamp_s, t, params_.stale_timeout_s);
  if (estimate_fresh && in.estimate.attitude_valid &&
      recent(in.flow.stamp_s, t, params_.flow_timeout_s)) {
    odometry_.update(in.flow.stamp_s, Eigen::Vector2d(in.flow.forward_mps, in.flow.right_mps),
                     in.estimate.yaw_rad, params_.flow_timeout_s);
  }
  learnDeckVelocity(in, estimate_fresh);
  fixDeckPosition(in, estimate_fresh);

  transition(in, estimate_fresh);

  MissionOutput out;
  out.hover_altitude_m = params_.hover_altitude_m;
  out.commit_height_m = params_.commit_height_m;
  commandForPhase(in, estimate_fresh, &out);

  if (inFlight() && !estimate_fresh) {
    // Stale estimate: the hover command, whatever the phase (a committed land still repeats).
    out.estimate_stale = true;
    out.source = CommandSource::kMission;
    out.descend = false;
    out.command = control::AttitudeSetpoint();
    out.altitude_target_m = std::numeric_limits<double>::quiet_NaN();
  }
  holdVelocity(in, &out);
  out.command = control::saturate(out.command, params_.limits);
  if (out.source != CommandSource::kMission) {
    out.reset_controller = reset_controller_;
    reset_controller_ = false;
  }

  out.phase = phase_;
  out.camera = camera_;
  out.reason = reason_;
  out.changed = changed_;
  changed_ = false;
  out.time_in_phase_s = t - phase_entry_s_;
  out.go_arounds = go_arounds_;
  last_step_s_ = t;
  return out;
}

}  // namespace mission
}  // namespace deck_landing
