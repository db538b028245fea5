// Every floating-point field of StateEstimate and AttitudeCommand is checked for NaN and inf.
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "deck_landing/ros/message_checks.h"

using deck_landing::AttitudeCommand;
using deck_landing::StateEstimate;
using deck_landing::ros_checks::allFinite;

TEST(MessageChecks, FiniteEstimatePasses) {
  StateEstimate e;
  e.x_l = 0.1;
  e.covariance[0] = 1e-4;
  EXPECT_TRUE(allFinite(e));
}

TEST(MessageChecks, EveryEstimateFieldIsChecked) {
  const std::vector<std::function<double&(StateEstimate&)>> fields = {
      [](StateEstimate& e) -> double& { return e.x_l; },
      [](StateEstimate& e) -> double& { return e.y_l; },
      [](StateEstimate& e) -> double& { return e.z_l; },
      [](StateEstimate& e) -> double& { return e.vx_l; },
      [](StateEstimate& e) -> double& { return e.vy_l; },
      [](StateEstimate& e) -> double& { return e.vz_l; },
      [](StateEstimate& e) -> double& { return e.roll; },
      [](StateEstimate& e) -> double& { return e.pitch; },
      [](StateEstimate& e) -> double& { return e.yaw; },
      [](StateEstimate& e) -> double& { return e.approach_heading; },
      [](StateEstimate& e) -> double& { return e.approach_distance; },
      [](StateEstimate& e) -> double& { return e.deck_heave; },
      [](StateEstimate& e) -> double& { return e.deck_heave_rate; },
  };
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()}) {
    for (std::size_t i = 0; i < fields.size(); ++i) {
      StateEstimate e;
      fields[i](e) = bad;
      EXPECT_FALSE(allFinite(e)) << "field " << i << " value " << bad;
    }
    for (std::size_t i = 0; i < 36; ++i) {
      StateEstimate e;
      e.covariance[i] = bad;
      EXPECT_FALSE(allFinite(e)) << "covariance " << i;
    }
  }
}

TEST(MessageChecks, EveryCommandFieldIsChecked) {
  AttitudeCommand c;
  EXPECT_TRUE(allFinite(c));
  for (int i = 0; i < 4; ++i) {
    AttitudeCommand bad;
    double* fields[] = {&bad.roll, &bad.pitch, &bad.yaw_rate, &bad.vertical_speed};
    *fields[i] = std::nan("");
    EXPECT_FALSE(allFinite(bad)) << "field " << i;
  }
}
