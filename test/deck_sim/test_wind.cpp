// Wind: the Dryden turbulence (MIL-F-8785C low altitude) against its definition - scales, the
// variances and the spectra of a long run within 10% - seeded and repeatable; in a Simulation it
// moves the wind around its steady value, and the hover mode holds a drone in it.
#include <cmath>
#include <complex>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "deck_sim/scenario.h"
#include "deck_sim/simulation.h"
#include "deck_sim/wind.h"

using namespace deck_sim;

namespace {

// One-sided spectrum per rad/s of `x` sampled every `dt_s`, by Welch's method (Hann windows of
// `segment` samples, half overlapping), at the frequencies k / (segment dt) [Hz], k = 0..segment/2.
std::vector<double> welchPsd(const std::vector<double>& x, double dt_s, int segment) {
  std::vector<double> window(segment), psd(segment / 2 + 1, 0.0);
  double window_power = 0.0;
  for (int n = 0; n < segment; ++n) {
    window[n] = 0.5 - 0.5 * std::cos(2.0 * M_PI * n / segment);
    window_power += window[n] * window[n];
  }
  int count = 0;
  cv::Mat in(1, segment, CV_64F), out;
  for (size_t start = 0; start + segment <= x.size(); start += segment / 2, ++count) {
    for (int n = 0; n < segment; ++n)
      in.at<double>(0, n) = window[n] * x[start + n];
    cv::dft(in, out, cv::DFT_COMPLEX_OUTPUT);
    for (int k = 0; k <= segment / 2; ++k) {
      const cv::Vec2d c = out.at<cv::Vec2d>(0, k);
      psd[k] += dt_s * (c[0] * c[0] + c[1] * c[1]) / (M_PI * window_power);
    }
  }
  for (double& p : psd)
    p /= count;
  return psd;
}

double variance(const std::vector<double>& x) {
  double mean = 0.0, var = 0.0;
  for (double v : x)
    mean += v / x.size();
  for (double v : x)
    var += (v - mean) * (v - mean) / x.size();
  return var;
}

}  // namespace

TEST(Dryden, LowAltitudeScalesFollowMilF8785C) {
  // At the model's floor of 10 ft: L_w = 10 ft, L_u = 10 / 0.18523^1.2 ft, sigma_u / sigma_w =
  // 1 / 0.18523^0.4.
  const DrydenScales s = drydenLowAltitudeScales(5.0, 1.0);  // 1 m is below 10 ft: clamped
  EXPECT_NEAR(s.sigma_w_mps, 0.5, 1e-12);
  EXPECT_NEAR(s.sigma_u_mps / s.sigma_w_mps, 1.963, 0.002);
  EXPECT_EQ(s.sigma_v_mps, s.sigma_u_mps);
  EXPECT_NEAR(s.length_w_m, 3.048, 1e-9);
  EXPECT_NEAR(s.length_u_m, 23.06, 0.02);
  const DrydenScales high = drydenLowAltitudeScales(5.0, 100.0);  // 328 ft
  EXPECT_NEAR(high.length_w_m, 100.0, 1e-9);
  EXPECT_LT(high.sigma_u_mps / high.sigma_w_mps, s.sigma_u_mps / s.sigma_w_mps);
  // Each spectrum integrates to its variance.
  double u = 0.0, v = 0.0;
  const double d_omega = 1e-4;
  for (double omega = 0.5 * d_omega; omega < 2000.0; omega += d_omega) {
    u += drydenLongitudinalPsd(omega, 0.7, 23.0, 5.0) * d_omega;
    v += drydenLateralPsd(omega, 0.7, 23.0, 5.0) * d_omega;
  }
  EXPECT_NEAR(u, 0.49, 0.01);
  EXPECT_NEAR(v, 0.49, 0.01);
}

