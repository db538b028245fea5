// The approach law (Sec. 4.4.2): heading sign, forward only while aligned (with its hysteresis),
// descent near the image border but not below 1 m, the switch at l < 0, saturation,
// anti-windup, reset and parameter validation.
#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "deck_landing/control/approach_law.h"

namespace dc = deck_landing::control;

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr double kDt = 0.05;

dc::ApproachInput input(double heading_rad, double distance_m, double altitude_m = 2.0,
                        double u_px = 200.0) {
  dc::ApproachInput in;
  in.dt_s = kDt;
  in.approach_valid = true;
  in.heading_rad = heading_rad;
  in.distance_m = distance_m;
  in.altitude_valid = true;
  in.altitude_m = altitude_m;
  in.leds_found = true;
  in.led_u_px = u_px;
  return in;
}
}  // namespace

TEST(ApproachLaw, YawRateTurnsTowardThePlatform) {
  dc::ApproachLaw law;
  // Platform to the left (positive heading): turn left, negative yaw rate.
  EXPECT_LT(law.update(input(10 * kDeg, 2.0)).command.yaw_rate_radps, 0.0);
  law.reset();
  EXPECT_GT(law.update(input(-10 * kDeg, 2.0)).command.yaw_rate_radps, 0.0);
  law.reset();
  EXPECT_NEAR(law.update(input(0.0, 2.0)).command.yaw_rate_radps, 0.0, 1e-12);
}

TEST(ApproachLaw, PitchesForwardOnlyWhileTheHeadingIsSmall) {
  dc::ApproachLaw law;
  const dc::ApproachOutput turning = law.update(input(10 * kDeg, 2.0));
  EXPECT_FALSE(turning.aligned);
  EXPECT_EQ(turning.command.pitch_rad, 0.0);  // hold while the heading is corrected
  const dc::ApproachOutput aligned = law.update(input(2 * kDeg, 2.0));
  EXPECT_TRUE(aligned.aligned);
  EXPECT_LT(aligned.command.pitch_rad, 0.0);  // nose down: toward +x_B, the platform
  EXPECT_EQ(aligned.command.roll_rad, 0.0);
}

TEST(ApproachLaw, AlignmentHasHysteresisBelowFiveDegrees) {
  dc::ApproachParams params;
  params.align_threshold_rad = 5 * kDeg;
  params.align_hysteresis_rad = 1 * kDeg;
  dc::ApproachLaw law(params);
  EXPECT_FALSE(law.update(input(4.5 * kDeg, 2.0)).aligned);  // not yet: needs < 4 degrees
  EXPECT_TRUE(law.update(input(3.5 * kDeg, 2.0)).aligned);
  EXPECT_TRUE(law.update(input(-4.8 * kDeg, 2.0)).aligned);  // stays while < 5
  const dc::ApproachOutput out = law.update(input(5.2 * kDeg, 2.0));
  EXPECT_FALSE(out.aligned);  // never forward at 5 degrees or more
  EXPECT_EQ(out.command.pitch_rad, 0.0);
  EXPECT_FALSE(law.update(input(4.5 * kDeg, 2.0)).aligned);
}

TEST(ApproachLaw, CloseToThePlatformTheOffsetAcrossTheTrackDecidesNotTheAngle) {
  // 3 cm to the side 6 cm ahead is 26 degrees: the angle alone would stop the drone short of the
  // platform for good (the approach stalled in seeds 6 and 17 of the approach experiment).
  dc::ApproachParams params;
  params.align_lateral_m = 0.05;
  dc::ApproachLaw law(params);
  const double close_heading_rad = std::atan2(0.03, 0.06);
  const dc::ApproachOutput close = law.update(input(close_heading_rad, 0.06));
  EXPECT_TRUE(close.aligned);
  EXPECT_LE(close.command.pitch_rad, -params.min_forward_pitch_rad);
  // The same angle 1 m away is 0.5 m across the track: turn first.
  law.reset();
  EXPECT_FALSE(law.update(input(close_heading_rad, 1.0)).aligned);
  // Beside the drone (l = 0 at 90 degrees) or behind it, the offset is no measure: the angle
  // decides.
  law.reset();
  EXPECT_FALSE(law.update(input(M_PI_2, 0.0)).aligned);
  law.reset();
  EXPECT_FALSE(law.update(input(close_heading_rad, -0.06)).aligned);
  // 0 turns the offset test off.
  params.align_lateral_m = 0.0;
  dc::ApproachLaw angle_only(params);
  EXPECT_FALSE(angle_only.update(input(close_heading_rad, 0.06)).aligned);
}

