// gtest of the shared estimator on synthetic trajectories with known noise: consistency (NEES),
// covariance health, gating, blind gaps, yaw ambiguity, the LED -> H handover, the heave model and
// every kind of bad input.
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "deck_landing/estimation/estimator.h"
#include "deck_landing/geometry/frames.h"
#include "synthetic.h"

namespace de = deck_landing::estimation;
namespace dg = deck_landing::geometry;
using synthetic::Truth;

namespace {

constexpr double kImuDt = 0.01;  // 100 Hz IMU
constexpr double kDeg = M_PI / 180.0;

/// A smooth trajectory: sinusoids around a centre, plus a constant velocity and a constant spin.
struct Trajectory {
  Eigen::Vector3d centre = Eigen::Vector3d(0.05, -0.03, -1.0);  // lens in W [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d amplitude = Eigen::Vector3d(0.05, 0.04, 0.03);
  Eigen::Vector3d omega = Eigen::Vector3d(0.6, 0.8, 0.5);
  double roll_amp = 0.03, pitch_amp = 0.03, attitude_omega = 1.1;
  double yaw0 = 0.4, yaw_amp = 0.2, yaw_omega = 0.3, yaw_rate = 0.0;
  double heave_amp = 0.0, heave_omega = 2.0 * M_PI / 3.0;

  Truth at(double t) const {
    Truth s;
    s.t = t;
    for (int i = 0; i < 3; ++i) {
      s.drone_m(i) = centre(i) + velocity(i) * t + amplitude(i) * std::sin(omega(i) * t);
      s.velocity_mps(i) = velocity(i) + amplitude(i) * omega(i) * std::cos(omega(i) * t);
      s.accel_mps2(i) = -amplitude(i) * omega(i) * omega(i) * std::sin(omega(i) * t);
    }
    const double w = attitude_omega;
    s.attitude.roll_rad = roll_amp * std::sin(w * t);
    s.attitude.pitch_rad = pitch_amp * std::cos(1.3 * w * t);
    s.attitude.yaw_rad = dg::wrapAngle(yaw0 + yaw_rate * t + yaw_amp * std::sin(yaw_omega * t));
    s.euler_rates << roll_amp * w * std::cos(w * t), -pitch_amp * 1.3 * w * std::sin(1.3 * w * t),
        yaw_rate + yaw_amp * yaw_omega * std::cos(yaw_omega * t);
    s.heave_m = heave_amp * std::sin(heave_omega * t);
    s.heave_rate_mps = heave_amp * heave_omega * std::cos(heave_omega * t);
    return s;
  }
};

struct RunOptions {
  double duration_s = 10.0;
  int sonar_every = 5;   // IMU ticks per sonar reading (20 Hz)
  int camera_every = 5;  // IMU ticks per camera frame (20 Hz)
  bool h = true;
  bool leds = false;
  double camera_lag_s = 0.0;  // detections arrive this late, stamped with the image's time
  std::function<bool(double)> h_hidden = [](double) { return false; };
};

using TruthFn = std::function<Truth(double)>;
using CheckFn = std::function<void(const de::Estimate&, const Truth&)>;

/// Feeds the estimator the sensors' view of the truth; calls `check` at 50 Hz.
void run(de::Estimator& estimator, synthetic::Sensors& sensors, const TruthFn& truth_at,
         const RunOptions& options, const CheckFn& check) {
  const int steps = static_cast<int>(std::lround(options.duration_s / kImuDt));
  const int lag_ticks = static_cast<int>(std::lround(options.camera_lag_s / kImuDt));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * kImuDt;
    const Truth truth = truth_at(t);
    estimator.addImu(sensors.imu(truth, kImuDt), t);
    if (k % options.sonar_every == 0)
      estimator.addSonar(sensors.sonar(truth), t);
    if (k % options.camera_every == 1 && k >= lag_ticks) {
      const Truth seen = truth_at((k - lag_ticks) * kImuDt);
      de::HDetectionSample h;
      if (options.h && !options.h_hidden(seen.t) && sensors.h(seen, &h))
        estimator.addHDetection(h, t);
      de::LedDetectionSample led;
      if (options.leds && sensors.led(seen, &led))
        estimator.addLedDetection(led, t);
    }
    if (k % 2 == 0)
      check(estimator.advanceTo(t), truth);
  }
}

bool allFinite(const de::Estimate& e) {
  const double values[] = {e.x_l_m,
                           e.y_l_m,
                           e.z_l_m,
                           e.vx_l_mps,
                           e.vy_l_mps,
                           e.vz_l_mps,
                           e.roll_rad,
                           e.pitch_rad,
                           e.yaw_rad,
                           e.approach_heading_rad,
                           e.approach_distance_m,
                           e.deck_heave_m,
                           e.deck_heave_rate_mps,
                           e.drone_altitude_m,
                           e.drone_climb_rate_mps};
  for (double v : values)
    if (!std::isfinite(v))
      return false;
  return e.covariance.allFinite();
}

// The p-quantile of chi-square with k degrees of freedom (Wilson-Hilferty; good to < 1% for k >
// 30).
double chiSquareQuantile(double k, double z_p) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z_p * std::sqrt(a), 3.0);
}

Eigen::Matrix3d positionYawCovariance(const de::Estimate& e) {
  Eigen::Matrix3d p;
  const int idx[] = {0, 1, 5};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      p(i, j) = e.covariance(idx[i], idx[j]);
  return p;
}

}  // namespace

// ---- parameters
// ----------------------------------------------------------------------------------

TEST(EstimatorParams, DefaultsAreValidAndBadFieldsAreNamed) {
  de::EstimatorParams params;
  std::string why;
  EXPECT_TRUE(params.isValid(&why)) << why;

  const auto expectNamed = [](const de::EstimatorParams& p, const std::string& field) {
    std::string reason;
    EXPECT_FALSE(p.isValid(&reason)) << field;
    EXPECT_NE(reason.find(field), std::string::npos) << reason;
    try {
      de::Estimator estimator(p);
      ADD_FAILURE() << "no exception for " << field;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(field), std::string::npos) << error.what();
    }
  };
  de::EstimatorParams p = params;
  p.kf2.gate_nis = -1.0;
  expectNamed(p, "kf2.gate_nis");
  p = params;
  p.kf1.sonar_sigma_m = NAN;
  expectNamed(p, "kf1.sonar_sigma_m");
  p = params;
  p.approach.lost_timeout_s = 0.0;
  expectNamed(p, "approach.lost_timeout_s");
  p = params;
  p.h_pixel_sigma_px = INFINITY;
  expectNamed(p, "h_pixel_sigma_px");
  p = params;
  p.sonar_max_range_m = p.sonar_min_range_m;
  expectNamed(p, "sonar_max_range_m");
  p = params;
  p.bottom_camera.k_over_f = -1.0;
  expectNamed(p, "bottom_camera.k_over_f");
  p = params;
  p.horizon_s = 0.0;
  expectNamed(p, "horizon_s");
}

// ---- accuracy and consistency -------------------------------------------------------------------

