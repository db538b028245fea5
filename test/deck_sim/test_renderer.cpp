// The renderer: each LED centre and the H centre render at the pinhole pixel (the geometry
// headers' project()) within 1 px, in both cameras, for random drone poses over a tilted deck; the
// LEDs stay visible to the paper's red rule from the front camera at 5 m; no per-frame
// reallocation.
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "deck_sim/deck_motion.h"
#include "deck_sim/renderer.h"
#include "deck_sim/world.h"

using namespace deck_sim;
namespace dg = deck_landing::geometry;

namespace {

bool isRed(const cv::Vec3b& bgr) {
  return bgr[2] > 150 && bgr[1] < 80 && bgr[0] < 80;
}  // Sec. 4.2
bool isDark(const cv::Vec3b& bgr) {
  return bgr[0] < 70 && bgr[1] < 70 && bgr[2] < 70;
}

// Centroid of the pixels within `radius` of `centre` for which `keep` holds; false if none.
template <typename Keep>
bool centroid(const cv::Mat& image, const Eigen::Vector2d& centre, double radius, Keep keep,
              Eigen::Vector2d* result, int* count = nullptr) {
  double su = 0, sv = 0;
  int n = 0;
  for (int r = std::max(0, int(centre.y() - radius));
       r <= std::min(image.rows - 1, int(centre.y() + radius) + 1); ++r) {
    for (int c = std::max(0, int(centre.x() - radius));
         c <= std::min(image.cols - 1, int(centre.x() + radius) + 1); ++c) {
      if (std::hypot(c - centre.x(), r - centre.y()) > radius)
        continue;
      if (!keep(image.at<cv::Vec3b>(r, c)))
        continue;
      su += c;
      sv += r;
      ++n;
    }
  }
  if (count)
    *count = n;
  if (n == 0)
    return false;
  *result = Eigen::Vector2d(su / n, sv / n);
  return true;
}

bool inside(const Eigen::Vector2d& uv, double margin, int w = 640, int h = 360) {
  return uv.x() > margin && uv.x() < w - 1 - margin && uv.y() > margin && uv.y() < h - 1 - margin;
}

struct Fixture {
  Fixture() {
    SceneParams scene;
    textures = std::make_shared<SceneTextures>(scene);
    bottom_renderer = std::make_unique<CameraRenderer>(textures, 640, 360, 1);
    front_renderer = std::make_unique<CameraRenderer>(textures, 640, 360, 2);
    deck = std::make_unique<EmulatorDeck>(EmulatorParams(), Eigen::Vector3d::Zero(), 0.4);
  }
  std::shared_ptr<SceneTextures> textures;
  std::unique_ptr<CameraRenderer> bottom_renderer, front_renderer;
  std::unique_ptr<EmulatorDeck> deck;
  dg::BottomCameraModel bottom;
  dg::FrontCameraModel front;
};

Eigen::Isometry3d bodyPose(const Eigen::Vector3d& position, double roll, double pitch, double yaw) {
  dg::EulerAngles a;
  a.roll_rad = roll;
  a.pitch_rad = pitch;
  a.yaw_rad = yaw;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = bodyToInertial(a);
  pose.translation() = position;
  return pose;
}

// Checks the H centre (dark-pixel centroid) and each separable LED (red-pixel centroid) against
// the pinhole projections `project(point_in_body)`; counts the checks made.
template <typename Project>
void checkFrame(const Fixture& f, const cv::Mat& image, const Eigen::Isometry3d& body,
                const Eigen::Isometry3d& deck_pose, Project project, double h_margin, int* h_checks,
                int* led_checks) {
  const Eigen::Isometry3d n_to_body = body.inverse();
  Eigen::Vector2d h_uv;
  const deck_landing::pad::LandingPad& pad = f.textures->params().pad;
  if (project(n_to_body * deck_pose.translation(), &h_uv) && inside(h_uv, h_margin)) {
    // The window: the H's outline projected, its farthest vertex plus 2 px.
    double radius = 0.0;
    bool all_in = true;
    for (const Eigen::Vector2d& corner : pad.hOutline()) {
      Eigen::Vector2d uv;
      all_in =
          all_in && project(n_to_body * (deck_pose * padPointInDeck(corner)), &uv) && inside(uv, 2);
      radius = std::max(radius, (uv - h_uv).norm());
    }
    if (all_in && radius > 6.0) {
      Eigen::Vector2d measured;
      ASSERT_TRUE(centroid(image, h_uv, radius + 2.0, isDark, &measured))
          << "no H at " << h_uv.transpose();
      EXPECT_LT((measured - h_uv).norm(), 1.0)
          << "H centre at " << measured.transpose() << ", pinhole " << h_uv.transpose();
      ++*h_checks;
    }
  }
  std::vector<Eigen::Vector2d> leds;
  for (const Eigen::Vector2d& led : pad.ledCentres()) {
    Eigen::Vector2d uv(-1e9, -1e9);
    project(n_to_body * (deck_pose * padPointInDeck(led)), &uv);
    leds.push_back(uv);
  }
  for (size_t i = 0; i < leds.size(); ++i) {
    double nearest = 1e9;
    for (size_t j = 0; j < leds.size(); ++j) {
      if (j != i)
        nearest = std::min(nearest, (leds[i] - leds[j]).norm());
    }
    const double window = 0.45 * nearest;
    if (window < 6.0 || !inside(leds[i], window + 1))
      continue;  // cores too close to tell apart
    Eigen::Vector2d measured;
    ASSERT_TRUE(centroid(image, leds[i], window, isRed, &measured))
        << "no LED at " << leds[i].transpose();
    EXPECT_LT((measured - leds[i]).norm(), 1.0)
        << "LED " << i << " at " << measured.transpose() << ", pinhole " << leds[i].transpose();
    ++*led_checks;
  }
}

}  // namespace