TEST(ApproachLaw, KeepsAMinimumForwardPitchAndReportsTheSwitch) {
  dc::ApproachParams params;
  params.min_forward_pitch_rad = 0.03;
  dc::ApproachLaw law(params);
  const dc::ApproachOutput ahead = law.update(input(0.0, 0.05));
  EXPECT_FALSE(ahead.switch_to_bottom_camera);
  EXPECT_DOUBLE_EQ(ahead.command.pitch_rad, -0.03);  // close: the P term alone would nearly stop
  // Closing fast: the derivative brakes, but never below the minimum, never backward.
  const dc::ApproachOutput braking = law.update(input(0.0, 0.01));
  EXPECT_DOUBLE_EQ(braking.command.pitch_rad, -0.03);
  const dc::ApproachOutput behind = law.update(input(0.0, -0.1));
  EXPECT_TRUE(behind.switch_to_bottom_camera);
  EXPECT_LT(behind.command.pitch_rad, 0.0);
}

TEST(ApproachLaw, OutputsAreSaturated) {
  dc::ApproachParams params;
  dc::ApproachLaw law(params);
  const dc::ApproachOutput out = law.update(input(3.0 * kDeg, 100.0, 50.0));
  EXPECT_DOUBLE_EQ(out.command.pitch_rad, -params.distance.output_limit);
  EXPECT_DOUBLE_EQ(out.command.vertical_speed_mps, 0.0);  // the set-point starts where it is
  law.reset();
  EXPECT_DOUBLE_EQ(law.update(input(170 * kDeg, 2.0)).command.yaw_rate_radps,
                   -params.heading.output_limit);
}

TEST(ApproachLaw, HeadingIntegralDoesNotWindUpWhileSaturated) {
  // No derivative, and an integral bound as large as the output: only conditional integration
  // keeps the integral from winding up.
  dc::ApproachParams params;
  params.heading = dc::PidGains{1.0, 0.05, 0.0, 0.8, 0.8, 0.0};
  dc::ApproachLaw law(params);
  for (int i = 0; i < 200; ++i) {
    EXPECT_DOUBLE_EQ(law.update(input(90 * kDeg, 2.0)).command.yaw_rate_radps, -0.8);
  }
  // The heading overshoots to the other side: the yaw rate reverses at once.
  EXPECT_GT(law.update(input(-3 * kDeg, 2.0)).command.yaw_rate_radps, 0.0);
}

TEST(ApproachLaw, HoldsAltitudeUntilTheLedsNearTheBorder) {
  dc::ApproachParams params;
  params.descend_u_px = 400.0;
  params.descent_rate_mps = 0.4;
  params.min_altitude_m = 1.0;
  dc::ApproachLaw law(params);
  dc::ApproachOutput out;
  for (int i = 0; i < 20; ++i)
    out = law.update(input(0.0, 2.0, 2.0, 300.0));
  EXPECT_FALSE(out.descending);
  EXPECT_DOUBLE_EQ(out.altitude_setpoint_m, 2.0);
  EXPECT_NEAR(out.command.vertical_speed_mps, 0.0, 1e-12);

  // Beyond u = 400: the set-point ramps down at 0.4 m/s, and the command descends.
  for (int i = 0; i < 20; ++i)
    out = law.update(input(0.0, 1.0, 2.0, 450.0));
  EXPECT_TRUE(out.descending);
  EXPECT_NEAR(out.altitude_setpoint_m, 2.0 - 0.4 * 20 * kDt, 1e-9);
  EXPECT_LT(out.command.vertical_speed_mps, 0.0);

  // Back inside the threshold: the set-point stays where it got to.
  const double held = out.altitude_setpoint_m;
  out = law.update(input(0.0, 1.0, 1.6, 380.0));
  EXPECT_FALSE(out.descending);
  EXPECT_DOUBLE_EQ(out.altitude_setpoint_m, held);
}