TEST(Estimator, HoverOverTheHTracksTheTruth) {
  synthetic::Noise noise;
  synthetic::Sensors sensors(1, noise);
  de::Estimator estimator(synthetic::paramsFor(noise));
  Trajectory trajectory;
  RunOptions options;
  options.duration_s = 20.0;
  options.camera_lag_s = 0.06;  // Wi-Fi latency: the estimator must compensate it
  double max_pos = 0.0, max_z = 0.0, max_yaw = 0.0, max_att = 0.0;
  run(
      estimator, sensors, [&](double t) { return trajectory.at(t); }, options,
      [&](const de::Estimate& e, const Truth& truth) {
        ASSERT_TRUE(allFinite(e));
        if (truth.t < 2.0)
          return;
        EXPECT_EQ(e.stage, de::Estimate::Stage::kLanding);
        EXPECT_TRUE(e.position_valid && e.altitude_valid && e.attitude_valid && e.yaw_valid);
        const auto err = synthetic::error(e, truth);
        max_pos = std::max(max_pos, err.head<2>().cwiseAbs().maxCoeff());
        max_z = std::max(max_z, std::fabs(err(2)));
        max_att = std::max(max_att, err.segment<2>(3).cwiseAbs().maxCoeff());
        max_yaw = std::max(max_yaw, std::fabs(err(5)));
      });
  // The paper's Table 1 maxima are 2.4-4.2 cm and 1-2 degrees; with these noise levels we expect
  // well under them.
  EXPECT_LT(max_pos, 0.02);
  EXPECT_LT(max_z, 0.03);  // the sonar's 1 cm noise partly passes: the heave state may follow it
  EXPECT_LT(max_att, 1.0 * kDeg);
  EXPECT_LT(max_yaw, 2.0 * kDeg);
  EXPECT_EQ(estimator.numericalResets(), 0u);
}

TEST(Estimator, HoverWithoutImuRatesAndAccelerationsStillTracks) {
  // The fall-back models: constant velocity in KF2, a random-walk climb rate in KF1. A degraded
  // mode: checked against the paper's standard deviations (about 1 cm) rather than its maxima.
  synthetic::Noise noise;
  synthetic::Sensors sensors(2, noise);
  sensors.imu_vectors = false;
  de::Estimator estimator(synthetic::paramsFor(noise));
  Trajectory trajectory;
  RunOptions options;
  options.duration_s = 20.0;
  double sum_pos = 0.0, sum_z = 0.0, max_yaw = 0.0;
  int n = 0;
  run(
      estimator, sensors, [&](double t) { return trajectory.at(t); }, options,
      [&](const de::Estimate& e, const Truth& truth) {
        ASSERT_TRUE(allFinite(e));
        if (truth.t < 2.0)
          return;
        EXPECT_EQ(e.stage, de::Estimate::Stage::kLanding);
        const auto err = synthetic::error(e, truth);
        sum_pos += 0.5 * err.head<2>().squaredNorm();
        sum_z += err(2) * err(2);
        max_yaw = std::max(max_yaw, std::fabs(err(5)));
        ++n;
      });
  EXPECT_LT(std::sqrt(sum_pos / n), 0.012);
  EXPECT_LT(std::sqrt(sum_z / n), 0.012);
  EXPECT_LT(max_yaw, 2.05 * kDeg);  // the paper's Table 1 maximum
}

// Monte-Carlo NEES. The truth follows the filters' own models: the drone hovers at an offset from
// the H under a PD controller driven by white acceleration (which the IMU reports, so that KF2's
// input is exact up to the IMU's noise), the IMU's yaw drifts as a random walk, the deck heaves as
// the damped oscillator of KF1, the IMU's noise is white. For each filter the normalised error
// squared, averaged over the runs at each time step, times the number of runs, is chi-square with
// (runs x dof) degrees of freedom when the filter is consistent: inside its 95% interval at 95% of
// the steps. The steps are correlated in time (KF2's error over about a second), so the fraction
// inside scatters by a few percent from seed to seed (measured over 12 seeds: 90-99%); the test
// asks for 90%, and for the mean over the steps inside the same interval.
struct NeesStatistic {
  double mean = 0.0;      ///< NEES averaged over runs and steps
  double fraction = 0.0;  ///< of the steps whose run-averaged NEES is inside [low, high]
  double low = 0.0, high = 0.0;
  bool consistent() const { return fraction >= 0.9 && mean >= low && mean <= high; }
};

struct NeesStudy {
  NeesStatistic kf2;              ///< (x_l, y_l, yaw), 3 dof
  NeesStatistic height;           ///< KF1's z_l, 1 dof
  NeesStatistic attitude;         ///< KF1's (roll, pitch), 2 dof
  double horizontal_rms_m = 0.0;  ///< of the (x_l, y_l) error over runs and steps [m]
};

constexpr double kNeesHoverOffsetM = 0.15;  // hover point from the H centre; within the 0.3 m deck

// The sensors' noise of the study, and the filter parameters that match it.
synthetic::Noise neesNoise() {
  synthetic::Noise noise;
  noise.h_px = 2.0;
  return noise;
}
de::EstimatorParams neesParams() {
  de::EstimatorParams params = synthetic::paramsFor(neesNoise());
  params.kf1.heave_sigma_m = 0.02;
  return params;
}

/// `miscalibrate` changes each run's sensors (their camera) after they are made: the world's
/// camera then differs from the one the filter is told of.
NeesStudy neesStudy(const de::EstimatorParams& params, unsigned seed,
                    const std::function<void(synthetic::Sensors*)>& miscalibrate = {}) {
  constexpr int kRuns = 50;
  constexpr double kDuration = 24.0, kStart = 4.0;
  constexpr double kAccelSigma = 0.05;  // white acceleration of the drone [m/s^2/sqrt(Hz)]
  constexpr double kStiffness = 1.0, kDamping = 1.4;  // PD hover: omega 1 rad/s, zeta 0.7
  constexpr int kSubsteps = 10;  // the heave integrated at 1 ms: its variance right to < 1%
  synthetic::Noise noise = neesNoise();
  // The world's heave is that of the nominal model, whatever the filter is told.
  const de::EstimatorParams nominal = neesParams();
  const double omega = 2.0 * M_PI / nominal.kf1.heave_period_s, zeta = nominal.kf1.heave_damping;
  const double heave_sigma = nominal.kf1.heave_sigma_m;
  const double heave_q = 4.0 * zeta * omega * omega * omega * heave_sigma * heave_sigma;

  const int samples = static_cast<int>((kDuration - kStart) / 0.02) + 2;
  std::vector<double> nees_kf2(samples, 0.0), nees_z(samples, 0.0), nees_att(samples, 0.0);
  std::vector<int> counts(samples, 0);
  double horizontal_sq_sum = 0.0;
  long horizontal_count = 0;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int run_index = 0; run_index < kRuns; ++run_index) {
    // The accelerometer's bias, drawn from the filter's prior.
    noise.accel_bias_up_mps2 = nominal.kf1.accel_bias_sigma_mps2 * gauss(rng);
    synthetic::Sensors sensors(seed * 1000 + run_index, noise);
    sensors.require_in_image = false;  // the geometry holds outside the image too
    if (miscalibrate)
      miscalibrate(&sensors);
    de::Estimator estimator(params);
    const double bearing = 2.0 * M_PI * unit(rng);
    const Eigen::Vector2d hover_point =
        kNeesHoverOffsetM * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    Eigen::Vector2d pos = hover_point + Eigen::Vector2d(0.02 * gauss(rng), 0.02 * gauss(rng));
    Eigen::Vector2d vel(0.01 * gauss(rng), 0.01 * gauss(rng));
    double heave = heave_sigma * gauss(rng);
    double heave_rate = heave_sigma * omega * gauss(rng);
    double last_t = 0.0;
    Truth state;
    // The drone's acceleration is drawn at each IMU tick and held until the next: the IMU reports
    // the one that acts next, as the estimator assumes (zero-order hold).
    const auto drawAccel = [&] {
      const Eigen::Vector2d white(gauss(rng), gauss(rng));
      return Eigen::Vector2d(kAccelSigma / std::sqrt(kImuDt) * white -
                             kStiffness * (pos - hover_point) - kDamping * vel);
    };
    Eigen::Vector2d accel = drawAccel();
    const TruthFn truth_at = [&](double t) {
      const double dt = t - last_t;
      if (dt > 0.0) {
        pos += vel * dt + 0.5 * accel * dt * dt;
        vel += accel * dt;
        accel = drawAccel();
        // Semi-implicit Euler keeps the lightly damped oscillator's energy right.
        const double h = dt / kSubsteps;
        for (int i = 0; i < kSubsteps; ++i) {
          heave_rate += (-omega * omega * heave - 2.0 * zeta * omega * heave_rate) * h +
                        std::sqrt(heave_q * h) * gauss(rng);
          heave += heave_rate * h;
        }
        last_t = t;
      }
      state.accel_mps2.head<2>() = accel;
      state.t = t;
      state.drone_m << pos.x(), pos.y(), -1.2 - 0.1 * std::sin(0.7 * t);
      state.velocity_mps << vel.x(), vel.y(), -0.07 * std::cos(0.7 * t);
      state.accel_mps2.z() = 0.049 * std::sin(0.7 * t);
      state.attitude.roll_rad = 0.03 * std::sin(1.1 * t);
      state.attitude.pitch_rad = 0.02 * std::cos(0.9 * t);
      state.attitude.yaw_rad = 0.3 + 0.2 * std::sin(0.4 * t);
      state.euler_rates << 0.033 * std::cos(1.1 * t), -0.018 * std::sin(0.9 * t),
          0.08 * std::cos(0.4 * t);
      state.heave_m = heave;
      state.heave_rate_mps = heave_rate;
      return state;
    };
    RunOptions options;
    options.duration_s = kDuration;
    int index = 0;
    run(estimator, sensors, truth_at, options, [&](const de::Estimate& e, const Truth& truth) {
      if (truth.t < kStart || index >= samples)
        return;
      const auto err = synthetic::error(e, truth);
      Eigen::Vector3d exy;
      exy << err(0), err(1), err(5);
      nees_kf2[index] += exy.dot(positionYawCovariance(e).ldlt().solve(exy));
      nees_z[index] += err(2) * err(2) / e.covariance(2, 2);
      horizontal_sq_sum += err(0) * err(0) + err(1) * err(1);
      ++horizontal_count;
      const Eigen::Vector2d e_att = err.segment<2>(3);
      nees_att[index] += e_att.dot(e.covariance.block<2, 2>(3, 3).ldlt().solve(e_att));
      ++counts[index];
      ++index;
    });
  }
  const auto statistic = [&](const std::vector<double>& nees, int dof) {
    NeesStatistic out;
    const double k = kRuns * dof;
    out.low = chiSquareQuantile(k, -1.959964) / kRuns;
    out.high = chiSquareQuantile(k, 1.959964) / kRuns;
    int inside = 0, total = 0;
    for (std::size_t i = 0; i < nees.size(); ++i) {
      if (counts[i] != kRuns)
        continue;
      const double average = nees[i] / kRuns;
      inside += (average >= out.low && average <= out.high) ? 1 : 0;
      out.mean += average;
      ++total;
    }
    if (total > 0) {
      out.mean /= total;
      out.fraction = static_cast<double>(inside) / total;
    }
    return out;
  };
  NeesStudy study;
  study.kf2 = statistic(nees_kf2, 3);
  study.height = statistic(nees_z, 1);
  study.attitude = statistic(nees_att, 2);
  study.horizontal_rms_m =
      horizontal_count > 0 ? std::sqrt(horizontal_sq_sum / horizontal_count) : 0.0;
  return study;
}

