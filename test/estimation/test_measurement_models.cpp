// gtest of the estimator's observation models against the cameras' own projections: a ground
// point or an H placed in the level frame, projected into the image, comes back where it was,
// with the covariance the pixel noise, the attitude and the height give it.
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "deck_landing/estimation/measurement_models.h"

namespace de = deck_landing::estimation;
namespace dg = deck_landing::geometry;

namespace {
// A level drone at `height_m` over the deck, its attitude and height exact.
de::DroneAtImage levelDrone(double height_m) {
  de::DroneAtImage drone;
  drone.height_m = height_m;
  return drone;
}
}  // namespace

TEST(LedObservation, ExactModelReturnsTheProjectedGroundPoint) {
  const dg::FrontCameraModel camera;
  const Eigen::Vector3d platform_in_body(3.0, -0.5, 2.0);  // level: x forward, y right, z down
  Eigen::Vector2d uv;
  ASSERT_TRUE(camera.project(platform_in_body, &uv));
  de::LedObservation obs;
  ASSERT_TRUE(de::ledObservation(camera, de::ApproachModel::kExact, uv.x(), uv.y(), 2.0,
                                 levelDrone(2.0), &obs));
  EXPECT_NEAR(obs.point_level_m.x(), 3.0, 1e-6);
  EXPECT_NEAR(obs.point_level_m.y(), -0.5, 1e-6);
}

TEST(LedObservation, PaperModelAgreesStraightAhead) {
  // Eqs. 14-18 assume a level drone heading at the platform: there they are exact.
  const dg::FrontCameraModel camera;
  Eigen::Vector2d uv;
  ASSERT_TRUE(camera.project(Eigen::Vector3d(2.5, 0.0, 1.5), &uv));
  de::LedObservation obs;
  ASSERT_TRUE(de::ledObservation(camera, de::ApproachModel::kPaper, uv.x(), uv.y(), 2.0,
                                 levelDrone(1.5), &obs));
  EXPECT_NEAR(obs.point_level_m.x(), 2.5, 1e-3);
  EXPECT_NEAR(obs.point_level_m.y(), 0.0, 1e-3);
}

TEST(LedObservation, CovarianceScalesWithThePixelNoiseAndGrowsWithTheOthers) {
  const dg::FrontCameraModel camera;
  Eigen::Vector2d uv;
  ASSERT_TRUE(camera.project(Eigen::Vector3d(3.0, 0.4, 2.0), &uv));
  de::LedObservation one, two, uncertain;
  de::DroneAtImage drone = levelDrone(2.0);
  ASSERT_TRUE(
      de::ledObservation(camera, de::ApproachModel::kExact, uv.x(), uv.y(), 1.0, drone, &one));
  ASSERT_TRUE(
      de::ledObservation(camera, de::ApproachModel::kExact, uv.x(), uv.y(), 2.0, drone, &two));
  EXPECT_NEAR((two.covariance - 4.0 * one.covariance).norm(), 0.0, 1e-9 * one.covariance.norm());
  EXPECT_GT(one.covariance.determinant(), 0.0);
  EXPECT_NEAR(one.covariance(0, 1), one.covariance(1, 0), 1e-15);
  drone.attitude_covariance = Eigen::Matrix2d::Identity() * 1e-4;
  drone.height_variance_m2 = 0.01;
  ASSERT_TRUE(de::ledObservation(camera, de::ApproachModel::kExact, uv.x(), uv.y(), 1.0, drone,
                                 &uncertain));
  EXPECT_GT(uncertain.covariance(0, 0), one.covariance(0, 0));
  EXPECT_GT(uncertain.covariance(1, 1), one.covariance(1, 1));
}

TEST(LedObservation, FailsWhenTheRayMissesTheGround) {
  const dg::FrontCameraModel camera;
  de::LedObservation obs;
  for (const de::ApproachModel model : {de::ApproachModel::kExact, de::ApproachModel::kPaper}) {
    EXPECT_FALSE(de::ledObservation(camera, model, 320.0, 180.0, 2.0, levelDrone(-1.0), &obs));
    EXPECT_FALSE(de::ledObservation(camera, model, NAN, 180.0, 2.0, levelDrone(2.0), &obs));
  }
}

TEST(HLevelObservation, ReturnsTheProjectedCentreAndAxis) {
  const dg::BottomCameraModel camera;
  const double height_m = 1.5, axis_rad = 0.7;
  const Eigen::Vector3d centre(0.2, -0.1, height_m);  // level: the level frame is B
  const Eigen::Vector3d along =
      centre + 0.1 * Eigen::Vector3d(std::cos(axis_rad), std::sin(axis_rad), 0.0);
  Eigen::Vector2d uv, uv_along;
  ASSERT_TRUE(camera.project(centre, &uv));
  ASSERT_TRUE(camera.project(along, &uv_along));
  const Eigen::Vector2d d = uv_along - uv;
  const double gamma = std::atan2(d.x(), d.y());  // from v toward +u
  de::HLevelObservation obs;
  ASSERT_TRUE(
      de::hLevelObservation(camera, uv.x(), uv.y(), gamma, 1.0, 0.02, levelDrone(height_m), &obs));
  EXPECT_NEAR(obs.value(0), 0.2, 1e-9);
  EXPECT_NEAR(obs.value(1), -0.1, 1e-9);
  EXPECT_NEAR(obs.value(2), axis_rad, 1e-9);
}

TEST(HLevelObservation, CovarianceFromThePixelAndTheAttitude) {
  const dg::BottomCameraModel camera;
  const double height_m = 1.5, sigma_px = 2.0;
  de::HLevelObservation obs;
  de::DroneAtImage drone = levelDrone(height_m);
  ASSERT_TRUE(
      de::hLevelObservation(camera, camera.u0_px, camera.v0_px, 0.0, sigma_px, 0.02, drone, &obs));
  // Straight below the lens: one pixel is k/f * height on the deck.
  const double sigma_m = sigma_px * camera.k_over_f * height_m;
  EXPECT_NEAR(obs.covariance(0, 0), sigma_m * sigma_m, 1e-6 * sigma_m * sigma_m);
  EXPECT_NEAR(obs.covariance(1, 1), sigma_m * sigma_m, 1e-6 * sigma_m * sigma_m);
  // A roll moves the seen point sideways by height x the angle; a pitch, along.
  EXPECT_NEAR(std::fabs(obs.jacobian(1, 3)), height_m, 1e-3);
  EXPECT_NEAR(std::fabs(obs.jacobian(0, 4)), height_m, 1e-3);
  drone.attitude_covariance = Eigen::Matrix2d::Identity() * 1e-4;
  de::HLevelObservation tilted;
  ASSERT_TRUE(de::hLevelObservation(camera, camera.u0_px, camera.v0_px, 0.0, sigma_px, 0.02, drone,
                                    &tilted));
  EXPECT_NEAR(tilted.covariance(1, 1) - obs.covariance(1, 1), 1e-4 * height_m * height_m, 1e-6);
}

TEST(HLevelObservation, FailsWithoutAHeightAboveTheDeck) {
  const dg::BottomCameraModel camera;
  de::HLevelObservation obs;
  EXPECT_FALSE(de::hLevelObservation(camera, 320.0, 180.0, 0.0, 1.0, 0.02, levelDrone(0.0), &obs));
  EXPECT_FALSE(de::hLevelObservation(camera, 320.0, 180.0, 0.0, 1.0, 0.02, levelDrone(-0.5), &obs));
}
