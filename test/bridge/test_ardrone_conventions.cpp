// The ardrone_autonomy conventions: command scaling, signs, clamping, the hover twist, NaN, the
// IMU's axes and yaw, and the altitude's levelling.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "deck_landing/bridge/ardrone_conventions.h"
#include "deck_landing/geometry/frames.h"

namespace db = deck_landing::bridge;
namespace dc = deck_landing::control;
namespace dg = deck_landing::geometry;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

db::DriverLimits limits() {
  db::DriverLimits l;
  l.euler_angle_max_rad = 0.2;
  l.control_vz_max_mps = 0.5;
  l.control_yaw_radps = 2.0;
  return l;
}

dc::AttitudeSetpoint command(double roll, double pitch, double yaw_rate, double vz) {
  dc::AttitudeSetpoint c;
  c.roll_rad = roll;
  c.pitch_rad = pitch;
  c.yaw_rate_radps = yaw_rate;
  c.vertical_speed_mps = vz;
  return c;
}

// B in N for Eq. 6 angles: C_L^N C_B^L.
Eigen::Quaterniond bodyInInertial(double roll, double pitch, double yaw) {
  dg::EulerAngles a;
  a.roll_rad = roll;
  a.pitch_rad = pitch;
  a.yaw_rad = yaw;
  return Eigen::Quaterniond(dg::rotationLocalToInertial() * dg::rotationBodyToLocal(a));
}

dg::EulerAngles anglesOf(const Eigen::Quaterniond& body_in_inertial) {
  return dg::eulerAnglesFromRotation(dg::rotationLocalToInertial().transpose() *
                                     body_in_inertial.toRotationMatrix());
}

}  // namespace

TEST(ArdroneCommand, EachChannelScaledByItsLimitWithTheDriversSigns) {
  db::CommandOutcome outcome;
  // Pitch nose down (negative) flies forward: +linear.x. Roll right flies right: -linear.y.
  db::DriverTwist t = db::toDriverTwist(command(0.05, -0.1, 0.5, 0.25), limits(), &outcome);
  EXPECT_EQ(outcome, db::CommandOutcome::kScaled);
  EXPECT_DOUBLE_EQ(t.linear_x, 0.5);     // -(-0.1) / 0.2
  EXPECT_DOUBLE_EQ(t.linear_y, -0.25);   // -(0.05) / 0.2
  EXPECT_DOUBLE_EQ(t.linear_z, 0.5);     // 0.25 / 0.5
  EXPECT_DOUBLE_EQ(t.angular_z, -0.25);  // turning right is clockwise from above: -angular.z
  // A command that is not all zero keeps the firmware out of its hover.
  EXPECT_NE(t.angular_x, 0.0);
  EXPECT_NE(t.angular_y, 0.0);
}

TEST(ArdroneCommand, BeyondOneIsClampedAndReported) {
  db::CommandOutcome outcome;
  const db::DriverTwist t = db::toDriverTwist(command(-0.5, 0.3, -9.0, 0.1), limits(), &outcome);
  EXPECT_EQ(outcome, db::CommandOutcome::kClamped);
  EXPECT_DOUBLE_EQ(t.linear_y, 1.0);   // roll -0.5 rad is 2.5 times the limit, to the left
  EXPECT_DOUBLE_EQ(t.linear_x, -1.0);  // nose up beyond the limit
  EXPECT_DOUBLE_EQ(t.angular_z, 1.0);  // a fast left turn
  EXPECT_DOUBLE_EQ(t.linear_z, 0.2);   // the one channel within its limit is untouched
}

TEST(ArdroneCommand, TheAllZeroCommandIsTheHoverTwist) {
  db::CommandOutcome outcome;
  const db::DriverTwist t = db::toDriverTwist(command(0, 0, 0, 0), limits(), &outcome);
  EXPECT_EQ(outcome, db::CommandOutcome::kHover);
  for (double v : {t.linear_x, t.linear_y, t.linear_z, t.angular_x, t.angular_y, t.angular_z})
    EXPECT_EQ(v, 0.0);
  // A tiny command is a command, not the hover.
  const db::DriverTwist tiny = db::toDriverTwist(command(0, 1e-12, 0, 0), limits(), &outcome);
  EXPECT_EQ(outcome, db::CommandOutcome::kScaled);
  EXPECT_NE(tiny.angular_x, 0.0);
}

