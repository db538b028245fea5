// The IMU's biases (turn-on draw and random walk, against the walk's statistics) and
// misalignment; the sonar's beam cone (the nearest surface in it, a deck's edge included) and its
// dropouts; bad values name their key.
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "deck_sim/scenario.h"
#include "deck_sim/sensors.h"
#include "deck_sim/world.h"

using namespace deck_sim;

namespace {

DroneState atRest() {
  DroneState truth;
  deck_landing::geometry::EulerAngles level;
  level.yaw_rad = 0.4;
  truth.pose.linear() = bodyToInertial(level);
  truth.attitude = level;
  return truth;
}

ImuParams noiseless() {
  ImuParams p;
  p.roll_pitch_noise_std_rad = p.yaw_noise_std_rad = 0.0;
  p.gyro_noise_std_radps = p.accel_noise_std_mps2 = 0.0;
  p.yaw_drift_flying_radps = p.yaw_drift_ground_radps = 0.0;
  return p;
}

std::unique_ptr<World> flyingAt(const Eigen::Vector3d& position) {
  DroneStart start;
  start.position_m = position;
  start.flying = true;
  return std::make_unique<World>(WorldParams(), DroneParams(),
                                 std::make_shared<StationaryDeck>(Eigen::Vector3d::Zero(), 0.0),
                                 start);
}

std::string errorOf(const std::string& yaml) {
  try {
    parseScenario(yaml);
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST(ImuBias, RandomWalkIncrementsHaveTheirVarianceAndAreIndependent) {
  ImuParams p = noiseless();
  const double gyro_walk = 0.01, accel_walk = 0.02, dt = 0.01;
  p.gyro_bias_walk_radps_per_sqrt_s = gyro_walk;
  p.accel_bias_walk_mps2_per_sqrt_s = accel_walk;
  std::mt19937_64 rng(1), bias_rng(2);
  ImuModel imu(p, 9.81, &rng, &bias_rng);
  const DroneState truth = atRest();
  const int samples = 1000000;  // 10000 s
  std::vector<Eigen::Vector3d> gyro(samples), accel(samples);
  for (int k = 0; k < samples; ++k) {
    const ImuSample s = imu.sample(truth, true, k * dt);
    gyro[k] = s.angular_velocity_radps;  // at rest, without noise: the bias itself
    accel[k] = s.linear_acceleration_mps2 - Eigen::Vector3d(0.0, 0.0, -9.81);
  }
  EXPECT_EQ(gyro[0], Eigen::Vector3d::Zero());  // no turn-on bias asked for
  for (int lag : {100, 1000}) {  // 1 s and 10 s
    SCOPED_TRACE("lag " + std::to_string(lag * dt) + " s");
    double gyro_var = 0.0, accel_var = 0.0, product = 0.0;
    int n = 0;
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    for (int k = lag; k < samples; k += lag, ++n) {
      const Eigen::Vector3d dg = gyro[k] - gyro[k - lag];
      gyro_var += dg.squaredNorm() / 3.0;
      accel_var += (accel[k] - accel[k - lag]).squaredNorm() / 3.0;
      if (n > 0)
        product += dg.dot(previous) / 3.0;
      previous = dg;
    }
    gyro_var /= n;
    accel_var /= n;
    EXPECT_NEAR(gyro_var / (gyro_walk * gyro_walk * lag * dt), 1.0, 0.10);
    EXPECT_NEAR(accel_var / (accel_walk * accel_walk * lag * dt), 1.0, 0.10);
    // Successive increments are uncorrelated: a walk, not a drift or a filtered noise.
    EXPECT_LT(std::fabs(product / (n - 1) / gyro_var), 4.0 / std::sqrt(3.0 * n));
  }
}

TEST(ImuBias, TurnOnBiasesAndMisalignmentAreDrawnWithTheirSpread) {
  ImuParams p = noiseless();
  p.gyro_bias_std_radps = 0.02;
  p.accel_bias_std_mps2 = 0.1;
  p.misalignment_std_rad = 0.01;
  double gyro_sq = 0.0, accel_sq = 0.0, roll_sq = 0.0;
  const int models = 400;
  for (int seed = 0; seed < models; ++seed) {
    std::mt19937_64 rng(seed), bias_rng(1000 + seed);
    ImuModel imu(p, 9.81, &rng, &bias_rng);
    const ImuSample s = imu.sample(atRest(), true, 0.0);
    gyro_sq += s.angular_velocity_radps.squaredNorm() / 3.0;
    roll_sq += s.attitude.roll_rad * s.attitude.roll_rad;
    // The force of gravity, turned back by the reported attitude, is straight up (less the bias).
    const Eigen::Vector3d up = bodyToInertial(s.attitude) * (s.linear_acceleration_mps2 -
                                                             imu.accelBias());
    EXPECT_NEAR(up.x(), 0.0, 1e-9);
    EXPECT_NEAR(up.y(), 0.0, 1e-9);
    accel_sq += imu.accelBias().squaredNorm() / 3.0;
  }
  // 1200 draws (400 for the roll): the sample std within about 6% (10%) of the true one.
  EXPECT_NEAR(std::sqrt(gyro_sq / models), 0.02, 0.02 * 0.08);
  EXPECT_NEAR(std::sqrt(accel_sq / models), 0.1, 0.1 * 0.08);
  EXPECT_NEAR(std::sqrt(roll_sq / models), 0.01, 0.01 * 0.15);
}

TEST(ImuBias, OffByDefaultAndWithoutTheGenerator) {
  std::mt19937_64 a(5), b(5);
  ImuModel plain(ImuParams(), 9.81, &a);
  ImuModel with_bias_rng(ImuParams(), 9.81, &b, nullptr);
  EXPECT_EQ(plain.gyroBias(), Eigen::Vector3d::Zero());
  const ImuSample s1 = plain.sample(atRest(), true, 0.01);
  const ImuSample s2 = with_bias_rng.sample(atRest(), true, 0.01);
  EXPECT_EQ(s1.angular_velocity_radps, s2.angular_velocity_radps);
  ImuParams biased;
  biased.gyro_bias_std_radps = 0.01;
  EXPECT_THROW(ImuModel(biased, 9.81, &a), std::invalid_argument);
}

TEST(SonarBeam, TheConeFindsTheDeckEdgeTheAxisMisses) {
  // 3 cm beyond the plate's edge (half side 0.3 m), 0.5 m above it: straight down is the floor
  // (0.65 m away); the beam's cone (half opening 0.175 rad: 8.8 cm at 0.5 m) reaches the plate.
  auto world = flyingAt(Eigen::Vector3d(0.33, 0.0, 0.5));
  std::mt19937_64 rng(1);
  SonarParams ray;
  ray.noise_std_m = 0.0;
  SonarParams cone = ray;
  cone.beam_cone = true;
  SonarModel axis_only(ray, &rng), beam(cone, &rng);
  const SonarSample a = axis_only.sample(*world, 0.0);
  const SonarSample b = beam.sample(*world, 0.0);
  EXPECT_NEAR(a.range_m, 0.65, 1e-3);
  EXPECT_EQ(a.surface, Surface::kFloor);
  EXPECT_EQ(b.surface, Surface::kDeck);
  EXPECT_GT(b.range_m, 0.5 - 2e-3);  // Bullet's ray against a box: within a millimetre or so
  EXPECT_LT(b.range_m, 0.5 / std::cos(0.175) + 1e-3);
  // Over the middle of the plate the cone and the axis agree.
  auto over = flyingAt(Eigen::Vector3d(0.0, 0.05, 0.5));
  EXPECT_NEAR(beam.sample(*over, 0.0).range_m, axis_only.sample(*over, 0.0).range_m, 2e-3);
}

TEST(SonarBeam, DropoutsHaveNoEchoAtTheirRate) {
  auto world = flyingAt(Eigen::Vector3d(0.0, 0.0, 0.8));
  SonarParams p;
  p.dropout_probability = 0.2;
  std::mt19937_64 rng(3);
  SonarModel sonar(p, &rng);
  int dropouts = 0;
  const int readings = 5000;
  for (int k = 0; k < readings; ++k) {
    const SonarSample s = sonar.sample(*world, 0.04 * k);
    if (s.dropout) {
      ++dropouts;
      EXPECT_FALSE(s.valid);
      EXPECT_EQ(s.range_m, std::numeric_limits<double>::infinity());
    } else {
      EXPECT_TRUE(s.valid);
    }
  }
  // Binomial: std sqrt(5000 0.2 0.8) = 28.
  EXPECT_NEAR(dropouts, 1000, 4 * 28);
}

TEST(SensorFaultKeys, BadValuesNameTheKey) {
  EXPECT_NE(errorOf("imu: {gyro_bias_std_radps: -1}").find("'imu.gyro_bias_std_radps'"),
            std::string::npos);
  EXPECT_NE(errorOf("imu: {gyro_bias_walk_radps_per_sqrt_s: 1}")
                .find("'imu.gyro_bias_walk_radps_per_sqrt_s'"),
            std::string::npos);
  EXPECT_NE(errorOf("imu: {accel_bias_std_mps2: 5}").find("'imu.accel_bias_std_mps2'"),
            std::string::npos);
  EXPECT_NE(errorOf("imu: {accel_bias_walk_mps2_per_sqrt_s: -0.1}")
                .find("'imu.accel_bias_walk_mps2_per_sqrt_s'"),
            std::string::npos);
  EXPECT_NE(errorOf("imu: {misalignment_std_rad: 1}").find("'imu.misalignment_std_rad'"),
            std::string::npos);
  EXPECT_NE(errorOf("sonar: {beam_cone: maybe}").find("'sonar.beam_cone'"), std::string::npos);
  EXPECT_NE(
      errorOf("faults: {sonar_dropout_probability: 1.5}").find("'faults.sonar_dropout_probability'"),
      std::string::npos);
}
