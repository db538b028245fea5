// The front camera of Sec. 4.1 and the approach geometry of Sec. 4.3 (Eqs. 14-19).
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "deck_landing/geometry/front_camera.h"

namespace dg = deck_landing::geometry;

namespace {
constexpr double kDeg = M_PI / 180.0;
}

TEST(FrontCamera, Eq14AnchorValues) {
  const dg::FrontCameraModel camera;
  dg::ApproachGeometry g;
  ASSERT_TRUE(dg::approachFromPixelPaper(camera, 320, 180, 1.0, &g));
  EXPECT_NEAR(g.heading_rad, 0.0, 1e-12);
  ASSERT_TRUE(dg::approachFromPixelPaper(camera, 320, 0, 1.0, &g));
  EXPECT_NEAR(g.heading_rad, -15.0 * kDeg, 1e-12);
  ASSERT_TRUE(dg::approachFromPixelPaper(camera, 320, 359, 1.0, &g));
  EXPECT_NEAR(g.heading_rad, (359.0 - 180.0) / 12.0 * kDeg, 1e-12);  // 14.92 degrees
}

TEST(FrontCamera, Eqs15To18AnchorValues) {
  const dg::FrontCameraModel camera;
  EXPECT_NEAR(dg::rayAngleFromAxis(camera, 320), 0.0, 1e-12);              // u = 320 -> theta = 0
  EXPECT_NEAR(camera.focalLengthUPx(), 320.0 / std::tan(M_PI / 6), 1e-9);  // Eq. 16
  EXPECT_NEAR(dg::rayAngleFromAxis(camera, 0), 30.0 * kDeg, 1e-12);        // top of the FOV
  EXPECT_NEAR(dg::rayAngleFromAxis(camera, 100), std::atan(220 * std::tan(M_PI / 6) / 320), 1e-12);
  dg::ApproachGeometry g;
  ASSERT_TRUE(dg::approachFromPixelPaper(camera, 320, 180, 2.0, &g));
  EXPECT_NEAR(g.distance_m, 2.0 * std::tan(15.0 * kDeg), 1e-12);  // Eq. 18 at theta = 0
  // theta = -15 degrees: the platform is straight below, l = 0.
  const double u_below = 320.0 + camera.focalLengthUPx() * std::tan(15.0 * kDeg);
  ASSERT_TRUE(dg::approachFromPixelPaper(camera, u_below, 180, 2.0, &g));
  EXPECT_NEAR(g.distance_m, 0.0, 1e-9);
  // Beyond it the platform is behind: l < 0, the switch to the bottom camera.
  ASSERT_TRUE(dg::approachFromPixelPaper(camera, 600, 180, 2.0, &g));
  EXPECT_LT(g.distance_m, 0.0);
}

TEST(FrontCamera, ProjectionPutsFarAheadAtSmallUAndLeftAtLargeV) {
  const dg::FrontCameraModel camera;
  Eigen::Vector2d near_uv, far_uv, left_uv;
  ASSERT_TRUE(camera.project(Eigen::Vector3d(0.5, 0, 1), &near_uv));
  ASSERT_TRUE(camera.project(Eigen::Vector3d(1.5, 0, 1), &far_uv));
  ASSERT_TRUE(camera.project(Eigen::Vector3d(1.0, -0.1, 1), &left_uv));
  EXPECT_LT(far_uv.x(), near_uv.x());
  EXPECT_NEAR(near_uv.y(), 180.0, 1e-9);
  EXPECT_GT(left_uv.y(), 180.0);
  EXPECT_NEAR(camera.rotationOpticalToBody().determinant(), 1.0, 1e-12);
  // 15 degrees backward of the vertical is the edge u = 640.
  Eigen::Vector2d back_edge;
  ASSERT_TRUE(camera.project(Eigen::Vector3d(-std::tan(15 * kDeg), 0, 1), &back_edge));
  EXPECT_NEAR(back_edge.x(), 640.0, 1e-9);
}