TEST(Renderer, BottomCameraDrawsTheHAndTheLedsAtThePinholePixel) {
  Fixture f;
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> offset(-0.25, 0.25), height(0.5, 1.8), tilt(-0.15, 0.15),
      yaw(-M_PI, M_PI), time(0.0, 30.0);
  cv::Mat image;
  int h_checks = 0, led_checks = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Isometry3d deck_pose = f.deck->poseAt(time(rng));
    const Eigen::Isometry3d body =
        bodyPose(deck_pose.translation() + Eigen::Vector3d(offset(rng), offset(rng), height(rng)),
                 tilt(rng), tilt(rng), yaw(rng));
    f.bottom_renderer->render(bottomCameraView(f.bottom, body), deck_pose, {}, ImageEffects(), &rng,
                              &image);
    ASSERT_EQ(image.type(), CV_8UC3);
    ASSERT_EQ(image.cols, 640);
    ASSERT_EQ(image.rows, 360);
    checkFrame(
        f, image, body, deck_pose,
        [&](const Eigen::Vector3d& p, Eigen::Vector2d* uv) { return f.bottom.project(p, uv); },
        10.0, &h_checks, &led_checks);
  }
  EXPECT_GT(h_checks, 20);
  EXPECT_GT(led_checks, 80);
}

TEST(Renderer, FrontCameraDrawsTheHAndTheLedsAtThePinholePixel) {
  Fixture f;
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> distance(0.6, 2.5), height(0.8, 2.0), tilt(-0.1, 0.1),
      bearing(-M_PI, M_PI), yaw_error(-0.2, 0.2), time(0.0, 30.0);
  cv::Mat image;
  int h_checks = 0, led_checks = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Eigen::Isometry3d deck_pose = f.deck->poseAt(time(rng));
    // The drone `distance` from the pad, heading roughly at it (the approach stage).
    const double b = bearing(rng), d = distance(rng);
    const Eigen::Vector3d position =
        deck_pose.translation() + Eigen::Vector3d(d * std::sin(b), d * std::cos(b), height(rng));
    const double heading_to_pad = dg::wrapAngle(b + M_PI);  // clockwise from north
    const Eigen::Isometry3d body =
        bodyPose(position, tilt(rng), tilt(rng), heading_to_pad + yaw_error(rng));
    f.front_renderer->render(frontCameraView(f.front, body), deck_pose, {}, ImageEffects(), &rng,
                             &image);
    checkFrame(
        f, image, body, deck_pose,
        [&](const Eigen::Vector3d& p, Eigen::Vector2d* uv) { return f.front.project(p, uv); }, 10.0,
        &h_checks, &led_checks);
  }
  EXPECT_GT(h_checks, 20);
  EXPECT_GT(led_checks, 60);
}

