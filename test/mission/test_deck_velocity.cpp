// The deck's velocity (deck_velocity.h): learnt from the flow and the relative velocity while the
// platform is far enough ahead, through noise; the feedforward lean that keeps pace with it.
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "deck_landing/mission/deck_velocity.h"

namespace dm = deck_landing::mission;

namespace {

constexpr double kDt = 1.0 / 30.0;  // an estimate per frame [s]

// A drone closing on a deck under way: its own velocity over the ground and the platform's
// relative to it sum to the deck's; both come with white noise of noise_mps per axis.
dm::DeckVelocitySample sampleOf(const Eigen::Vector2d& deck_mps, const Eigen::Vector2d& drone_mps,
                                double distance_m, double noise_mps, std::mt19937* rng) {
  std::normal_distribution<double> noise(0.0, noise_mps);
  dm::DeckVelocitySample s;
  s.dt_s = kDt;
  s.drone_velocity_local_mps = drone_mps + Eigen::Vector2d(noise(*rng), noise(*rng));
  s.relative_velocity_local_mps = deck_mps - drone_mps + Eigen::Vector2d(noise(*rng), noise(*rng));
  s.platform_distance_m = distance_m;
  s.track_age_s = 10.0;
  return s;
}

}  // namespace

TEST(DeckVelocity, LearnsADeckUnderWayThroughNoiseWhileTheDroneAccelerates) {
  dm::DeckVelocityEstimate estimate;
  std::mt19937 rng(7);
  const Eigen::Vector2d deck(1.0, 0.4);
  for (int i = 0; i < 300; ++i) {  // 10 s: the drone speeds up from rest toward 1.5 m/s north
    const Eigen::Vector2d drone(1.5 * (1.0 - std::exp(-i * kDt / 2.0)), 0.0);
    ASSERT_TRUE(estimate.learn(sampleOf(deck, drone, 3.0, 0.15, &rng)));
  }
  ASSERT_TRUE(estimate.valid());
  EXPECT_LT((estimate.velocityInLocal() - deck).norm(), 0.08) << estimate.velocityInLocal();
}

TEST(DeckVelocity, CountsOnlyOnceLearntLongEnough) {
  dm::DeckVelocityParams params;
  params.min_learning_s = 1.0;
  dm::DeckVelocityEstimate estimate(params);
  std::mt19937 rng(1);
  EXPECT_FALSE(estimate.valid());
  EXPECT_EQ(estimate.feedforwardLeanInLocal(), Eigen::Vector2d::Zero());
  for (int i = 0; i < 15; ++i)  // half a second
    estimate.learn(sampleOf(Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d::Zero(), 3.0, 0.0, &rng));
  EXPECT_FALSE(estimate.valid());
  EXPECT_EQ(estimate.feedforwardLeanInLocal(), Eigen::Vector2d::Zero());
  for (int i = 0; i < 20; ++i)
    estimate.learn(sampleOf(Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d::Zero(), 3.0, 0.0, &rng));
  EXPECT_TRUE(estimate.valid());
  estimate.reset();
  EXPECT_FALSE(estimate.valid());
  EXPECT_EQ(estimate.velocityInLocal(), Eigen::Vector2d::Zero());
}

TEST(DeckVelocity, KeepsWhatItLearntOnceThePlatformIsNear) {
  dm::DeckVelocityEstimate estimate;
  std::mt19937 rng(3);
  for (int i = 0; i < 120; ++i)
    estimate.learn(sampleOf(Eigen::Vector2d(0.0, 1.2), Eigen::Vector2d::Zero(), 2.5, 0.0, &rng));
  // Over the deck the flow is the drone's over the deck: the sum says the deck stands still.
  dm::DeckVelocitySample over_deck;
  over_deck.dt_s = kDt;
  over_deck.platform_distance_m = 0.4;
  for (int i = 0; i < 120; ++i)
    EXPECT_FALSE(estimate.learn(over_deck));
  EXPECT_NEAR(estimate.velocityInLocal().y(), 1.2, 1e-9);
  EXPECT_TRUE(estimate.valid());
}

