// VelocityHold: a PI loop on the firmware's flow velocity keeps a turning, climbing drone still
// in a steady wind; the lean kept from one hold to the next, in L through a turn and a re-fixed
// yaw; bad input.
#include <cmath>
#include <deque>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "deck_landing/control/velocity_hold.h"

namespace dc = deck_landing::control;

namespace {

constexpr double kG = 9.81;

// An AR.Drone-like point mass (mass 0.42 kg, drag 0.244 N s/m: tum_ardrone's identified model) in
// a steady wind, in L (north, east). The attitude follows the command after a 0.1 s link delay
// with a 0.1 s time constant; the drone turns at `yaw_rate`.
struct ToyDrone {
  Eigen::Vector2d position = Eigen::Vector2d::Zero(), velocity = Eigen::Vector2d::Zero();
  Eigen::Vector2d wind{0.0, 3.0};  // toward the east [m/s]
  double roll = 0.0, pitch = 0.0, yaw = 0.3, yaw_rate = 0.35;
  std::deque<dc::AttitudeSetpoint> link = std::deque<dc::AttitudeSetpoint>(2);

  Eigen::Vector2d levelVelocity() const {  // L -> level body
    return Eigen::Vector2d(std::cos(yaw) * velocity.x() + std::sin(yaw) * velocity.y(),
                           -std::sin(yaw) * velocity.x() + std::cos(yaw) * velocity.y());
  }
  void step(double dt, const dc::AttitudeSetpoint& command) {
    link.push_back(command);
    const dc::AttitudeSetpoint flown = link.front();
    link.pop_front();
    const double a = 1.0 - std::exp(-dt / 0.1);
    roll += a * (flown.roll_rad - roll);
    pitch += a * (flown.pitch_rad - pitch);
    const Eigen::Vector2d accel_body(-kG * pitch, kG * roll);
    const Eigen::Vector2d accel(std::cos(yaw) * accel_body.x() - std::sin(yaw) * accel_body.y(),
                                std::sin(yaw) * accel_body.x() + std::cos(yaw) * accel_body.y());
    velocity += dt * (accel - 0.244 / 0.42 * (velocity - wind));
    position += dt * velocity;
    yaw = std::remainder(yaw + yaw_rate * dt, 2.0 * M_PI);
  }
};

}  // namespace

TEST(VelocityHold, KeepsATurningDroneStillInASteadyWind) {
  const double dt = 0.05;
  ToyDrone held;
  dc::VelocityHold hold;
  double worst_m = 0.0;
  for (double t = 0.0; t < 60.0; t += dt) {
    held.step(dt, hold.update(dt, held.levelVelocity(), held.yaw));
    worst_m = std::max(worst_m, held.position.norm());
  }
  // The wind blows it off until the integral holds the lean against it: it settles downwind by
  // that lean / ki (the drag's tilt, atan(0.244 * 3 / (0.42 * g)) = 0.18 rad, over 0.15 rad/m).
  const double lean_rad = std::atan(0.244 * 3.0 / (0.42 * kG));
  EXPECT_LT(held.velocity.norm(), 0.05);
  EXPECT_NEAR(held.position.y(), lean_rad / dc::VelocityHoldParams().ki_rad_per_m, 0.1);
  EXPECT_NEAR(held.position.x(), 0.0, 0.1);
  EXPECT_LT(worst_m, 1.5);
  // Level, the same drone goes with the wind.
  ToyDrone level;
  for (double t = 0.0; t < 60.0; t += dt)
    level.step(dt, dc::AttitudeSetpoint());
  EXPECT_GT(level.position.norm(), 100.0);
}

TEST(VelocityHold, KeepsItsLeanFromOneHoldToTheNextAndThroughATurn) {
  dc::VelocityHoldParams p;
  p.kp_rad_per_mps = 0.0;
  p.ki_rad_per_m = 0.1;
  dc::VelocityHold hold(p);
  // Facing north, drifting east for 1.8 s at 1 m/s: the integral leans west by 0.18 rad.
  for (int i = 0; i < 36; ++i)
    hold.update(0.05, Eigen::Vector2d(0.0, 1.0), 0.0);
  dc::AttitudeSetpoint now = hold.update(0.05, Eigen::Vector2d::Zero(), 0.0);
  EXPECT_NEAR(now.roll_rad, -0.18, 1e-9);
  // Between holds the drone turns to face west (in steps: a turn): the lean to the west is then a
  // pitch down, and the next hold starts from it.
  for (double yaw = 0.0; yaw > -M_PI_2;) {
    yaw = std::max(-M_PI_2, yaw - 0.05);
    hold.followHeading(yaw);
  }
  now = hold.update(0.05, Eigen::Vector2d::Zero(), -M_PI_2);
  EXPECT_NEAR(now.pitch_rad, -0.18, 1e-9);
  EXPECT_NEAR(now.roll_rad, 0.0, 1e-9);
  // A re-fixed yaw (a 1 rad step, the drone has not turned): the lean stays put in B.
  hold.followHeading(-M_PI_2 + 1.0);
  const dc::AttitudeSetpoint fixed = hold.update(0.05, Eigen::Vector2d::Zero(), -M_PI_2 + 1.0);
  EXPECT_NEAR(fixed.pitch_rad, now.pitch_rad, 1e-9);
  EXPECT_NEAR(fixed.roll_rad, now.roll_rad, 1e-9);
  hold.reset();
  EXPECT_EQ(hold.integralLeanInLocal().norm(), 0.0);
}

