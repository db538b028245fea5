// The hovering and landing law (Sec. 5.3): the body-frame position errors and their signs, the
// heading from the H, the altitude planner z_d = c and c - q t, the commit height, saturation,
// anti-windup, reset and parameter validation.
#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "deck_landing/control/landing_law.h"

namespace dc = deck_landing::control;

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr double kDt = 0.05;

dc::LandingInput input(double x_l, double y_l, double yaw_rad = 0.0, double altitude_m = 1.0,
                       bool descend = false, double time_s = 0.0) {
  dc::LandingInput in;
  in.time_s = time_s;
  in.dt_s = kDt;
  in.position_valid = in.yaw_valid = in.altitude_valid = true;
  in.x_l_m = x_l;
  in.y_l_m = y_l;
  in.yaw_rad = yaw_rad;
  in.altitude_m = altitude_m;
  in.descend = descend;
  in.hover_altitude_m = 1.0;
  in.commit_height_m = 0.26;
  return in;
}
}  // namespace

TEST(LandingLaw, PitchesTowardAnHAheadAndRollsTowardAnHToTheRight) {
  dc::LandingLaw law;
  // Heading north: an H 0.3 m north is ahead: nose down (negative pitch) moves toward +x_B.
  dc::LandingOutput out = law.update(input(0.3, 0.0));
  EXPECT_NEAR(out.x_b_m, 0.3, 1e-12);
  EXPECT_LT(out.command.pitch_rad, 0.0);
  EXPECT_NEAR(out.command.roll_rad, 0.0, 1e-12);
  law.reset();
  // An H 0.3 m east is to the right: positive roll moves toward +y_B.
  out = law.update(input(0.0, 0.3));
  EXPECT_NEAR(out.y_b_m, 0.3, 1e-12);
  EXPECT_GT(out.command.roll_rad, 0.0);
  EXPECT_NEAR(out.command.pitch_rad, 0.0, 1e-12);
  law.reset();
  // Behind and to the left: the opposite signs.
  out = law.update(input(-0.3, -0.3));
  EXPECT_GT(out.command.pitch_rad, 0.0);
  EXPECT_LT(out.command.roll_rad, 0.0);
}

TEST(LandingLaw, PositionErrorsAreInTheBodyFrame) {
  dc::LandingLaw law;
  // Heading east (yaw 90 degrees): an H to the east is ahead, an H to the north is on the left.
  dc::LandingOutput out = law.update(input(0.0, 0.4, 90 * kDeg));
  EXPECT_NEAR(out.x_b_m, 0.4, 1e-12);
  EXPECT_NEAR(out.y_b_m, 0.0, 1e-12);
  EXPECT_LT(out.command.pitch_rad, 0.0);
  law.reset();
  out = law.update(input(0.4, 0.0, 90 * kDeg));
  EXPECT_NEAR(out.x_b_m, 0.0, 1e-12);
  EXPECT_NEAR(out.y_b_m, -0.4, 1e-12);
  EXPECT_LT(out.command.roll_rad, 0.0);
}

TEST(LandingLaw, YawRateAlignsTheDroneWithTheH) {
  dc::LandingParams params;
  dc::LandingLaw law(params);
  EXPECT_LT(law.update(input(0, 0, 10 * kDeg)).command.yaw_rate_radps, 0.0);  // turned right
  law.reset();
  EXPECT_GT(law.update(input(0, 0, -10 * kDeg)).command.yaw_rate_radps, 0.0);
  law.reset();
  // The H is symmetric: 175 degrees is 5 degrees short of aligned, so turn right (the near way).
  const dc::LandingOutput out = law.update(input(0, 0, 175 * kDeg));
  EXPECT_NEAR(out.gamma_rad, -5 * kDeg, 1e-9);
  EXPECT_GT(out.command.yaw_rate_radps, 0.0);
  // Eq. 24: with the deck set at delta, a yaw of delta is aligned.
  params.deck_heading_rad = 0.3;
  dc::LandingLaw set(params);
  EXPECT_NEAR(set.update(input(0, 0, 0.3)).command.yaw_rate_radps, 0.0, 1e-12);
}

TEST(LandingLaw, HoverPlannerHoldsTheHoverAltitude) {
  dc::LandingLaw law;
  dc::LandingOutput out = law.update(input(0, 0, 0, 1.3));
  EXPECT_DOUBLE_EQ(out.altitude_setpoint_m, 1.0);
  EXPECT_LT(out.command.vertical_speed_mps, 0.0);  // too high: descend
  law.reset();
  out = law.update(input(0, 0, 0, 0.7));
  EXPECT_GT(out.command.vertical_speed_mps, 0.0);  // too low: climb
  EXPECT_FALSE(out.land_requested);
}

