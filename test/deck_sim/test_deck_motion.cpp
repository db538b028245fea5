// Deck motion models: the emulator's Eq. 13 bounds, its heave and tilt limits over a long run, the
// plane through the three servo points; the ship's sums of sinusoids and forward speed.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "deck_sim/deck_motion.h"

using deck_sim::DeckState;
using deck_sim::EmulatorDeck;
using deck_sim::EmulatorParams;
using deck_sim::ShipDeck;
using deck_sim::ShipParams;
using deck_sim::Sinusoid;

namespace {
constexpr double kDeg = M_PI / 180.0;
}

TEST(EmulatorDeck, ServoHeightsFollowEq13AndStayInRange) {
  EmulatorParams params;
  // Set-points that overshoot both ends of the servo's range: they must saturate.
  params.servos = {{{0.05, 3.0, 0.0}, {0.045, 4.1, 1.0}, {0.02, 2.3, 2.0}}};
  ASSERT_TRUE(params.isValid());
  const EmulatorDeck deck(params, Eigen::Vector3d::Zero(), 0.0);
  const double l = params.arm_length_m, d = params.joint_offset_m, beta = std::asin(d / l);
  double min_h = 1.0, max_h = -1.0;
  for (double t = 0.0; t < 60.0; t += 0.01) {
    const auto alpha = deck.servoAnglesAt(t);
    const auto h = deck.servoHeightsAt(t);
    for (int i = 0; i < 3; ++i) {
      ASSERT_GE(alpha[i], beta - 1e-12);
      ASSERT_LE(alpha[i], M_PI_2 + 1e-12);
      ASSERT_NEAR(h[i], l * std::sin(alpha[i]) - d, 1e-12);  // Eq. 13
      ASSERT_GE(h[i], -1e-12);
      ASSERT_LE(h[i], 0.06 + 1e-12);
      min_h = std::min(min_h, h[i]);
      max_h = std::max(max_h, h[i]);
    }
  }
  // The overshooting set-points reach both ends: 0 cm (alpha = beta) and 6 cm (alpha = pi/2).
  EXPECT_NEAR(min_h, 0.0, 1e-9);
  EXPECT_NEAR(max_h, 0.06, 1e-9);
}

TEST(EmulatorDeck, HeaveAtMostSixCmAndTiltAtMostTenDegreesOverALongRun) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> amplitude(0.0, 0.05), period(1.0, 8.0), phase(0.0, 6.3);
  double max_tilt = 0.0, max_heave = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    EmulatorParams params;
    for (Sinusoid& s : params.servos)
      s = {amplitude(rng), period(rng), phase(rng)};
    const Eigen::Vector3d rest(0.3, -0.2, 0.0);
    const EmulatorDeck deck(params, rest, 0.4);
    for (double t = 0.0; t < 600.0; t += 0.02) {
      const Eigen::Isometry3d pose = deck.poseAt(t);
      const double heave = pose.translation().z() - rest.z();
      ASSERT_GE(heave, -1e-12);
      ASSERT_LE(heave, 0.06 + 1e-12);
      // The H centre moves only vertically: the servos push the plate up and down.
      ASSERT_NEAR((pose.translation() - rest).head<2>().norm(), 0.0, 1e-12);
      const double tilt = deck_sim::deckTiltRad(pose);
      ASSERT_LE(tilt, 10.0 * kDeg);
      max_tilt = std::max(max_tilt, tilt);
      max_heave = std::max(max_heave, heave);
    }
  }
  // The random set-points use most of the range (not a vacuous bound).
  EXPECT_GT(max_tilt, 5.0 * kDeg);
  EXPECT_GT(max_heave, 0.04);
}

TEST(EmulatorDeck, TheSteepestPlaneIsAboutTenDegrees) {
  // One servo at 0 cm and two at 6 cm: the slope over the triangle's height (34.6 cm), 9.8 deg.
  EmulatorParams params;
  params.mean_height_m = 0.03;
  params.servos = {{{-0.05, 1e6, M_PI_2}, {0.05, 1e6, M_PI_2}, {0.05, 1e6, M_PI_2}}};
  const EmulatorDeck deck(params, Eigen::Vector3d::Zero(), 0.0);
  const auto h = deck.servoHeightsAt(0.0);
  EXPECT_NEAR(h[0], 0.0, 1e-9);
  EXPECT_NEAR(h[1], 0.06, 1e-9);
  const double expected = std::atan(0.06 / (0.40 * std::sqrt(3.0) / 2.0));
  EXPECT_NEAR(deck_sim::deckTiltRad(deck.poseAt(0.0)), expected, 1e-9);
  EXPECT_NEAR(expected / kDeg, 9.83, 0.01);
  EXPECT_NEAR(deck.poseAt(0.0).translation().z(), 0.04, 1e-9);  // the mean of 0, 6 and 6 cm
}

TEST(EmulatorDeck, ThePlateIsThePlaneThroughTheThreeServoPoints) {
  EmulatorParams params;
  const EmulatorDeck deck(params, Eigen::Vector3d(1.0, 2.0, 0.1), -0.7);
  for (double t = 0.0; t < 20.0; t += 0.37) {
    const Eigen::Isometry3d pose = deck.poseAt(t);
    for (const Eigen::Vector3d& p : deck.servoPointsAt(t)) {
      const Eigen::Vector3d in_deck = pose.inverse() * p;
      ASSERT_NEAR(in_deck.z(), 0.0, 1e-12);  // on the plate
      // and 40 / sqrt(3) cm from the H centre, up to the cosine of the tilt
      ASSERT_NEAR(in_deck.head<2>().norm(), 0.4 / std::sqrt(3.0), 0.4 / std::sqrt(3.0) * 0.016);
    }
  }
}