TEST(ArdroneCommand, NanOrInfInAnyChannelNeverReachesTheTwist) {
  const dc::AttitudeSetpoint bad[] = {command(kNan, 0, 0, 0), command(0, kInf, 0, 0),
                                      command(0, 0, -kInf, 0), command(0.1, 0.1, 0.1, kNan)};
  for (const dc::AttitudeSetpoint& c : bad) {
    db::CommandOutcome outcome;
    const db::DriverTwist t = db::toDriverTwist(c, limits(), &outcome);
    EXPECT_EQ(outcome, db::CommandOutcome::kRejected);
    for (double v : {t.linear_x, t.linear_y, t.linear_z, t.angular_x, t.angular_y, t.angular_z})
      EXPECT_EQ(v, 0.0) << "the hover twist, and never a NaN";
  }
}

TEST(ArdroneCommand, TheSimulatedFirmwareUndoesTheScaling) {
  const dc::AttitudeSetpoint c = command(0.07, -0.13, 0.9, -0.3);
  dc::AttitudeSetpoint back;
  bool hover = true;
  ASSERT_TRUE(db::fromDriverTwist(db::toDriverTwist(c, limits()), limits(), &back, &hover));
  EXPECT_FALSE(hover);
  EXPECT_NEAR(back.roll_rad, c.roll_rad, 1e-12);
  EXPECT_NEAR(back.pitch_rad, c.pitch_rad, 1e-12);
  EXPECT_NEAR(back.yaw_rate_radps, c.yaw_rate_radps, 1e-12);
  EXPECT_NEAR(back.vertical_speed_mps, c.vertical_speed_mps, 1e-12);

  ASSERT_TRUE(db::fromDriverTwist(db::hoverTwist(), limits(), &back, &hover));
  EXPECT_TRUE(hover);
  db::DriverTwist too_far;
  too_far.linear_x = 3.0;  // a driver clamps to +-1
  ASSERT_TRUE(db::fromDriverTwist(too_far, limits(), &back, &hover));
  EXPECT_DOUBLE_EQ(back.pitch_rad, -0.2);
  db::DriverTwist nan_twist;
  nan_twist.angular_y = kNan;
  EXPECT_FALSE(db::fromDriverTwist(nan_twist, limits(), &back, &hover));
  EXPECT_TRUE(hover);
}

TEST(ArdroneCommand, LimitsOutsideTheSdksBoundsAreInvalid) {
  std::string why;
  EXPECT_TRUE(db::DriverLimits().isValid(&why)) << why;
  db::DriverLimits l;
  l.euler_angle_max_rad = 0.6;
  EXPECT_FALSE(l.isValid(&why));
  EXPECT_NE(why.find("euler_angle_max"), std::string::npos);
  l = db::DriverLimits();
  l.control_vz_max_mps = kNan;
  EXPECT_FALSE(l.isValid(&why));
  EXPECT_NE(why.find("control_vz_max"), std::string::npos);
  l = db::DriverLimits();
  l.control_yaw_radps = 0.1;
  EXPECT_FALSE(l.isValid(&why));
  EXPECT_NE(why.find("control_yaw"), std::string::npos);
}

TEST(ArdroneImu, LevelDroneHeadingEastReadsMinusNinetyDegreesInTheDriversYaw) {
  // The driver's yaw is counter-clockwise from its zero (north here): heading east (psi = +90
  // deg, clockwise) reads -90 deg about its z (up).
  db::ImuReading driver;
  driver.orientation = Eigen::AngleAxisd(-M_PI_2, Eigen::Vector3d::UnitZ());
  const db::ImuReading body = db::driverImuToBody(driver, 0.0);
  const dg::EulerAngles a = anglesOf(body.orientation);
  EXPECT_NEAR(a.yaw_rad, M_PI_2, 1e-12);
  EXPECT_NEAR(a.roll_rad, 0.0, 1e-12);
  EXPECT_NEAR(a.pitch_rad, 0.0, 1e-12);
  // x_B points east in N.
  EXPECT_NEAR((body.orientation * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX()).norm(), 0.0,
              1e-12);
}

