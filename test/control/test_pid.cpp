// The discrete PID (Eqs. 20-23): each term, saturation, both anti-windup mechanisms, reset, bad
// input and the validation of its gains.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "deck_landing/control/pid.h"

namespace dc = deck_landing::control;

namespace {
dc::PidGains gains(double kp, double ki, double kd, double limit = 100.0, double integral = 100.0,
                   double tau = 0.0) {
  return dc::PidGains{kp, ki, kd, limit, integral, tau};
}
}  // namespace

TEST(Pid, ProportionalHasTheErrorsSign) {
  dc::Pid pid(gains(2.0, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(pid.update(0.5, 0.05), 1.0);
  EXPECT_DOUBLE_EQ(pid.update(-0.25, 0.05), -0.5);
}

TEST(Pid, IntegralSumsErrorTimesDt) {
  // Eq. 21 with dt: a constant error of 1 for 10 steps of 0.1 s integrates to 1 s.
  dc::Pid pid(gains(0.0, 0.5, 0.0));
  double out = 0.0;
  for (int i = 0; i < 10; ++i)
    out = pid.update(1.0, 0.1);
  EXPECT_NEAR(pid.integral(), 1.0, 1e-12);
  EXPECT_NEAR(out, 0.5, 1e-12);
}

TEST(Pid, DerivativeIsTheErrorsDifferenceOverDt) {
  // Eq. 22 over dt; no derivative on the first step (no previous error, no kick).
  dc::Pid pid(gains(0.0, 0.0, 0.1));
  EXPECT_DOUBLE_EQ(pid.update(1.0, 0.05), 0.0);
  EXPECT_NEAR(pid.update(1.5, 0.05), 0.1 * 0.5 / 0.05, 1e-12);
  EXPECT_NEAR(pid.update(1.5, 0.05), 0.0, 1e-12);
}

TEST(Pid, DerivativeFilterSmoothsAStep) {
  dc::Pid raw(gains(0.0, 0.0, 1.0));
  dc::Pid filtered(gains(0.0, 0.0, 1.0, 100.0, 0.0, 0.2));
  raw.update(0.0, 0.05);
  filtered.update(0.0, 0.05);
  const double raw_kick = raw.update(1.0, 0.05);
  const double filtered_kick = filtered.update(1.0, 0.05);
  EXPECT_NEAR(raw_kick, 20.0, 1e-9);
  EXPECT_NEAR(filtered_kick, 20.0 * 0.05 / 0.25, 1e-9);  // alpha = dt / (tau + dt)
  EXPECT_GT(filtered.update(1.0, 0.05), 0.0);            // and decays afterwards
}

TEST(Pid, OutputIsSaturatedBothWays) {
  dc::Pid pid(gains(10.0, 0.0, 0.0, 0.3));
  EXPECT_DOUBLE_EQ(pid.update(1.0, 0.05), 0.3);
  EXPECT_TRUE(pid.saturated());
  EXPECT_DOUBLE_EQ(pid.update(-1.0, 0.05), -0.3);
  EXPECT_DOUBLE_EQ(pid.update(0.01, 0.05), 0.1);
  EXPECT_FALSE(pid.saturated());
}

TEST(Pid, IntegralContributionIsClamped) {
  dc::Pid pid(gains(0.0, 1.0, 0.0, 10.0, 0.25));
  for (int i = 0; i < 100; ++i)
    pid.update(1.0, 0.1);
  EXPECT_NEAR(pid.lastOutput(), 0.25, 1e-12);
  EXPECT_NEAR(pid.integral(), 0.25, 1e-12);
}

TEST(Pid, ConditionalIntegrationStopsWindupWhileSaturated) {
  // A large error saturates the output; the integral must not keep growing, so that the output
  // comes off the limit as soon as the error reverses.
  dc::Pid pid(gains(1.0, 1.0, 0.0, 0.5, 100.0));
  for (int i = 0; i < 200; ++i)
    pid.update(2.0, 0.05);
  EXPECT_DOUBLE_EQ(pid.lastOutput(), 0.5);
  EXPECT_LT(pid.integral(), 0.05);  // frozen from the first saturated step
  EXPECT_LT(pid.update(-0.2, 0.05), 0.0);

  // Without conditional integration (only the clamp) the same history would hold the output
  // at the limit: check the clamp alone lets the integral reach it.
  dc::Pid clamp_only(gains(0.0, 1.0, 0.0, 100.0, 100.0));
  for (int i = 0; i < 200; ++i)
    clamp_only.update(2.0, 0.05);
  EXPECT_NEAR(clamp_only.integral(), 20.0, 1e-9);
}

TEST(Pid, IntegrationUnwindsWhenTheErrorOpposesTheSaturation) {
  // Build up an integral, then tighten the limit so that the integral alone saturates.
  dc::Pid pid(gains(1.0, 1.0, 0.0, 100.0, 100.0));
  for (int i = 0; i < 20; ++i)
    pid.update(1.0, 0.1);
  EXPECT_NEAR(pid.integral(), 2.0, 1e-9);
  pid.setGains(gains(1.0, 1.0, 0.0, 0.5, 100.0));
  // Saturated positive, error negative: integrating reduces the saturation, so it integrates.
  EXPECT_DOUBLE_EQ(pid.update(-0.1, 0.1), 0.5);
  EXPECT_NEAR(pid.integral(), 1.99, 1e-9);
  // Saturated negative with a negative error: frozen.
  EXPECT_DOUBLE_EQ(pid.update(-5.0, 0.1), -0.5);
  EXPECT_NEAR(pid.integral(), 1.99, 1e-9);
}

TEST(Pid, ResetForgetsEverything) {
  dc::Pid pid(gains(1.0, 1.0, 1.0));
  pid.update(1.0, 0.1);
  pid.update(2.0, 0.1);
  pid.reset();
  EXPECT_EQ(pid.integral(), 0.0);
  EXPECT_EQ(pid.lastOutput(), 0.0);
  // No derivative kick from the error before the reset, integral from zero.
  EXPECT_NEAR(pid.update(1.0, 0.1), 1.0 + 0.1, 1e-12);
}

TEST(Pid, BadStepsNeverGiveNaN) {
  dc::Pid pid(gains(1.0, 1.0, 1.0));
  pid.update(1.0, 0.1);
  const double integral = pid.integral();
  EXPECT_EQ(pid.update(std::nan(""), 0.1), 0.0);
  EXPECT_DOUBLE_EQ(pid.integral(), integral);
  // dt <= 0 or NaN: P and the stored I only.
  EXPECT_NEAR(pid.update(2.0, 0.0), 2.0 + integral, 1e-12);
  EXPECT_NEAR(pid.update(2.0, std::nan("")), 2.0 + integral, 1e-12);
  EXPECT_NEAR(pid.update(2.0, -1.0), 2.0 + integral, 1e-12);
  EXPECT_TRUE(std::isfinite(pid.update(std::numeric_limits<double>::infinity(), 0.1)));
}

TEST(Pid, GainsAreValidatedByName) {
  std::string why;
  EXPECT_TRUE(dc::PidGains().isValid(&why)) << why;
  dc::PidGains bad = gains(-1.0, 0.0, 0.0);
  EXPECT_FALSE(bad.isValid(&why));
  EXPECT_EQ(why.rfind("kp", 0), 0u) << why;
  bad = gains(1.0, 0.0, -0.1);
  EXPECT_FALSE(bad.isValid(&why));
  EXPECT_EQ(why.rfind("kd", 0), 0u) << why;
  bad = gains(1.0, 0.0, 0.0, 0.0);
  EXPECT_FALSE(bad.isValid(&why));
  EXPECT_EQ(why.rfind("output_limit", 0), 0u) << why;
  bad = gains(1.0, std::nan(""), 0.0);
  EXPECT_FALSE(bad.isValid(&why));
  EXPECT_EQ(why.rfind("ki", 0), 0u) << why;
  EXPECT_THROW(dc::Pid{gains(-1.0, 0.0, 0.0)}, std::invalid_argument);
}

TEST(Pid, LiveRetuningKeepsTheStateWithinTheNewLimits) {
  dc::Pid pid(gains(0.0, 1.0, 0.0, 10.0, 5.0));
  for (int i = 0; i < 20; ++i)
    pid.update(1.0, 0.1);
  EXPECT_NEAR(pid.integral(), 2.0, 1e-9);
  pid.setGains(gains(0.0, 2.0, 0.0, 10.0, 1.0));  // |ki I| <= 1 -> I <= 0.5
  EXPECT_NEAR(pid.integral(), 0.5, 1e-12);
  EXPECT_THROW(pid.setGains(gains(0.0, 0.0, 0.0, -1.0)), std::invalid_argument);
}
