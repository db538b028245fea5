// Eqs. 7-12 and 25-27: the bottom camera's projection and the H centre's position from its pixel.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "deck_landing/geometry/bottom_camera.h"

namespace dg = deck_landing::geometry;

TEST(BottomCamera, DefaultsAreThePapers) {
  const dg::BottomCameraModel camera;
  EXPECT_EQ(camera.width_px, 640);
  EXPECT_EQ(camera.height_px, 360);
  EXPECT_DOUBLE_EQ(camera.k_over_f, 0.00146);
  EXPECT_TRUE(camera.isValid());
}

TEST(BottomCamera, PixelAxesFollowEqs7And8) {
  const dg::BottomCameraModel camera;
  Eigen::Vector2d uv;
  ASSERT_TRUE(camera.project(Eigen::Vector3d(0, 0, 1), &uv));
  EXPECT_NEAR(uv.x(), 320.0, 1e-12);
  EXPECT_NEAR(uv.y(), 180.0, 1e-12);
  ASSERT_TRUE(camera.project(Eigen::Vector3d(0, 0.1, 1), &uv));  // right of the drone: u grows
  EXPECT_NEAR(uv.x(), 320.0 + 0.1 / 0.00146, 1e-9);
  ASSERT_TRUE(camera.project(Eigen::Vector3d(0.1, 0, 1), &uv));  // ahead of the drone: v shrinks
  EXPECT_NEAR(uv.y(), 180.0 - 0.1 / 0.00146, 1e-9);
  EXPECT_FALSE(camera.project(Eigen::Vector3d(0, 0, -1), &uv));  // behind the lens
  EXPECT_FALSE(camera.project(Eigen::Vector3d(0, 0, 0), &uv));
}

TEST(BottomCamera, RayAndProjectionAreInverse) {
  const dg::BottomCameraModel camera;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 640), v(0, 360), depth(0.2, 3.0);
  for (int i = 0; i < 1000; ++i) {
    const double pu = u(rng), pv = v(rng), z = depth(rng);
    const Eigen::Vector3d point = camera.rayInBody(pu, pv) * z;  // Eqs. 11-12
    Eigen::Vector2d uv;
    ASSERT_TRUE(camera.project(point, &uv));
    ASSERT_NEAR(uv.x(), pu, 1e-9);
    ASSERT_NEAR(uv.y(), pv, 1e-9);
  }
}

TEST(BottomCamera, IntrinsicMatrixAgreesWithProjection) {
  const dg::BottomCameraModel camera;
  const Eigen::Vector3d p_body(0.3, -0.2, 1.1);
  const Eigen::Vector3d p_optical =
      dg::BottomCameraModel::rotationOpticalToBody().transpose() * p_body;
  const Eigen::Vector3d h = camera.intrinsicMatrix() * p_optical;
  Eigen::Vector2d uv;
  ASSERT_TRUE(camera.project(p_body, &uv));
  EXPECT_NEAR(h.x() / h.z(), uv.x(), 1e-9);
  EXPECT_NEAR(h.y() / h.z(), uv.y(), 1e-9);
  EXPECT_NEAR(dg::BottomCameraModel::rotationOpticalToBody().determinant(), 1.0, 1e-12);
}

// Place a point, project it through a known pose, recover it through Eqs. 25-27.
TEST(BottomCamera, LocatePixelRecoversThePointForRandomPoses) {
  const dg::BottomCameraModel camera;
  std::mt19937 rng(5);
  const double max_tilt = 20.0 * M_PI / 180.0;
  std::uniform_real_distribution<double> tilt(-max_tilt, max_tilt), yaw(-M_PI, M_PI),
      height(0.26, 2.0), offset(-0.4, 0.4);
  int checked = 0;
  for (int i = 0; i < 5000; ++i) {
    dg::EulerAngles attitude;
    attitude.roll_rad = tilt(rng);
    attitude.pitch_rad = tilt(rng);
    attitude.yaw_rad = yaw(rng);
    const double z_l = height(rng);
    const Eigen::Vector3d p_local(offset(rng) * z_l, offset(rng) * z_l, z_l);
    const Eigen::Vector3d p_body = dg::rotationBodyToLocal(attitude).transpose() * p_local;
    Eigen::Vector2d uv;
    if (!camera.project(p_body, &uv) || !camera.contains(uv))
      continue;
    dg::PixelOnPlane found;
    ASSERT_TRUE(dg::locatePixel(camera, uv.x(), uv.y(), attitude, z_l, &found));
    ASSERT_LT((found.in_local_m - p_local).cwiseAbs().maxCoeff(), 1e-9);
    ASSERT_LT((found.in_body_m - p_body).cwiseAbs().maxCoeff(), 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(BottomCamera, LocatePixelRejectsBadInput) {
  const dg::BottomCameraModel camera;
  dg::EulerAngles level;
  dg::PixelOnPlane found;
  EXPECT_FALSE(dg::locatePixel(camera, 320, 180, level, 0.0, &found));
  EXPECT_FALSE(dg::locatePixel(camera, 320, 180, level, -1.0, &found));
  EXPECT_FALSE(dg::locatePixel(camera, NAN, 180, level, 1.0, &found));
  EXPECT_FALSE(dg::locatePixel(camera, 320, INFINITY, level, 1.0, &found));
  level.roll_rad = NAN;
  EXPECT_FALSE(dg::locatePixel(camera, 320, 180, level, 1.0, &found));
  dg::EulerAngles upside_down;
  upside_down.roll_rad = M_PI;  // the camera looks up: its rays never reach the deck
  EXPECT_FALSE(dg::locatePixel(camera, 320, 180, upside_down, 1.0, &found));
}

TEST(BottomCamera, ValidationNamesTheField) {
  dg::BottomCameraModel camera;
  std::string why;
  camera.k_over_f = -1.0;
  EXPECT_FALSE(camera.isValid(&why));
  EXPECT_NE(why.find("k_over_f"), std::string::npos);
  camera = dg::BottomCameraModel();
  camera.u0_px = NAN;
  EXPECT_FALSE(camera.isValid(&why));
  EXPECT_NE(why.find("u0_px"), std::string::npos);
}

TEST(BottomCamera, ACameraInfoThatIsNoCameraIsInvalid) {
  // What a fuzzer's camera_info once set: fx = 1e300, a 100000 x 100000 image, a 180 degree view.
  std::string why;
  dg::BottomCameraModel camera;
  camera.k_over_f = 1.0 / 1e300;
  EXPECT_FALSE(camera.isValid(&why));
  EXPECT_NE(why.find("k_over_f"), std::string::npos) << why;
  camera = dg::BottomCameraModel();
  camera.width_px = camera.height_px = 100000;
  camera.u0_px = camera.v0_px = 50000;
  EXPECT_FALSE(camera.isValid(&why));
  EXPECT_NE(why.find("width_px"), std::string::npos) << why;
  camera = dg::BottomCameraModel();
  camera.k_over_f = 1e6;  // a view of almost 180 degrees
  EXPECT_FALSE(camera.isValid(&why));
  camera = dg::BottomCameraModel();
  camera.width_px = 1920;  // any real size is fine
  camera.height_px = 1080;
  camera.u0_px = 960;
  camera.v0_px = 540;
  camera.k_over_f = 1.0 / 1400.0;
  EXPECT_TRUE(camera.isValid(&why)) << why;
}
