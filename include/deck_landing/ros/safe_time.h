// Time arithmetic that cannot throw. ros::Time - ros::Time builds a ros::Duration, whose int32
// seconds throw std::runtime_error ("Duration is out of dual 32-bit range") when two stamps lie
// more than 2^31 s apart: one hostile stamp then ends the whole nodelet manager. Every wrapper
// compares stamps in double seconds instead, and checks a stamp against its own clock before
// letting it drive anything.
#pragma once

#include <cmath>

#include <ros/time.h>

namespace deck_landing {
namespace ros_time {

/// `later` - `earlier` [s], as a double: never throws, exact to well below a microsecond for any
/// two ros::Time values.
inline double secondsBetween(const ros::Time& later, const ros::Time& earlier) {
  return later.toSec() - earlier.toSec();
}

/// Where a stamp lies relative to the receiver's clock.
enum class StampCheck {
  kOk = 0,
  kUnset,       ///< zero: the sender filled no stamp
  kFromFuture,  ///< later than now + max_lead_s
  kTooOld,      ///< earlier than now - max_age_s
};

/// Checks `stamp` against the receiver's clock `now`. A zero `now` (sim time before the first
/// /clock) has nothing to compare with: then only an unset stamp fails. `max_age_s` may be
/// infinite (no age limit).
inline StampCheck checkStamp(const ros::Time& stamp, const ros::Time& now, double max_lead_s,
                             double max_age_s) {
  if (stamp.isZero())
    return StampCheck::kUnset;
  if (now.isZero())
    return StampCheck::kOk;
  const double age_s = secondsBetween(now, stamp);
  if (age_s < -max_lead_s)
    return StampCheck::kFromFuture;
  if (age_s > max_age_s)
    return StampCheck::kTooOld;
  return StampCheck::kOk;
}

/// A ros::Time from seconds, clamped into what ros::Time holds (fromSec throws beyond it); NaN
/// gives zero.
inline ros::Time timeFromSeconds(double seconds) {
  constexpr double kMaxSeconds = 4294967295.0;  // uint32 seconds
  if (!(seconds > 0.0))
    return ros::Time();
  ros::Time t;
  t.fromSec(std::fmin(seconds, kMaxSeconds));
  return t;
}

}  // namespace ros_time
}  // namespace deck_landing