TEST(Renderer, LedsAreVisibleToThePaperRuleFromFiveMetres) {
  Fixture f;
  std::mt19937_64 rng(23);
  cv::Mat image;
  // 3.8 m up and 3.2 m south of the pad (5 m away), heading north: the LEDs 50 degrees below the
  // horizon, near the forward edge of the front camera's view (45 degrees).
  const Eigen::Isometry3d deck_pose = f.deck->poseAt(0.0);
  const Eigen::Isometry3d body =
      bodyPose(deck_pose.translation() + Eigen::Vector3d(0.0, -3.2, 3.8), 0.0, 0.0, 0.0);
  ASSERT_NEAR((body.translation() - deck_pose.translation()).norm(), 5.0, 0.05);
  f.front_renderer->render(frontCameraView(f.front, body), deck_pose, {}, ImageEffects(), &rng,
                           &image);
  Eigen::Vector2d expected;
  ASSERT_TRUE(f.front.project(body.inverse() * deck_pose.translation(), &expected));
  ASSERT_TRUE(inside(expected, 5)) << expected.transpose();
  int red = 0, red_total = 0;
  Eigen::Vector2d measured;
  ASSERT_TRUE(centroid(image, expected, 20.0, isRed, &measured, &red));
  centroid(image, Eigen::Vector2d(320, 180), 1000.0, isRed, &measured, &red_total);
  EXPECT_GE(red, 20);                            // four cores of at least 2 px radius
  EXPECT_EQ(red, red_total);                     // and nothing else in the frame is red
  EXPECT_LT((measured - expected).norm(), 1.5);  // the platform centroid of Sec. 4.2
}

TEST(Renderer, DistractorLightsAreRed) {
  Fixture f;
  std::mt19937_64 rng(24);
  cv::Mat image;
  const Eigen::Isometry3d body = bodyPose(Eigen::Vector3d(0.0, -2.0, 1.5), 0.0, 0.0, 0.0);
  RedLight light;
  light.position_m = Eigen::Vector3d(0.3, -0.6, -0.15);
  const CameraView view = frontCameraView(f.front, body);
  Eigen::Vector2d expected;
  ASSERT_TRUE(CameraRenderer::project(view, light.position_m, &expected));
  ASSERT_TRUE(inside(expected, 10));
  f.front_renderer->render(view, f.deck->poseAt(0.0), {light}, ImageEffects(), &rng, &image);
  Eigen::Vector2d measured;
  ASSERT_TRUE(centroid(image, expected, 8.0, isRed, &measured));
  EXPECT_LT((measured - expected).norm(), 1.0);
}

TEST(Renderer, ReusesItsBuffersAndIsDeterministic) {
  Fixture f;
  std::mt19937_64 rng_a(5), rng_b(5);
  cv::Mat a, b;
  const Eigen::Isometry3d body = bodyPose(Eigen::Vector3d(0.1, 0.0, 1.0), 0.05, -0.02, 0.3);
  ImageEffects effects;
  effects.blur_sigma_px = 0.8;
  effects.exposure_gain = 1.2;
  f.bottom_renderer->render(bottomCameraView(f.bottom, body), f.deck->poseAt(1.0), {}, effects,
                            &rng_a, &a);
  const uchar* data = a.data;
  for (int i = 0; i < 5; ++i) {
    f.bottom_renderer->render(bottomCameraView(f.bottom, body), f.deck->poseAt(1.0 + i), {},
                              effects, &rng_a, &a);
  }
  EXPECT_EQ(a.data, data);  // rendered in place
  CameraRenderer other(f.textures, 640, 360, 1);
  other.render(bottomCameraView(f.bottom, body), f.deck->poseAt(1.0), {}, effects, &rng_b, &b);
  for (int i = 0; i < 5; ++i) {
    other.render(bottomCameraView(f.bottom, body), f.deck->poseAt(1.0 + i), {}, effects, &rng_b,
                 &b);
  }
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  // The noise is there: a flat region varies.
  cv::Scalar mean, stddev;
  cv::meanStdDev(a(cv::Rect(0, 0, 20, 20)), mean, stddev);
  EXPECT_GT(stddev[0], 0.5);
}

