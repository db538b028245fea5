// gtest of the estimator's IMU history: sorted readings, the yaw unwrapped through +-pi, the
// interpolation (and its weights) at an image's stamp, the short extrapolation, the trimming.
#include <cmath>

#include <gtest/gtest.h>

#include "deck_landing/estimation/imu_history.h"

using deck_landing::estimation::ImuHistory;

TEST(ImuHistory, KeepsTheReadingsSorted) {
  ImuHistory h;
  EXPECT_TRUE(h.empty());
  EXPECT_TRUE(h.add(1.0, 0.0, 0.0, 0.0));
  EXPECT_FALSE(h.add(1.0, 0.1, 0.0, 0.0));  // repeated
  EXPECT_FALSE(h.add(0.9, 0.1, 0.0, 0.0));  // out of order
  EXPECT_TRUE(h.add(1.1, 0.1, 0.0, 0.0));
  EXPECT_EQ(h.size(), 2u);
  EXPECT_DOUBLE_EQ(h.oldest().stamp_s, 1.0);
  EXPECT_DOUBLE_EQ(h.newest().stamp_s, 1.1);
}

TEST(ImuHistory, UnwrapsTheYawThroughPi) {
  ImuHistory h;
  h.add(0.0, 0.0, 0.0, 3.1);
  h.add(0.01, 0.0, 0.0, -3.1);  // 0.083 rad further on, reported wrapped
  h.add(0.02, 0.0, 0.0, -3.0);
  EXPECT_DOUBLE_EQ(h.oldest().yaw_unwrapped_rad, 3.1);
  EXPECT_NEAR(h.newest().yaw_unwrapped_rad, 2.0 * M_PI - 3.0, 1e-12);
  EXPECT_NEAR(h.yawChangeSince(0.0), 2.0 * M_PI - 6.1, 1e-12);
}

TEST(ImuHistory, InterpolatesBetweenTheTwoReadingsAround) {
  ImuHistory h;
  h.add(1.0, 0.10, -0.20, 0.0);
  h.add(1.1, 0.30, 0.00, 0.4);
  ImuHistory::Record r;
  ImuHistory::Sources sources;
  ASSERT_TRUE(h.at(1.025, &r, &sources));
  EXPECT_DOUBLE_EQ(r.stamp_s, 1.025);
  EXPECT_NEAR(r.roll_rad, 0.15, 1e-12);
  EXPECT_NEAR(r.pitch_rad, -0.15, 1e-12);
  EXPECT_NEAR(r.yaw_unwrapped_rad, 0.1, 1e-12);
  ASSERT_EQ(sources.count, 2);
  EXPECT_DOUBLE_EQ(sources.stamps_s[0], 1.0);
  EXPECT_DOUBLE_EQ(sources.stamps_s[1], 1.1);
  EXPECT_NEAR(sources.weights[0], 0.75, 1e-12);
  EXPECT_NEAR(sources.weights[1], 0.25, 1e-12);
  EXPECT_NEAR(h.yawChangeSince(1.025), 0.3, 1e-12);
}

TEST(ImuHistory, InterpolatesTheRollTheShortWayThroughPi) {
  ImuHistory h;
  h.add(0.0, 3.1, 0.0, 0.0);
  h.add(0.1, -3.1, 0.0, 0.0);
  ImuHistory::Record r;
  ASSERT_TRUE(h.at(0.05, &r));
  EXPECT_NEAR(r.roll_rad, 3.1 + 0.5 * (2.0 * M_PI - 6.2), 1e-12);
}

TEST(ImuHistory, AnswersOnlyWithinWhatItCovers) {
  ImuHistory h;
  ImuHistory::Record r;
  EXPECT_FALSE(h.at(1.0, &r));
  EXPECT_DOUBLE_EQ(h.yawChangeSince(1.0), 0.0);
  h.add(1.0, 0.1, 0.2, 0.3);
  h.add(1.01, 0.1, 0.2, 0.5);
  EXPECT_FALSE(h.at(0.999, &r));  // before the oldest
  EXPECT_DOUBLE_EQ(h.yawChangeSince(0.999), 0.0);
  // Just past the newest: that reading, alone.
  ImuHistory::Sources sources;
  ASSERT_TRUE(h.at(1.01 + 0.9 * ImuHistory::kExtrapolationS, &r, &sources));
  EXPECT_DOUBLE_EQ(r.stamp_s, 1.01);
  EXPECT_DOUBLE_EQ(r.yaw_unwrapped_rad, 0.5);
  EXPECT_EQ(sources.count, 1);
  EXPECT_DOUBLE_EQ(sources.weights[0], 1.0);
  EXPECT_FALSE(h.at(1.01 + 1.1 * ImuHistory::kExtrapolationS, &r));
}

TEST(ImuHistory, ForgetsTheOldReadingsButKeepsTwo) {
  ImuHistory h;
  for (int i = 0; i < 10; ++i)
    h.add(0.1 * i, 0.0, 0.0, 0.0);
  h.forgetBefore(0.45);
  EXPECT_EQ(h.size(), 5u);
  EXPECT_NEAR(h.oldest().stamp_s, 0.5, 1e-12);
  h.forgetBefore(100.0);
  EXPECT_EQ(h.size(), 2u);
  EXPECT_NEAR(h.oldest().stamp_s, 0.8, 1e-12);
  h.clear();
  EXPECT_TRUE(h.empty());
}