void printNees(const char* label, const NeesStudy& study) {
  const auto line = [label](const char* name, const NeesStatistic& s) {
    std::printf("%s %-24s mean NEES %.2f, %3.0f%% of the steps inside [%.2f, %.2f]\n", label, name,
                s.mean, 100.0 * s.fraction, s.low, s.high);
  };
  line("kf2 (x_l, y_l, yaw)", study.kf2);
  line("kf1 z_l", study.height);
  line("kf1 (roll, pitch)", study.attitude);
  std::printf("%s horizontal error rms %.1f mm\n", label, 1000.0 * study.horizontal_rms_m);
}

TEST(Estimator, NeesWithinChiSquareBoundsAtEveryStepOnModelTrajectories) {
  const NeesStudy study = neesStudy(neesParams(), 42);
  printNees("matched:", study);
  const auto expectConsistent = [](const NeesStatistic& s, const char* name) {
    RecordProperty(std::string(name) + "_mean_nees", std::to_string(s.mean));
    EXPECT_GE(s.fraction, 0.9) << name << ": steps inside the 95% interval";
    EXPECT_GT(s.mean, s.low) << name;
    EXPECT_LT(s.mean, s.high) << name;
  };
  expectConsistent(study.kf2, "kf2");
  expectConsistent(study.height, "kf1_height");
  expectConsistent(study.attitude, "kf1_attitude");
}

// The same check must fail for a filter that is told the wrong noise: the measurement noise (R)
// or the process noise (Q) scaled, so that the filter is over- or under-confident.
TEST(Estimator, NeesCheckFailsForOverOrUnderConfidentFilters) {
  const auto scaleR = [](double variance_factor) {
    de::EstimatorParams p = neesParams();
    const double f = std::sqrt(variance_factor);
    p.h_pixel_sigma_px *= f;
    p.h_angle_sigma_rad *= f;
    p.kf1.sonar_sigma_m *= f;
    p.kf1.attitude_sigma_rad *= f;
    return p;
  };
  const auto scaleQ = [](double variance_factor) {
    de::EstimatorParams p = neesParams();
    const double f = std::sqrt(variance_factor);
    p.kf2.acceleration_sigma_mps2 *= f;
    p.kf2.yaw_walk_rad2_per_s *= variance_factor;
    p.kf1.gyro_sigma_radps *= f;
    p.kf1.acceleration_sigma_mps2 *= f;
    p.kf1.heave_sigma_m *= f;
    return p;
  };
  struct Case {
    const char* name;
    de::EstimatorParams params;
  };
  const Case cases[] = {{"R x 0.5:", scaleR(0.5)},
                        {"R x 2:", scaleR(2.0)},
                        {"Q x 0.25:", scaleQ(0.25)},
                        {"Q x 4:", scaleQ(4.0)}};
  for (const Case& c : cases) {
    const NeesStudy study = neesStudy(c.params, 42);
    printNees(c.name, study);
    // Each case scales the noise of all three filters: each of them must trip.
    EXPECT_FALSE(study.kf2.consistent()) << c.name << " kf2 passed the consistency check";
    EXPECT_FALSE(study.height.consistent()) << c.name << " kf1_height passed the consistency check";
    EXPECT_FALSE(study.attitude.consistent())
        << c.name << " kf1_attitude passed the consistency check";
  }
}

// Calibration tolerance (issue #15): the world's bottom camera 5% off in focal length, or turned
// 2 degrees on its mount, while the filter is told the nominal camera. The filter neither models
// nor estimates these errors: KF2 is then not consistent (its mean NEES far above the 95% band;
// docs/estimator.md), because each is a bias, not noise.
// What must hold: KF1 does not use the camera and stays consistent, and KF2's horizontal error
// is the miscalibration's own geometric effect, not amplified by the filter: 5% of the 0.15 m
// offset, or 2 degrees at the 1.2 m height (which shrinks to under 1 cm at the commit height).
TEST(Estimator, AMiscalibratedBottomCameraBiasesKf2ByItsGeometryOnly) {
  struct Case {
    const char* name;
    double geometric_bias_m;
    std::function<void(synthetic::Sensors*)> miscalibrate;
  };
  const double k_over_f = deck_landing::geometry::BottomCameraModel().k_over_f;
  const double tilt_bias_m = 1.2 * std::tan(2.0 * kDeg);
  const std::vector<Case> cases = {
      {"focal +5%:", 0.05 * kNeesHoverOffsetM,
       [=](synthetic::Sensors* s) { s->bottom.k_over_f = k_over_f / 1.05; }},
      {"focal -5%:", 0.05 * kNeesHoverOffsetM,
       [=](synthetic::Sensors* s) { s->bottom.k_over_f = k_over_f / 0.95; }},
      {"mount 2 deg about x_B:", tilt_bias_m,
       [](synthetic::Sensors* s) {
         s->bottom_mount = Eigen::AngleAxisd(2.0 * kDeg, Eigen::Vector3d::UnitX()).matrix();
       }},
      {"mount 2 deg about y_B:", tilt_bias_m, [](synthetic::Sensors* s) {
         s->bottom_mount = Eigen::AngleAxisd(2.0 * kDeg, Eigen::Vector3d::UnitY()).matrix();
       }}};
  const double matched_rms_m = neesStudy(neesParams(), 42).horizontal_rms_m;
  for (const Case& c : cases) {
    const NeesStudy study = neesStudy(neesParams(), 42, c.miscalibrate);
    printNees(c.name, study);
    EXPECT_TRUE(study.height.consistent()) << c.name;
    EXPECT_TRUE(study.attitude.consistent()) << c.name;
    EXPECT_LT(study.horizontal_rms_m, 1.15 * std::hypot(c.geometric_bias_m, matched_rms_m))
        << c.name << " the filter amplifies the miscalibration";
    EXPECT_GT(study.horizontal_rms_m, matched_rms_m) << c.name << " no miscalibration applied";
  }
}

