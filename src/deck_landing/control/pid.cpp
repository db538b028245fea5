#include "deck_landing/control/pid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace control {

params::FieldList fieldList(PidGains& g, const std::string& prefix) {
  using params::Bounds;
  using params::real;
  const Bounds non_negative = Bounds::nonNegative();
  return {
      real(params::prefixed(prefix, "kp"), g.kp, "out/err", non_negative, "proportional gain"),
      real(params::prefixed(prefix, "ki"), g.ki, "out/(err s)", non_negative, "integral gain"),
      real(params::prefixed(prefix, "kd"), g.kd, "out s/err", non_negative, "derivative gain"),
      real(params::prefixed(prefix, "output_limit"), g.output_limit, "out", Bounds::positive(),
           "|u| saturation"),
      real(params::prefixed(prefix, "integral_limit"), g.integral_limit, "out", non_negative,
           "bound on |ki I| (0 disables the integral)"),
      real(params::prefixed(prefix, "derivative_filter_s"), g.derivative_filter_s, "s",
           non_negative, "the derivative's low-pass time constant (0: unfiltered)"),
  };
}

bool PidGains::isValid(std::string* why) const {
  PidGains copy = *this;  // the list points into the fields it checks
  return params::checkFields(fieldList(copy, ""), why);
}

double clampSymmetric(double value, double limit) {
  return std::clamp(value, -limit, limit);
}

Pid::Pid(const PidGains& gains) {
  setGains(gains);
}

void Pid::setGains(const PidGains& gains) {
  params::requireValid(gains, "PID gains");
  gains_ = gains;
  clampIntegral();
}

void Pid::clampIntegral() {
  if (gains_.ki <= 0.0 || gains_.integral_limit <= 0.0) {
    integral_ = 0.0;
    return;
  }
  const double bound = gains_.integral_limit / gains_.ki;
  integral_ = clampSymmetric(integral_, bound);
}

void Pid::reset() {
  integral_ = 0.0;
  previous_error_ = 0.0;
  has_previous_error_ = false;
  filtered_derivative_ = 0.0;
  last_output_ = 0.0;
  saturated_ = false;
}

double Pid::update(double error, double dt_s) {
  if (!std::isfinite(error)) {
    // No action rather than a NaN out; the state is kept for when the measurement returns.
    saturated_ = false;
    last_output_ = 0.0;
    return 0.0;
  }
  const bool step_ok = std::isfinite(dt_s) && dt_s > 0.0;

  double derivative_term = 0.0;
  if (step_ok && has_previous_error_) {
    const double raw = (error - previous_error_) / dt_s;  // Eq. 22 over dt
    // First-order low-pass, exact for a zero-order-held input: alpha = dt / (tau + dt).
    const double alpha = dt_s / (gains_.derivative_filter_s + dt_s);
    filtered_derivative_ += alpha * (raw - filtered_derivative_);
    derivative_term = gains_.kd * filtered_derivative_;
  }
  if (step_ok) {
    previous_error_ = error;
    has_previous_error_ = true;
  }

  const double proportional_term = gains_.kp * error;
  double candidate_integral = integral_;
  if (step_ok && gains_.ki > 0.0 && gains_.integral_limit > 0.0) {
    candidate_integral = clampSymmetric(integral_ + error * dt_s,  // Eq. 21 times dt
                                        gains_.integral_limit / gains_.ki);
  }
  const double unsaturated = proportional_term + gains_.ki * candidate_integral + derivative_term;
  // Conditional integration: keep the new integral unless the output saturates and the error
  // pushes the same way, which would only wind the integral up.
  const bool winding_up = std::fabs(unsaturated) > gains_.output_limit &&
                          std::signbit(unsaturated) == std::signbit(error) && error != 0.0;
  if (!winding_up)
    integral_ = candidate_integral;

  const double output = proportional_term + gains_.ki * integral_ + derivative_term;  // Eq. 23
  last_output_ = clampSymmetric(output, gains_.output_limit);
  saturated_ = last_output_ != output;
  return last_output_;
}

}  // namespace control
}  // namespace deck_landing