TEST(Renderer, FrontCameraFramesAgreeWithTheApproachGeometry) {
  // End to end through the frames: the LED centroid of a rendered front frame, fed to the
  // geometry header's exact approach model (Sec. 4.3), gives back the true heading and distance.
  Fixture f;
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> distance(0.6, 1.6), bearing(-M_PI, M_PI),
      yaw_error(-0.2, 0.2), height(1.0, 2.0);
  const deck_sim::StationaryDeck deck(Eigen::Vector3d::Zero(), 0.0);
  cv::Mat image;
  int checks = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const double b = bearing(rng), d = distance(rng), z = height(rng);
    const Eigen::Vector3d position(d * std::sin(b), d * std::cos(b), z);
    const double yaw = dg::wrapAngle(b + M_PI + yaw_error(rng));
    const Eigen::Isometry3d body = bodyPose(position, 0.0, 0.0, yaw);
    f.front_renderer->render(frontCameraView(f.front, body), deck.poseAt(0.0), {}, ImageEffects(),
                             &rng, &image);
    Eigen::Vector2d expected_uv;
    if (!f.front.project(body.inverse() * Eigen::Vector3d::Zero(), &expected_uv) ||
        !inside(expected_uv, 20))
      continue;
    Eigen::Vector2d centroid_uv;
    ASSERT_TRUE(centroid(image, expected_uv, 40.0, isRed, &centroid_uv));
    dg::ApproachGeometry g;
    ASSERT_TRUE(
        dg::approachFromPixelExact(f.front, centroid_uv.x(), centroid_uv.y(), 0.0, 0.0, z, &g));
    // The truth: x_B and y_B projected on the ground, in (east, north).
    const Eigen::Vector2d x_b(std::sin(yaw), std::cos(yaw)), y_b(std::cos(yaw), -std::sin(yaw));
    const Eigen::Vector2d to_pad = -position.head<2>();
    EXPECT_NEAR(g.distance_m, to_pad.dot(x_b), 0.01);
    EXPECT_NEAR(g.heading_rad, -std::atan2(to_pad.dot(y_b), to_pad.dot(x_b)), 0.01);
    ++checks;
  }
  EXPECT_GT(checks, 10);
}

namespace {

// Pixels of `image` within `margin_px` of the plate's image in `view` (the deck at `deck_pose`).
cv::Mat nearThePlate(const CameraView& view, const Eigen::Isometry3d& deck_pose, double plate_m,
                     int margin_px) {
  cv::Mat mask = cv::Mat::zeros(view.height_px, view.width_px, CV_8UC1);
  std::vector<cv::Point> polygon;
  const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector2d uv;
    if (!CameraRenderer::project(
            view, deck_pose * Eigen::Vector3d(0.5 * sx[i] * plate_m, 0.5 * sy[i] * plate_m, 0.0),
            &uv))
      return cv::Mat();
    polygon.emplace_back(static_cast<int>(std::lround(uv.x())),
                         static_cast<int>(std::lround(uv.y())));
  }
  cv::fillConvexPoly(mask, polygon, cv::Scalar(255));
  cv::dilate(mask, mask, cv::Mat(), cv::Point(-1, -1), margin_px);
  return mask;
}

}  // namespace