// ---- covariance health
// ---------------------------------------------------------------------------

TEST(Estimator, CovarianceStaysSymmetricPositiveSemiDefiniteThrough10000RandomSteps) {
  synthetic::Noise noise;
  de::Estimator estimator(synthetic::paramsFor(noise));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss;
  double t = 0.0;
  const auto checkPsd = [](const auto& p, const char* name, int step) {
    const double scale = std::max(1.0, p.cwiseAbs().maxCoeff());
    ASSERT_TRUE(p.allFinite()) << name << " at step " << step;
    ASSERT_LT((p - p.transpose()).cwiseAbs().maxCoeff(), 1e-9 * scale) << name << " at " << step;
    using Matrix = std::decay_t<decltype(p)>;
    Eigen::SelfAdjointEigenSolver<Matrix> solver(p);
    ASSERT_GT(solver.eigenvalues().minCoeff(), -1e-9 * scale) << name << " at step " << step;
  };
  for (int step = 0; step < 10000; ++step) {
    t += 0.002 + 0.05 * unit(rng);
    const double kind = unit(rng);
    if (kind < 0.4) {
      de::ImuSample imu;
      imu.stamp_s = t;
      imu.roll_rad = 0.2 * gauss(rng);
      imu.pitch_rad = 0.2 * gauss(rng);
      imu.yaw_rad = M_PI * (2.0 * unit(rng) - 1.0);
      imu.has_rates = unit(rng) < 0.8;
      imu.body_rates_radps = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
      imu.has_specific_force = unit(rng) < 0.8;
      imu.specific_force_mps2 = Eigen::Vector3d(gauss(rng), gauss(rng), -9.8 + 3.0 * gauss(rng));
      estimator.addImu(imu, t);
    } else if (kind < 0.6) {
      de::SonarSample sonar;
      sonar.stamp_s = t - 0.1 * unit(rng);
      sonar.range_m = 0.3 + 2.0 * unit(rng);
      estimator.addSonar(sonar, t);
    } else if (kind < 0.85) {
      de::HDetectionSample h;
      h.stamp_s = t - 0.2 * unit(rng);
      h.found = unit(rng) < 0.9;
      h.u_px = 640.0 * unit(rng);
      h.v_px = 360.0 * unit(rng);
      h.angle_rad = M_PI * (unit(rng) - 0.5);
      estimator.addHDetection(h, t);
    } else {
      de::LedDetectionSample led;
      led.stamp_s = t - 0.2 * unit(rng);
      led.found = unit(rng) < 0.9;
      led.u_px = 640.0 * unit(rng);
      led.v_px = 360.0 * unit(rng);
      estimator.addLedDetection(led, t);
    }
    const de::Estimate e = estimator.advanceTo(t);
    ASSERT_TRUE(allFinite(e)) << "step " << step;
    checkPsd(e.covariance, "estimate", step);
    checkPsd(estimator.kf2().covariance(), "kf2", step);
    checkPsd(estimator.kf1().verticalCovariance(), "kf1 vertical", step);
    checkPsd(estimator.kf1().attitudeCovariance(), "kf1 attitude", step);
    checkPsd(estimator.approachFilter().covariance(), "approach", step);
  }
  EXPECT_EQ(estimator.numericalResets(), 0u);
}

// ---- outliers, blind gaps, yaw ------------------------------------------------------------------

TEST(Estimator, OutliersAreGated) {
  synthetic::Noise noise;
  synthetic::Sensors sensors(3, noise);
  de::Estimator estimator(synthetic::paramsFor(noise));
  Trajectory trajectory;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double max_pos = 0.0, max_z = 0.0;
  int h_outliers = 0, sonar_outliers = 0;
  const int steps = 1500;
  for (int k = 0; k <= steps; ++k) {
    const double t = k * kImuDt;
    const Truth truth = trajectory.at(t);
    estimator.addImu(sensors.imu(truth, kImuDt), t);
    if (k % 5 == 0) {
      de::SonarSample sonar = sensors.sonar(truth);
      if (t > 3.0 && unit(rng) < 0.1) {  // a reflection: half a metre short
        sonar.range_m -= 0.5;
        ++sonar_outliers;
      }
      estimator.addSonar(sonar, t);
    }
    if (k % 5 == 1) {
      de::HDetectionSample h;
      if (sensors.h(truth, &h)) {
        if (t > 3.0 && unit(rng) < 0.1) {  // a false match 60 px away
          h.u_px += 60.0;
          h.v_px -= 30.0;
          ++h_outliers;
        }
        estimator.addHDetection(h, t);
      }
    }
    if (k % 2 == 0 && t > 3.0) {
      const auto err = synthetic::error(estimator.advanceTo(t), truth);
      max_pos = std::max(max_pos, err.head<2>().cwiseAbs().maxCoeff());
      max_z = std::max(max_z, std::fabs(err(2)));
    }
  }
  ASSERT_GT(h_outliers, 10);
  ASSERT_GT(sonar_outliers, 10);
  const auto& r = estimator.rejections();
  EXPECT_GE(r.count(de::InputSource::kH, de::RejectReason::kGated),
            static_cast<std::uint64_t>(h_outliers));
  EXPECT_GE(r.count(de::InputSource::kSonar, de::RejectReason::kGated),
            static_cast<std::uint64_t>(sonar_outliers));
  EXPECT_LT(max_pos, 0.02);
  EXPECT_LT(max_z, 0.03);  // the sonar's 1 cm noise partly passes: the heave state may follow it
}

TEST(Estimator, RecoversWithin1sOfReacquiringAfterA2sBlindGap) {
  synthetic::Noise noise;
  synthetic::Sensors sensors(11, noise);
  de::Estimator estimator(synthetic::paramsFor(noise));
  Trajectory trajectory;
  trajectory.amplitude << 0.12, 0.10, 0.03;  // the drone keeps moving while blind
  trajectory.omega << 0.9, 0.7, 0.5;
  constexpr double kBlindFrom = 5.0, kBlindTo = 7.0;
  RunOptions options;
  options.duration_s = 10.0;
  options.h_hidden = [](double t) { return t >= kBlindFrom && t < kBlindTo; };
  double sigma_before = 0.0, sigma_end_of_gap = 0.0, worst_after = 0.0, worst_before = 0.0;
  bool valid_through_gap = true;
  run(
      estimator, sensors, [&](double t) { return trajectory.at(t); }, options,
      [&](const de::Estimate& e, const Truth& truth) {
        const auto err = synthetic::error(e, truth);
        const double pos_err = err.head<2>().norm();
        const double sigma = std::sqrt(e.covariance(0, 0) + e.covariance(1, 1));
        if (truth.t > 4.0 && truth.t < kBlindFrom) {
          sigma_before = std::max(sigma_before, sigma);
          worst_before = std::max(worst_before, pos_err);
        }
        if (truth.t >= kBlindFrom && truth.t < kBlindTo) {
          sigma_end_of_gap = sigma;
          valid_through_gap = valid_through_gap && e.position_valid;
        }
        if (truth.t >= kBlindTo + 1.0)
          worst_after = std::max(worst_after, pos_err);
      });
  EXPECT_LT(worst_before, 0.02);
  EXPECT_TRUE(valid_through_gap) << "KF2 must predict through a 2 s gap";
  EXPECT_GT(sigma_end_of_gap, 5.0 * sigma_before) << "the covariance must grow while blind";
  EXPECT_LT(worst_after, 0.02) << "error 1 s after re-acquiring";
}

