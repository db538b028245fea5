// The laws with their default gains around a toy AR.Drone-like plant (not the simulator: first-
// order roll and pitch response, acceleration g tan(angle), linear drag, integrated yaw rate and
// vertical speed): the combination of signs, frames and gains must converge. The simulator's
// closed-loop tests are the real check; these catch a sign or frame error in seconds.
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "deck_landing/control/approach_law.h"
#include "deck_landing/control/landing_law.h"
#include "deck_landing/geometry/front_camera.h"

namespace dc = deck_landing::control;
namespace dg = deck_landing::geometry;

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kControlDt = 0.05;  // 20 Hz, as the paper's AR.Drone

struct ToyDrone {
  Eigen::Vector2d position_ne = Eigen::Vector2d::Zero();  ///< drone relative to the H [m]
  Eigen::Vector2d velocity_ne = Eigen::Vector2d::Zero();  ///< [m/s]
  double yaw_rad = 0.0;
  double altitude_m = 1.0;
  double roll_rad = 0.0;
  double pitch_rad = 0.0;

  static constexpr double kAttitudeTau = 0.1;  ///< [s]
  static constexpr double kDrag = 0.5;         ///< [1/s]
  static constexpr double kGravity = 9.81;     ///< [m/s^2]

  void advance(const dc::AttitudeSetpoint& command, double duration_s) {
    const double h = 0.005;
    for (double t = 0.0; t < duration_s - 1e-9; t += h) {
      roll_rad += (command.roll_rad - roll_rad) * h / kAttitudeTau;
      pitch_rad += (command.pitch_rad - pitch_rad) * h / kAttitudeTau;
      yaw_rad += command.yaw_rate_radps * h;
      altitude_m += command.vertical_speed_mps * h;
      // Positive pitch (nose up) accelerates toward -x_B, positive roll toward +y_B.
      const double forward = -kGravity * std::tan(pitch_rad);
      const double right = kGravity * std::tan(roll_rad);
      const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
      const Eigen::Vector2d acceleration(c * forward - s * right, s * forward + c * right);
      velocity_ne += (acceleration - kDrag * velocity_ne) * h;
      position_ne += velocity_ne * h;
    }
  }

  /// The H relative to the drone in the level body frame [m].
  Eigen::Vector2d hInBody() const {
    const Eigen::Vector2d h_ne = -position_ne;
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return Eigen::Vector2d(c * h_ne.x() + s * h_ne.y(), -s * h_ne.x() + c * h_ne.y());
  }
};

}  // namespace

TEST(ToyClosedLoop, LandingLawHoversOverTheHThenLands) {
  dc::LandingLaw law;
  ToyDrone drone;
  drone.position_ne = Eigen::Vector2d(0.4, -0.3);
  drone.yaw_rad = 20 * kDeg;
  drone.altitude_m = 0.8;
  double t = 0.0;
  auto step = [&](bool descend) {
    dc::LandingInput in;
    in.time_s = t;
    in.dt_s = t > 0.0 ? kControlDt : 0.0;
    in.position_valid = in.yaw_valid = in.altitude_valid = true;
    in.x_l_m = -drone.position_ne.x();
    in.y_l_m = -drone.position_ne.y();
    in.yaw_rad = drone.yaw_rad;
    in.altitude_m = drone.altitude_m;
    in.descend = descend;
    const dc::LandingOutput out = law.update(in);
    drone.advance(out.command, kControlDt);
    t += kControlDt;
    return out;
  };
  for (int i = 0; i < 200; ++i)
    step(false);  // 10 s of hover
  EXPECT_LT(drone.position_ne.norm(), 0.05);
  EXPECT_LT(std::fabs(drone.yaw_rad), 2 * kDeg);
  EXPECT_NEAR(drone.altitude_m, 1.0, 0.05);

  drone.position_ne = Eigen::Vector2d(0.05, 0.05);
  bool requested = false;
  const double landing_start_s = t;
  while (!requested && t < landing_start_s + 15.0) {
    requested = step(true).land_requested;
    EXPECT_LT(drone.position_ne.norm(), 0.1) << "at t = " << t;
  }
  ASSERT_TRUE(requested);
  // (1 - 0.26) m at 0.15 m/s, plus the altitude loop's lag.
  EXPECT_NEAR(t - landing_start_s, (1.0 - 0.26) / 0.15, 1.5);
}

TEST(ToyClosedLoop, ApproachLawReachesThePlatformKeepingTheLedsInView) {
  dc::ApproachLaw law;
  const dg::FrontCameraModel camera;
  ToyDrone drone;
  drone.altitude_m = 2.0;
  drone.position_ne = Eigen::Vector2d(-1.6, 0.3);     // south of the platform, a little east
  drone.yaw_rad = std::atan2(-0.3, 1.6) + 20 * kDeg;  // 20 degrees right of the platform
  double min_altitude = drone.altitude_m;
  bool switched = false;
  bool descended = false;
  int steps = 0;
  for (int i = 0; i < 1200 && !switched; ++i, ++steps) {  // 60 s at most
    const Eigen::Vector2d h_b = drone.hInBody();
    Eigen::Vector2d uv;
    const bool visible = camera.project(Eigen::Vector3d(h_b.x(), h_b.y(), drone.altitude_m), &uv) &&
                         camera.contains(uv);
    ASSERT_TRUE(visible) << "LEDs out of view at t = " << i * kControlDt << " s";
    dc::ApproachInput in;
    in.dt_s = i > 0 ? kControlDt : 0.0;
    in.approach_valid = true;
    in.heading_rad = -std::atan2(h_b.y(), h_b.x());  // platform left of x_B is positive
    in.distance_m = h_b.x();
    in.altitude_valid = true;
    in.altitude_m = drone.altitude_m;
    in.leds_found = true;
    in.led_u_px = uv.x();
    const dc::ApproachOutput out = law.update(in);
    descended = descended || out.descending;
    switched = out.switch_to_bottom_camera;
    drone.advance(out.command, kControlDt);
    min_altitude = std::min(min_altitude, drone.altitude_m);
  }
  ASSERT_TRUE(switched);
  RecordProperty("approach_time_s", std::to_string(steps * kControlDt));
  EXPECT_LT(steps * kControlDt, 30.0);  // the paper's approaches took 20 s on average
  EXPECT_TRUE(descended);
  EXPECT_GT(min_altitude, 0.9);              // never much below 1 m
  EXPECT_LT(drone.position_ne.norm(), 0.6);  // over the platform: the bottom camera sees the H
}
