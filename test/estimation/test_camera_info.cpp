// camera_info <-> the camera models (no roscore: plain message structs): a model published as
// camera_info and read back is the same model; what a camera_info says is read the way the models
// define it; an unusable camera_info is refused with its reason.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "deck_landing/ros/camera_info.h"

namespace dg = deck_landing::geometry;
namespace ci = deck_landing::camera_info;

TEST(CameraInfo, FrontModelRoundTrips) {
  dg::FrontCameraModel model;
  model.width_px = 1280;
  model.height_px = 720;
  model.fov_u_rad = 1.1;
  model.fov_v_rad = 0.6;
  model.u0_px = 655.5;
  model.v0_px = 351.25;
  model.axis_depression_rad = 1.2;
  const sensor_msgs::CameraInfo info = ci::toCameraInfo(model, "front_camera_optical");
  EXPECT_EQ(info.header.frame_id, "front_camera_optical");
  EXPECT_EQ(info.width, 1280u);
  EXPECT_EQ(info.height, 720u);
  EXPECT_DOUBLE_EQ(info.K[0], model.focalLengthUPx());
  EXPECT_DOUBLE_EQ(info.K[4], model.focalLengthVPx());
  EXPECT_DOUBLE_EQ(info.P[2], model.u0_px);
  EXPECT_DOUBLE_EQ(info.P[3], 0.0);

  dg::FrontCameraModel back;
  std::string why;
  ASSERT_TRUE(ci::toFrontCameraModel(info, model, &back, &why)) << why;
  EXPECT_EQ(back.width_px, model.width_px);
  EXPECT_EQ(back.height_px, model.height_px);
  EXPECT_NEAR(back.fov_u_rad, model.fov_u_rad, 1e-12);
  EXPECT_NEAR(back.fov_v_rad, model.fov_v_rad, 1e-12);
  EXPECT_DOUBLE_EQ(back.u0_px, model.u0_px);
  EXPECT_DOUBLE_EQ(back.v0_px, model.v0_px);
  EXPECT_DOUBLE_EQ(back.axis_depression_rad, 1.2);  // not in camera_info: the mounted model's
  EXPECT_TRUE(back.intrinsicMatrix().isApprox(model.intrinsicMatrix(), 1e-12));
}

TEST(CameraInfo, BottomModelRoundTrips) {
  dg::BottomCameraModel model;
  model.width_px = 320;
  model.height_px = 240;
  model.k_over_f = 0.0031;
  model.u0_px = 161.0;
  model.v0_px = 118.5;
  const sensor_msgs::CameraInfo info = ci::toCameraInfo(model, "bottom_camera_optical");
  EXPECT_EQ(info.distortion_model, "plumb_bob");
  ASSERT_EQ(info.D.size(), 5u);
  EXPECT_DOUBLE_EQ(info.K[0], 1.0 / 0.0031);
  EXPECT_DOUBLE_EQ(info.K[4], 1.0 / 0.0031);
  EXPECT_DOUBLE_EQ(info.R[0] + info.R[4] + info.R[8], 3.0);
  dg::BottomCameraModel back;
  ASSERT_TRUE(ci::toBottomCameraModel(info, &back));
  EXPECT_EQ(back.width_px, 320);
  EXPECT_EQ(back.height_px, 240);
  EXPECT_NEAR(back.k_over_f, model.k_over_f, 1e-15);
  EXPECT_DOUBLE_EQ(back.u0_px, model.u0_px);
  EXPECT_DOUBLE_EQ(back.v0_px, model.v0_px);
}

TEST(CameraInfo, ReadsADriversCameraInfo) {
  // A driver's 640x360 camera of 60 x 30 degrees, centred.
  sensor_msgs::CameraInfo info;
  info.width = 640;
  info.height = 360;
  const double fx = 320.0 / std::tan(M_PI / 6.0), fy = 180.0 / std::tan(M_PI / 12.0);
  info.K = {fx, 0, 320, 0, fy, 180, 0, 0, 1};
  dg::FrontCameraModel front;
  ASSERT_TRUE(ci::toFrontCameraModel(info, dg::FrontCameraModel(), &front));
  EXPECT_NEAR(front.fov_u_rad, M_PI / 3.0, 1e-12);
  EXPECT_NEAR(front.fov_v_rad, M_PI / 6.0, 1e-12);
  dg::BottomCameraModel bottom;
  ASSERT_TRUE(ci::toBottomCameraModel(info, &bottom));
  EXPECT_NEAR(bottom.k_over_f, 1.0 / fx, 1e-15);  // from fx alone
}

TEST(CameraInfo, RefusesAnUnusableCameraInfo) {
  const dg::FrontCameraModel mounted;
  sensor_msgs::CameraInfo info = ci::toCameraInfo(mounted, "f");
  dg::FrontCameraModel front;
  front.width_px = 17;  // left unchanged on a refusal
  dg::BottomCameraModel bottom;
  bottom.width_px = 17;
  std::string why;

  sensor_msgs::CameraInfo no_focal = info;
  no_focal.K[0] = 0.0;
  EXPECT_FALSE(ci::toFrontCameraModel(no_focal, mounted, &front, &why));
  EXPECT_EQ(why, "focal length not positive");
  why.clear();
  EXPECT_FALSE(ci::toBottomCameraModel(no_focal, &bottom, &why));
  EXPECT_EQ(why, "focal length not positive");
  sensor_msgs::CameraInfo no_fy = info;
  no_fy.K[4] = NAN;
  EXPECT_FALSE(ci::toFrontCameraModel(no_fy, mounted, &front));

  sensor_msgs::CameraInfo no_size = info;
  no_size.width = 0;
  why.clear();
  EXPECT_FALSE(ci::toFrontCameraModel(no_size, mounted, &front, &why));
  EXPECT_NE(why.find("width_px"), std::string::npos) << why;
  why.clear();
  EXPECT_FALSE(ci::toBottomCameraModel(no_size, &bottom, &why));
  EXPECT_NE(why.find("width_px"), std::string::npos) << why;

  sensor_msgs::CameraInfo off_centre = info;
  off_centre.K[2] = 5000.0;
  EXPECT_FALSE(ci::toFrontCameraModel(off_centre, mounted, &front));
  EXPECT_FALSE(ci::toBottomCameraModel(off_centre, &bottom));
  EXPECT_EQ(front.width_px, 17);
  EXPECT_EQ(bottom.width_px, 17);
}