// The floor is drawn only where the plate does not certainly cover the frame: whatever the buffer
// held before never shows, and outside the plate the frame is the floor of a full rendering.
TEST(Renderer, FloorIsLeftOutOnlyUnderThePlate) {
  Fixture f;
  ImageEffects effects;
  effects.noise_std = 0.0;
  std::mt19937_64 pose_rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double plate_m = f.textures->params().pad.plate_size_m;
  int skipped = 0, partial = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const double u01 = 0.5 + 0.5 * unit(pose_rng);
    const double height = trial % 2 == 0 ? 0.2 + 0.3 * u01 : 0.5 + 1.2 * u01;  // [m]
    const Eigen::Isometry3d body =
        bodyPose(Eigen::Vector3d(0.15 * unit(pose_rng), 0.15 * unit(pose_rng), height),
                 0.1 * unit(pose_rng), 0.1 * unit(pose_rng), M_PI * unit(pose_rng));
    const Eigen::Isometry3d deck_pose = f.deck->poseAt(0.37 * trial);
    for (const bool front : {false, true}) {
      SCOPED_TRACE(::testing::Message() << "trial " << trial << (front ? " front" : " bottom"));
      const CameraView view =
          front ? frontCameraView(f.front, body) : bottomCameraView(f.bottom, body);
      CameraRenderer& renderer = front ? *f.front_renderer : *f.bottom_renderer;
      std::mt19937_64 rng(1);
      cv::Mat magenta(360, 640, CV_8UC3, cv::Scalar(255, 0, 255));
      cv::Mat green(360, 640, CV_8UC3, cv::Scalar(0, 255, 0));
      cv::Mat no_plate(360, 640, CV_8UC3, cv::Scalar(0, 0, 0));
      renderer.render(view, deck_pose, {}, effects, &rng, &magenta);
      const bool drew_floor = renderer.lastFrameDrewFloor();
      renderer.render(view, deck_pose, {}, effects, &rng, &green);
      renderer.render(view, deck_pose, {}, effects, &rng, &no_plate, false);
      ASSERT_TRUE(renderer.lastFrameDrewFloor());  // no plate: all floor
      ASSERT_EQ(cv::norm(magenta, green, cv::NORM_INF), 0.0) << "a stale pixel shows";
      const cv::Mat near = nearThePlate(view, deck_pose, plate_m, 3);
      if (near.empty())
        continue;  // the plate crosses the camera's near plane
      cv::Mat diff, away, channels[3];
      cv::absdiff(magenta, no_plate, diff);
      cv::split(diff, channels);
      cv::max(channels[0], channels[1], diff);
      cv::max(diff, channels[2], diff);
      cv::bitwise_not(near, away);
      double worst = 0.0;
      cv::minMaxLoc(diff, nullptr, &worst, nullptr, nullptr, away);
      EXPECT_LE(worst, 1.0) << "the floor away from the plate differs from a full rendering";
      if (!drew_floor)
        ++skipped;
      else if (cv::countNonZero(near) > 0)
        ++partial;
    }
  }
  EXPECT_GT(skipped, 5);  // low over the plate: no floor at all
  EXPECT_GT(partial, 10);
}