TEST(ArdroneImu, RollAndPitchSignsAndTheYawZeroHeading) {
  // REP-103 body axes: a positive rotation about x (forward) lowers the right side, as the
  // paper's roll does; a positive rotation about y (left) lowers the nose: the paper's pitch is
  // its negative.
  const double roll = 0.1, pitch = 0.05, yaw_driver = 0.3, zero_heading = 0.4;
  db::ImuReading driver;
  driver.orientation = Eigen::AngleAxisd(yaw_driver, Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  const dg::EulerAngles a = anglesOf(db::driverImuToBody(driver, zero_heading).orientation);
  EXPECT_NEAR(a.roll_rad, roll, 1e-12);
  EXPECT_NEAR(a.pitch_rad, pitch, 1e-12);
  EXPECT_NEAR(a.yaw_rad, zero_heading - yaw_driver, 1e-12);  // clockwise from north
}

TEST(ArdroneImu, RatesAndAccelerationsChangeAxesAndBackAgain) {
  db::ImuReading driver;
  driver.angular_velocity_radps = Eigen::Vector3d(0.1, 0.2, 0.3);    // z up: turning left
  driver.linear_acceleration_mps2 = Eigen::Vector3d(0.0, 0.0, 9.8);  // at rest: +g along up
  const db::ImuReading body = db::driverImuToBody(driver, 1.0);
  EXPECT_TRUE(body.angular_velocity_radps.isApprox(Eigen::Vector3d(0.1, -0.2, -0.3)));
  EXPECT_TRUE(body.linear_acceleration_mps2.isApprox(Eigen::Vector3d(0.0, 0.0, -9.8)));

  const db::ImuReading sim = [] {
    db::ImuReading r;
    r.orientation = bodyInInertial(0.05, -0.08, 2.5);
    r.angular_velocity_radps = Eigen::Vector3d(-0.3, 0.2, 0.1);
    r.linear_acceleration_mps2 = Eigen::Vector3d(0.5, -0.2, -9.7);
    return r;
  }();
  const db::ImuReading round = db::driverImuToBody(db::bodyImuToDriver(sim, -0.7), -0.7);
  EXPECT_NEAR(round.orientation.angularDistance(sim.orientation), 0.0, 1e-12);
  EXPECT_TRUE(round.angular_velocity_radps.isApprox(sim.angular_velocity_radps));
  EXPECT_TRUE(round.linear_acceleration_mps2.isApprox(sim.linear_acceleration_mps2));
}

TEST(ArdroneAltitude, TheVerticalAltitudeBecomesARangeAlongZb) {
  EXPECT_DOUBLE_EQ(db::rangeFromAltitude(1.0, 0.0, 0.0), 1.0);
  const double roll = 0.2, pitch = -0.1;
  const double range = db::rangeFromAltitude(1.5, roll, pitch);
  EXPECT_NEAR(range, 1.5 / (std::cos(roll) * std::cos(pitch)), 1e-12);
  EXPECT_NEAR(db::altitudeFromRange(range, roll, pitch), 1.5, 1e-12);
  EXPECT_TRUE(std::isinf(db::rangeFromAltitude(1.0, 1.5, 0.0)));  // on its side: no floor below
  EXPECT_TRUE(std::isnan(db::rangeFromAltitude(kNan, 0.0, 0.0)));
}

TEST(ArdroneAltitude, Rep117InfinitiesOutsideTheLimits) {
  EXPECT_EQ(db::rep117Range(0.0, 0.05, 6.0), -kInf);  // the firmware reads 0 on the ground
  EXPECT_EQ(db::rep117Range(7.0, 0.05, 6.0), kInf);
  EXPECT_DOUBLE_EQ(db::rep117Range(2.0, 0.05, 6.0), 2.0);
  EXPECT_TRUE(std::isnan(db::rep117Range(kNan, 0.05, 6.0)));  // not a reading: the caller counts it
}
