// bench_estimator: the estimator's cost per input, one JSON object per line (see scripts/bench).
//   estimator_h_update_us  Estimator::addHDetection (Eqs. 25-27 with its numerical Jacobian, KF2)
//                          against a bare LinearKalmanFilter<5> update with a 3-D measurement
//   estimator_imu_step_us  Estimator::addImu + advanceTo (predicts KF1, KF2, the approach filter)
//                          against a bare LinearKalmanFilter<5> predict
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "deck_landing/estimation/estimator.h"
#include "deck_landing/estimation/kalman_filter.h"
#include "deck_landing/geometry/bottom_camera.h"
#include "deck_landing/geometry/frames.h"

namespace de = deck_landing::estimation;
namespace dg = deck_landing::geometry;

namespace {

using Clock = std::chrono::steady_clock;

double microseconds(Clock::duration d) {
  return std::chrono::duration<double, std::micro>(d).count();
}

void print(const char* figure, double value, const char* baseline, double baseline_value,
           const char* goal) {
  std::printf(
      "{\"figure\": \"%s\", \"value\": %.3f, \"unit\": \"us\", \"baseline\": \"%s\", "
      "\"baseline_value\": %.3f, \"ratio\": %.2f, \"goal\": \"%s\"}\n",
      figure, value, baseline, baseline_value, value / baseline_value, goal);
}

}  // namespace

int main() {
  constexpr int kSteps = 20000;
  de::Estimator estimator{de::EstimatorParams()};
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, 1.0);
  dg::EulerAngles attitude;
  attitude.yaw_rad = 0.3;
  const Eigen::Vector3d h_in_local(0.05, -0.03, 1.0);
  const dg::BottomCameraModel camera;
  Eigen::Vector2d uv;
  camera.project(dg::rotationBodyToLocal(attitude).transpose() * h_in_local, &uv);

  Clock::duration imu_time{}, h_time{};
  int h_calls = 0;
  for (int k = 0; k < kSteps; ++k) {
    const double t = 0.01 * k;
    de::ImuSample imu;
    imu.stamp_s = t;
    imu.roll_rad = 0.002 * noise(rng);
    imu.pitch_rad = 0.002 * noise(rng);
    imu.yaw_rad = attitude.yaw_rad;
    imu.has_rates = imu.has_specific_force = true;
    imu.specific_force_mps2 = Eigen::Vector3d(0, 0, -9.80665);
    auto start = Clock::now();
    estimator.addImu(imu, t);
    estimator.advanceTo(t);
    imu_time += Clock::now() - start;
    if (k % 5 == 0) {
      de::SonarSample sonar;
      sonar.stamp_s = t;
      sonar.range_m = 1.0 + 0.01 * noise(rng);
      estimator.addSonar(sonar, t);
    }
    if (k % 5 == 1) {
      de::HDetectionSample h{t, true, uv.x() + noise(rng), uv.y() + noise(rng), -0.3};
      start = Clock::now();
      estimator.addHDetection(h, t);
      h_time += Clock::now() - start;
      ++h_calls;
    }
  }

  // Baselines: the bare filter arithmetic of KF2.
  de::LinearKalmanFilter<5> kf;
  Eigen::Matrix<double, 5, 5> f = Eigen::Matrix<double, 5, 5>::Identity(), q = f * 1e-4;
  f(0, 2) = f(1, 3) = 0.01;
  Eigen::Matrix<double, 3, 5> hm = Eigen::Matrix<double, 3, 5>::Zero();
  hm(0, 0) = hm(1, 1) = hm(2, 4) = 1.0;
  const Eigen::Matrix3d r = Eigen::Matrix3d::Identity() * 1e-4;
  Clock::duration predict_time{}, update_time{};
  for (int k = 0; k < kSteps; ++k) {
    auto start = Clock::now();
    kf.predict(f, q);
    predict_time += Clock::now() - start;
    const Eigen::Vector3d z(1e-3 * noise(rng), 1e-3 * noise(rng), 1e-3 * noise(rng));
    start = Clock::now();
    kf.update<3>(z, hm, r, INFINITY);
    update_time += Clock::now() - start;
  }
  print("estimator_h_update_us", microseconds(h_time) / h_calls,
        "LinearKalmanFilter<5> update, 3-D measurement", microseconds(update_time) / kSteps,
        "<= 100 us (20 Hz camera)");
  print("estimator_imu_step_us", microseconds(imu_time) / kSteps, "LinearKalmanFilter<5> predict",
        microseconds(predict_time) / kSteps, "<= 100 us (200 Hz IMU)");
  // The figures only mean something if the H was being fused.
  const de::Estimate last = estimator.advanceTo(0.01 * kSteps);
  if (last.stage != de::Estimate::Stage::kLanding || estimator.numericalResets() != 0) {
    std::fprintf(stderr, "bench_estimator: the estimator did not track the H\n");
    return 1;
  }
  return 0;
}
