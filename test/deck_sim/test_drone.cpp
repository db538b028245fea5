// The drone in the Bullet world: hover holds altitude; a step in u2 (and u1) accelerates the right
// way with the right magnitude; the saturations hold; the watchdog; NaN commands; takeoff, land and
// resting on the moving deck; the sonar ray equals the geometry.
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "deck_sim/deck_motion.h"
#include "deck_sim/sensors.h"
#include "deck_sim/world.h"

using namespace deck_sim;

namespace {

constexpr double kDt = 1.0 / 400.0;  // physics step [s]

std::shared_ptr<const DeckMotionModel> stationary() {
  return std::make_shared<StationaryDeck>(Eigen::Vector3d::Zero(), 0.0);
}

std::unique_ptr<World> flyingAt(const Eigen::Vector3d& position, double yaw,
                                std::shared_ptr<const DeckMotionModel> deck = stationary()) {
  DroneStart start;
  start.position_m = position;
  start.yaw_rad = yaw;
  start.flying = true;
  return std::make_unique<World>(WorldParams(), DroneParams(), deck, start);
}

// Runs for `duration` seconds, refreshing `command` every 50 ms (a 20 Hz controller).
void fly(World* world, const AttitudeSetpoint& command, double duration) {
  const int steps = static_cast<int>(std::lround(duration / kDt));
  for (int i = 0; i < steps; ++i) {
    if (i % 20 == 0)
      world->setCommand(command);
    world->step(kDt);
  }
}

void wait(World* world, double duration) {
  const int steps = static_cast<int>(std::lround(duration / kDt));
  for (int i = 0; i < steps; ++i)
    world->step(kDt);
}

Eigen::Vector3d bodyX(const DroneState& s) {
  return s.pose.linear().col(0);
}
Eigen::Vector3d bodyY(const DroneState& s) {
  return s.pose.linear().col(1);
}

}  // namespace

TEST(Drone, HoverHoldsAltitude) {
  auto world = flyingAt(Eigen::Vector3d(1.0, -1.0, 1.5), 0.3);  // over the floor
  const Eigen::Vector3d start = world->droneState().pose.translation();
  wait(world.get(), 10.0);  // no command: the watchdog hovers
  const DroneState s = world->droneState();
  EXPECT_EQ(world->mode(), FlightMode::kFlying);
  EXPECT_TRUE(world->watchdogActive());
  EXPECT_NEAR(s.pose.translation().z(), start.z(), 0.01);
  EXPECT_LT((s.pose.translation() - start).head<2>().norm(), 0.01);
  EXPECT_LT(std::fabs(s.attitude.roll_rad) + std::fabs(s.attitude.pitch_rad), 1e-3);
  EXPECT_NEAR(s.attitude.yaw_rad, 0.3, 1e-3);
}

TEST(Drone, PitchStepAcceleratesTowardMinusXBodyWithGTanTheta) {
  const double yaw = 0.7;
  auto world = flyingAt(Eigen::Vector3d(0.0, -2.0, 1.5), yaw);
  AttitudeSetpoint cmd;
  cmd.pitch_rad = 0.1;         // nose up
  fly(world.get(), cmd, 1.0);  // > 6 time constants: the attitude has settled
  const DroneState a = world->droneState();
  EXPECT_NEAR(a.attitude.pitch_rad, 0.1, 2e-3);
  fly(world.get(), cmd, 0.2);
  const DroneState b = world->droneState();
  const Eigen::Vector3d accel = (b.velocity_mps - a.velocity_mps) / 0.2;
  const Eigen::Vector3d v_mid = 0.5 * (a.velocity_mps + b.velocity_mps);
  const DroneParams p;
  // Level flight with a tilted thrust: g tan(theta) along -x_B, less the linear drag.
  const Eigen::Vector3d heading(std::sin(yaw), std::cos(yaw), 0.0);  // x_B projected, in N
  const double expected =
      -9.81 * std::tan(0.1) - p.horizontal_drag_n_s_per_m / p.mass_kg * v_mid.dot(heading);
  EXPECT_NEAR(accel.dot(heading), expected, 0.03 * std::fabs(expected));
  EXPECT_NEAR(accel.dot(Eigen::Vector3d(heading.y(), -heading.x(), 0.0)), 0.0, 0.02);
  EXPECT_LT(b.velocity_mps.dot(bodyX(b)), -0.3);  // moving backward
  EXPECT_NEAR(b.velocity_mps.z(), 0.0, 0.01);     // altitude held
  EXPECT_NEAR(b.pose.translation().z(), 1.5, 0.02);
}

