// Every floating-point field of StateEstimate and AttitudeCommand is checked for NaN and inf; an
// estimate for physical plausibility; stamps as doubles; exceptions in callbacks contained.
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include <stdexcept>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "deck_landing/ros/callback_guard.h"
#include "deck_landing/ros/message_checks.h"
#include "deck_landing/ros/safe_time.h"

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

// ---- plausibility: finite is not enough

namespace {
StateEstimate hovering() {
  StateEstimate e;
  e.x_l = 0.05;
  e.y_l = -0.03;
  e.z_l = 1.0;
  e.roll = 0.02;
  e.pitch = -0.01;
  e.yaw = 3.0;
  for (int i = 0; i < 6; ++i)
    e.covariance[7 * i] = 1e-4;
  return e;
}
}  // namespace

TEST(MessageChecks, AHoveringEstimateIsPlausible) {
  std::string why;
  EXPECT_TRUE(deck_landing::ros_checks::plausible(hovering(), {}, &why)) << why;
  StateEstimate at_pi = hovering();
  at_pi.roll = M_PI;  // wrapped angles reach pi itself
  at_pi.yaw = -M_PI;
  EXPECT_TRUE(deck_landing::ros_checks::plausible(at_pi));
}

TEST(MessageChecks, EachImpossibleValueIsNamed) {
  // What a fuzzer once got out of the estimator, each finite.
  const std::vector<std::pair<std::string, std::function<void(StateEstimate&)>>> cases = {
      {"x_l", [](StateEstimate& e) { e.x_l = std::numeric_limits<double>::max(); }},
      {"y_l", [](StateEstimate& e) { e.y_l = -60.0 * 1e3; }},
      {"z_l", [](StateEstimate& e) { e.z_l = -6.9e94; }},
      {"z_l", [](StateEstimate& e) { e.z_l = -78.0; }},
      {"vz_l", [](StateEstimate& e) { e.vz_l = 1e5; }},
      {"roll", [](StateEstimate& e) { e.roll = 345.6; }},
      {"pitch", [](StateEstimate& e) { e.pitch = 2.0; }},
      {"yaw", [](StateEstimate& e) { e.yaw = -7.0; }},
      {"approach_heading", [](StateEstimate& e) { e.approach_heading = 4.0; }},
      {"approach_distance", [](StateEstimate& e) { e.approach_distance = 1e9; }},
      {"deck_heave", [](StateEstimate& e) { e.deck_heave = 50.0; }},
      {"covariance diagonal 2", [](StateEstimate& e) { e.covariance[14] = -1.0; }},
  };
  for (const auto& c : cases) {
    StateEstimate e = hovering();
    c.second(e);
    std::string why;
    EXPECT_FALSE(deck_landing::ros_checks::plausible(e, {}, &why)) << c.first;
    EXPECT_EQ(why.rfind(c.first, 0), 0u) << why;
  }
  StateEstimate nan = hovering();
  nan.z_l = std::nan("");
  EXPECT_FALSE(deck_landing::ros_checks::plausible(nan));
}

// ---- time arithmetic that cannot throw

TEST(SafeTime, StampsFarApartGiveSecondsNotAnException) {
  const ros::Time early(1.0), late(4294967295u, 0u);  // the ends of what ros::Time holds
  EXPECT_THROW(late - early, std::runtime_error);     // what ended the nodelet manager
  EXPECT_DOUBLE_EQ(deck_landing::ros_time::secondsBetween(late, early), 4294967294.0);
  EXPECT_DOUBLE_EQ(deck_landing::ros_time::secondsBetween(early, late), -4294967294.0);
}

TEST(SafeTime, TimeFromSecondsClampsInsteadOfThrowing) {
  using deck_landing::ros_time::timeFromSeconds;
  EXPECT_TRUE(timeFromSeconds(std::nan("")).isZero());
  EXPECT_TRUE(timeFromSeconds(-5.0).isZero());
  EXPECT_EQ(timeFromSeconds(1e300).sec, 4294967295u);
  EXPECT_DOUBLE_EQ(timeFromSeconds(12.5).toSec(), 12.5);
}

TEST(SafeTime, StampsAreCheckedAgainstTheReceiversClock) {
  using deck_landing::ros_time::checkStamp;
  using deck_landing::ros_time::StampCheck;
  const ros::Time now(1000.0);
  EXPECT_EQ(checkStamp(ros::Time(1000.5), now, 1.0, 10.0), StampCheck::kOk);
  EXPECT_EQ(checkStamp(ros::Time(1001.5), now, 1.0, 10.0), StampCheck::kFromFuture);
  EXPECT_EQ(checkStamp(ros::Time(4294967295u, 0u), now, 1.0, 10.0), StampCheck::kFromFuture);
  EXPECT_EQ(checkStamp(ros::Time(989.0), now, 1.0, 10.0), StampCheck::kTooOld);
  EXPECT_EQ(checkStamp(ros::Time(1.0), now, 1.0, INFINITY), StampCheck::kOk);
  EXPECT_EQ(checkStamp(ros::Time(), now, 1.0, 10.0), StampCheck::kUnset);
  // Sim time before the first /clock: nothing to compare with.
  EXPECT_EQ(checkStamp(ros::Time(5e8), ros::Time(), 1.0, 10.0), StampCheck::kOk);
}

// ---- exceptions in callbacks

TEST(CallbackGuard, ContainsAndCountsEveryException) {
  ros::Time::init();  // the throttled log reads the clock
  deck_landing::CallbackGuard guard("test");
  int ran = 0;
  EXPECT_TRUE(guard.run("fine", [&] { ++ran; }));
  EXPECT_FALSE(guard.run("duration", [] { ros::Time(4294967295u, 0u) - ros::Time(1.0); }));
  EXPECT_FALSE(guard.run("unknown", [] { throw 42; }));
  EXPECT_FALSE(guard.run("logic", [] { throw std::logic_error("bad"); }));
  EXPECT_EQ(ran, 1);
  EXPECT_EQ(guard.count(), 3u);
}