TEST(FrontCamera, ExactAgreesWithPaperInTheVerticalPlaneWhenLevel) {
  const dg::FrontCameraModel camera;
  for (double u = 0; u <= 640; u += 20) {
    dg::ApproachGeometry paper, exact;
    ASSERT_TRUE(dg::approachFromPixelPaper(camera, u, 180, 1.7, &paper));
    ASSERT_TRUE(dg::approachFromPixelExact(camera, u, 180, 0, 0, 1.7, &exact));
    EXPECT_NEAR(exact.distance_m, paper.distance_m, 1e-9) << "u " << u;
    // In front the bearing is straight ahead; behind the drone it is straight behind.
    EXPECT_NEAR(std::fabs(exact.heading_rad), exact.distance_m > 0 ? 0.0 : M_PI, 1e-12);
  }
}

// Place the platform, project it through a known roll and pitch, recover heading and distance.
TEST(FrontCamera, ExactRecoversThePlatformForRandomPoses) {
  const dg::FrontCameraModel camera;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> tilt(-10 * kDeg, 10 * kDeg), altitude(0.8, 2.5),
      forward(-0.3, 5.0), lateral(-1.0, 1.0);
  int checked = 0;
  for (int i = 0; i < 5000; ++i) {
    dg::EulerAngles attitude;
    attitude.roll_rad = tilt(rng);
    attitude.pitch_rad = tilt(rng);
    const double h = altitude(rng), x = forward(rng), y = lateral(rng);
    const Eigen::Vector3d p_body =
        dg::rotationBodyToLocal(attitude).transpose() * Eigen::Vector3d(x, y, h);
    Eigen::Vector2d uv;
    if (!camera.project(p_body, &uv) || !camera.contains(uv))
      continue;
    dg::ApproachGeometry g;
    ASSERT_TRUE(dg::approachFromPixelExact(camera, uv.x(), uv.y(), attitude.roll_rad,
                                           attitude.pitch_rad, h, &g));
    ASSERT_NEAR(g.distance_m, x, 1e-9);
    ASSERT_NEAR(g.heading_rad, -std::atan2(y, x), 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 500);
}

TEST(FrontCamera, RejectsBadInput) {
  const dg::FrontCameraModel camera;
  dg::ApproachGeometry g;
  EXPECT_FALSE(dg::approachFromPixelPaper(camera, NAN, 180, 1.0, &g));
  EXPECT_FALSE(dg::approachFromPixelPaper(camera, 320, 180, 0.0, &g));
  EXPECT_FALSE(dg::approachFromPixelExact(camera, 320, 180, 0, 0, -1.0, &g));
  EXPECT_FALSE(dg::approachFromPixelExact(camera, 320, INFINITY, 0, 0, 1.0, &g));
  // Pitched 80 degrees nose up, the axis points above the horizon.
  EXPECT_FALSE(dg::approachFromPixelExact(camera, 0, 180, 0, 80 * kDeg, 1.0, &g));
  dg::FrontCameraModel bad;
  std::string why;
  bad.fov_u_rad = 0.0;
  EXPECT_FALSE(bad.isValid(&why));
  EXPECT_NE(why.find("fov_u_rad"), std::string::npos);
}

TEST(FrontCamera, ACameraInfoThatIsNoCameraIsInvalid) {
  std::string why;
  dg::FrontCameraModel camera;
  camera.fov_u_rad = M_PI;  // 180 degrees
  EXPECT_FALSE(camera.isValid(&why));
  EXPECT_NE(why.find("fov_u_rad"), std::string::npos) << why;
  camera = dg::FrontCameraModel();
  camera.fov_v_rad = 2.0 * std::atan(0.5 * 360 / 1e300);  // fy = 1e300
  EXPECT_FALSE(camera.isValid(&why));
  EXPECT_NE(why.find("fov_v_rad"), std::string::npos) << why;
  camera = dg::FrontCameraModel();
  camera.height_px = 100000;
  EXPECT_FALSE(camera.isValid(&why));
  EXPECT_NE(why.find("height_px"), std::string::npos) << why;
}