TEST(Drone, RollStepAcceleratesTowardPlusYBody) {
  auto world = flyingAt(Eigen::Vector3d(0.0, 0.0, 1.0), -1.2);
  AttitudeSetpoint cmd;
  cmd.roll_rad = 0.08;
  fly(world.get(), cmd, 1.5);
  const DroneState s = world->droneState();
  EXPECT_GT(s.velocity_mps.dot(bodyY(s)), 0.3);
  EXPECT_NEAR(s.velocity_mps.dot(bodyX(s)), 0.0, 0.02);
}

TEST(Drone, SaturationsHold) {
  auto world = flyingAt(Eigen::Vector3d(0.0, 0.0, 1.0), 0.0);
  const DroneParams p;
  AttitudeSetpoint cmd;
  cmd.pitch_rad = -1.0;
  cmd.roll_rad = 0.9;
  cmd.yaw_rate_radps = 10.0;
  cmd.vertical_speed_mps = 5.0;
  EXPECT_EQ(world->setCommand(cmd), CommandResult::kClamped);
  EXPECT_EQ(world->commandInEffect().pitch_rad, -p.max_tilt_rad);
  double max_tilt = 0.0, max_vz = 0.0, max_yaw_rate = 0.0;
  for (int i = 0; i < 800; ++i) {
    if (i % 20 == 0)
      world->setCommand(cmd);
    world->step(kDt);
    const DroneState s = world->droneState();
    max_tilt =
        std::max({max_tilt, std::fabs(s.attitude.pitch_rad), std::fabs(s.attitude.roll_rad)});
    max_vz = std::max(max_vz, s.velocity_mps.z());
    max_yaw_rate = std::max(max_yaw_rate, std::fabs(s.angular_velocity_body_radps.z()));
  }
  EXPECT_LE(max_tilt, p.max_tilt_rad + 1e-3);
  EXPECT_GT(max_tilt, p.max_tilt_rad - 0.01);  // and reaches it
  EXPECT_LE(max_vz, p.max_vertical_speed_mps + 0.01);
  EXPECT_GT(max_vz, p.max_vertical_speed_mps - 0.05);
  EXPECT_LE(max_yaw_rate, p.max_yaw_rate_radps * 1.05);
  EXPECT_GT(max_yaw_rate, p.max_yaw_rate_radps * 0.9);
}

TEST(Drone, VerticalSpeedAndYawRateAreTracked) {
  auto world = flyingAt(Eigen::Vector3d(0.0, 0.0, 1.0), 0.0);
  AttitudeSetpoint cmd;
  cmd.vertical_speed_mps = 0.5;
  cmd.yaw_rate_radps = 0.5;  // turns right: yaw (clockwise from north) grows
  fly(world.get(), cmd, 2.0);
  const DroneState s = world->droneState();
  EXPECT_NEAR(s.velocity_mps.z(), 0.5, 0.01);
  EXPECT_NEAR(s.angular_velocity_body_radps.z(), 0.5, 0.01);
  EXPECT_NEAR(s.attitude.yaw_rad, 0.5 * 2.0 - 0.5 * 0.1, 0.03);  // less the yaw loop's lag
}

TEST(Drone, WatchdogHoversHalfASecondAfterTheLastCommand) {
  auto world = flyingAt(Eigen::Vector3d(0.0, 0.0, 1.0), 0.0);
  AttitudeSetpoint cmd;
  cmd.pitch_rad = 0.15;
  fly(world.get(), cmd, 0.45);  // the last command at 0.4 s
  wait(world.get(), 0.4);       // 0.45 s since: still in effect
  EXPECT_FALSE(world->watchdogActive());
  EXPECT_GT(world->droneState().attitude.pitch_rad, 0.14);
  wait(world.get(), 0.1);  // 0.55 s since the last command: the watchdog fired
  EXPECT_TRUE(world->watchdogActive());
  wait(world.get(), 1.5);
  EXPECT_NEAR(world->droneState().attitude.pitch_rad, 0.0, 1e-3);
}

