#include "deck_sim/deck_motion.h"

#include <algorithm>
#include <cmath>

#include "deck_landing/params/validation.h"

namespace deck_sim {

namespace dp = deck_landing::params;
using dp::Bounds;
using dp::fail;
using dp::FieldList;

namespace {

// Half-width of the central difference that turns poses into velocities [s]: small against the
// fastest deck period (about 1 s) and large against the rounding of the poses.
constexpr double kVelocityStepS = 5e-4;
}  // namespace

double Sinusoid::valueAt(double t_s) const {
  return amplitude * std::sin(2.0 * M_PI * t_s / period_s + phase_rad);
}

FieldList fieldList(Sinusoid& p, const char* amplitude_key, const char* amplitude_unit) {
  return {
      dp::real(amplitude_key, p.amplitude, amplitude_unit, Bounds::finite(), "amplitude"),
      dp::real("period_s", p.period_s, "s", Bounds::positive(), "period"),
      dp::real("phase_rad", p.phase_rad, "rad", Bounds::finite(), "phase at t = 0"),
  };
}

bool Sinusoid::isValid(const std::string& name, std::string* why) const {
  Sinusoid copy = *this;
  std::string problem;
  if (dp::checkFields(fieldList(copy, "amplitude", "-"), &problem))
    return true;
  return fail(why, name + "." + problem);
}

Eigen::Matrix3d padYawRotation(double pad_angle_rad) {
  // delta is clockwise seen from above, i.e. a negative turn about z_N (up).
  return Eigen::AngleAxisd(-pad_angle_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Vector3d padPointInDeck(const Eigen::Vector2d& p) {
  return Eigen::Vector3d(p.y(), p.x(), 0.0);
}

DeckState DeckMotionModel::stateAt(double t_s) const {
  DeckState state;
  state.pose = poseAt(t_s);
  const Eigen::Isometry3d before = poseAt(t_s - kVelocityStepS);
  const Eigen::Isometry3d after = poseAt(t_s + kVelocityStepS);
  state.linear_velocity_mps = (after.translation() - before.translation()) / (2.0 * kVelocityStepS);
  const Eigen::AngleAxisd turn(after.linear() * before.linear().transpose());
  state.angular_velocity_radps = turn.axis() * turn.angle() / (2.0 * kVelocityStepS);
  return state;
}

double deckTiltRad(const Eigen::Isometry3d& deck_pose) {
  const double cos_tilt = std::clamp(deck_pose.linear()(2, 2), -1.0, 1.0);
  return std::acos(cos_tilt);
}

// ---------------------------------------------------------------------------------------------

StationaryDeck::StationaryDeck(const Eigen::Vector3d& position_m, double pad_angle_rad) {
  pose_.setIdentity();
  pose_.linear() = padYawRotation(pad_angle_rad);
  pose_.translation() = position_m;
}

Eigen::Isometry3d StationaryDeck::poseAt(double) const {
  return pose_;
}

// ---------------------------------------------------------------------------------------------

FieldList fieldList(EmulatorParams& p, const std::string& prefix) {
  return {
      dp::real(prefix + "plate_size_m", p.plate_size_m, "m", Bounds::positive(), "side of the square plate"),
      dp::real(prefix + "triangle_side_m", p.triangle_side_m, "m", Bounds::positive(),
               "side of the servos' equilateral triangle"),
      dp::real(prefix + "arm_length_m", p.arm_length_m, "m", Bounds::positive(), "l of Eq. 13"),
      dp::real(prefix + "joint_offset_m", p.joint_offset_m, "m", Bounds::nonNegative(),
               "d of Eq. 13, below arm_length_m"),
      dp::real(prefix + "mean_height_m", p.mean_height_m, "m", Bounds::nonNegative(),
               "centre of each servo's height set-point, at most arm_length_m - joint_offset_m"),
  };
}

bool EmulatorParams::isValid(std::string* why) const {
  EmulatorParams copy = *this;
  if (!dp::checkFields(fieldList(copy), why))
    return false;
  // The triangle's vertices must lie on the plate.
  if (triangle_side_m / std::sqrt(3.0) > 0.5 * std::sqrt(2.0) * plate_size_m)
    return fail(why, "triangle_side_m is too large for plate_size_m");
  if (joint_offset_m >= arm_length_m)
    return fail(why, "joint_offset_m must lie in [0, arm_length_m)");
  if (mean_height_m > maxHeightM())
    return fail(why, "mean_height_m must lie in [0, arm_length_m - joint_offset_m]");
  for (int i = 0; i < 3; ++i) {
    if (!servos[i].isValid("servos[" + std::to_string(i) + "]", why))
      return false;
  }
  return true;
}

EmulatorDeck::EmulatorDeck(const EmulatorParams& params, const Eigen::Vector3d& rest_position_m,
                           double pad_angle_rad)
    : params_(params), rest_position_m_(rest_position_m), yaw_(padYawRotation(pad_angle_rad)) {
  // Fig. 6: the servos at the vertices of an equilateral triangle centred on the H.
  const double radius = params_.triangle_side_m / std::sqrt(3.0);
  for (int i = 0; i < 3; ++i) {
    const double angle = M_PI_2 + i * 2.0 * M_PI / 3.0;
    base_xy_[i] = Eigen::Vector2d(radius * std::cos(angle), radius * std::sin(angle));
  }
}

std::array<double, 3> EmulatorDeck::servoAnglesAt(double t_s) const {
  const double l = params_.arm_length_m, d = params_.joint_offset_m;
  const double beta = std::asin(d / l);  // h = 0
  std::array<double, 3> alpha;
  for (int i = 0; i < 3; ++i) {
    // The height set-point of Fig. 8, turned into the arm angle by inverting Eq. 13; the servo
    // cannot leave [beta, pi/2], so a set-point beyond the range saturates.
    const double h_set = params_.mean_height_m + params_.servos[i].valueAt(t_s);
    const double s = std::clamp((h_set + d) / l, d / l, 1.0);
    alpha[i] = std::clamp(std::asin(s), beta, M_PI_2);
  }
  return alpha;
}

std::array<double, 3> EmulatorDeck::servoHeightsAt(double t_s) const {
  const std::array<double, 3> alpha = servoAnglesAt(t_s);
  std::array<double, 3> h;
  for (int i = 0; i < 3; ++i) {
    h[i] = params_.arm_length_m * std::sin(alpha[i]) - params_.joint_offset_m;  // Eq. 13
  }
  return h;
}

std::array<Eigen::Vector3d, 3> EmulatorDeck::servoPointsAt(double t_s) const {
  const std::array<double, 3> h = servoHeightsAt(t_s);
  std::array<Eigen::Vector3d, 3> points;
  for (int i = 0; i < 3; ++i) {
    points[i] = rest_position_m_ + yaw_ * Eigen::Vector3d(base_xy_[i].x(), base_xy_[i].y(), 0.0) +
                Eigen::Vector3d(0.0, 0.0, h[i]);
  }
  return points;
}

Eigen::Isometry3d EmulatorDeck::poseAt(double t_s) const {
  const std::array<Eigen::Vector3d, 3> p = servoPointsAt(t_s);
  // The plate is the plane through the three servo points; the H centre sits above the triangle's
  // centroid, at the mean of the three heights.
  Eigen::Vector3d normal = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
  if (normal.z() < 0.0)
    normal = -normal;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), normal).toRotationMatrix() *
      yaw_;
  pose.translation() = (p[0] + p[1] + p[2]) / 3.0;
  return pose;
}

// ---------------------------------------------------------------------------------------------

FieldList fieldList(ShipParams& p, const std::string& prefix) {
  return {
      dp::real(prefix + "forward_speed_mps", p.forward_speed_mps, "m/s", Bounds::finite(),
               "along the pad's +x"),
      dp::real(prefix + "deck_length_m", p.deck_length_m, "m", Bounds::positive(),
               "along the pad's +x"),
      dp::real(prefix + "deck_width_m", p.deck_width_m, "m", Bounds::positive(),
               "along the pad's +y"),
  };
}

bool ShipParams::isValid(std::string* why) const {
  const std::pair<const char*, const std::vector<Sinusoid>*> groups[] = {
      {"heave", &heave}, {"roll", &roll}, {"pitch", &pitch}};
  for (const auto& group : groups) {
    for (size_t i = 0; i < group.second->size(); ++i) {
      if (!(*group.second)[i].isValid(std::string(group.first) + "[" + std::to_string(i) + "]",
                                      why))
        return false;
    }
  }
  ShipParams copy = *this;
  return dp::checkFields(fieldList(copy), why);
}

ShipDeck::ShipDeck(const ShipParams& params, const Eigen::Vector3d& start_position_m,
                   double pad_angle_rad)
    : params_(params), start_position_m_(start_position_m), yaw_(padYawRotation(pad_angle_rad)) {}

Eigen::Isometry3d ShipDeck::poseAt(double t_s) const {
  auto sum = [t_s](const std::vector<Sinusoid>& terms) {
    double total = 0.0;
    for (const Sinusoid& term : terms)
      total += term.valueAt(t_s);
    return total;
  };
  const Eigen::Vector3d forward = yaw_ * Eigen::Vector3d::UnitY();    // the pad's +x
  const Eigen::Vector3d starboard = yaw_ * Eigen::Vector3d::UnitX();  // the pad's +y
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(sum(params_.roll), forward) *
                   Eigen::AngleAxisd(sum(params_.pitch), starboard))
                      .toRotationMatrix() *
                  yaw_;
  pose.translation() = start_position_m_ + forward * params_.forward_speed_mps * t_s +
                       Eigen::Vector3d(0.0, 0.0, sum(params_.heave));
  return pose;
}

}  // namespace deck_sim
