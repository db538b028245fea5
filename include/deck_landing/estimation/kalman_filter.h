// A linear Kalman filter of fixed size (Eigen), shared by the approach filter, KF1 and KF2.
//
// Predict: x <- F x + u,  P <- F P F^T + Q.
// Update:  y = z - H x,  S = H P H^T + R,  NIS = y^T S^-1 y (the normalised innovation squared),
//          rejected when NIS exceeds the chi-square quantile of the gate; otherwise
//          K = P H^T S^-1,  x <- x + K y,  P <- (I - K H) P (I - K H)^T + K R K^T (Joseph form,
//          which keeps P symmetric positive semi-definite under rounding).
//
// ROS-free: Eigen and std only.
#pragma once

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace deck_landing {
namespace estimation {

/// The 95% quantile of the chi-square distribution with `dof` degrees of freedom (1 to 6), a 95%
/// NIS gate for a caller that wants one; +inf for other `dof` (no gate). The estimator's filters
/// do not use it: each gates at its own `gate_nis` parameter (99% or 99.9%), since a 95% gate
/// drops the largest innovations of 1 good measurement in 20 and makes the filter overconfident.
inline double chiSquare95(int dof) {
  static constexpr double kQuantiles[] = {3.841458820694124,  5.991464547107979,
                                          7.814727903251178,  9.487729036781154,
                                          11.070497693516351, 12.591587243743977};
  if (dof < 1 || dof > 6)
    return INFINITY;
  return kQuantiles[dof - 1];
}

/// The outcome of one measurement update.
struct UpdateResult {
  bool accepted = false;  ///< false when gated out or when S was not positive definite
  double nis = 0.0;       ///< normalised innovation squared (NaN when S was not invertible)
};

template <int N>
class LinearKalmanFilter {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;

  LinearKalmanFilter() { reset(Vector::Zero(), Matrix::Identity()); }

  /// Sets the state and its covariance (symmetrised).
  void reset(const Vector& x, const Matrix& p) {
    x_ = x;
    p_ = 0.5 * (p + p.transpose());
  }

  /// x <- F x + u, P <- F P F^T + Q.
  void predict(const Matrix& f, const Matrix& q, const Vector& u = Vector::Zero()) {
    x_ = f * x_ + u;
    p_ = f * p_ * f.transpose() + q;
    p_ = 0.5 * (p_ + p_.transpose());
  }

  /// Measurement z = H x + v, v ~ N(0, R). `innovation` is z - H x, passed in so that angles can
  /// be wrapped by the caller. `gate` is the NIS threshold (e.g. chiSquare95(M) for a 95% gate,
  /// +inf for none).
  template <int M>
  UpdateResult updateWithInnovation(const Eigen::Matrix<double, M, 1>& innovation,
                                    const Eigen::Matrix<double, M, N>& h,
                                    const Eigen::Matrix<double, M, M>& r, double gate) {
    return updateCorrelated<M>(innovation, h, r, Eigen::Matrix<double, N, M>::Zero(), gate);
  }

  /// As updateWithInnovation, for a measurement noise v correlated with the state's error
  /// e = x_true - x: `cross` = E[e v^T]. Then S = H P H^T + R + H C + C^T H^T,
  /// K = (P H^T + C) S^-1, and P <- (I - K H) P (I - K H)^T + K R K^T - (I - K H) C K^T -
  /// K C^T (I - K H)^T (the Joseph form with the cross terms). `gain`, when given, receives K
  /// (left unchanged when not accepted).
  template <int M>
  UpdateResult updateCorrelated(const Eigen::Matrix<double, M, 1>& innovation,
                                const Eigen::Matrix<double, M, N>& h,
                                const Eigen::Matrix<double, M, M>& r,
                                const Eigen::Matrix<double, N, M>& cross, double gate,
                                Eigen::Matrix<double, N, M>* gain = nullptr) {
    UpdateResult result;
    const Eigen::Matrix<double, M, M> s =
        h * p_ * h.transpose() + r + h * cross + cross.transpose() * h.transpose();
    const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(0.5 * (s + s.transpose()));
    if (llt.info() != Eigen::Success) {
      result.nis = NAN;
      return result;
    }
    result.nis = innovation.dot(llt.solve(innovation));
    if (!std::isfinite(result.nis) || result.nis > gate)
      return result;
    // K = (P H^T + C) S^-1 computed as (S^-1 (H P + C^T))^T, S being symmetric.
    const Eigen::Matrix<double, N, M> k = llt.solve(h * p_ + cross.transpose()).transpose();
    const Matrix i_kh = Matrix::Identity() - k * h;
    const Matrix cross_terms = i_kh * cross * k.transpose();
    x_ += k * innovation;
    p_ = i_kh * p_ * i_kh.transpose() + k * r * k.transpose() - cross_terms -
         cross_terms.transpose();
    p_ = 0.5 * (p_ + p_.transpose());
    if (gain)
      *gain = k;
    result.accepted = true;
    return result;
  }

  /// As updateWithInnovation, with the innovation z - H x.
  template <int M>
  UpdateResult update(const Eigen::Matrix<double, M, 1>& z, const Eigen::Matrix<double, M, N>& h,
                      const Eigen::Matrix<double, M, M>& r, double gate) {
    return updateWithInnovation<M>(z - h * x_, h, r, gate);
  }

  const Vector& state() const { return x_; }
  const Matrix& covariance() const { return p_; }
  /// Direct access for the callers that wrap an angle or clamp a component after an update.
  Vector& mutableState() { return x_; }

 private:
  Vector x_;
  Matrix p_;
};

/// Covariance of y = f(x) for x ~ N(x0, cov_x), to first order: J cov_x J^T with the Jacobian J
/// taken by central differences of step `step` on each input (returned in `jacobian_out` when
/// given). `f` returns false when undefined; then false is returned.
template <int In, int Out, typename Function>
bool propagateCovariance(Function f, const Eigen::Matrix<double, In, 1>& x0,
                         const Eigen::Matrix<double, In, 1>& step,
                         const Eigen::Matrix<double, In, In>& cov_x,
                         Eigen::Matrix<double, Out, 1>* y0, Eigen::Matrix<double, Out, Out>* cov_y,
                         Eigen::Matrix<double, Out, In>* jacobian_out = nullptr) {
  if (!f(x0, y0))
    return false;
  Eigen::Matrix<double, Out, In> jacobian;
  for (int i = 0; i < In; ++i) {
    Eigen::Matrix<double, In, 1> plus = x0, minus = x0;
    plus(i) += step(i);
    minus(i) -= step(i);
    Eigen::Matrix<double, Out, 1> y_plus, y_minus;
    if (!f(plus, &y_plus) || !f(minus, &y_minus))
      return false;
    jacobian.col(i) = (y_plus - y_minus) / (2.0 * step(i));
  }
  if (jacobian_out)
    *jacobian_out = jacobian;
  *cov_y = jacobian * cov_x * jacobian.transpose();
  *cov_y = 0.5 * (*cov_y + cov_y->transpose());
  return cov_y->allFinite() && y0->allFinite();
}

}  // namespace estimation
}  // namespace deck_landing
