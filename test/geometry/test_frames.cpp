// Eqs. 5 and 6 against an independent composition, round trips and orthonormality.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "deck_landing/geometry/frames.h"

namespace dg = deck_landing::geometry;

namespace {
dg::EulerAngles angles(double roll, double pitch, double yaw) {
  dg::EulerAngles a;
  a.roll_rad = roll;
  a.pitch_rad = pitch;
  a.yaw_rad = yaw;
  return a;
}
}  // namespace

TEST(Frames, LocalToInertialSwapsNorthEastAndFlipsDown) {
  const Eigen::Matrix3d c = dg::rotationLocalToInertial();
  EXPECT_TRUE((c * Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(0, 1, 0)));   // north
  EXPECT_TRUE((c * Eigen::Vector3d(0, 1, 0)).isApprox(Eigen::Vector3d(1, 0, 0)));   // east
  EXPECT_TRUE((c * Eigen::Vector3d(0, 0, 1)).isApprox(Eigen::Vector3d(0, 0, -1)));  // down
  EXPECT_NEAR(c.determinant(), 1.0, 1e-12);
  EXPECT_TRUE((c * c.transpose()).isApprox(Eigen::Matrix3d::Identity()));
}

TEST(Frames, BodyToLocalMatchesAngleAxisComposition) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> any(-M_PI, M_PI), tilt(-1.5, 1.5);
  for (int i = 0; i < 1000; ++i) {
    const double roll = any(rng), pitch = tilt(rng), yaw = any(rng);
    const Eigen::Matrix3d expected = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                         .toRotationMatrix();
    const Eigen::Matrix3d c = dg::rotationBodyToLocal(angles(roll, pitch, yaw));
    ASSERT_LT((c - expected).cwiseAbs().maxCoeff(), 1e-12) << "roll " << roll << " pitch " << pitch;
    ASSERT_LT((c * c.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
    ASSERT_NEAR(c.determinant(), 1.0, 1e-12);
  }
}

TEST(Frames, EulerAnglesRoundTrip) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> any(-M_PI + 1e-6, M_PI), tilt(-1.55, 1.55);
  for (int i = 0; i < 1000; ++i) {
    const dg::EulerAngles in = angles(any(rng), tilt(rng), any(rng));
    const dg::EulerAngles out = dg::eulerAnglesFromRotation(dg::rotationBodyToLocal(in));
    ASSERT_NEAR(dg::wrapAngle(out.roll_rad - in.roll_rad), 0.0, 1e-9);
    ASSERT_NEAR(out.pitch_rad, in.pitch_rad, 1e-9);
    ASSERT_NEAR(dg::wrapAngle(out.yaw_rad - in.yaw_rad), 0.0, 1e-9);
  }
}

TEST(Frames, PositiveAnglesTurnTheWayThePaperSays) {
  // Positive pitch raises the nose: x_B gains an upward (negative z_L) component.
  EXPECT_LT((dg::rotationBodyToLocal(angles(0, 0.2, 0)) * Eigen::Vector3d::UnitX()).z(), 0.0);
  // Positive roll lowers the right side: y_B gains a downward component.
  EXPECT_GT((dg::rotationBodyToLocal(angles(0.2, 0, 0)) * Eigen::Vector3d::UnitY()).z(), 0.0);
  // Positive yaw turns x_B from north toward east.
  EXPECT_GT((dg::rotationBodyToLocal(angles(0, 0, 0.2)) * Eigen::Vector3d::UnitX()).y(), 0.0);
}

TEST(Frames, WrapAngles) {
  EXPECT_NEAR(dg::wrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(dg::wrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(dg::wrapAngle(M_PI), M_PI, 1e-12);
  EXPECT_NEAR(dg::wrapAngle(0.3 + 8 * M_PI), 0.3, 1e-9);
  EXPECT_NEAR(dg::wrapHalfTurn(M_PI - 0.1), -0.1, 1e-12);
  EXPECT_NEAR(dg::wrapHalfTurn(-M_PI / 2), M_PI / 2, 1e-12);
  EXPECT_NEAR(dg::wrapHalfTurn(0.2 + M_PI), 0.2, 1e-12);
}

TEST(Frames, DronePositionFromRelativeHCentre) {
  const Eigen::Vector3d drone_n(1.0, -2.0, 1.5), h_n(0.2, 0.1, 0.05);
  const Eigen::Vector3d h_in_local = dg::rotationLocalToInertial().transpose() * (h_n - drone_n);
  EXPECT_TRUE(dg::dronePositionInInertial(h_in_local, h_n).isApprox(drone_n, 1e-12));
  // The H 1.45 m below the drone: z_l is positive (down).
  EXPECT_NEAR(h_in_local.z(), 1.45, 1e-12);
}