TEST(Estimator, YawNeverFlipsWhileSpinningWithADriftingImu) {
  synthetic::Noise noise;
  noise.h_angle_rad = 0.05;
  noise.imu_yaw_offset_rad = 60.0 * kDeg;  // the IMU's yaw is off by 60 degrees at start
  noise.yaw_drift_walk_rad2_per_s = 2e-3;  // and drifts fast
  synthetic::Sensors sensors(13, noise, 0.7);
  de::EstimatorParams params = synthetic::paramsFor(noise);
  params.pad_set_angle_rad = 0.7;
  params.kf2.initial_yaw_sigma_rad = 1.0;
  de::Estimator estimator(params);
  Trajectory trajectory;
  trajectory.yaw_rate = 0.6;  // a full turn every 10 s
  trajectory.yaw_amp = 0.0;
  RunOptions options;
  options.duration_s = 25.0;
  options.h_hidden = [](double t) { return std::fmod(t, 6.0) > 4.5; };  // and blind now and then
  double worst = 0.0;
  run(
      estimator, sensors, [&](double t) { return trajectory.at(t); }, options,
      [&](const de::Estimate& e, const Truth& truth) {
        if (!e.yaw_valid)
          return;
        worst = std::max(worst, std::fabs(synthetic::error(e, truth)(5)));
      });
  EXPECT_TRUE(estimator.kf2().yawFixed());
  EXPECT_LT(worst, 10.0 * kDeg) << "the yaw flipped or drifted away";
}

// ---- approach stage and handover
// -----------------------------------------------------------------

TEST(Estimator, ApproachThenHandoverToTheHWithoutAJump) {
  synthetic::Noise noise;
  synthetic::Sensors sensors(17, noise);
  de::Estimator estimator(synthetic::paramsFor(noise));
  // Flying north at 0.25 m/s, 1 m up, from 1.5 m south of the H, heading at it; passes over it.
  Trajectory trajectory;
  trajectory.centre << -1.5, 0.08, -1.0;
  trajectory.velocity << 0.25, 0.0, 0.0;
  trajectory.amplitude << 0.0, 0.02, 0.02;
  trajectory.yaw0 = 0.0;
  trajectory.yaw_amp = 0.03;
  RunOptions options;
  options.duration_s = 9.0;
  options.leds = true;
  std::vector<de::Estimate> estimates;
  std::vector<Truth> truths;
  run(
      estimator, sensors, [&](double t) { return trajectory.at(t); }, options,
      [&](const de::Estimate& e, const Truth& truth) {
        estimates.push_back(e);
        truths.push_back(truth);
      });
  int first_approach = -1, handover = -1;
  double worst_heading = 0.0, sum_heading = 0.0;
  int heading_samples = 0;
  for (std::size_t i = 0; i < estimates.size(); ++i) {
    const de::Estimate& e = estimates[i];
    ASSERT_TRUE(allFinite(e));
    if (e.stage == de::Estimate::Stage::kApproach && first_approach < 0)
      first_approach = i;
    if (e.stage == de::Estimate::Stage::kLanding && handover < 0)
      handover = i;
    if (e.stage == de::Estimate::Stage::kApproach && e.approach_distance_m > 0.5) {
      // Heading to the platform: the bearing of the H from x_B, negated.
      const Truth& truth = truths[i];
      const Eigen::Vector2d level =
          de::yawRotation(-truth.attitude.yaw_rad) * Eigen::Vector2d(truth.xL(), truth.yL());
      const double heading_error =
          std::fabs(e.approach_heading_rad + std::atan2(level.y(), level.x()));
      worst_heading = std::max(worst_heading, heading_error);
      sum_heading += heading_error;
      ++heading_samples;
      EXPECT_NEAR(e.approach_distance_m, level.x(), 0.05 * level.x() + 0.03);
    }
  }
  ASSERT_GE(first_approach, 0) << "the LEDs were never used";
  ASSERT_GT(handover, first_approach) << "no handover to the H";
  ASSERT_GT(heading_samples, 50);
  // The paper (Fig. 21): mean error 1.03 degrees, max 8.35.
  EXPECT_LT(sum_heading / heading_samples, 1.03 * kDeg);
  EXPECT_LT(worst_heading, 4.0 * kDeg);

  // The step across the handover. What the controllers hold, the H in the drone's level frame
  // (x_b, y_b, l and the heading), must not step by more than the H measurement's own noise (pixel
  // and attitude noise at this height) plus the motion of one step. In L, the position also turns
  // with the yaw, which the first H corrects by the IMU yaw's drift so far: that is bounded by
  // the prior's drift, not by the H's noise.
  const de::Estimate& before = estimates[handover - 1];
  const de::Estimate& after = estimates[handover];
  const double z = truths[handover].zL();
  const double measurement_sigma = std::hypot(z * 0.00146 * noise.h_px, z * noise.attitude_rad);
  const double motion = 0.25 * 0.02;
  const auto level = [](const de::Estimate& e) {
    return Eigen::Vector2d(de::yawRotation(-e.yaw_rad) * Eigen::Vector2d(e.x_l_m, e.y_l_m));
  };
  const double level_jump = (level(after) - level(before)).norm();
  const double bound = measurement_sigma + motion;  // within 1 sigma of the H's noise
  EXPECT_LT(level_jump, bound) << "level-frame jump at the handover";
  EXPECT_LT(std::fabs(after.approach_distance_m - before.approach_distance_m), bound);
  EXPECT_LT(std::fabs(dg::wrapAngle(after.approach_heading_rad - before.approach_heading_rad)),
            bound / level(before).norm());
  const double drift_sigma = std::sqrt(noise.yaw_drift_walk_rad2_per_s * truths[handover].t +
                                       std::pow(noise.h_angle_rad, 2));
  const double yaw_jump = std::fabs(dg::wrapAngle(after.yaw_rad - before.yaw_rad));
  EXPECT_LT(yaw_jump, 3.0 * drift_sigma);
  const double jump = std::hypot(after.x_l_m - before.x_l_m, after.y_l_m - before.y_l_m);
  EXPECT_LT(jump, bound + yaw_jump * level(before).norm());
  // Then the H estimate is accurate while the H is in view, and l goes negative once the platform
  // is behind.
  bool saw_behind = false;
  for (std::size_t i = handover + 20; i < estimates.size(); ++i) {
    if (std::fabs(truths[i].xL()) > 0.2)
      continue;  // about to leave the bottom image
    const auto err = synthetic::error(estimates[i], truths[i]);
    EXPECT_LT(err.head<2>().norm(), 0.02) << "t = " << truths[i].t;
    saw_behind = saw_behind || estimates[i].approach_distance_m < 0.0;
  }
  EXPECT_TRUE(saw_behind);
}