TEST(Drone, NonFiniteCommandsAreRejected) {
  auto world = flyingAt(Eigen::Vector3d(0.0, 0.0, 1.0), 0.0);
  AttitudeSetpoint cmd;
  cmd.pitch_rad = 0.15;
  cmd.vertical_speed_mps = 0.3;
  fly(world.get(), cmd, 0.5);
  cmd = AttitudeSetpoint();
  cmd.vertical_speed_mps = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(world->setCommand(cmd), CommandResult::kRejected);
  cmd.vertical_speed_mps = 0.0;
  cmd.roll_rad = std::numeric_limits<double>::infinity();
  EXPECT_EQ(world->setCommand(cmd), CommandResult::kRejected);
  const double rejected_at_z = world->droneState().pose.translation().z();
  // Hovering at once (not after the 0.5 s watchdog): level within 0.4 s, climbing stopped.
  wait(world.get(), 0.4);
  EXPECT_FALSE(world->watchdogActive());
  EXPECT_LT(std::fabs(world->droneState().attitude.pitch_rad), 0.15 * std::exp(-0.4 / 0.15) + 1e-3);
  wait(world.get(), 1.6);
  const DroneState s = world->droneState();
  EXPECT_TRUE(s.pose.translation().allFinite());
  EXPECT_NEAR(s.pose.translation().z(), rejected_at_z, 0.1);  // less than the 0.3 m/s would give
  EXPECT_NEAR(s.velocity_mps.z(), 0.0, 0.01);
  EXPECT_NEAR(s.attitude.roll_rad, 0.0, 1e-3);
  EXPECT_NEAR(s.attitude.pitch_rad, 0.0, 1e-3);
}

TEST(Drone, TakeoffClimbsAndLandStopsTheRotorsOnContact) {
  DroneStart start;
  start.position_m = Eigen::Vector3d(1.5, 0.5, 0.0);
  World world(WorldParams(), DroneParams(), stationary(), start);
  wait(&world, 0.5);
  EXPECT_EQ(world.mode(), FlightMode::kLanded);
  EXPECT_EQ(world.contact(), Surface::kFloor);
  const double floor_z = WorldParams().floor_height_m;
  EXPECT_NEAR(world.droneState().pose.translation().z(),
              floor_z + DroneParams().lens_above_bottom_m, 2e-3);
  EXPECT_FALSE(world.land());
  // Resting: no creep over a minute.
  const Eigen::Vector3d rest = world.droneState().pose.translation();
  wait(&world, 60.0);
  EXPECT_LT((world.droneState().pose.translation() - rest).norm(), 1e-4);
  ASSERT_TRUE(world.takeoff());
  wait(&world, 4.0);
  EXPECT_EQ(world.mode(), FlightMode::kFlying);
  const double height = world.droneState().pose.translation().z() - floor_z;
  EXPECT_NEAR(height, DroneParams().takeoff_height_m, 0.1);
  ASSERT_TRUE(world.land());
  wait(&world, 4.0);
  EXPECT_EQ(world.mode(), FlightMode::kLanded);
  EXPECT_FALSE(world.rotorsOn());
  EXPECT_NEAR(world.droneState().pose.translation().z(),
              floor_z + DroneParams().lens_above_bottom_m, 3e-3);
}

TEST(Drone, EmergencyCutsTheRotorsAndResetClearsIt) {
  auto world = flyingAt(Eigen::Vector3d(1.5, 0.0, 0.5), 0.0);
  world->toggleEmergency();
  EXPECT_EQ(world->mode(), FlightMode::kEmergency);
  EXPECT_FALSE(world->takeoff());
  wait(world.get(), 1.5);
  EXPECT_EQ(world->contact(), Surface::kFloor);
  world->toggleEmergency();
  EXPECT_EQ(world->mode(), FlightMode::kLanded);
  EXPECT_TRUE(world->takeoff());
}