TEST(Dryden, VariancesAndSpectraOfALongRunMatchTheModel) {
  const double w20 = 5.0, dt = 0.02, height = 1.0;
  const Eigen::Vector3d mean_wind(3.0, 4.0, 0.0);  // 5 m/s toward north-east-ish
  std::mt19937_64 rng(42);
  DrydenTurbulence turbulence(w20, mean_wind, &rng);
  const int samples = 1 << 20;  // 21000 s: about 900 correlation times of u
  std::vector<double> u(samples), v(samples), w(samples);
  const Eigen::Vector3d u_dir = mean_wind.normalized();
  const Eigen::Vector3d v_dir = Eigen::Vector3d::UnitZ().cross(u_dir);
  for (int k = 0; k < samples; ++k) {
    const Eigen::Vector3d gust = turbulence.step(dt, height);
    u[k] = gust.dot(u_dir);
    v[k] = gust.dot(v_dir);
    w[k] = gust.z();
    ASSERT_NEAR(u[k], turbulence.components().x(), 1e-12);
  }
  const DrydenScales s = drydenLowAltitudeScales(w20, height);
  EXPECT_NEAR(variance(u) / (s.sigma_u_mps * s.sigma_u_mps), 1.0, 0.10);
  EXPECT_NEAR(variance(v) / (s.sigma_v_mps * s.sigma_v_mps), 1.0, 0.10);
  EXPECT_NEAR(variance(w) / (s.sigma_w_mps * s.sigma_w_mps), 1.0, 0.10);

  const int segment = 4096;  // 82 s: 0.0122 Hz per bin
  const std::vector<double> pu = welchPsd(u, dt, segment), pv = welchPsd(v, dt, segment),
                            pw = welchPsd(w, dt, segment);
  const double v_speed = turbulence.speedMps();
  // Bands of bins from 0.05 to 3 Hz (Nyquist 25 Hz), each a factor 1.5 wide.
  for (double f0 = 0.05; f0 < 3.0; f0 *= 1.5) {
    const int k0 = static_cast<int>(std::ceil(f0 * segment * dt));
    const int k1 = static_cast<int>(std::floor(1.5 * f0 * segment * dt));
    double eu = 0, ev = 0, ew = 0, mu = 0, mv = 0, mw = 0;
    for (int k = k0; k <= k1; ++k) {
      const double omega = 2.0 * M_PI * k / (segment * dt);
      eu += pu[k];
      ev += pv[k];
      ew += pw[k];
      mu += drydenLongitudinalPsd(omega, s.sigma_u_mps, s.length_u_m, v_speed);
      mv += drydenLateralPsd(omega, s.sigma_v_mps, s.length_v_m, v_speed);
      mw += drydenLateralPsd(omega, s.sigma_w_mps, s.length_w_m, v_speed);
    }
    SCOPED_TRACE("band from " + std::to_string(f0) + " Hz");
    EXPECT_NEAR(eu / mu, 1.0, 0.10);
    EXPECT_NEAR(ev / mv, 1.0, 0.10);
    EXPECT_NEAR(ew / mw, 1.0, 0.10);
  }
}

TEST(Dryden, SeededAndRepeatable) {
  std::mt19937_64 a(7), b(7), c(8);
  DrydenTurbulence ta(2.0, Eigen::Vector3d(2, 0, 0), &a), tb(2.0, Eigen::Vector3d(2, 0, 0), &b),
      tc(2.0, Eigen::Vector3d(2, 0, 0), &c);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3d x = ta.step(0.0025, 1.0);
    ASSERT_EQ(x, tb.step(0.0025, 1.0));
    if (k == 999)
      EXPECT_NE(x, tc.step(0.0025, 1.0));
    else
      tc.step(0.0025, 1.0);
  }
}

TEST(Dryden, InASimulationTheWindVariesAroundItsSteadyValue) {
  Scenario s;
  s.initial.position_m = Eigen::Vector3d(0.0, 0.0, 1.0);
  s.initial.flying = true;
  s.wind.steady_mps = Eigen::Vector3d(0.0, 0.9, 0.0);  // the breeze, toward north
  s.wind.turbulence = TurbulenceModel::kDryden;
  s.drone.hover_mode = true;
  Simulation sim(s);
  sim.setCameraEnabled(Camera::kFront, false);
  sim.setCameraEnabled(Camera::kBottom, false);
  SensorOutputs out;
  const Eigen::Vector3d start = sim.droneTruth().pose.translation();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double max_distance = 0.0, sum_sq_w = 0.0;
  const int steps = 60 * 400;
  for (int k = 0; k < steps; ++k) {
    sim.advanceSteps(1, &out);
    out.clear();
    sum += sim.windMps();
    sum_sq_w += sim.windMps().z() * sim.windMps().z();
    max_distance =
        std::max(max_distance, (sim.droneTruth().pose.translation() - start).head<2>().norm());
  }
  const Eigen::Vector3d mean = sum / steps;
  EXPECT_NEAR(mean.y(), 0.9, 0.2);  // u's correlation time is 25 s: a minute is a few of them
  EXPECT_GT(std::sqrt(sum_sq_w / steps), 0.03);  // sigma_w = 0.09 m/s
  // The hover holds it: the steady offset (0.23 m) and the turbulence's push, not a drift away.
  EXPECT_LT(max_distance, 0.6);
  // Still air by default: no turbulence stream, the wind is exactly the steady one.
  Scenario still = s;
  still.wind.turbulence = TurbulenceModel::kNone;
  Simulation calm(still);
  calm.advanceSteps(10, &out);
  EXPECT_EQ(calm.windMps(), still.wind.steady_mps);
}

TEST(Dryden, BadKeysAreNamed) {
  auto errorOf = [](const std::string& yaml) -> std::string {
    try {
      parseScenario(yaml);
    } catch (const ScenarioError& error) {
      return error.what();
    }
    return "";
  };
  EXPECT_NE(errorOf("wind: {turbulence: {model: karman}}").find("'wind.turbulence.model'"),
            std::string::npos);
  EXPECT_NE(errorOf("wind: {turbulence: {model: dryden}}")
                .find("'wind.turbulence.wind_speed_20ft_mps': dryden needs a wind speed"),
            std::string::npos);
  EXPECT_NE(errorOf("wind: {turbulence: {wind_speed_20ft_mps: -1}}")
                .find("'wind.turbulence.wind_speed_20ft_mps'"),
            std::string::npos);
  EXPECT_EQ(errorOf("wind: {turbulence: {model: dryden, wind_speed_20ft_mps: 3}}"), "");
}