// The step of the published estimate across the LED -> H handover, over many approaches. What the
// controllers hold, the H in the drone's level frame (x_b, y_b, l and the approach heading), steps
// by the Kalman gain times the innovation: the approach estimate's error corrected by the H. It
// stays under 1 sigma of the H position measurement's noise at that height (pixel and attitude)
// at every handover because the approach estimate is better than one H measurement (the approach
// filter integrates the IMU's acceleration) and because KF2's prior keeps its correlation with the
// yaw (so the first H's yaw correction turns the prior rather than overruling it). The yaw in L
// moves by the IMU drift the first H corrects; after it, the yaw error is what its std says.
TEST(Estimator, HandoverStepsByLessThanTheHMeasurementNoise) {
  constexpr int kApproaches = 100;
  synthetic::Noise noise;
  const de::EstimatorParams params = synthetic::paramsFor(noise);
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double sum_level2 = 0.0, max_level = 0.0, sum_heading2 = 0.0, max_heading = 0.0, sum_yaw2 = 0.0,
         sum_yaw_error2 = 0.0, sum_yaw_variance = 0.0, sum_sigma2 = 0.0;
  int handovers = 0;
  for (int run_index = 0; run_index < kApproaches; ++run_index) {
    synthetic::Sensors sensors(500 + run_index, noise);
    de::Estimator estimator(params);
    Trajectory trajectory;
    trajectory.centre << -1.5, 0.1 * unit(rng), -1.0 - 0.1 * unit(rng);
    trajectory.velocity << 0.25, 0.0, 0.0;
    trajectory.amplitude << 0.0, 0.02, 0.02;
    trajectory.yaw0 = 0.05 * unit(rng);
    trajectory.yaw_amp = 0.03;
    RunOptions options;
    options.duration_s = 7.0;
    options.leds = true;
    de::Estimate before, previous;
    Truth truth_before, truth_previous;
    bool have_previous = false, done = false;
    run(
        estimator, sensors, [&](double t) { return trajectory.at(t); }, options,
        [&](const de::Estimate& e, const Truth& truth) {
          if (done)
            return;
          if (e.stage == de::Estimate::Stage::kLanding) {
            if (!have_previous || previous.stage != de::Estimate::Stage::kApproach)
              return;
            before = previous;
            truth_before = truth_previous;
            done = true;
            // The step, less the true motion of the H in the level frame over it.
            const auto level = [](const Eigen::Vector2d& xy, double yaw) {
              return Eigen::Vector2d(de::yawRotation(-yaw) * xy);
            };
            const Eigen::Vector2d step = level({e.x_l_m, e.y_l_m}, e.yaw_rad) -
                                         level({before.x_l_m, before.y_l_m}, before.yaw_rad);
            const Eigen::Vector2d motion =
                level({truth.xL(), truth.yL()}, truth.attitude.yaw_rad) -
                level({truth_before.xL(), truth_before.yL()}, truth_before.attitude.yaw_rad);
            const Eigen::Vector2d jump = step - motion;
            const double z = truth.zL();
            const double sigma =
                std::hypot(z * params.bottom_camera.k_over_f * noise.h_px, z * noise.attitude_rad);
            sum_level2 += jump.squaredNorm() / 2.0;
            sum_sigma2 += sigma * sigma;
            max_level = std::max(max_level, jump.norm() / sigma);
            const double distance = level({e.x_l_m, e.y_l_m}, e.yaw_rad).norm();
            const auto heading = [](const Eigen::Vector2d& level_point) {
              return -std::atan2(level_point.y(), level_point.x());
            };
            const double true_heading_step =
                dg::wrapAngle(heading(level({truth.xL(), truth.yL()}, truth.attitude.yaw_rad)) -
                              heading(level({truth_before.xL(), truth_before.yL()},
                                            truth_before.attitude.yaw_rad)));
            const double heading_step =
                dg::wrapAngle(e.approach_heading_rad - before.approach_heading_rad) -
                true_heading_step;
            sum_heading2 += std::pow(heading_step * distance / sigma, 2);
            max_heading = std::max(max_heading, std::fabs(heading_step) * distance / sigma);
            sum_yaw2 += std::pow(dg::wrapAngle(e.yaw_rad - before.yaw_rad), 2);
            sum_yaw_error2 += std::pow(dg::wrapAngle(e.yaw_rad - truth.attitude.yaw_rad), 2);
            sum_yaw_variance += e.covariance(5, 5);
            ++handovers;
            return;
          }
          previous = e;
          truth_previous = truth;
          have_previous = true;
        });
  }
  ASSERT_GT(handovers, kApproaches * 9 / 10);
  const double rms_level = std::sqrt(sum_level2 / handovers);
  const double rms_sigma = std::sqrt(sum_sigma2 / handovers);
  const double rms_heading = std::sqrt(sum_heading2 / handovers);  // in units of sigma / distance
  const double rms_yaw = std::sqrt(sum_yaw2 / handovers);
  const double rms_yaw_error = std::sqrt(sum_yaw_error2 / handovers);
  const double yaw_sigma = std::sqrt(sum_yaw_variance / handovers);
  std::printf(
      "handover over %d approaches: level-frame step rms %.2f mm per axis, largest %.2f sigma of "
      "the H's noise (%.2f mm rms); heading step rms %.2f, largest %.2f sigma/distance; yaw step "
      "rms %.2f deg, yaw error after it %.2f deg rms (its std %.2f deg)\n",
      handovers, 1e3 * rms_level, max_level, 1e3 * rms_sigma, rms_heading, max_heading,
      rms_yaw / kDeg, rms_yaw_error / kDeg, yaw_sigma / kDeg);
  EXPECT_LT(max_level, 1.0) << "a level-frame step above 1 sigma of the H measurement's noise";
  EXPECT_LT(rms_level, 0.5 * rms_sigma);
  EXPECT_LT(max_heading, 1.0) << "a heading step above 1 sigma of the H's noise over the distance";
  // The yaw after the step is as good as its covariance says (100 runs: the rms within 15%).
  EXPECT_LT(rms_yaw_error, 1.15 * yaw_sigma) << "the first H leaves the yaw within its std";
}

TEST(Estimator, PaperApproachModelIsSelectableAndCoarser) {
  synthetic::Noise noise;
  noise.led_px = 0.5;
  Trajectory trajectory;
  trajectory.centre << -0.9, 0.2, -1.2;  // the platform 0.9 m north, 0.2 m west, 1.2 m below
  trajectory.amplitude.setZero();
  trajectory.roll_amp = trajectory.pitch_amp = 0.05;
  trajectory.yaw0 = -0.15;
  trajectory.yaw_amp = 0.0;
  double worst[2] = {0.0, 0.0}, sum[2] = {0.0, 0.0};
  int samples[2] = {0, 0};
  for (int m = 0; m < 2; ++m) {
    synthetic::Sensors sensors(19, noise);
    de::EstimatorParams params = synthetic::paramsFor(noise);
    params.approach_model = m == 0 ? de::ApproachModel::kExact : de::ApproachModel::kPaper;
    de::Estimator estimator(params);
    RunOptions options;
    options.duration_s = 4.0;
    options.leds = true;
    options.h = false;
    run(
        estimator, sensors, [&](double t) { return trajectory.at(t); }, options,
        [&](const de::Estimate& e, const Truth& truth) {
          if (truth.t < 1.0)
            return;
          ASSERT_EQ(e.stage, de::Estimate::Stage::kApproach);
          const Eigen::Vector2d level =
              de::yawRotation(-truth.attitude.yaw_rad) * Eigen::Vector2d(truth.xL(), truth.yL());
          const double error = std::fabs(e.approach_heading_rad + std::atan2(level.y(), level.x()));
          worst[m] = std::max(worst[m], error);
          sum[m] += error;
          ++samples[m];
        });
  }
  const double mean[2] = {sum[0] / samples[0], sum[1] / samples[1]};
  std::printf(
      "approach heading error, mean / max: exact model %.2f / %.2f deg, paper's Eq. 14 "
      "%.2f / %.2f deg\n",
      mean[0] / kDeg, worst[0] / kDeg, mean[1] / kDeg, worst[1] / kDeg);
  EXPECT_LT(mean[0], 1.03 * kDeg) << "the paper's mean error";
  EXPECT_LT(worst[1], 8.35 * kDeg) << "the paper's max error";
  EXPECT_GT(mean[1], mean[0]) << "Eq. 14 ignores the tilt; the exact model does not";
}

// ---- the heave model ----------------------------------------------------------------------------