TEST(VelocityHold, OnlyAHoldThatBeganSlowlyLearnsTheWindsLean) {
  const double dt = 0.05;
  // Still air, a drone coming in at 2 m/s (an approach interrupted): the hold brakes it and swings
  // it back to where the hold began; none of that lean is the wind's.
  ToyDrone braked;
  braked.wind.setZero();
  braked.yaw_rate = 0.0;
  braked.velocity = Eigen::Vector2d(2.0 * std::cos(braked.yaw), 2.0 * std::sin(braked.yaw));
  dc::VelocityHold hold;
  hold.startHold(braked.levelVelocity());
  double largest_wind_lean_rad = 0.0;
  for (double t = 0.0; t < 30.0; t += dt) {
    braked.step(dt, hold.update(dt, braked.levelVelocity(), braked.yaw));
    largest_wind_lean_rad = std::max(largest_wind_lean_rad, hold.windLeanInLocal().norm());
  }
  EXPECT_LT(braked.velocity.norm(), 0.05);
  EXPECT_EQ(largest_wind_lean_rad, 0.0);
  // In the 3 m/s wind of the first test, the estimate finds the drag's tilt once the drone holds.
  ToyDrone windy;
  windy.yaw_rate = 0.0;
  dc::VelocityHold learner;
  learner.startHold(windy.levelVelocity());
  for (double t = 0.0; t < 60.0; t += dt)
    windy.step(dt, learner.update(dt, windy.levelVelocity(), windy.yaw));
  const double lean_rad = std::atan(0.244 * 3.0 / (0.42 * kG));
  EXPECT_NEAR(learner.windLeanInLocal().x(), 0.0, 0.01);
  EXPECT_NEAR(learner.windLeanInLocal().y(), -lean_rad, 0.01);  // leaning west, into the wind
  // The same hold begun over the deck (a go-around): the flow is over a surface that may move,
  // and the lean is not the wind's alone. It holds as before and learns nothing.
  ToyDrone over_deck;
  over_deck.yaw_rate = 0.0;
  dc::VelocityHold deck_hold;
  deck_hold.startHold(over_deck.levelVelocity(), /*over_ground=*/false);
  for (double t = 0.0; t < 60.0; t += dt)
    over_deck.step(dt, deck_hold.update(dt, over_deck.levelVelocity(), over_deck.yaw));
  EXPECT_LT(over_deck.velocity.norm(), 0.05);
  EXPECT_EQ(deck_hold.windLeanInLocal().norm(), 0.0);
}

TEST(VelocityHold, BrakesAgainstTheVelocityWithinItsBound) {
  dc::VelocityHoldParams p;
  p.kp_rad_per_mps = 0.1;
  p.ki_rad_per_m = 0.0;
  dc::VelocityHold hold(p);
  // Moving forward at 1 m/s: nose up; moving right: roll left.
  dc::AttitudeSetpoint c = hold.update(0.05, Eigen::Vector2d(1.0, 0.0), 0.0);
  EXPECT_NEAR(c.pitch_rad, 0.1, 1e-12);
  EXPECT_NEAR(c.roll_rad, 0.0, 1e-12);
  c = hold.update(0.05, Eigen::Vector2d(0.0, 1.0), 0.0);
  EXPECT_NEAR(c.roll_rad, -0.1, 1e-12);
  c = hold.update(0.05, Eigen::Vector2d(10.0, 10.0), 0.0);
  EXPECT_NEAR(std::hypot(c.roll_rad, c.pitch_rad), p.max_tilt_rad, 1e-12);
  EXPECT_EQ(c.yaw_rate_radps, 0.0);
  EXPECT_EQ(c.vertical_speed_mps, 0.0);
}

TEST(VelocityHold, IgnoresBadInputAndRejectsBadParameters) {
  dc::VelocityHold hold;
  const dc::AttitudeSetpoint good = hold.update(0.05, Eigen::Vector2d(0.1, 0.0), 0.0);
  for (const auto& v : {Eigen::Vector2d(NAN, 0.0), Eigen::Vector2d(0.0, INFINITY)}) {
    const dc::AttitudeSetpoint c = hold.update(0.05, v, 0.0);
    EXPECT_EQ(c.roll_rad, good.roll_rad);
    EXPECT_EQ(c.pitch_rad, good.pitch_rad);
  }
  EXPECT_EQ(hold.update(NAN, Eigen::Vector2d::Zero(), 0.0).roll_rad, good.roll_rad);
  EXPECT_EQ(hold.update(0.05, Eigen::Vector2d::Zero(), NAN).roll_rad, good.roll_rad);
  EXPECT_TRUE(hold.integralLeanInLocal().allFinite());
  for (auto field :
       {&dc::VelocityHoldParams::kp_rad_per_mps, &dc::VelocityHoldParams::ki_rad_per_m,
        &dc::VelocityHoldParams::max_tilt_rad, &dc::VelocityHoldParams::yaw_jump_rad}) {
    dc::VelocityHoldParams p;
    p.*field = -1.0;
    std::string why;
    EXPECT_FALSE(p.isValid(&why));
    EXPECT_THROW(dc::VelocityHold bad(p), std::invalid_argument);
  }
}