TEST(LandingLaw, HoveringItDescendsNoLowerThanKeepsTheHInView) {
  dc::LandingParams params;
  params.view_fraction = 0.5;
  params.view_half_tan_forward = 0.25;  // x_B: 0.125 m of offset per metre of height
  params.view_half_tan_right = 0.5;     // y_B: 0.25 m per metre
  dc::LandingLaw law(params);
  // 0.3 m ahead at 3 m: in view down to 0.3 / 0.125 = 2.4 m, and no lower.
  dc::LandingOutput out = law.update(input(0.3, 0.0, 0.0, 3.0));
  EXPECT_NEAR(out.altitude_setpoint_m, 2.4, 1e-12);
  EXPECT_TRUE(out.view_floor);
  EXPECT_LT(out.command.vertical_speed_mps, 0.0);
  // The same offset across the frame's wider side: 0.3 / 0.25 = 1.2 m.
  law.reset();
  EXPECT_NEAR(law.update(input(0.0, 0.3, 0.0, 3.0)).altitude_setpoint_m, 1.2, 1e-12);
  // Lower than that already: it holds where it is, it does not climb.
  law.reset();
  out = law.update(input(0.3, 0.0, 0.0, 1.5));
  EXPECT_NEAR(out.altitude_setpoint_m, 1.5, 1e-12);
  EXPECT_NEAR(out.command.vertical_speed_mps, 0.0, 1e-12);
  // Centred: the hover altitude c, as without the floor.
  law.reset();
  out = law.update(input(0.02, 0.0, 0.0, 3.0));
  EXPECT_DOUBLE_EQ(out.altitude_setpoint_m, 1.0);
  EXPECT_FALSE(out.view_floor);
  // Landing (descending) keeps the paper's planner: z_d = c - q t whatever the offset.
  law.reset();
  EXPECT_DOUBLE_EQ(law.update(input(0.3, 0.0, 0.0, 1.0, true, 0.0)).altitude_setpoint_m, 1.0);
  EXPECT_LT(law.update(input(0.3, 0.0, 0.0, 1.0, true, 1.0)).altitude_setpoint_m, 1.0);
  // Off (the paper's planner): c.
  dc::LandingParams paper_params;
  paper_params.view_fraction = 0.0;
  dc::LandingLaw paper(paper_params);
  EXPECT_DOUBLE_EQ(paper.update(input(0.3, 0.0, 0.0, 3.0)).altitude_setpoint_m, 1.0);
  // Bad values name the field.
  params.view_fraction = 1.5;
  std::string why;
  EXPECT_FALSE(params.isValid(&why));
  EXPECT_NE(why.find("view_fraction"), std::string::npos) << why;
  params.view_fraction = 0.5;
  params.view_half_tan_forward = 0.0;
  EXPECT_FALSE(params.isValid(&why));
  EXPECT_NE(why.find("view_half_tan_forward"), std::string::npos) << why;
}

TEST(LandingLaw, LandPlannerDescendsAtQFromTheFirstDescendingStep) {
  dc::LandingParams params;
  params.descent_rate_mps = 0.2;
  dc::LandingLaw law(params);
  // Hovering for a while: z_d = c.
  for (int i = 0; i < 10; ++i) {
    EXPECT_DOUBLE_EQ(law.update(input(0, 0, 0, 1.0, false, 10.0 + i * kDt)).altitude_setpoint_m,
                     1.0);
  }
  // Landing from t = 20 s: z_d = c - q (t - 20).
  EXPECT_DOUBLE_EQ(law.update(input(0, 0, 0, 1.0, true, 20.0)).altitude_setpoint_m, 1.0);
  const dc::LandingOutput out = law.update(input(0, 0, 0, 1.0, true, 22.0));
  EXPECT_NEAR(out.altitude_setpoint_m, 1.0 - 0.2 * 2.0, 1e-9);
  EXPECT_LT(out.command.vertical_speed_mps, 0.0);
  // Far along: never below 0.
  EXPECT_DOUBLE_EQ(law.update(input(0, 0, 0, 0.5, true, 40.0)).altitude_setpoint_m, 0.0);
  // Back to hover, then landing again restarts the ramp.
  law.update(input(0, 0, 0, 0.5, false, 41.0));
  EXPECT_DOUBLE_EQ(law.update(input(0, 0, 0, 0.5, true, 42.0)).altitude_setpoint_m, 1.0);
}