TEST(Drone, LandsOnAndRidesTheMovingDeck) {
  EmulatorParams emulator;
  emulator.servos = {{{0.03, 3.0, 0.0}, {0.03, 4.0, 2.0}, {0.03, 5.0, 4.0}}};
  auto deck = std::make_shared<EmulatorDeck>(emulator, Eigen::Vector3d::Zero(), 0.0);
  auto world = flyingAt(Eigen::Vector3d(0.0, 0.0, 0.6), 0.0, deck);
  ASSERT_TRUE(world->land());
  wait(world.get(), 3.0);
  EXPECT_EQ(world->mode(), FlightMode::kLanded);
  EXPECT_EQ(world->contact(), Surface::kDeck);
  // Resting on the deck: it moves with the plate (paper Fig. 29), staying where it touched down.
  const Eigen::Vector3d on_deck =
      world->deckState().pose.inverse() * world->droneState().pose.translation();
  double max_slip = 0.0, max_gap = 0.0;
  for (int i = 0; i < 4000; ++i) {
    world->step(kDt);
    const Eigen::Vector3d p =
        world->deckState().pose.inverse() * world->droneState().pose.translation();
    max_slip = std::max(max_slip, (p - on_deck).head<2>().norm());
    max_gap = std::max(max_gap, std::fabs(p.z() - DroneParams().lens_above_bottom_m));
  }
  EXPECT_LT(max_slip, 0.03);
  EXPECT_LT(max_gap, 0.002);                  // the lens 1 cm above the plate throughout
  EXPECT_LT(on_deck.head<2>().norm(), 0.05);  // it came straight down
}

TEST(Sonar, EqualsTheGeometryWithoutNoise) {
  EmulatorParams emulator;
  auto deck = std::make_shared<EmulatorDeck>(emulator, Eigen::Vector3d::Zero(), 0.3);
  SonarParams params;
  params.noise_std_m = 0.0;
  std::mt19937_64 rng(3);
  SonarModel sonar(params, &rng);
  std::uniform_real_distribution<double> tilt(-0.2, 0.2), height(0.3, 2.0), yaw(-3.0, 3.0);
  for (int trial = 0; trial < 20; ++trial) {
    auto world = flyingAt(Eigen::Vector3d(0.02, -0.03, height(rng)), yaw(rng), deck);
    AttitudeSetpoint cmd;
    cmd.roll_rad = tilt(rng);
    cmd.pitch_rad = tilt(rng);
    fly(world.get(), cmd, 0.3);
    const SonarSample s = sonar.sample(*world, world->timeS());
    const DroneState d = world->droneState();
    const Eigen::Vector3d origin = d.pose.translation(), ray = d.pose.linear().col(2);
    const Eigen::Isometry3d plate = world->deckState().pose;
    const Eigen::Vector3d normal = plate.linear().col(2);
    const double expected = normal.dot(plate.translation() - origin) / normal.dot(ray);
    const Eigen::Vector3d hit = plate.inverse() * (origin + expected * ray);
    if (std::fabs(hit.x()) < 0.29 && std::fabs(hit.y()) < 0.29) {
      ASSERT_EQ(s.surface, Surface::kDeck);
      ASSERT_TRUE(s.valid);
      EXPECT_NEAR(s.range_m, expected, 0.01);
    } else {
      const double to_floor = (WorldParams().floor_height_m - origin.z()) / ray.z();
      EXPECT_NEAR(s.range_m, to_floor, 0.01);
    }
  }
}

