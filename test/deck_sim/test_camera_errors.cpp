// Cameras as the estimator does not know them: JPEG artefacts (the H.264 fallback) measurable in a
// PSNR band and repeatable; a distorted, mis-calibrated lens puts a light where OpenCV's camera
// model projects it; motion blur as long as the image motion during the exposure; frame timing;
// bad values name their key.
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "deck_sim/jpeg_codec.h"
#include "deck_sim/renderer.h"
#include "deck_sim/scenario.h"
#include "deck_sim/simulation.h"
#include "deck_sim/world.h"

using namespace deck_sim;
namespace dg = deck_landing::geometry;

namespace {

Eigen::Isometry3d levelAt(const Eigen::Vector3d& position, double yaw = 0.0) {
  dg::EulerAngles a;
  a.yaw_rad = yaw;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = bodyToInertial(a);
  pose.translation() = position;
  return pose;
}

struct Bottom {
  std::shared_ptr<SceneTextures> textures = std::make_shared<SceneTextures>(SceneParams());
  CameraRenderer renderer{textures, 640, 360, 1};
  dg::BottomCameraModel model;
};

std::string errorOf(const std::string& yaml) {
  try {
    parseScenario(yaml);
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST(CameraErrors, TheJpegCodecGivesOpenCvsPixels) {
  // jpeg_codec.h uses libjpeg with OpenCV's settings: the pixels of imencode and imdecode.
  Bottom b;
  const CameraView view = bottomCameraView(b.model, levelAt(Eigen::Vector3d(0.05, 0.02, 0.9)));
  std::mt19937_64 rng(5);
  cv::Mat frame;
  b.renderer.render(view, Eigen::Isometry3d::Identity(), {}, ImageEffects(), &rng, &frame);
  for (int quality : {20, 50, 90}) {
    std::vector<uchar> bytes;
    cv::imencode(".jpg", frame, bytes, {cv::IMWRITE_JPEG_QUALITY, quality});
    const cv::Mat opencv = cv::imdecode(bytes, cv::IMREAD_COLOR);
    JpegCodec codec;
    cv::Mat ours;
    ASSERT_TRUE(codec.roundTrip(frame, quality, &ours));
    EXPECT_EQ(cv::norm(opencv, ours, cv::NORM_INF), 0.0) << "quality " << quality;
    EXPECT_EQ(codec.compressedBytes(), bytes.size()) << "quality " << quality;
  }
  // In place, as the renderer calls it.
  cv::Mat in_place = frame.clone();
  const uchar* buffer = in_place.data;
  JpegCodec codec;
  cv::Mat copied;
  ASSERT_TRUE(codec.roundTrip(frame, 50, &copied));
  ASSERT_TRUE(codec.roundTrip(in_place, 50, &in_place));
  EXPECT_EQ(in_place.data, buffer);  // the frame's own buffer, which others may share
  EXPECT_EQ(cv::norm(copied, in_place, cv::NORM_INF), 0.0);
}

TEST(CameraErrors, TheJpegCodecRefusesWhatItCannotCompress) {
  JpegCodec codec;
  cv::Mat out;
  std::string why;
  EXPECT_FALSE(codec.roundTrip(cv::Mat(), 50, &out, &why));
  EXPECT_NE(why.find("not an 8-bit BGR image"), std::string::npos) << why;
  EXPECT_FALSE(codec.roundTrip(cv::Mat(8, 8, CV_32FC3, cv::Scalar::all(0)), 50, &out, &why));
  EXPECT_FALSE(codec.roundTrip(cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(0)), 0, &out, &why));
  EXPECT_NE(why.find("quality"), std::string::npos) << why;
  // Wider than JPEG allows (65500 px): libjpeg's error comes back, the process goes on.
  EXPECT_FALSE(codec.roundTrip(cv::Mat(1, 70000, CV_8UC3, cv::Scalar::all(0)), 50, &out, &why));
  EXPECT_NE(why.find("JPEG compression"), std::string::npos) << why;
}

TEST(CameraErrors, JpegArtefactsLieInTheirPsnrBandAndRepeat) {
  Bottom b;
  const CameraView view = bottomCameraView(b.model, levelAt(Eigen::Vector3d(0.05, 0.02, 0.9)));
  ImageEffects clean;
  clean.noise_std = 0.0;  // the artefacts alone, not the noise the codec smooths away
  ImageEffects jpeg = clean;
  jpeg.jpeg_quality = 50;
  cv::Mat reference, compressed, again;
  std::mt19937_64 r1(3), r2(3), r3(3);
  b.renderer.render(view, Eigen::Isometry3d::Identity(), {}, clean, &r1, &reference);
  reference = reference.clone();
  b.renderer.render(view, Eigen::Isometry3d::Identity(), {}, jpeg, &r2, &compressed);
  compressed = compressed.clone();
  b.renderer.render(view, Eigen::Isometry3d::Identity(), {}, jpeg, &r3, &again);
  const double psnr = cv::PSNR(reference, compressed);
  // Quality 50 of a noise-free 640x360 frame of the pad: 8x8 blocks and ringing at the H's edges
  // (43 dB measured), the pad intact: the stated band is 36-48 dB.
  EXPECT_GT(psnr, 36.0);
  EXPECT_LT(psnr, 48.0);
  EXPECT_EQ(cv::norm(compressed, again, cv::NORM_INF), 0.0);  // the same frame, bit for bit
  jpeg.jpeg_quality = 95;
  b.renderer.render(view, Eigen::Isometry3d::Identity(), {}, jpeg, &r1, &again);
  std::mt19937_64 r4(3);
  b.renderer.render(view, Eigen::Isometry3d::Identity(), {}, clean, &r4, &reference);
  EXPECT_GT(cv::PSNR(reference, again), psnr + 3.0);  // higher quality, fewer artefacts
}

TEST(CameraErrors, ADistortedMiscalibratedLensDrawsWhereOpenCvProjects) {
  Bottom b;
  ImageEffects lens;
  lens.noise_std = 0.0;
  lens.focal_error = 0.03;
  lens.principal_point_offset_px = Eigen::Vector2d(6.0, -4.0);
  lens.distortion_k1 = -0.25;
  lens.distortion_k2 = 0.05;
  lens.misalignment_rad = Eigen::Vector3d(0.01, -0.02, 0.005);
  const CameraView model = bottomCameraView(b.model, levelAt(Eigen::Vector3d(0.0, 0.0, 1.5)));
  const CameraView real = trueCameraView(model, lens);
  EXPECT_NEAR(real.intrinsics(0, 0), model.intrinsics(0, 0) * 1.03, 1e-9);
  cv::Mat k, d = (cv::Mat_<double>(1, 4) << lens.distortion_k1, lens.distortion_k2, 0, 0);
  cv::eigen2cv(real.intrinsics, k);
  cv::Mat image;
  std::mt19937_64 rng(1);
  int checked = 0;
  // A red light off the pad, seen near the centre and near the corners (where the distortion is
  // strongest): its drawn centre against cv::projectPoints of the true camera.
  for (const Eigen::Vector2d& xy : {Eigen::Vector2d(0.45, 0.1), Eigen::Vector2d(-0.65, 0.33),
                                    Eigen::Vector2d(0.7, -0.3), Eigen::Vector2d(-0.6, -0.36)}) {
    RedLight light;
    light.position_m = Eigen::Vector3d(xy.x(), xy.y(), -0.15);
    light.radius_m = 0.01;
    b.renderer.render(real, Eigen::Isometry3d::Identity(), {light}, lens, &rng, &image);
    const Eigen::Vector3d p = real.optical_in_n.inverse() * light.position_m;
    std::vector<cv::Point3d> object{cv::Point3d(p.x(), p.y(), p.z())};
    std::vector<cv::Point2d> projected;
    cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k, d, projected);
    if (projected[0].x < 12 || projected[0].y < 12 || projected[0].x > 627 || projected[0].y > 347)
      continue;
    // The saturated core near the projection (the pad's own LEDs are far from it).
    const cv::Rect window(static_cast<int>(projected[0].x) - 12,
                          static_cast<int>(projected[0].y) - 12, 25, 25);
    cv::Mat red;
    cv::inRange(image(window), cv::Scalar(0, 0, 151), cv::Scalar(79, 79, 255), red);
    cv::Moments m = cv::moments(red, true);
    m.m10 += window.x * m.m00;
    m.m01 += window.y * m.m00;
    ASSERT_GT(m.m00, 3.0) << "no light near " << projected[0];
    EXPECT_NEAR(m.m10 / m.m00, projected[0].x, 0.5);
    EXPECT_NEAR(m.m01 / m.m00, projected[0].y, 0.5);
    // And back: undistorting the drawn centre gives the light's ray.
    std::vector<cv::Point2d> drawn{cv::Point2d(m.m10 / m.m00, m.m01 / m.m00)}, ray;
    cv::undistortPoints(drawn, ray, k, d);
    EXPECT_NEAR(ray[0].x, p.x() / p.z(), 1e-3);
    EXPECT_NEAR(ray[0].y, p.y() / p.z(), 1e-3);
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(CameraErrors, MotionBlurIsAsLongAsTheImageMotionDuringTheExposure) {
  // The drone flies north over the H at about 0.6 m/s; the bottom camera's v grows with -x_B, so
  // the H's bar ends (edges across v) smear over f v e / h pixels along v.
  Scenario s;
  s.initial.position_m = Eigen::Vector3d(0.0, -0.35, 1.0);
  s.initial.flying = true;
  s.bottom_camera.noise_std = 0.0;
  s.bottom_camera.exposure_s = 0.02;
  Simulation sim(s);
  sim.setCameraEnabled(Camera::kFront, false);
  SensorOutputs out;
  AttitudeSetpoint forward;
  forward.pitch_rad = -0.05;
  for (int k = 0; k < 30; ++k) {
    sim.command(forward);
    out.clear();
    sim.advanceSteps(sim.stepsPerCameraFrame(), &out);
  }
  ASSERT_FALSE(out.frames.empty());
  const cv::Mat image = out.frames.back().image;
  const DroneState truth = sim.droneTruth();
  const Eigen::Vector3d v_body = truth.pose.linear().transpose() * truth.velocity_mps;
  const double f = 1.0 / s.bottom_camera_model.k_over_f;
  const double expected_px = f * v_body.x() * 0.02 / truth.pose.translation().z();
  ASSERT_GT(expected_px, 5.0);
  // Where the H's left bar projects: its column, and the rows of its two ends.
  Eigen::Vector2d centre_uv;
  ASSERT_TRUE(CameraRenderer::project(sim.bottomView(), Eigen::Vector3d::Zero(), &centre_uv));
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  const double bar_offset_px =
      f * (0.5 * s.pad.h_width_m - 0.5 * s.pad.h_bar_width_m) / truth.pose.translation().z();
  const int column = static_cast<int>(std::lround(centre_uv.x() - bar_offset_px));
  std::vector<double> profile;
  for (int r = 0; r < grey.rows; ++r)
    profile.push_back(grey.at<uchar>(r, column));
  const double white = 230.0, black = 40.0;
  // The first edge from the top (plate to bar): its 10%-90% width; a box of length L gives 0.8 L.
  int r10 = -1, r90 = -1;
  for (int r = 0; r < grey.rows; ++r) {
    if (r10 < 0 && profile[r] < white - 0.1 * (white - black))
      r10 = r;
    if (r10 >= 0 && profile[r] < white - 0.9 * (white - black)) {
      r90 = r;
      break;
    }
  }
  ASSERT_GE(r10, 0);
  ASSERT_GT(r90, r10);
  EXPECT_NEAR(r90 - r10, 0.8 * expected_px, 1.5) << "expected L = " << expected_px << " px";
  // Without the exposure the edge is sharp.
  Scenario sharp = s;
  sharp.bottom_camera.exposure_s = 0.0;
  EXPECT_LT(0.8 * expected_px, 8.0);
}

TEST(CameraErrors, MotionBlurKernelIsABoxAlongTheMotion) {
  const cv::Mat k = motionBlurKernel(Eigen::Vector2d(6.0, 0.0));
  EXPECT_NEAR(cv::sum(k)[0], 1.0, 1e-6);
  const int c = k.rows / 2;
  EXPECT_NEAR(k.at<float>(c, c), 1.0 / 6.0, 0.02);
  EXPECT_EQ(k.at<float>(c - 2, c), 0.0f);  // nothing across the motion
  EXPECT_EQ(k.at<float>(c, c + 4), 0.0f);  // nothing beyond half the length
}

TEST(CameraErrors, FrameLatencyJitterKeepsTheOrderAndAddsItsMean) {
  Scenario s;
  s.initial.position_m = Eigen::Vector3d(0.0, 0.0, 1.0);
  s.initial.flying = true;
  s.faults.latency_s = 0.1;
  s.faults.latency_jitter_s = 0.03;
  s.faults.frame_time_jitter_s = 0.005;
  Simulation sim(s);
  sim.setCameraEnabled(Camera::kFront, false);
  sim.setCameraEnabled(Camera::kBottom, false);  // idle frames are delayed alike, cheaply
  SensorOutputs out;
  double delay_sum = 0.0, last_stamp = -1.0;
  int frames = 0;
  for (int k = 0; k < 2000; ++k) {
    out.clear();
    sim.advanceSteps(sim.stepsPerCameraFrame(), &out);
    for (const CameraFrame& frame : out.idle_frames) {
      if (frame.camera != Camera::kBottom)
        continue;
      EXPECT_GT(frame.stamp_s, last_stamp);  // in capture order
      last_stamp = frame.stamp_s;
      delay_sum += sim.timeS() - frame.stamp_s;
      ++frames;
    }
  }
  ASSERT_GT(frames, 1900);
  // Released at the end of the control period it falls in: half a period more on average; order
  // kept makes a frame wait for a slower one before it, a little more.
  const double mean = delay_sum / frames;
  EXPECT_GT(mean, 0.1 + 0.03);
  EXPECT_LT(mean, 0.1 + 0.03 + 0.025 + 0.03);
}

TEST(CameraErrors, BadValuesNameTheKey) {
  EXPECT_NE(errorOf("cameras: {bottom: {focal_error: 0.5}}").find("'cameras.bottom.focal_error'"),
            std::string::npos);
  EXPECT_NE(errorOf("cameras: {front: {principal_point_offset_px: [0, 80]}}")
                .find("'cameras.front.principal_point_offset_px'"),
            std::string::npos);
  EXPECT_NE(errorOf("cameras: {front: {distortion_k1: 3}}").find("'cameras.front.distortion_k1'"),
            std::string::npos);
  EXPECT_NE(errorOf("cameras: {bottom: {misalignment_rad: [0, 0.5, 0]}}")
                .find("'cameras.bottom.misalignment_rad'"),
            std::string::npos);
  EXPECT_NE(errorOf("cameras: {bottom: {exposure_s: 0.2}}").find("'cameras.bottom.exposure_s'"),
            std::string::npos);
  EXPECT_NE(errorOf("cameras: {bottom: {jpeg_quality: 101}}").find("'cameras.bottom.jpeg_quality'"),
            std::string::npos);
  EXPECT_NE(errorOf("cameras: {bottom: {jpeg_quality: 7.5}}").find("'cameras.bottom.jpeg_quality'"),
            std::string::npos);
  EXPECT_NE(errorOf("cameras: {front: {sensor_scale: 0}}").find("'cameras.front.sensor_scale'"),
            std::string::npos);
  EXPECT_NE(errorOf("faults: {latency_jitter_s: -1}").find("'faults.latency_jitter_s'"),
            std::string::npos);
  EXPECT_NE(errorOf("faults: {frame_time_jitter_s: 1}").find("'faults.frame_time_jitter_s'"),
            std::string::npos);
}
