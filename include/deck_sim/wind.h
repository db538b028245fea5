// Continuous turbulence of the wind: the Dryden model of MIL-F-8785C (low altitude, below 1000 ft)
// as shaping filters driven by seeded white noise, discretised exactly (the samples have the
// model's autocovariance at any step size). The discrete 1-cosine gusts of the same standard are
// Scenario::wind's gusts (simulation.h).
//
// Low-altitude scales (h in ft, clamped to the model's [10, 1000] ft; W20 the wind speed at 20 ft):
//   sigma_w = 0.1 W20,  sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4,
//   L_w = h,  L_u = L_v = h / (0.177 + 0.000823 h)^1.2.
// Spectra (Omega spatial frequency [rad/m]), frozen turbulence carried past the drone at the mean
// wind speed V (omega = V Omega):
//   Phi_u = sigma_u^2 (2 L_u / pi) / (1 + (L_u Omega)^2)
//   Phi_v = sigma_v^2 (L_v / pi) (1 + 3 (L_v Omega)^2) / (1 + (L_v Omega)^2)^2, Phi_w alike.
// u lies along the mean wind, v across it (horizontal), w up.
//
// ROS-free: Eigen and std only.
#pragma once

#include <random>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

namespace deck_sim {

/// MIL-F-8785C low-altitude intensities [m/s] and scale lengths [m].
struct DrydenScales {
  double sigma_u_mps = 0.0, sigma_v_mps = 0.0, sigma_w_mps = 0.0;
  double length_u_m = 0.0, length_v_m = 0.0, length_w_m = 0.0;
};
DrydenScales drydenLowAltitudeScales(double wind_speed_20ft_mps, double height_m);

/// One-sided temporal spectrum [(m/s)^2 / (rad/s)] at `omega_radps` of the longitudinal
/// component (first-order form) or of a lateral/vertical one (second-order form), carried at
/// `speed_mps`; each integrates to sigma^2 over [0, inf).
double drydenLongitudinalPsd(double omega_radps, double sigma_mps, double length_m,
                             double speed_mps);
double drydenLateralPsd(double omega_radps, double sigma_mps, double length_m, double speed_mps);

class DrydenTurbulence {
 public:
  /// `wind_speed_20ft_mps` sets the intensity, `mean_wind_n_mps` the direction of u and the
  /// speed the field is carried at (at least kMinimumSpeedMps). Throws std::invalid_argument for
  /// a non-positive intensity.
  DrydenTurbulence(double wind_speed_20ft_mps, const Eigen::Vector3d& mean_wind_n_mps,
                   std::mt19937_64* rng);
  /// Advances by `dt_s` at `height_m` above the ground; the turbulent velocity in N [m/s].
  Eigen::Vector3d step(double dt_s, double height_m);
  /// The components (u, v, w) of the last step [m/s].
  const Eigen::Vector3d& components() const { return uvw_mps_; }
  double speedMps() const { return speed_mps_; }
  /// Below this, the field is carried at this speed (Taylor's frozen turbulence needs a carrier).
  static constexpr double kMinimumSpeedMps = 0.5;

 private:
  double w20_mps_;
  double speed_mps_;
  Eigen::Vector3d u_dir_, v_dir_;
  std::mt19937_64* rng_;
  double u_state_ = 0.0;  // unit variance
  Eigen::Vector2d v_state_ = Eigen::Vector2d::Zero(), w_state_ = Eigen::Vector2d::Zero();
  Eigen::Vector3d uvw_mps_ = Eigen::Vector3d::Zero();
};

}  // namespace deck_sim
