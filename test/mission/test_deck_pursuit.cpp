// DeckPursuit: the flight toward where a deck that ran out of view now is.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "deck_landing/mission/deck_pursuit.h"

namespace dm = deck_landing::mission;
using Eigen::Vector2d;

TEST(DeckPursuit, FliesTowardThePredictedDeckFasterThanTheDeck) {
  dm::DeckPursuitParams p;
  dm::DeckPursuit pursuit(p);
  // Seen 3 m north at t = 10 s, steaming north at 1 m/s; the pursuit begins half a second later.
  pursuit.begin(10.5, 10.0, 1.0, Vector2d(3.0, 0.0), Vector2d(1.0, 0.0));
  ASSERT_TRUE(pursuit.active(10.5));
  EXPECT_TRUE(pursuit.predictedDeckInLocal(12.0).isApprox(Vector2d(5.0, 0.0)));
  const dm::DeckPursuitCommand c = pursuit.update(12.0, Vector2d(1.0, 0.0), 0.0);
  // v = v_deck + k (p_deck - p_drone) = 1 + 1 * 4, capped at the most.
  EXPECT_NEAR(c.velocity_local_mps.x(), p.max_speed_mps, 1e-9);
  EXPECT_NEAR(c.velocity_local_mps.y(), 0.0, 1e-9);
  EXPECT_NEAR(c.yaw_rate_radps, 0.0, 1e-9);  // facing it
  // Caught up: the deck's own velocity.
  const dm::DeckPursuitCommand level = pursuit.update(12.0, Vector2d(5.0, 0.0), 0.0);
  EXPECT_TRUE(level.velocity_local_mps.isApprox(Vector2d(1.0, 0.0)));
}

TEST(DeckPursuit, TurnsTowardTheDecksBearing) {
  dm::DeckPursuit pursuit;
  pursuit.begin(0.0, 0.0, 1.0, Vector2d(0.0, 2.0), Vector2d(0.0, 0.5));  // 2 m east, steaming east
  const dm::DeckPursuitCommand c = pursuit.update(0.1, Vector2d::Zero(), 0.0);  // facing north
  EXPECT_GT(c.yaw_rate_radps, 0.0);  // turn right (clockwise), toward the east
  EXPECT_NEAR(c.yaw_rate_radps, dm::DeckPursuitParams().heading_gain_per_s * M_PI_2, 1e-9);
  EXPECT_GT(c.velocity_local_mps.y(), 0.0);
}

TEST(DeckPursuit, EndsAfterItsDurationOrWhenEnded) {
  dm::DeckPursuitParams p;
  p.duration_s = 2.0;
  dm::DeckPursuit pursuit(p);
  EXPECT_FALSE(pursuit.active(0.0));  // never begun
  pursuit.begin(1.0, 1.0, 1.0, Vector2d(1.0, 0.0), Vector2d(0.5, 0.0));
  EXPECT_TRUE(pursuit.active(2.9));
  EXPECT_FALSE(pursuit.active(3.0));
  EXPECT_TRUE(pursuit.update(3.5, Vector2d::Zero(), 0.0).velocity_local_mps.isZero());
  pursuit.begin(4.0, 4.0, 1.0, Vector2d(1.0, 0.0), Vector2d(0.5, 0.0));
  pursuit.end();
  EXPECT_FALSE(pursuit.active(4.1));
}

TEST(DeckPursuit, BadInputNeverBeginsNorSteers) {
  dm::DeckPursuit pursuit;
  pursuit.begin(0.0, 0.0, 1.0, Vector2d(NAN, 0.0), Vector2d::Zero());
  EXPECT_FALSE(pursuit.active(0.1));
  pursuit.begin(0.0, 0.0, 1.0, Vector2d(1.0, 0.0), Vector2d(0.5, 0.0));
  const dm::DeckPursuitCommand c = pursuit.update(0.1, Vector2d(INFINITY, 0.0), 0.0);
  EXPECT_TRUE(c.velocity_local_mps.isZero());
  EXPECT_EQ(c.yaw_rate_radps, 0.0);
  pursuit.begin(0.0, 0.0, 0.2, Vector2d(1.0, 0.0), Vector2d(0.5, 0.0));  // a glimpse
  EXPECT_FALSE(pursuit.active(0.1));
  pursuit.begin(0.0, 0.0, 1.0, Vector2d(1.0, 0.0), Vector2d(0.1, 0.0));  // a still deck
  EXPECT_FALSE(pursuit.active(0.1));
  dm::DeckPursuitParams none;
  none.duration_s = 0.0;
  dm::DeckPursuit off(none);
  off.begin(0.0, 0.0, 1.0, Vector2d(1.0, 0.0), Vector2d(0.5, 0.0));
  EXPECT_FALSE(off.active(0.0));
}

TEST(DeckPursuit, ParametersAreValidatedByTheirNames) {
  dm::DeckPursuitParams p;
  std::string why;
  EXPECT_TRUE(p.isValid(&why)) << why;
  p.max_speed_mps = 0.0;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_NE(why.find("max_speed_mps"), std::string::npos) << why;
  EXPECT_THROW(dm::DeckPursuit{p}, std::invalid_argument);
}
