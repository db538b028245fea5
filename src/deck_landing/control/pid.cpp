#include "deck_landing/control/pid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace control {

bool PidGains::isValid(std::string* why) const {
  const struct {
    const char* name;
    double value;
  } non_negative[] = {{"kp", kp},
                      {"ki", ki},
                      {"kd", kd},
                      {"integral_limit", integral_limit},
                      {"derivative_filter_s", derivative_filter_s}};
  for (const auto& field : non_negative) {
    if (!std::isfinite(field.value) || field.value < 0.0) {
      return params::fail(why, std::string(field.name) + " must be a finite number >= 0");
    }
  }
  if (!std::isfinite(output_limit) || output_limit <= 0.0) {
    return params::fail(why, "output_limit must be a finite number > 0");
  }
  return true;
}

void visitFields(PidGains& gains, const std::string& prefix,
                 const params::RealFieldVisitor& visit) {
  visit(prefix + "_kp", gains.kp);
  visit(prefix + "_ki", gains.ki);
  visit(prefix + "_kd", gains.kd);
  visit(prefix + "_output_limit", gains.output_limit);
  visit(prefix + "_integral_limit", gains.integral_limit);
  visit(prefix + "_derivative_filter_s", gains.derivative_filter_s);
}

bool validGains(std::initializer_list<NamedGains> gains, std::string* why) {
  std::string field;
  for (const NamedGains& named : gains) {
    if (!named.gains.isValid(&field))
      return params::fail(why, std::string(named.prefix) + "_" + field);
  }
  return true;
}

double clampSymmetric(double value, double limit) {
  return std::clamp(value, -limit, limit);
}

Pid::Pid(const PidGains& gains) {
  setGains(gains);
}

void Pid::setGains(const PidGains& gains) {
  requireValid(gains, "PID gains");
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