TEST(LandingLaw, RequestsLandAtTheCommitHeightOnlyWhileDescending) {
  dc::LandingLaw law;
  EXPECT_FALSE(law.update(input(0, 0, 0, 0.30, true, 1.0)).land_requested);
  EXPECT_TRUE(law.update(input(0, 0, 0, 0.25, true, 1.05)).land_requested);
  law.reset();
  EXPECT_FALSE(law.update(input(0, 0, 0, 0.20, false, 2.0)).land_requested);
  dc::LandingInput no_altitude = input(0, 0, 0, 0.2, true, 3.0);
  no_altitude.altitude_valid = false;
  EXPECT_FALSE(law.update(no_altitude).land_requested);
}

TEST(LandingLaw, OutputsAreSaturated) {
  dc::LandingParams params;
  params.view_fraction = 0.0;  // the planner's c, not the view floor: full descent
  dc::LandingLaw law(params);
  const dc::LandingOutput out = law.update(input(10.0, -10.0, 80 * kDeg, 9.0));
  EXPECT_DOUBLE_EQ(std::fabs(out.command.pitch_rad), params.x.output_limit);
  EXPECT_DOUBLE_EQ(std::fabs(out.command.roll_rad), params.y.output_limit);
  EXPECT_DOUBLE_EQ(out.command.yaw_rate_radps, -params.yaw.output_limit);
  EXPECT_DOUBLE_EQ(out.command.vertical_speed_mps, -params.altitude.output_limit);
}

TEST(LandingLaw, PositionIntegralDoesNotWindUpWhileSaturated) {
  dc::LandingParams params;
  params.x = dc::PidGains{0.12, 0.1, 0.0, 0.2, 0.2, 0.0};
  dc::LandingLaw law(params);
  for (int i = 0; i < 400; ++i) {
    EXPECT_DOUBLE_EQ(law.update(input(5.0, 0.0)).command.pitch_rad, -0.2);  // 20 s saturated
  }
  // The H now slightly behind: the pitch reverses at once instead of unwinding an integral.
  EXPECT_GT(law.update(input(-0.1, 0.0)).command.pitch_rad, 0.0);
}

TEST(LandingLaw, HoldsWithoutAPositionOrYaw) {
  dc::LandingLaw law;
  dc::LandingInput in = input(0.5, 0.5, 0.2, 1.3);
  in.position_valid = false;
  dc::LandingOutput out = law.update(in);
  EXPECT_EQ(out.command.roll_rad, 0.0);
  EXPECT_EQ(out.command.pitch_rad, 0.0);
  EXPECT_EQ(out.command.yaw_rate_radps, 0.0);
  EXPECT_LT(out.command.vertical_speed_mps, 0.0);  // the altitude is still held
  in = input(0.5, 0.5, 0.2, 1.0);
  in.yaw_valid = false;
  EXPECT_EQ(law.update(in).command.pitch_rad, 0.0);
  in = input(std::nan(""), 0.5, 0.2, std::nan(""));
  out = law.update(in);
  EXPECT_TRUE(out.command.isFinite());
  EXPECT_EQ(out.command.vertical_speed_mps, 0.0);
}

TEST(LandingLaw, ResetForgetsThePlannerAndTheIntegrals) {
  dc::LandingLaw law;
  for (int i = 0; i < 100; ++i)
    law.update(input(0.5, 0.5, 0.0, 0.9, true, i * kDt));
  law.reset();
  const dc::LandingOutput out = law.update(input(0.0, 0.0, 0.0, 1.0, true, 100.0));
  EXPECT_DOUBLE_EQ(out.altitude_setpoint_m, 1.0);
  EXPECT_NEAR(out.command.pitch_rad, 0.0, 1e-12);
  EXPECT_NEAR(out.command.roll_rad, 0.0, 1e-12);
  EXPECT_NEAR(out.command.vertical_speed_mps, 0.0, 1e-12);
}

TEST(LandingLaw, ParametersAreValidatedByTheirNames) {
  std::string why;
  EXPECT_TRUE(dc::LandingParams().isValid(&why)) << why;
  dc::LandingParams p;
  p.y.kd = -0.1;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("y_kd", 0), 0u) << why;
  p = dc::LandingParams();
  p.descent_rate_mps = 0.0;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("descent_rate_mps", 0), 0u) << why;
  EXPECT_THROW(dc::LandingLaw{p}, std::invalid_argument);
}
