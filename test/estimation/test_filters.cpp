// gtest of the estimator's building blocks: the Kalman filter template, the discretisation, and
// the three filters on their own (the heave model, the yaw branch choice, the approach turn).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "deck_landing/estimation/filters.h"
#include "deck_landing/estimation/kalman_filter.h"
#include "deck_landing/geometry/frames.h"

namespace de = deck_landing::estimation;
namespace dg = deck_landing::geometry;

TEST(KalmanFilter, ChiSquareQuantiles) {
  EXPECT_NEAR(de::chiSquare95(1), 3.841, 1e-3);
  EXPECT_NEAR(de::chiSquare95(2), 5.991, 1e-3);
  EXPECT_NEAR(de::chiSquare95(3), 7.815, 1e-3);
  EXPECT_TRUE(std::isinf(de::chiSquare95(0)));
}

TEST(KalmanFilter, UpdateShrinksTheCovarianceAndTheGateRejects) {
  de::LinearKalmanFilter<2> kf;
  kf.reset(Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity());
  const Eigen::Matrix<double, 1, 2> h(1.0, 0.0);
  const Eigen::Matrix<double, 1, 1> r(1.0);
  // S = 2: an innovation of 1 gives NIS 0.5, accepted; the mean moves half way.
  auto result = kf.update<1>(Eigen::Matrix<double, 1, 1>(1.0), h, r, de::chiSquare95(1));
  EXPECT_TRUE(result.accepted);
  EXPECT_NEAR(result.nis, 0.5, 1e-12);
  EXPECT_NEAR(kf.state()(0), 0.5, 1e-12);
  EXPECT_NEAR(kf.covariance()(0, 0), 0.5, 1e-12);
  EXPECT_NEAR(kf.covariance()(1, 1), 1.0, 1e-12);
  // S = 1.5: an innovation of 10 gives NIS 66, far beyond the gate: nothing changes.
  const Eigen::Vector2d before = kf.state();
  result = kf.update<1>(Eigen::Matrix<double, 1, 1>(10.5), h, r, de::chiSquare95(1));
  EXPECT_FALSE(result.accepted);
  EXPECT_GT(result.nis, 60.0);
  EXPECT_EQ(kf.state(), before);
}

