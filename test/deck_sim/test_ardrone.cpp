// The drone as an AR.Drone flies (drone.hover_mode, drone.optical_flow, drone.command_link): the
// firmware's hover holds a drone in wind; a non-zero command flies it; the flow estimate's bias
// walk makes it drift as documented (config/scenarios/reference.yaml); commands arrive late, in
// order, with their jitter, and at the firmware's tick; bad values name their key.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "deck_sim/scenario.h"
#include "deck_sim/simulation.h"
#include "deck_sim/world.h"

using namespace deck_sim;

namespace {

constexpr double kDt = 1.0 / 400.0;

std::unique_ptr<World> hoveringInWind(bool hover_mode, const Eigen::Vector3d& wind) {
  DroneParams drone;
  drone.hover_mode = hover_mode;
  DroneStart start;
  start.position_m = Eigen::Vector3d(0.5, -1.0, 1.0);
  start.yaw_rad = 0.7;
  start.flying = true;
  auto world = std::make_unique<World>(
      WorldParams(), drone, std::make_shared<StationaryDeck>(Eigen::Vector3d::Zero(), 0.0), start);
  world->setWind(wind);
  return world;
}

// A hovering drone in a scenario, both cameras off (nothing is rendered).
Scenario hoverScenario(std::uint64_t seed) {
  Scenario s;
  s.seed = seed;
  s.initial.position_m = Eigen::Vector3d(0.0, 0.0, 1.0);
  s.initial.flying = true;
  s.drone.hover_mode = true;
  return s;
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

TEST(HoverMode, HoldsTheDroneInASteadyWind) {
  const Eigen::Vector3d wind(0.9, 0.0, 0.0);  // the 0.9 m/s breeze, toward east
  auto held = hoveringInWind(true, wind);
  auto drifting = hoveringInWind(false, wind);
  const Eigen::Vector3d start = held->droneState().pose.translation();
  for (int i = 0; i < static_cast<int>(30.0 / kDt); ++i) {  // no command at all: the watchdog
    held->step(kDt);
    drifting->step(kDt);
  }
  const DroneState s = held->droneState();
  EXPECT_TRUE(held->hoverEngaged());
  // With an exact flow estimate the drone settles downwind by the documented offset
  // (drag * w * tau * T_i / m: 0.23 m with the defaults) and stays there.
  const DroneParams p;
  const double offset_m = p.horizontal_drag_n_s_per_m * 0.9 * p.hover_velocity_time_constant_s *
                          p.hover_integral_time_s / p.mass_kg;
  const Eigen::Vector2d moved = (s.pose.translation() - start).head<2>();
  EXPECT_NEAR(moved.x(), offset_m, 0.15 * offset_m);
  EXPECT_NEAR(moved.y(), 0.0, 0.02);
  EXPECT_LT(moved.norm(), 0.3);
  EXPECT_LT(s.velocity_mps.head<2>().norm(), 0.02);
  EXPECT_NEAR(s.pose.translation().z(), 1.0, 0.03);
  // Leaning into the wind: roll/pitch hold the drag of 0.9 m/s, within the tilt limit.
  EXPECT_GT(std::hypot(s.attitude.roll_rad, s.attitude.pitch_rad), 0.02);
  // Without the hover mode (today's default) the drone goes with the wind: 27 m in 30 s.
  EXPECT_GT((drifting->droneState().pose.translation() - start).norm(), 20.0);
  EXPECT_FALSE(drifting->hoverEngaged());
}

TEST(HoverMode, ANonZeroCommandFliesTheDrone) {
  auto world = hoveringInWind(true, Eigen::Vector3d::Zero());
  const Eigen::Vector3d start = world->droneState().pose.translation();
  AttitudeSetpoint forward;
  forward.pitch_rad = -0.1;  // nose down: toward +x_B
  for (int i = 0; i < static_cast<int>(2.0 / kDt); ++i) {
    if (i % 20 == 0)
      world->setCommand(forward);
    world->step(kDt);
  }
  EXPECT_FALSE(world->hoverEngaged());
  const DroneState s = world->droneState();
  const Eigen::Vector3d moved = s.pose.translation() - start;
  EXPECT_GT(moved.dot(s.pose.linear().col(0)), 1.0);
  // Back to zero: the hover mode stops it.
  for (int i = 0; i < static_cast<int>(4.0 / kDt); ++i) {
    if (i % 20 == 0)
      world->setCommand(AttitudeSetpoint());
    world->step(kDt);
  }
  EXPECT_TRUE(world->hoverEngaged());
  EXPECT_LT(world->droneState().velocity_mps.norm(), 0.05);
}

TEST(HoverMode, DriftsAsTheFlowBiasWalkDocuments) {
  // The hover holds the integrated flow estimate, so the true position drifts by the integral of
  // the bias: a random walk's integral, std = walk * t^1.5 / sqrt(3) per axis.
  const double walk = 0.005, duration = 40.0;
  const double predicted_std = walk * std::pow(duration, 1.5) / std::sqrt(3.0);
  // Where the drone ends in that wind with an exact flow estimate: the drift is measured from it.
  auto endAfterHover = [&](std::uint64_t seed, double bias_walk, double noise) {
    Scenario s = hoverScenario(seed);
    s.wind.steady_mps = Eigen::Vector3d(0.9, 0.0, 0.0);
    s.optical_flow.bias_walk_mps_per_sqrt_s = bias_walk;
    s.optical_flow.noise_std_mps = noise;
    Simulation sim(s);
    sim.setCameraEnabled(Camera::kFront, false);
    sim.setCameraEnabled(Camera::kBottom, false);
    SensorOutputs out;
    sim.advance(duration, &out);
    return Eigen::Vector2d(sim.droneTruth().pose.translation().head<2>());
  };
  const Eigen::Vector2d exact_end = endAfterHover(1, 0.0, 0.0);
  double sum_sq = 0.0;
  int axes = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Eigen::Vector2d drift = endAfterHover(seed, walk, 0.05) - exact_end;
    for (int i = 0; i < 2; ++i) {
      EXPECT_LT(std::fabs(drift[i]), 4.0 * predicted_std) << "seed " << seed;
      sum_sq += drift[i] * drift[i];
      ++axes;
    }
  }
  const double rms = std::sqrt(sum_sq / axes);
  // 24 axes: the sample std lies within about +-30% of the true one (95%); the loop's lag
  // lowers it slightly.
  EXPECT_GT(rms, 0.55 * predicted_std) << "predicted " << predicted_std;
  EXPECT_LT(rms, 1.35 * predicted_std) << "predicted " << predicted_std;
}

TEST(CommandLink, CommandsArriveLateInOrderWithTheirJitter) {
  Scenario s = hoverScenario(3);
  s.drone.hover_mode = false;
  s.command_link.latency_s = 0.08;
  s.command_link.latency_jitter_s = 0.01;
  Simulation sim(s);
  sim.setCameraEnabled(Camera::kFront, false);
  sim.setCameraEnabled(Camera::kBottom, false);
  SensorOutputs out;
  std::vector<double> sent_s;
  std::vector<double> delays;
  double seen = 0.0;
  for (int k = 1; k <= 400; ++k) {  // a new command every 50 ms, its roll its number
    AttitudeSetpoint cmd;
    cmd.roll_rad = 1e-4 * k;
    EXPECT_EQ(sim.command(cmd), CommandResult::kAccepted);
    sent_s.push_back(sim.timeS());
    for (int i = 0; i < 20; ++i) {
      sim.advanceSteps(1, &out);
      const double roll = sim.world().commandInEffect().roll_rad;
      if (roll != seen) {
        const int number = static_cast<int>(std::lround(roll / 1e-4));
        EXPECT_GT(number, static_cast<int>(std::lround(seen / 1e-4)));  // never out of order
        delays.push_back(sim.timeS() - kDt - sent_s[number - 1]);
        seen = roll;
      }
    }
  }
  ASSERT_GT(delays.size(), 300u);
  double mean = 0.0, var = 0.0;
  for (double d : delays)
    mean += d / delays.size();
  for (double d : delays)
    var += (d - mean) * (d - mean) / delays.size();
  EXPECT_NEAR(mean, 0.08, 0.003);
  EXPECT_NEAR(std::sqrt(var), 0.01, 0.002);  // steps of 2.5 ms add about 0.7 ms rms
}

TEST(CommandLink, TheFirmwareTakesTheNewestCommandAtItsTick) {
  Scenario s = hoverScenario(4);
  s.drone.hover_mode = false;
  s.command_link.rate_hz = 25.0;  // every 16 physics steps
  Simulation sim(s);
  sim.setCameraEnabled(Camera::kFront, false);
  sim.setCameraEnabled(Camera::kBottom, false);
  SensorOutputs out;
  int changes = 0;
  double last = sim.world().commandInEffect().roll_rad;
  for (int k = 1; k <= 400; ++k) {  // a new command every physics step
    AttitudeSetpoint cmd;
    cmd.roll_rad = 1e-4 * k;
    sim.command(cmd);
    sim.advanceSteps(1, &out);
    const double roll = sim.world().commandInEffect().roll_rad;
    if (roll != last) {
      ++changes;
      EXPECT_DOUBLE_EQ(roll, 1e-4 * k);  // the newest one, not a queued older one
      EXPECT_EQ((sim.stepIndex() - 1) % 16, 0) << "at step " << sim.stepIndex();
      last = roll;
    }
  }
  EXPECT_EQ(changes, 25);  // 400 steps = 1 s at 25 Hz
}

TEST(CommandLink, NonFiniteCommandsAreStillRejectedAtOnce) {
  Scenario s = hoverScenario(5);
  s.command_link.latency_s = 0.1;
  Simulation sim(s);
  AttitudeSetpoint bad;
  bad.pitch_rad = std::nan("");
  EXPECT_EQ(sim.command(bad), CommandResult::kRejected);
  EXPECT_EQ(sim.counters().commands_rejected, 1u);
  AttitudeSetpoint big;
  big.roll_rad = 2.0;
  EXPECT_EQ(sim.command(big), CommandResult::kClamped);
}

TEST(ArdroneKeys, BadValuesNameTheKey) {
  EXPECT_NE(errorOf("drone: {hover_mode: sometimes}").find("'drone.hover_mode'"),
            std::string::npos);
  EXPECT_NE(errorOf("drone: {hover_velocity_time_constant_s: 0}")
                .find("'drone.hover_velocity_time_constant_s'"),
            std::string::npos);
  EXPECT_NE(errorOf("drone: {hover_integral_time_s: -1}").find("'drone.hover_integral_time_s'"),
            std::string::npos);
  EXPECT_NE(errorOf("drone: {optical_flow: {noise_std_mps: -0.1}}")
                .find("'drone.optical_flow.noise_std_mps'"),
            std::string::npos);
  EXPECT_NE(errorOf("drone: {optical_flow: {bias_walk_mps_per_sqrt_s: 3}}")
                .find("'drone.optical_flow.bias_walk_mps_per_sqrt_s'"),
            std::string::npos);
  EXPECT_NE(errorOf("drone: {optical_flow: {rate_hz: 0}}").find("'drone.optical_flow.rate_hz'"),
            std::string::npos);
  EXPECT_NE(errorOf("drone: {command_link: {latency_s: 3}}")
                .find("'drone.command_link.latency_s'"),
            std::string::npos);
  EXPECT_NE(errorOf("drone: {command_link: {latency_jitter_s: -1}}")
                .find("'drone.command_link.latency_jitter_s'"),
            std::string::npos);
  EXPECT_NE(errorOf("drone: {command_link: {rate_hz: 0.5}}").find("'drone.command_link.rate_hz'"),
            std::string::npos);
  EXPECT_NE(errorOf("drone: {command_link: {delay: 1}}").find("'drone.command_link.delay'"),
            std::string::npos);
}