TEST(ApproachLaw, NeverDescendsBelowTheMinimumAltitude) {
  dc::ApproachLaw law;
  dc::ApproachOutput out;
  for (int i = 0; i < 400; ++i)
    out = law.update(input(0.0, 0.5, 1.5, 600.0));
  EXPECT_DOUBLE_EQ(out.altitude_setpoint_m, 1.0);
  EXPECT_FALSE(out.descending);
  // Below 1 m the altitude PID climbs back.
  EXPECT_GT(law.update(input(0.0, 0.5, 0.8, 600.0)).command.vertical_speed_mps, 0.0);
  // Starting below 1 m: the set-point starts at 1 m.
  law.reset();
  out = law.update(input(0.0, 0.5, 0.7, 200.0));
  EXPECT_DOUBLE_EQ(out.altitude_setpoint_m, 1.0);
  EXPECT_GT(out.command.vertical_speed_mps, 0.0);
}

TEST(ApproachLaw, HoldsWithoutAnEstimate) {
  dc::ApproachLaw law;
  dc::ApproachInput in = input(20 * kDeg, 2.0);
  in.approach_valid = false;
  dc::ApproachOutput out = law.update(in);
  EXPECT_EQ(out.command.yaw_rate_radps, 0.0);
  EXPECT_EQ(out.command.pitch_rad, 0.0);
  EXPECT_FALSE(out.switch_to_bottom_camera);
  in = input(std::nan(""), 2.0);
  out = law.update(in);
  EXPECT_TRUE(out.command.isFinite());
  EXPECT_EQ(out.command.yaw_rate_radps, 0.0);
  in = input(0.0, 2.0, std::nan(""));
  out = law.update(in);
  EXPECT_TRUE(out.command.isFinite());
  EXPECT_EQ(out.command.vertical_speed_mps, 0.0);
}

TEST(ApproachLaw, ResetForgetsTheSetPointAndTheIntegrals) {
  dc::ApproachLaw law;
  for (int i = 0; i < 100; ++i)
    law.update(input(4 * kDeg, 2.0, 2.0, 500.0));
  law.reset();
  const dc::ApproachOutput out = law.update(input(0.0, 2.0, 1.7, 200.0));
  EXPECT_DOUBLE_EQ(out.altitude_setpoint_m, 1.7);
  EXPECT_NEAR(out.command.yaw_rate_radps, 0.0, 1e-12);  // no heading integral left
  EXPECT_NEAR(out.command.vertical_speed_mps, 0.0, 1e-12);
}

TEST(ApproachLaw, ParametersAreValidatedByTheirNames) {
  std::string why;
  EXPECT_TRUE(dc::ApproachParams().isValid(&why)) << why;
  dc::ApproachParams p;
  p.heading.kp = -1.0;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("heading_kp", 0), 0u) << why;
  p = dc::ApproachParams();
  p.altitude.output_limit = 0.0;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("altitude_output_limit", 0), 0u) << why;
  p = dc::ApproachParams();
  p.align_hysteresis_rad = p.align_threshold_rad;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("align_hysteresis_rad", 0), 0u) << why;
  p = dc::ApproachParams();
  p.align_lateral_m = std::nan("");
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("align_lateral_m", 0), 0u) << why;
  p = dc::ApproachParams();
  p.min_forward_pitch_rad = 1.0;  // above the distance PID's limit
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("min_forward_pitch_rad", 0), 0u) << why;
  p = dc::ApproachParams();
  p.min_altitude_m = -1.0;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("min_altitude_m", 0), 0u) << why;
  EXPECT_THROW(dc::ApproachLaw{p}, std::invalid_argument);
}
