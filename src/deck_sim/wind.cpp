#include "deck_sim/wind.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>  // the initial draw (LLT)

namespace deck_sim {

namespace {

constexpr double kFeetPerMetre = 1.0 / 0.3048;

// The second-order shaping filter (1 + sqrt(3) T s) / (1 + T s)^2 as two first-order lags
// x1 = n / (1 + T s), x2 = x1 / (1 + T s), output sqrt(3) x1 + (1 - sqrt(3)) x2. Its state is
// kept at the stationary covariance P = [1/2 1/4; 1/4 1/4], for which the output has unit
// variance; a step of dt is exact: x <- Phi x + w, w ~ N(0, P - Phi P Phi').
double secondOrderStep(double dt_s, double time_constant_s, std::mt19937_64* rng,
                       Eigen::Vector2d* x) {
  const double e = std::exp(-dt_s / time_constant_s);
  Eigen::Matrix2d phi;
  phi << e, 0.0, e * dt_s / time_constant_s, e;
  Eigen::Matrix2d p;
  p << 0.5, 0.25, 0.25, 0.25;
  const Eigen::Matrix2d q = p - phi * p * phi.transpose();
  // Cholesky by hand: q is nearly singular at small dt / T, where the second pivot may round
  // below zero.
  const double l11 = std::sqrt(q(0, 0));  // (1 - e^2) / 2 > 0 for dt > 0
  const double l21 = q(1, 0) / l11;
  const double l22 = std::sqrt(std::max(0.0, q(1, 1) - l21 * l21));
  std::normal_distribution<double> normal;
  const double n1 = normal(*rng), n2 = normal(*rng);
  *x = phi * *x + Eigen::Vector2d(l11 * n1, l21 * n1 + l22 * n2);
  return std::sqrt(3.0) * x->x() + (1.0 - std::sqrt(3.0)) * x->y();
}

}  // namespace

DrydenScales drydenLowAltitudeScales(double wind_speed_20ft_mps, double height_m) {
  const double h_ft = std::clamp(height_m * kFeetPerMetre, 10.0, 1000.0);
  const double base = 0.177 + 0.000823 * h_ft;
  DrydenScales s;
  s.sigma_w_mps = 0.1 * wind_speed_20ft_mps;
  s.sigma_u_mps = s.sigma_w_mps / std::pow(base, 0.4);
  s.sigma_v_mps = s.sigma_u_mps;
  s.length_w_m = h_ft / kFeetPerMetre;
  s.length_u_m = h_ft / std::pow(base, 1.2) / kFeetPerMetre;
  s.length_v_m = s.length_u_m;
  return s;
}

double drydenLongitudinalPsd(double omega_radps, double sigma_mps, double length_m,
                             double speed_mps) {
  const double t = length_m / speed_mps;
  return sigma_mps * sigma_mps * 2.0 * t / M_PI / (1.0 + t * t * omega_radps * omega_radps);
}

double drydenLateralPsd(double omega_radps, double sigma_mps, double length_m, double speed_mps) {
  const double t = length_m / speed_mps;
  const double x2 = t * t * omega_radps * omega_radps;
  return sigma_mps * sigma_mps * t / M_PI * (1.0 + 3.0 * x2) / ((1.0 + x2) * (1.0 + x2));
}

DrydenTurbulence::DrydenTurbulence(double wind_speed_20ft_mps,
                                   const Eigen::Vector3d& mean_wind_n_mps, std::mt19937_64* rng)
    : w20_mps_(wind_speed_20ft_mps), rng_(rng) {
  if (!(w20_mps_ > 0.0) || !std::isfinite(w20_mps_))
    throw std::invalid_argument("turbulence: the wind speed at 20 ft must be positive");
  const Eigen::Vector2d horizontal = mean_wind_n_mps.head<2>();
  speed_mps_ = std::max(kMinimumSpeedMps, mean_wind_n_mps.norm());
  u_dir_ = horizontal.norm() > 1e-9
               ? Eigen::Vector3d(horizontal.x(), horizontal.y(), 0.0).normalized()
               : Eigen::Vector3d::UnitX();
  v_dir_ = Eigen::Vector3d::UnitZ().cross(u_dir_);
  // Start in the stationary distribution: no transient at the start of a run.
  std::normal_distribution<double> normal;
  u_state_ = normal(*rng_);
  const Eigen::Matrix2d p = (Eigen::Matrix2d() << 0.5, 0.25, 0.25, 0.25).finished();
  const Eigen::Matrix2d l = p.llt().matrixL();
  v_state_ = l * Eigen::Vector2d(normal(*rng_), normal(*rng_));
  w_state_ = l * Eigen::Vector2d(normal(*rng_), normal(*rng_));
}

Eigen::Vector3d DrydenTurbulence::step(double dt_s, double height_m) {
  const DrydenScales s = drydenLowAltitudeScales(w20_mps_, height_m);
  // Longitudinal: a first-order Gauss-Markov process, exact for any dt.
  const double a = std::exp(-dt_s * speed_mps_ / s.length_u_m);
  u_state_ = a * u_state_ + std::sqrt(1.0 - a * a) * std::normal_distribution<double>()(*rng_);
  const double v = secondOrderStep(dt_s, s.length_v_m / speed_mps_, rng_, &v_state_);
  const double w = secondOrderStep(dt_s, s.length_w_m / speed_mps_, rng_, &w_state_);
  uvw_mps_ = Eigen::Vector3d(s.sigma_u_mps * u_state_, s.sigma_v_mps * v, s.sigma_w_mps * w);
  return uvw_mps_.x() * u_dir_ + uvw_mps_.y() * v_dir_ + uvw_mps_.z() * Eigen::Vector3d::UnitZ();
}

}  // namespace deck_sim