TEST(Sonar, RangeLimitsAndOutliers) {
  SonarParams params;
  params.noise_std_m = 0.0;
  params.max_range_m = 1.0;
  std::mt19937_64 rng(5);
  SonarModel sonar(params, &rng);
  auto world = flyingAt(Eigen::Vector3d(2.0, 2.0, 1.5), 0.0);  // 1.65 m above the floor
  SonarSample s = sonar.sample(*world, 0.0);
  EXPECT_FALSE(s.valid);
  EXPECT_TRUE(std::isinf(s.range_m) && s.range_m > 0.0);
  EXPECT_NEAR(s.true_range_m, 1.65, 1e-3);

  params.max_range_m = 6.0;
  params.outlier_probability = 0.5;
  SonarModel noisy(params, &rng);
  int outliers = 0;
  for (int i = 0; i < 400; ++i) {
    s = noisy.sample(*world, 0.0);
    if (s.outlier) {
      ++outliers;
      EXPECT_GE(s.range_m, params.min_range_m);
      EXPECT_LE(s.range_m, params.max_range_m);
    } else {
      EXPECT_NEAR(s.range_m, 1.65, 1e-3);
    }
  }
  EXPECT_GT(outliers, 150);
  EXPECT_LT(outliers, 250);
}

TEST(Imu, YawDriftsAtTheFlyingAndStandingRates) {
  ImuParams params;
  params.yaw_noise_std_rad = 0.0;
  params.roll_pitch_noise_std_rad = 0.0;
  std::mt19937_64 rng(11);
  ImuModel imu(params, 9.81, &rng);
  auto world = flyingAt(Eigen::Vector3d(0.0, 0.0, 1.0), 0.2);
  const DroneState s = world->droneState();
  imu.sample(s, true, 0.0);
  const double yaw = s.attitude.yaw_rad;
  const ImuSample flying = imu.sample(s, true, 60.0);
  EXPECT_NEAR(std::fabs(flying.attitude.yaw_rad - yaw), 12.0 * M_PI / 180.0, 1e-6);
  const ImuSample standing = imu.sample(s, false, 120.0);
  EXPECT_NEAR(std::fabs(standing.attitude.yaw_rad - yaw), 16.0 * M_PI / 180.0, 1e-6);
  EXPECT_NEAR(standing.attitude.roll_rad, s.attitude.roll_rad, 1e-12);
  // Hovering: the accelerometer reads the specific force, -g along z_B.
  EXPECT_NEAR(standing.linear_acceleration_mps2.z(), -9.81, 0.2);
}

TEST(Drone, RestsOnASailingShipDeck) {
  ShipParams ship;
  ship.forward_speed_mps = 1.5;
  ship.heave = {{0.3, 8.0, 0.0}};
  ship.roll = {{0.05, 9.0, 1.0}};
  auto deck = std::make_shared<ShipDeck>(ship, Eigen::Vector3d::Zero(), 0.0);  // sailing north
  WorldParams params;
  params.floor_height_m = -3.0;
  params.deck_size_m = Eigen::Vector2d(20.0, 10.0);
  DroneStart start;
  start.position_m = Eigen::Vector3d(0.5, 0.5, 0.0);
  World world(params, DroneParams(), deck, start);
  wait(&world, 1.0);
  ASSERT_EQ(world.contact(), Surface::kDeck);
  const Eigen::Vector3d on_deck =
      world.deckState().pose.inverse() * world.droneState().pose.translation();
  wait(&world, 10.0);
  EXPECT_EQ(world.contact(), Surface::kDeck);
  const Eigen::Vector3d later =
      world.deckState().pose.inverse() * world.droneState().pose.translation();
  EXPECT_LT((later - on_deck).norm(), 0.05);  // carried 15 m north with the deck
  EXPECT_GT(world.droneState().pose.translation().y(), 15.0);
}

TEST(Drone, SteadyWindPushesAHoveringDroneDownwind) {
  DroneStart start;
  start.position_m = Eigen::Vector3d(0.0, -2.0, 1.0);
  start.flying = true;
  World world(WorldParams(), DroneParams(), stationary(), start);
  world.setWind(Eigen::Vector3d(1.0, 0.0, 0.0));  // 1 m/s toward east
  wait(&world, 8.0);
  const DroneState s = world.droneState();
  // Linear drag: the drone drifts at the wind's speed once the transient (m / c = 1.2 s) is over.
  EXPECT_NEAR(s.velocity_mps.x(), 1.0, 0.02);
  EXPECT_NEAR(s.velocity_mps.y(), 0.0, 0.01);
  EXPECT_NEAR(s.pose.translation().z(), 1.0, 0.02);
}