// The camera's blur is drawn only around what is not flat (the pad's edges, the H, the LEDs, the
// lights) and over the floor at the floor's own resolution: on and around the plate the frame is
// the whole frame's blur bit for bit, and elsewhere the floor within 5 (its tile lines, drawn
// at a quarter of the resolution) and half a grey level on average.
TEST(Renderer, BlurAroundThePadIsTheWholeFramesBlur) {
  Fixture f;
  ImageEffects sharp_effects, blurred_effects;
  sharp_effects.noise_std = blurred_effects.noise_std = 0.0;
  blurred_effects.blur_sigma_px = 0.8;
  const cv::Size kernel(5, 5);  // 2.5 sigma each side, as the renderer cuts it
  std::mt19937_64 pose_rng(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double plate_m = f.textures->params().pad.plate_size_m;
  int compared = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const double height = 0.3 + 1.5 * (0.5 + 0.5 * unit(pose_rng));  // [m]
    const Eigen::Isometry3d body =
        bodyPose(Eigen::Vector3d(0.4 * unit(pose_rng), 0.4 * unit(pose_rng) - 0.5, height),
                 0.1 * unit(pose_rng), 0.1 * unit(pose_rng), M_PI * unit(pose_rng));
    const Eigen::Isometry3d deck_pose = f.deck->poseAt(0.29 * trial);
    const std::vector<RedLight> lights = {
        {Eigen::Vector3d(0.3 * unit(pose_rng), 0.3 * unit(pose_rng), 0.05), 0.01}};
    for (const bool front : {false, true}) {
      SCOPED_TRACE(::testing::Message() << "trial " << trial << (front ? " front" : " bottom"));
      const CameraView view =
          front ? frontCameraView(f.front, body) : bottomCameraView(f.bottom, body);
      CameraRenderer& renderer = front ? *f.front_renderer : *f.bottom_renderer;
      std::mt19937_64 rng(1);
      cv::Mat blurred, reference;
      renderer.render(view, deck_pose, lights, blurred_effects, &rng, &blurred);
      renderer.render(view, deck_pose, lights, sharp_effects, &rng, &reference);
      cv::GaussianBlur(reference, reference, kernel, blurred_effects.blur_sigma_px);
      cv::Mat diff, channels[3];
      cv::absdiff(blurred, reference, diff);
      cv::split(diff, channels);
      cv::max(channels[0], channels[1], diff);
      cv::max(diff, channels[2], diff);
      const cv::Mat near = nearThePlate(view, deck_pose, plate_m, 2);
      if (near.empty())
        continue;  // the plate crosses the camera's near plane
      double worst_near = 0.0;
      cv::minMaxLoc(diff, nullptr, &worst_near, nullptr, nullptr, near);
      EXPECT_EQ(worst_near, 0.0) << "the pad's blur differs from the whole frame's";
      cv::Mat away;
      cv::bitwise_not(near, away);
      if (cv::countNonZero(away) > 0) {
        double worst_away = 0.0;
        cv::minMaxLoc(diff, nullptr, &worst_away, nullptr, nullptr, away);
        EXPECT_LE(worst_away, 5.0) << "the floor's blur differs from the frame's";
        EXPECT_LT(cv::mean(diff, away)[0], 0.5) << "the floor's blur differs from the frame's";
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 30);
}

// A frame depends on its view, its deck pose and its generator only: not on the frames the
// renderer drew before it (its scratch buffers hold their leftovers), whatever the blur.
TEST(Renderer, AFrameDoesNotDependOnTheFramesBefore) {
  Fixture f;
  ImageEffects effects;
  effects.noise_std = 4.0;
  effects.blur_sigma_px = 2.0;
  const Eigen::Isometry3d before = bodyPose(Eigen::Vector3d(0.3, -0.6, 0.9), 0.1, -0.05, 0.7);
  const Eigen::Isometry3d body = bodyPose(Eigen::Vector3d(-0.2, -0.9, 1.3), -0.05, 0.08, -0.4);
  for (const bool front : {false, true}) {
    SCOPED_TRACE(front ? "front" : "bottom");
    CameraRenderer fresh(f.textures, 640, 360, 1);
    auto view = [&](const Eigen::Isometry3d& b) {
      return front ? frontCameraView(f.front, b) : bottomCameraView(f.bottom, b);
    };
    cv::Mat after_another, alone;
    std::mt19937_64 other_rng(3), rng_a(9), rng_b(9);
    f.bottom_renderer->render(view(before), f.deck->poseAt(0.0), {}, effects, &other_rng,
                              &after_another);
    f.bottom_renderer->render(view(body), f.deck->poseAt(1.0), {}, effects, &rng_a,
                              &after_another);
    fresh.render(view(body), f.deck->poseAt(1.0), {}, effects, &rng_b, &alone);
    EXPECT_EQ(cv::norm(after_another, alone, cv::NORM_INF), 0.0);
  }
}
