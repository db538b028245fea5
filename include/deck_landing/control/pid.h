// Discrete PID controller of the paper (Sec. 4.4.1, Eqs. 20-23), written with the step length dt
// passed in so that the gains keep their meaning when the rate changes:
//
//   e(k)   = s_d(k) - s(k)                                  (Eq. 20, formed by the caller)
//   I(k)   = I(k-1) + e(k) dt                               (Eq. 21 times dt)
//   D(k)   = (e(k) - e(k-1)) / dt, low-pass filtered        (Eq. 22 over dt)
//   u(k)   = kp e(k) + ki I(k) + kd D(k), saturated         (Eq. 23)
//
// The paper's per-step gains relate to these as P = kp, I = ki dt, D = kd / dt.
//
// Design choices (the paper is silent on them):
// - The caller forms the error, so angles are wrapped where they are measured (an error of
//   359 degrees is never seen here).
// - Derivative on the error, as Eq. 22, through a first-order low-pass filter with time constant
//   `derivative_filter_s` (0 = unfiltered). The first step after a reset has no derivative (no
//   e(k-1)), so there is no kick on engagement; a set-point step later does kick, bounded by the
//   filter and the output saturation. The laws of this package only step their set-points at
//   engagement, where the controller is reset.
// - Anti-windup twice over: the integral's contribution |ki I| is clamped to `integral_limit`,
//   and the integral is frozen (conditional integration) on a step where the output saturates
//   and the error would push it further into saturation.
// - Output saturated to [-output_limit, output_limit].
// - A step with a non-finite error returns 0 and leaves the state alone; a step with dt <= 0 or
//   non-finite dt neither integrates nor differentiates (P and the stored I only). The output is
//   never NaN.
//
// ROS-free: std only.
#pragma once

#include <stdexcept>
#include <string>

#include "deck_landing/params/field_list.h"

namespace deck_landing {
namespace control {

/// Gains and limits of one PID. Units: the output's unit per the error's unit (kp), per error
/// unit-second (ki), per error unit per second (kd).
struct PidGains {
  double kp = 0.0;                   ///< proportional gain [out / err]
  double ki = 0.0;                   ///< integral gain [out / (err s)]
  double kd = 0.0;                   ///< derivative gain [out / (err / s)]
  double output_limit = 1.0;         ///< |u| saturation [out], > 0
  double integral_limit = 0.0;       ///< bound on |ki I| [out], >= 0 (0 disables the integral)
  double derivative_filter_s = 0.0;  ///< time constant of the derivative's low-pass [s], >= 0

  /// True when every field is within its bounds (fieldList()); otherwise false and `why` names
  /// the field ("kp must be ...").
  bool isValid(std::string* why = nullptr) const;
};

class Pid {
 public:
  Pid() = default;
  /// `gains` must be valid (see PidGains::isValid); throws std::invalid_argument otherwise.
  explicit Pid(const PidGains& gains);

  /// Changes gains and limits, keeping the state (live tuning); the stored integral is clamped to
  /// the new `integral_limit`. Throws std::invalid_argument when `gains` is not valid.
  void setGains(const PidGains& gains);
  const PidGains& gains() const { return gains_; }

  /// One step: `error` = desired - measured (Eq. 20) [err], `dt_s` since the last step [s].
  /// Returns the saturated output [out].
  double update(double error, double dt_s);

  /// Forgets the integral, the previous error and the filtered derivative.
  void reset();

  /// The integral I(k) [err s].
  double integral() const { return integral_; }
  /// The last output [out] (0 after a reset).
  double lastOutput() const { return last_output_; }
  /// True when the last output was clamped to the output limit.
  bool saturated() const { return saturated_; }

 private:
  void clampIntegral();

  PidGains gains_;
  double integral_ = 0.0;
  double previous_error_ = 0.0;
  bool has_previous_error_ = false;
  double filtered_derivative_ = 0.0;
  double last_output_ = 0.0;
  bool saturated_ = false;
};

/// The six fields of `gains` with their bounds, named "<prefix>_kp", "_ki", "_kd",
/// "_output_limit", "_integral_limit", "_derivative_filter_s" (without the prefix's underscore
/// when it is empty): the ROS parameters of a law's or the mission's PID.
params::FieldList fieldList(PidGains& gains, const std::string& prefix);

/// `value` clamped to [-limit, limit] (limit >= 0).
double clampSymmetric(double value, double limit);

}  // namespace control
}  // namespace deck_landing