TEST(Estimator, DeckHeaveIsNotTakenForDroneMotion) {
  synthetic::Noise noise;
  synthetic::Sensors sensors(23, noise);
  de::Estimator estimator(synthetic::paramsFor(noise));
  Trajectory trajectory;
  trajectory.amplitude << 0.03, 0.03, 0.0;  // the drone holds its altitude exactly
  trajectory.heave_amp = 0.03;              // the deck heaves 3 cm (emulator: up to 6 cm)
  trajectory.heave_omega = 2.0 * M_PI / 3.5;
  RunOptions options;
  options.duration_s = 30.0;
  double sum_alt = 0.0, sum_z = 0.0, sum_heave = 0.0;
  int n = 0;
  run(
      estimator, sensors, [&](double t) { return trajectory.at(t); }, options,
      [&](const de::Estimate& e, const Truth& truth) {
        if (truth.t < 8.0)
          return;
        sum_alt += std::pow(e.drone_altitude_m - truth.altitude(), 2);
        sum_z += std::pow(e.z_l_m - truth.zL(), 2);
        sum_heave += std::pow(e.deck_heave_m - truth.heave_m, 2);
        ++n;
      });
  const double rms_alt = std::sqrt(sum_alt / n), rms_z = std::sqrt(sum_z / n);
  const double rms_heave = std::sqrt(sum_heave / n);
  std::printf("heave 3 cm: rms error drone altitude %.2f cm, z_l %.2f cm, heave %.2f cm\n",
              100 * rms_alt, 100 * rms_z, 100 * rms_heave);
  // Taking the heave for drone motion would give an altitude error of the heave's rms, 2.1 cm.
  EXPECT_LT(rms_alt, 0.012);
  EXPECT_LT(rms_heave, 0.012);
  EXPECT_LT(rms_z, 0.01);
}

// ---- bad input ----------------------------------------------------------------------------------

class BadInput : public ::testing::Test {
 protected:
  BadInput() : sensors_(29, noise_), estimator_(synthetic::paramsFor(noise_)) {}

  // Two seconds of good data so that every filter is running.
  void warmUp() {
    RunOptions options;
    options.duration_s = 2.0;
    run(
        estimator_, sensors_, [&](double t) { return trajectory_.at(t); }, options,
        [](const de::Estimate&, const Truth&) {});
    now_ = 2.0;
    ASSERT_EQ(estimator_.advanceTo(now_).stage, de::Estimate::Stage::kLanding);
  }
  std::uint64_t count(de::InputSource s, de::RejectReason r) const {
    return estimator_.rejections().count(s, r);
  }
  void expectHealthy() {
    const de::Estimate e = estimator_.advanceTo(now_);
    ASSERT_TRUE(allFinite(e));
    const auto err = synthetic::error(e, trajectory_.at(now_));
    EXPECT_LT(err.head<3>().cwiseAbs().maxCoeff(), 0.03);
  }

  synthetic::Noise noise_;
  synthetic::Sensors sensors_;
  de::Estimator estimator_;
  Trajectory trajectory_;
  double now_ = 0.0;
};

TEST_F(BadInput, NonFiniteFieldsAreRejectedAndCounted) {
  warmUp();
  using S = de::InputSource;
  const auto reason = de::RejectReason::kNonFinite;
  de::ImuSample imu = sensors_.imu(trajectory_.at(now_), kImuDt);
  imu.stamp_s = now_ + 0.001;
  for (int field = 0; field < 5; ++field) {
    de::ImuSample bad = imu;
    if (field == 0)
      bad.roll_rad = NAN;
    if (field == 1)
      bad.pitch_rad = INFINITY;
    if (field == 2)
      bad.yaw_rad = -INFINITY;
    if (field == 3)
      bad.body_rates_radps.y() = NAN;
    if (field == 4)
      bad.specific_force_mps2.z() = NAN;
    EXPECT_FALSE(estimator_.addImu(bad, now_ + 0.001)) << field;
  }
  EXPECT_EQ(count(S::kImu, reason), 5u);

  de::SonarSample sonar = sensors_.sonar(trajectory_.at(now_));
  sonar.range_m = NAN;
  EXPECT_FALSE(estimator_.addSonar(sonar, now_));
  sonar.range_m = 1.0;
  sonar.stamp_s = NAN;
  EXPECT_FALSE(estimator_.addSonar(sonar, now_));
  EXPECT_EQ(count(S::kSonar, reason), 2u);

  de::HDetectionSample h;
  ASSERT_TRUE(sensors_.h(trajectory_.at(now_), &h));
  for (int field = 0; field < 3; ++field) {
    de::HDetectionSample bad = h;
    if (field == 0)
      bad.u_px = NAN;
    if (field == 1)
      bad.v_px = INFINITY;
    if (field == 2)
      bad.angle_rad = NAN;
    EXPECT_FALSE(estimator_.addHDetection(bad, now_)) << field;
  }
  EXPECT_EQ(count(S::kH, reason), 3u);

  de::LedDetectionSample led;
  led.stamp_s = now_;
  led.found = true;
  led.u_px = NAN;
  led.v_px = 100.0;
  EXPECT_FALSE(estimator_.addLedDetection(led, now_));
  EXPECT_EQ(count(S::kLed, reason), 1u);
  // A NaN clock is refused too, and the estimate of a NaN time is still finite.
  EXPECT_FALSE(estimator_.addImu(imu, NAN));
  EXPECT_TRUE(allFinite(estimator_.advanceTo(NAN)));
  expectHealthy();
}

TEST_F(BadInput, SonarRangesOutsideTheSensorAreRejected) {
  warmUp();
  using S = de::InputSource;
  using R = de::RejectReason;
  de::SonarSample s = sensors_.sonar(trajectory_.at(now_));
  s.range_m = 0.0;
  EXPECT_FALSE(estimator_.addSonar(s, now_));
  s.range_m = -0.4;
  EXPECT_FALSE(estimator_.addSonar(s, now_));
  EXPECT_EQ(count(S::kSonar, R::kBadRange), 2u);
  s.range_m = 0.01;  // below the sample's min_range 0.02
  EXPECT_FALSE(estimator_.addSonar(s, now_));
  s.range_m = 7.0;  // beyond its max_range 6
  EXPECT_FALSE(estimator_.addSonar(s, now_));
  s.min_range_m = NAN;  // no limits in the sample: the parameters' (0.02 to 6 m)
  s.max_range_m = NAN;
  EXPECT_FALSE(estimator_.addSonar(s, now_));
  EXPECT_EQ(count(S::kSonar, R::kOutOfRange), 3u);
  expectHealthy();
}

TEST_F(BadInput, ASonarCannotWidenTheConfiguredLimits) {
  warmUp();
  de::SonarSample s = sensors_.sonar(trajectory_.at(now_));
  s.min_range_m = 0.0;
  s.max_range_m = 1e300;  // a message claiming any range at all
  s.range_m = 458.0;
  EXPECT_FALSE(estimator_.addSonar(s, now_));
  EXPECT_EQ(count(de::InputSource::kSonar, de::RejectReason::kOutOfRange), 1u);
  expectHealthy();
}