TEST(EmulatorDeck, VelocitiesMatchTheMotion) {
  const EmulatorDeck deck(EmulatorParams(), Eigen::Vector3d::Zero(), 0.0);
  const double t = 3.3, h = 1e-3;
  const DeckState state = deck.stateAt(t);
  const double vz =
      (deck.poseAt(t + h).translation().z() - deck.poseAt(t - h).translation().z()) / (2 * h);
  EXPECT_NEAR(state.linear_velocity_mps.z(), vz, 1e-5);
  EXPECT_GT(state.angular_velocity_radps.norm(), 1e-3);  // the default servos rock the plate
}

TEST(PadYaw, PadAngleTurnsTheBarsClockwiseFromNorth) {
  const Eigen::Vector3d bars =
      deck_sim::padYawRotation(M_PI_2) * deck_sim::padPointInDeck({1.0, 0.0});
  EXPECT_TRUE(bars.isApprox(Eigen::Vector3d(1.0, 0.0, 0.0), 1e-12)) << bars.transpose();  // east
  const Eigen::Vector3d bars0 =
      deck_sim::padYawRotation(0.0) * deck_sim::padPointInDeck({1.0, 0.0});
  EXPECT_TRUE(bars0.isApprox(Eigen::Vector3d(0.0, 1.0, 0.0), 1e-12));  // north
}

TEST(StationaryDeck, NeverMoves) {
  const deck_sim::StationaryDeck deck(Eigen::Vector3d(0.1, 0.2, 0.3), 0.5);
  const DeckState s = deck.stateAt(12.0);
  EXPECT_TRUE(s.pose.isApprox(deck.poseAt(0.0)));
  EXPECT_EQ(s.linear_velocity_mps.norm(), 0.0);
  EXPECT_NEAR(deck_sim::deckTiltRad(s.pose), 0.0, 1e-12);
}

TEST(ShipDeck, SumsOfSinusoidsAndForwardSpeed) {
  ShipParams params;
  params.heave = {{0.5, 8.0, 0.0}, {0.2, 5.0, 1.0}};
  params.roll = {{0.05, 10.0, 0.3}};
  params.pitch = {{0.02, 7.0, 0.0}};
  params.forward_speed_mps = 3.0;
  ASSERT_TRUE(params.isValid());
  const ShipDeck ship(params, Eigen::Vector3d(0, 0, 0), M_PI_2);  // sailing east
  const double t = 2.7;
  const Eigen::Isometry3d pose = ship.poseAt(t);
  const double heave =
      0.5 * std::sin(2 * M_PI * t / 8.0) + 0.2 * std::sin(2 * M_PI * t / 5.0 + 1.0);
  EXPECT_NEAR(pose.translation().z(), heave, 1e-12);
  EXPECT_NEAR(pose.translation().x(), 3.0 * t, 1e-12);
  EXPECT_NEAR(pose.translation().y(), 0.0, 1e-12);
  const DeckState state = ship.stateAt(t);
  EXPECT_NEAR(state.linear_velocity_mps.x(), 3.0, 1e-6);
  // With no pitch at this instant... roll and pitch combine into the tilt.
  const double roll = 0.05 * std::sin(2 * M_PI * t / 10.0 + 0.3),
               pitch = 0.02 * std::sin(2 * M_PI * t / 7.0);
  const double expected_cos_tilt = std::cos(roll) * std::cos(pitch);
  EXPECT_NEAR(std::cos(deck_sim::deckTiltRad(pose)), expected_cos_tilt, 1e-9);
  // Roll turns about the forward axis (east): the forward axis stays horizontal under roll alone.
  ShipParams roll_only;
  roll_only.roll = {{0.1, 10.0, M_PI_2}};
  const Eigen::Isometry3d rolled = ShipDeck(roll_only, Eigen::Vector3d::Zero(), M_PI_2).poseAt(0.0);
  const Eigen::Vector3d forward = rolled.linear() * deck_sim::padPointInDeck({1.0, 0.0});
  EXPECT_NEAR(forward.z(), 0.0, 1e-12);
  EXPECT_NEAR(deck_sim::deckTiltRad(rolled), 0.1, 1e-12);
}

TEST(DeckParams, InvalidFieldsAreNamed) {
  EmulatorParams e;
  e.joint_offset_m = 0.08;
  std::string why;
  EXPECT_FALSE(e.isValid(&why));
  EXPECT_NE(why.find("joint_offset_m"), std::string::npos) << why;
  e = EmulatorParams();
  e.servos[2].period_s = 0.0;
  EXPECT_FALSE(e.isValid(&why));
  EXPECT_NE(why.find("servos[2].period_s"), std::string::npos) << why;
  ShipParams s;
  s.heave = {{0.1, -1.0, 0.0}};
  EXPECT_FALSE(s.isValid(&why));
  EXPECT_NE(why.find("heave[0].period_s"), std::string::npos) << why;
}