TEST(DeckVelocity, WaitsForANewTrackToSettle) {
  dm::DeckVelocityEstimate estimate;
  std::mt19937 rng(4);
  dm::DeckVelocitySample young =
      sampleOf(Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d::Zero(), 3.0, 0.0, &rng);
  young.track_age_s = 0.2;
  young.relative_velocity_local_mps.setZero();  // a new track's velocity starts at zero
  EXPECT_FALSE(estimate.learn(young));
  young.track_age_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(estimate.learn(young));
  EXPECT_EQ(estimate.velocityInLocal(), Eigen::Vector2d::Zero());
}

TEST(DeckVelocity, IgnoresNonFiniteAndImplausibleSamples) {
  dm::DeckVelocityEstimate estimate;
  std::mt19937 rng(5);
  for (int i = 0; i < 60; ++i)
    estimate.learn(sampleOf(Eigen::Vector2d(0.5, 0.0), Eigen::Vector2d::Zero(), 2.0, 0.0, &rng));
  const Eigen::Vector2d before = estimate.velocityInLocal();
  dm::DeckVelocitySample bad =
      sampleOf(Eigen::Vector2d(0.5, 0.0), Eigen::Vector2d::Zero(), 2.0, 0.0, &rng);
  bad.relative_velocity_local_mps.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(estimate.learn(bad));
  bad.relative_velocity_local_mps.x() = 40.0;  // a glitch, no deck's speed
  EXPECT_FALSE(estimate.learn(bad));
  bad.relative_velocity_local_mps.x() = 0.5;
  bad.platform_distance_m = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(estimate.learn(bad));
  EXPECT_EQ(estimate.velocityInLocal(), before);
}

TEST(DeckVelocity, TheFeedforwardIsTheDragsLeanTowardTheDecksVelocity) {
  dm::DeckVelocityParams params;
  params.feedforward_drag_per_s = 0.58;
  dm::DeckVelocityEstimate estimate(params);
  std::mt19937 rng(2);
  for (int i = 0; i < 60; ++i)
    estimate.learn(sampleOf(Eigen::Vector2d(0.0, -1.5), Eigen::Vector2d::Zero(), 2.0, 0.0, &rng));
  const Eigen::Vector2d lean = estimate.feedforwardLeanInLocal(9.81);
  // Steady flight at 1.5 m/s west against linear drag: g tan(theta) = c v.
  EXPECT_NEAR(lean.x(), 0.0, 1e-12);
  EXPECT_NEAR(lean.y(), -std::atan(0.58 * 1.5 / 9.81), 1e-9);

  params.feedforward_drag_per_s = 0.0;  // the feedforward off: the estimate is still learnt
  dm::DeckVelocityEstimate off(params);
  for (int i = 0; i < 60; ++i)
    off.learn(sampleOf(Eigen::Vector2d(0.0, -1.5), Eigen::Vector2d::Zero(), 2.0, 0.0, &rng));
  EXPECT_TRUE(off.valid());
  EXPECT_EQ(off.feedforwardLeanInLocal(), Eigen::Vector2d::Zero());
}

TEST(DeckVelocity, RejectsInvalidParametersByName) {
  const auto why_of = [](dm::DeckVelocityParams p) {
    std::string why;
    EXPECT_FALSE(p.isValid(&why));
    return why;
  };
  dm::DeckVelocityParams p;
  p.time_constant_s = 0.0;
  EXPECT_NE(why_of(p).find("time_constant_s"), std::string::npos);
  p = dm::DeckVelocityParams();
  p.feedforward_drag_per_s = -0.1;
  EXPECT_NE(why_of(p).find("feedforward_drag_per_s"), std::string::npos);
  p = dm::DeckVelocityParams();
  p.learn_beyond_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(why_of(p).find("learn_beyond_m"), std::string::npos);
  p = dm::DeckVelocityParams();
  p.max_speed_mps = 0.0;
  EXPECT_NE(why_of(p).find("max_speed_mps"), std::string::npos);
  EXPECT_THROW(dm::DeckVelocityEstimate{p}, std::invalid_argument);
}