TEST_F(BadInput, PhysicallyImpossibleValuesAreRejectedAsImplausible) {
  warmUp();
  using S = de::InputSource;
  const auto implausible = de::RejectReason::kImplausible;
  de::ImuSample imu = sensors_.imu(trajectory_.at(now_), kImuDt);
  imu.stamp_s = now_ + 0.001;
  for (int field = 0; field < 5; ++field) {
    de::ImuSample bad = imu;
    if (field == 0)
      bad.roll_rad = 345.6;
    if (field == 1)
      bad.pitch_rad = 2.0;
    if (field == 2)
      bad.yaw_rad = 1e300;
    if (field == 3)
      bad.body_rates_radps.x() = 1e5;
    if (field == 4)
      bad.specific_force_mps2.z() = -1e308;
    EXPECT_FALSE(estimator_.addImu(bad, now_ + 0.001)) << field;
  }
  EXPECT_EQ(count(S::kImu, implausible), 5u);

  de::HDetectionSample h;
  ASSERT_TRUE(sensors_.h(trajectory_.at(now_), &h));
  for (int field = 0; field < 3; ++field) {
    de::HDetectionSample bad = h;
    if (field == 0)
      bad.u_px = -500.0;
    if (field == 1)
      bad.v_px = 1e9;
    if (field == 2)
      bad.angle_rad = 1e12;
    EXPECT_FALSE(estimator_.addHDetection(bad, now_)) << field;
  }
  EXPECT_EQ(count(S::kH, implausible), 3u);
  de::LedDetectionSample led{now_, true, 641.0 + de::kDetectionMarginPx, 100.0};
  EXPECT_FALSE(estimator_.addLedDetection(led, now_));
  EXPECT_EQ(count(S::kLed, implausible), 1u);
  estimator_.countRejection(S::kImu, implausible);  // a wrapper's own rejection joins the table
  EXPECT_EQ(count(S::kImu, implausible), 6u);
  expectHealthy();
}

TEST_F(BadInput, RollStaysWrappedThroughAFullTurn) {
  // A roll past pi (a flip, or rates a sensor really reported) comes back wrapped, never as a
  // number of whole turns.
  warmUp();
  de::ImuSample imu = sensors_.imu(trajectory_.at(now_), kImuDt);
  double t = now_;
  for (int i = 1; i <= 400; ++i) {
    t += kImuDt;
    imu.stamp_s = t;
    imu.roll_rad = dg::wrapAngle(i * 2.0 * M_PI / 100.0);  // four turns in 4 s
    imu.has_rates = true;
    imu.body_rates_radps = Eigen::Vector3d(2.0 * M_PI, 0.0, 0.0);
    estimator_.addImu(imu, t);
    ASSERT_LE(std::fabs(estimator_.kf1().roll()), M_PI + 1e-9) << i;
  }
}

// REP 117: a sonar reads -inf nearer than its min_range (the drone on the deck) and +inf with
// nothing within max_range. Neither is a height to fuse, and neither is bad input to count.
TEST_F(BadInput, SonarInfinitiesOfRep117AreNoReadingAndNoBadInput) {
  warmUp();
  de::SonarSample s = sensors_.sonar(trajectory_.at(now_));
  const std::uint64_t before = estimator_.rejections().total();
  s.range_m = -INFINITY;
  EXPECT_FALSE(estimator_.addSonar(s, now_));
  s.range_m = INFINITY;
  EXPECT_FALSE(estimator_.addSonar(s, now_));
  EXPECT_EQ(estimator_.rejections().total(), before);
  s.stamp_s = NAN;  // a NaN stamp is bad input still, whatever the range
  EXPECT_FALSE(estimator_.addSonar(s, now_));
  EXPECT_EQ(count(de::InputSource::kSonar, de::RejectReason::kNonFinite), 1u);
  expectHealthy();
}

TEST_F(BadInput, StampsFromTheFutureOrBeyondTheHorizonAreRejected) {
  warmUp();
  using S = de::InputSource;
  using R = de::RejectReason;
  de::HDetectionSample h;
  ASSERT_TRUE(sensors_.h(trajectory_.at(now_), &h));
  h.stamp_s = now_ + 1.0;
  EXPECT_FALSE(estimator_.addHDetection(h, now_));
  h.stamp_s = now_ - 2.0;
  EXPECT_FALSE(estimator_.addHDetection(h, now_));
  EXPECT_EQ(count(S::kH, R::kFromFuture), 1u);
  EXPECT_EQ(count(S::kH, R::kTooOld), 1u);
  de::SonarSample s = sensors_.sonar(trajectory_.at(now_));
  s.stamp_s = now_ + 0.5;
  EXPECT_FALSE(estimator_.addSonar(s, now_));
  EXPECT_EQ(count(S::kSonar, R::kFromFuture), 1u);
  de::LedDetectionSample led;
  led.found = true;
  led.u_px = 300;
  led.v_px = 180;
  led.stamp_s = now_ - 5.0;
  EXPECT_FALSE(estimator_.addLedDetection(led, now_));
  EXPECT_EQ(count(S::kLed, R::kTooOld), 1u);
  de::ImuSample imu = sensors_.imu(trajectory_.at(now_), kImuDt);
  imu.stamp_s = now_ - 0.3;  // within the horizon but older than the last IMU sample
  EXPECT_FALSE(estimator_.addImu(imu, now_));
  EXPECT_EQ(count(S::kImu, R::kTooOld), 1u);
  expectHealthy();
}

TEST_F(BadInput, DetectionsBeforeTheSonarAreNotReady) {
  de::HDetectionSample h;
  ASSERT_TRUE(sensors_.h(trajectory_.at(0.0), &h));
  EXPECT_FALSE(estimator_.addHDetection(h, 0.0));
  de::LedDetectionSample led{0.0, true, 320.0, 180.0};
  EXPECT_FALSE(estimator_.addLedDetection(led, 0.0));
  EXPECT_EQ(count(de::InputSource::kH, de::RejectReason::kNotReady), 1u);
  EXPECT_EQ(count(de::InputSource::kLed, de::RejectReason::kNotReady), 1u);
  const de::Estimate e = estimator_.advanceTo(0.0);
  EXPECT_EQ(e.stage, de::Estimate::Stage::kNone);
  EXPECT_FALSE(e.position_valid || e.altitude_valid || e.yaw_valid);
  EXPECT_TRUE(allFinite(e));
}

TEST_F(BadInput, RaysThatMissTheDeckAreRejected) {
  warmUp();
  // A drone rolled 80 degrees left: the ray of a pixel at the right edge does not reach the deck.
  de::ImuSample imu = sensors_.imu(trajectory_.at(now_), kImuDt);
  imu.stamp_s = now_ + 0.01;
  imu.roll_rad = -80.0 * kDeg;
  ASSERT_TRUE(estimator_.addImu(imu, now_ + 0.01));
  de::HDetectionSample h{now_ + 0.01, true, 639.0, 180.0, 0.0};
  EXPECT_FALSE(estimator_.addHDetection(h, now_ + 0.01));
  EXPECT_EQ(count(de::InputSource::kH, de::RejectReason::kGeometry), 1u);
  EXPECT_TRUE(allFinite(estimator_.advanceTo(now_ + 0.02)));
}

TEST_F(BadInput, ABackwardClockJumpResetsTheFilters) {
  warmUp();
  EXPECT_EQ(estimator_.clockResets(), 0u);
  // The simulator restarts: time goes back to 0.5 s.
  const Truth truth = trajectory_.at(0.5);
  de::ImuSample imu = sensors_.imu(truth, kImuDt);
  EXPECT_TRUE(estimator_.addImu(imu, 0.5));
  EXPECT_EQ(estimator_.clockResets(), 1u);
  const de::Estimate e = estimator_.advanceTo(0.5);
  EXPECT_EQ(e.stage, de::Estimate::Stage::kNone) << "the old H fix must be forgotten";
  EXPECT_FALSE(e.position_valid || e.altitude_valid || e.yaw_valid);
  EXPECT_TRUE(e.attitude_valid);
  // And it runs again from there.
  RunOptions options;
  options.duration_s = 2.0;
  de::Estimate last;
  run(
      estimator_, sensors_,
      [&](double t) {
        Truth truth = trajectory_.at(t + 0.5);
        truth.t = t;  // the sensors stamp with the new clock
        return truth;
      },
      options, [&](const de::Estimate&, const Truth&) {});
  // run() uses its own time from 0: that is another backward jump (2.5 -> 0).
  EXPECT_EQ(estimator_.clockResets(), 2u);
  last = estimator_.advanceTo(2.0);
  EXPECT_EQ(last.stage, de::Estimate::Stage::kLanding);
  EXPECT_TRUE(allFinite(last));
}