TEST(KalmanFilter, DiscretisationMatchesTheConstantVelocityClosedForm) {
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a.topRightCorner<2, 2>().setIdentity();
  Eigen::Matrix4d qc = Eigen::Matrix4d::Zero();
  qc(2, 2) = qc(3, 3) = 0.49;
  Eigen::Matrix4d f, q;
  const double dt = 0.3;
  de::discretise<4>(a, qc, dt, &f, &q);
  EXPECT_NEAR(f(0, 2), dt, 1e-12);
  EXPECT_NEAR(f(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(q(0, 0), 0.49 * dt * dt * dt / 3.0, 1e-12);
  EXPECT_NEAR(q(0, 2), 0.49 * dt * dt / 2.0, 1e-12);
  EXPECT_NEAR(q(2, 2), 0.49 * dt, 1e-12);
  EXPECT_NEAR(q(0, 1), 0.0, 1e-12);
}

TEST(KalmanFilter, PropagatedCovarianceOfALinearMapIsExact) {
  Eigen::Matrix<double, 2, 2> m;
  m << 2.0, 1.0, -1.0, 3.0;
  const auto f = [&](const Eigen::Vector2d& x, Eigen::Vector2d* y) {
    *y = m * x;
    return true;
  };
  Eigen::Matrix2d cov;
  cov << 1.0, 0.2, 0.2, 0.5;
  Eigen::Vector2d y;
  Eigen::Matrix2d cov_y;
  ASSERT_TRUE((de::propagateCovariance<2, 2>(f, Eigen::Vector2d(1, 2), Eigen::Vector2d(0.1, 0.1),
                                             cov, &y, &cov_y)));
  EXPECT_LT((cov_y - m * cov * m.transpose()).cwiseAbs().maxCoeff(), 1e-9);
}

// ---- KF1
// -----------------------------------------------------------------------------------------

namespace {
// Drives KF1 at 100 Hz IMU / 20 Hz sonar over a deck heaving by `heave(t)` while the drone's
// altitude is `altitude(t)` with acceleration `accel(t)`.
template <typename Altitude, typename Accel, typename Heave>
void driveKf1(de::AttitudeAltitudeFilter* kf, Altitude altitude, Accel accel, Heave heave,
              double duration, bool with_accel, double* rms_alt, double* rms_z) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss;
  double sum_alt = 0.0, sum_z = 0.0;
  int n = 0;
  for (int k = 0; k * 0.01 <= duration; ++k) {
    const double t = k * 0.01;
    kf->predict(t);
    kf->setImuInputs(Eigen::Vector3d::Zero(), true, accel(t) + 0.05 * gauss(rng), with_accel);
    kf->updateAttitude(0.005 * gauss(rng), 0.005 * gauss(rng));
    if (k % 5 == 0)
      kf->updateSonar(altitude(t) - heave(t) + 0.01 * gauss(rng), true, 0.0);
    if (t > 8.0) {
      sum_alt += std::pow(kf->vertical()(de::AttitudeAltitudeFilter::kAltitude) - altitude(t), 2);
      sum_z += std::pow(kf->heightAboveDeck() - (altitude(t) - heave(t)), 2);
      ++n;
    }
  }
  *rms_alt = std::sqrt(sum_alt / n);
  *rms_z = std::sqrt(sum_z / n);
}
}  // namespace

TEST(AttitudeAltitudeFilter, HeaveWithoutAccelerationIsHeaveNotDroneMotion) {
  de::AttitudeAltitudeParams params;
  params.acceleration_sigma_mps2 = 0.005;  // the 0.05 m/s^2 per sample above, at 100 Hz
  de::AttitudeAltitudeFilter kf(params);
  double rms_alt, rms_z;
  const auto heave = [](double t) { return 0.04 * std::sin(2.0 * M_PI * t / 4.0); };
  driveKf1(
      &kf, [](double) { return 1.0; }, [](double) { return 0.0; }, heave, 30.0, true, &rms_alt,
      &rms_z);
  // A model without heave would have the heave's rms, 2.8 cm, in the drone's altitude.
  EXPECT_LT(rms_alt, 0.012);
  EXPECT_LT(rms_z, 0.008);
}

TEST(AttitudeAltitudeFilter, AClimbSeenByTheAccelerometerIsDroneMotion) {
  de::AttitudeAltitudeParams params;
  params.acceleration_sigma_mps2 = 0.005;
  de::AttitudeAltitudeFilter kf(params);
  double rms_alt, rms_z;
  // The drone bobs 5 cm at the heave model's period; the deck is still.
  const double w = 2.0 * M_PI / 4.0;
  driveKf1(
      &kf, [&](double t) { return 1.0 + 0.05 * std::sin(w * t); },
      [&](double t) { return -0.05 * w * w * std::sin(w * t); }, [](double) { return 0.0; }, 30.0,
      true, &rms_alt, &rms_z);
  EXPECT_LT(rms_alt, 0.012);
  EXPECT_LT(rms_z, 0.008);
  EXPECT_LT(std::fabs(kf.vertical()(de::AttitudeAltitudeFilter::kHeave)), 0.015);
}

TEST(AttitudeAltitudeFilter, WithoutAccelerationTheHeightAboveTheDeckStillTracks) {
  de::AttitudeAltitudeFilter kf;
  double rms_alt, rms_z;
  const double w = 2.0 * M_PI / 5.0;
  driveKf1(
      &kf, [&](double t) { return 1.0 + 0.2 * std::sin(w * t); }, [](double) { return 0.0; },
      [](double t) { return 0.03 * std::sin(1.7 * t); }, 30.0, false, &rms_alt, &rms_z);
  EXPECT_LT(rms_z, 0.015);  // the sonar alone: 1 cm per reading
}

TEST(AttitudeAltitudeFilter, TheHeightAboveTheDeckFollowsASurfaceStep) {
  de::AttitudeAltitudeFilter kf;
  for (int k = 0; k < 200; ++k) {
    kf.predict(k * 0.05);
    kf.updateAttitude(0.0, 0.0);
    const double range = k < 100 ? 1.0 : 0.85;  // the drone crosses onto a 15 cm higher surface
    kf.updateSonar(range, true, 0.0);
  }
  EXPECT_NEAR(kf.heightAboveDeck(), 0.85, 0.02);
}

// ---- KF2
// -----------------------------------------------------------------------------------------

TEST(PositionYawFilter, TakesTheYawBranchNearestThePrediction) {
  de::PositionYawFilter kf;
  kf.setYawPrior(2.9);  // near +pi
  kf.predict(0.0, 0.0);
  de::HObservation obs;
  obs.point_level_m = Eigen::Vector2d(0.1, 0.0);
  obs.covariance = Eigen::Vector3d(1e-4, 1e-4, 1e-3).asDiagonal();
  // psi = -alpha modulo pi: alpha = 0.1 gives -0.1 or pi - 0.1; the prior picks pi - 0.1.
  obs.axis_angle_level_rad = 0.1;
  auto result = kf.update(obs);
  ASSERT_TRUE(result.accepted);
  EXPECT_NEAR(result.measured_yaw_rad, M_PI - 0.1, 1e-9);
  // The drone turns through +-pi: measurements alternate around the wrap, the yaw follows.
  double yaw = M_PI - 0.1;
  for (int k = 1; k <= 40; ++k) {
    yaw = dg::wrapAngle(yaw + 0.01);
    kf.predict(0.05 * k, 0.01);
    obs.axis_angle_level_rad = dg::wrapHalfTurn(-yaw);
    result = kf.update(obs);
    ASSERT_TRUE(result.accepted) << k;
    EXPECT_LT(std::fabs(dg::wrapAngle(kf.state()(de::PositionYawFilter::kYaw) - yaw)), 0.01) << k;
  }
  // The position in L rotates with that yaw: 0.1 m ahead of a drone heading south-ish.
  EXPECT_NEAR(kf.state()(de::PositionYawFilter::kX), 0.1 * std::cos(yaw), 1e-3);
}

TEST(PositionYawFilter, PredictsThroughBlindFramesAndLosesThePositionAfterTheTimeout) {
  de::PositionYawParams params;
  params.lost_timeout_s = 1.0;
  de::PositionYawFilter kf(params);
  kf.setYawPrior(0.0);
  kf.predict(0.0, 0.0);
  de::HObservation obs;
  obs.point_level_m = Eigen::Vector2d(0.2, -0.1);
  obs.covariance = Eigen::Vector3d(1e-4, 1e-4, 1e-3).asDiagonal();
  ASSERT_TRUE(kf.update(obs).accepted);
  const double p0 = kf.covariance()(0, 0);
  kf.predict(0.9, 0.0);
  EXPECT_TRUE(kf.positionValid(0.9));
  EXPECT_GT(kf.covariance()(0, 0), 10.0 * p0);
  kf.predict(1.1, 0.0);
  EXPECT_FALSE(kf.positionValid(1.1));
  // The next H re-initialises it, without a gate.
  obs.point_level_m = Eigen::Vector2d(-0.3, 0.3);
  const auto result = kf.update(obs);
  EXPECT_TRUE(result.accepted && result.initialised);
  EXPECT_NEAR(kf.state()(de::PositionYawFilter::kX), -0.3, 1e-3);
}

// ---- approach filter
// -----------------------------------------------------------------------------

TEST(ApproachFilter, AYawTurnRotatesThePointInTheLevelFrame) {
  de::ApproachFilter kf;
  kf.predict(0.0, 0.0);
  ASSERT_TRUE(
      kf.update(Eigen::Vector2d(2.0, 0.0), Eigen::Matrix2d::Identity() * 1e-4, 0.0, 0.0).accepted);
  EXPECT_TRUE(kf.valid(0.0));
  // The drone turns 90 degrees right: the platform, dead ahead before, is now on its left.
  kf.predict(0.05, M_PI_2);
  EXPECT_NEAR(kf.state()(0), 0.0, 1e-6);
  EXPECT_NEAR(kf.state()(1), -2.0, 1e-6);
  EXPECT_FALSE(kf.valid(2.0));
}
