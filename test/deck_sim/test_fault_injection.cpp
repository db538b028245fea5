// The fault matrix's injection (deck_sim/faults.h, fault_injection.h): each sensor mode does what
// it says inside its window and nothing outside it, a link cut stops readings and commands both
// ways and the firmware's watchdog then hovers, the clock's offset, and the scenario keys (bad
// values name their key; the keys survive scenarioToYaml).
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "deck_sim/simulation.h"

using namespace deck_sim;

namespace {

const std::string kDir = DECK_SIM_SCENARIO_DIR;

struct FaultyRun {
  std::vector<ImuSample> imu;
  std::vector<SonarSample> sonar;
  // Frames of the active cameras with the simulated time at which each came out.
  std::vector<std::pair<double, CameraFrame>> frames;
  SimulationCounters counters;
  FaultCounters fault_counters;
};

Scenario baseScenario() {
  Scenario s = loadScenario(kDir + "/landing_stationary.yaml");
  s.initial.flying = true;
  s.initial.position_m = Eigen::Vector3d(0.0, 0.0, 1.0);
  s.imu.rate_hz = 100.0;  // the counts below
  s.sonar.rate_hz = 25.0;
  s.faults.latency_s = 0.0;  // a frame comes out at its capture unless a fault delays it
  return s;
}

FaultyRun fly(const Scenario& scenario, double duration_s, bool front_only = false) {
  Simulation sim(scenario);
  if (front_only)
    sim.setCameraEnabled(Camera::kBottom, false);
  FaultyRun run;
  SensorOutputs out;
  const int periods = static_cast<int>(std::lround(duration_s / sim.cameraPeriodS()));
  for (int k = 0; k < periods; ++k) {
    sim.command(AttitudeSetpoint());
    out.clear();
    sim.advanceSteps(sim.stepsPerCameraFrame(), &out);
    run.imu.insert(run.imu.end(), out.imu.begin(), out.imu.end());
    run.sonar.insert(run.sonar.end(), out.sonar.begin(), out.sonar.end());
    for (CameraFrame& f : out.frames) {
      f.image = f.image.clone();
      run.frames.emplace_back(sim.timeS(), f);
    }
  }
  run.counters = sim.counters();
  run.fault_counters = sim.faultCounters();
  return run;
}

SensorFault fault(FaultSensor sensor, FaultMode mode, double start_s, double duration_s) {
  SensorFault f;
  f.sensor = sensor;
  f.mode = mode;
  f.start_s = start_s;
  f.duration_s = duration_s;
  return f;
}

template <typename Sample>
int countIn(const std::vector<Sample>& samples, double from_s, double to_s) {
  return static_cast<int>(std::count_if(samples.begin(), samples.end(), [&](const Sample& s) {
    return s.stamp_s >= from_s && s.stamp_s < to_s;
  }));
}

}  // namespace

TEST(FaultInjection, NoFaultsLeaveEveryStreamAlone) {
  const FaultyRun plain = fly(baseScenario(), 2.0);
  EXPECT_EQ(plain.fault_counters.readings_suppressed, 0u);
  EXPECT_EQ(plain.imu.size(), 200u);  // 100 Hz
  EXPECT_EQ(plain.sonar.size(), 50u);  // 25 Hz
}

TEST(FaultInjection, AnImuThatIsOffPublishesNothingInItsWindowOnly) {
  Scenario s = baseScenario();
  s.faults.sensor_faults.push_back(fault(FaultSensor::kImu, FaultMode::kOff, 0.5, 1.0));
  const FaultyRun run = fly(s, 2.0);
  EXPECT_EQ(countIn(run.imu, 0.5, 1.5), 0);
  EXPECT_EQ(countIn(run.imu, 0.0, 0.5), 49);  // 0.01 ... 0.49
  EXPECT_EQ(countIn(run.imu, 1.5, 2.01), 51);
  EXPECT_EQ(run.sonar.size(), 50u);  // another sensor is untouched
  EXPECT_EQ(run.fault_counters.readings_suppressed, 100u);
}

TEST(FaultInjection, AStuckSonarRepeatsItsLastReadingWithNewStamps) {
  Scenario s = baseScenario();
  s.sonar.noise_std_m = 0.01;  // every real reading differs
  s.faults.sensor_faults.push_back(fault(FaultSensor::kSonar, FaultMode::kStuck, 1.0, 0.6));
  const FaultyRun run = fly(s, 2.0);
  ASSERT_EQ(run.sonar.size(), 50u);
  const auto before = std::find_if(run.sonar.begin(), run.sonar.end(),
                                   [](const SonarSample& x) { return x.stamp_s >= 1.0; }) - 1;
  int stuck = 0;
  for (const SonarSample& x : run.sonar) {
    if (x.stamp_s >= 1.0 && x.stamp_s < 1.6) {
      EXPECT_EQ(x.range_m, before->range_m);
      EXPECT_GT(x.stamp_s, before->stamp_s);
      ++stuck;
    }
  }
  EXPECT_EQ(stuck, 15);
  EXPECT_NE(run.sonar.back().range_m, before->range_m);  // after the window: live again
}

TEST(FaultInjection, GarbageIsNonFiniteOrAbsurdAndTheSameForTheSameSeed) {
  Scenario s = baseScenario();
  s.faults.sensor_faults.push_back(fault(FaultSensor::kImu, FaultMode::kGarbage, 0.5, 1.0));
  s.faults.sensor_faults.push_back(
      fault(FaultSensor::kFrontCamera, FaultMode::kGarbage, 0.5, 1.0));
  const FaultyRun a = fly(s, 2.0, true), b = fly(s, 2.0, true);
  int non_finite = 0, non_unit = 0;
  for (const ImuSample& x : a.imu) {
    if (x.stamp_s < 0.5 || x.stamp_s >= 1.5) {
      EXPECT_NEAR(x.orientation_body_to_inertial.norm(), 1.0, 1e-9);
      continue;
    }
    const double norm = x.orientation_body_to_inertial.norm();
    non_finite += !std::isfinite(norm) || !x.angular_velocity_radps.allFinite();
    non_unit += std::isfinite(norm) && std::abs(norm - 1.0) > 0.01;
  }
  EXPECT_GT(non_finite, 20);
  EXPECT_GT(non_unit, 0);
  ASSERT_EQ(a.imu.size(), b.imu.size());
  for (std::size_t i = 0; i < a.imu.size(); ++i) {
    const Eigen::Vector4d qa = a.imu[i].orientation_body_to_inertial.coeffs();
    const Eigen::Vector4d qb = b.imu[i].orientation_body_to_inertial.coeffs();
    for (int k = 0; k < 4; ++k)
      EXPECT_TRUE(qa[k] == qb[k] || (std::isnan(qa[k]) && std::isnan(qb[k])));
  }
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t i = 0; i < a.frames.size(); ++i)
    EXPECT_EQ(cv::norm(a.frames[i].second.image, b.frames[i].second.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(a.fault_counters.readings_garbage, 100u + 20u);  // IMU 100 Hz, front camera 20 Hz
}

TEST(FaultInjection, DelayedFramesComeOutLateWithTheirCaptureStampsInOrder) {
  Scenario s = baseScenario();
  SensorFault late = fault(FaultSensor::kFrontCamera, FaultMode::kDelayed, 0.5, 0.5);
  late.delay_s = 0.3;
  s.faults.sensor_faults.push_back(late);
  const FaultyRun run = fly(s, 2.0, true);
  ASSERT_EQ(run.frames.size(), 40u);  // none lost
  double last_stamp_s = 0.0;
  for (const auto& [out_s, frame] : run.frames) {
    // One video link: the frames after the window wait behind the delayed ones.
    EXPECT_GT(frame.stamp_s, last_stamp_s);
    last_stamp_s = frame.stamp_s;
    if (frame.stamp_s >= 0.5 && frame.stamp_s < 1.0)
      EXPECT_NEAR(out_s - frame.stamp_s, 0.3, 0.051) << frame.stamp_s;
    if (frame.stamp_s >= 1.3)
      EXPECT_NEAR(out_s, frame.stamp_s, 1e-9);
  }
  EXPECT_EQ(run.fault_counters.readings_delayed, 10u);
}

TEST(FaultInjection, AnIntermittentCameraDeliversItsOnFraction) {
  Scenario s = baseScenario();
  SensorFault flicker = fault(FaultSensor::kFrontCamera, FaultMode::kIntermittent, 0.0, 4.0);
  flicker.period_s = 0.5;
  flicker.on_fraction = 0.3;
  s.faults.sensor_faults.push_back(flicker);
  const FaultyRun run = fly(s, 4.0, true);
  for (const auto& entry : run.frames) {
    const double phase = std::fmod(entry.second.stamp_s, 0.5) / 0.5;
    EXPECT_LT(phase, 0.3) << entry.second.stamp_s;
  }
  EXPECT_NEAR(static_cast<double>(run.frames.size()), 0.3 * 80, 4.0);
}

TEST(FaultInjection, ALinkCutStopsReadingsAndCommandsAndTheWatchdogHovers) {
  Scenario s = baseScenario();
  s.command_link.loss_hover_s = 0.5;
  s.faults.link_cuts.push_back({1.0, 1.5});
  Simulation sim(s);
  SensorOutputs out;
  AttitudeSetpoint pitch;
  pitch.pitch_rad = -0.1;  // forward
  int readings_in_cut = 0;
  bool hovered_in_cut = false;
  for (int k = 0; k < 60; ++k) {  // 3 s
    const CommandResult result = sim.command(pitch);
    const bool cut = sim.timeS() >= 1.0 && sim.timeS() < 2.5;
    EXPECT_EQ(result == CommandResult::kLost, cut) << sim.timeS();
    out.clear();
    sim.advanceSteps(sim.stepsPerCameraFrame(), &out);
    for (const ImuSample& x : out.imu)
      readings_in_cut += x.stamp_s >= 1.0 && x.stamp_s < 2.5;
    for (const CameraFrame& f : out.frames)
      readings_in_cut += f.stamp_s >= 1.0 && f.stamp_s < 2.5;
    if (sim.timeS() > 1.6 && sim.timeS() < 2.5)
      hovered_in_cut = hovered_in_cut || sim.world().commandInEffect().pitch_rad == 0.0;
    if (sim.timeS() > 1.0 && sim.timeS() < 1.45)
      EXPECT_EQ(sim.world().commandInEffect().pitch_rad, -0.1);  // kept until the watchdog
  }
  EXPECT_EQ(readings_in_cut, 0);
  EXPECT_EQ(out.truth.size(), 5u);  // the truth is no reading of the drone's: never cut
  EXPECT_TRUE(hovered_in_cut);
  EXPECT_EQ(sim.counters().commands_lost, 30u);
  EXPECT_EQ(sim.counters().link_loss_hovers, 1u);
  EXPECT_EQ(sim.world().commandInEffect().pitch_rad, -0.1);  // the link back: commands again
}

TEST(FaultInjection, TheClockOffsetSumsTheJumpsSoFar) {
  const std::vector<ClockJump> jumps = {{10.0, 2.5}, {20.0, -1.0}};
  EXPECT_EQ(clockOffsetAt(jumps, 9.99), 0.0);
  EXPECT_EQ(clockOffsetAt(jumps, 10.0), 2.5);
  EXPECT_EQ(clockOffsetAt(jumps, 25.0), 1.5);
}

TEST(FaultInjection, ScenarioKeysRoundTripAndBadValuesNameTheirKey) {
  const std::string yaml = R"(
faults:
  sensor_faults:
    - {sensor: sonar, mode: delayed, start_s: 3, duration_s: 2, delay_s: 0.25}
    - {sensor: front_camera, mode: intermittent, start_s: 1, duration_s: 9, period_s: 0.4, on_fraction: 0.25}
  link_cuts: [{start_s: 12, duration_s: 3}]
  clock_jumps: [{at_s: 5, jump_s: -2}]
  node_restarts: [{node: estimator, at_s: 20, down_s: 1.5}]
)";
  const Scenario s = parseScenario(yaml);
  ASSERT_EQ(s.faults.sensor_faults.size(), 2u);
  EXPECT_EQ(s.faults.sensor_faults[0].sensor, FaultSensor::kSonar);
  EXPECT_EQ(s.faults.sensor_faults[0].mode, FaultMode::kDelayed);
  EXPECT_EQ(s.faults.sensor_faults[0].delay_s, 0.25);
  EXPECT_EQ(s.faults.sensor_faults[1].on_fraction, 0.25);
  EXPECT_EQ(s.faults.node_restarts.at(0).node, "estimator");
  const Scenario again = parseScenario(scenarioToYaml(s));
  EXPECT_EQ(scenarioToYaml(again), scenarioToYaml(s));
  EXPECT_EQ(again.faults.clock_jumps.at(0).jump_s, -2.0);
  EXPECT_EQ(again.faults.link_cuts.at(0).duration_s, 3.0);

  auto errorOf = [](const std::string& text) {
    try {
      parseScenario(text);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(errorOf("faults: {sensor_faults: [{sensor: lidar, mode: off}]}")
                .find("faults.sensor_faults[0].sensor"),
            std::string::npos);
  EXPECT_NE(errorOf("faults: {sensor_faults: [{sensor: imu, mode: melted}]}").find("stuck"),
            std::string::npos);
  EXPECT_NE(errorOf("faults: {sensor_faults: [{sensor: imu, mode: off, duration_s: 0}]}")
                .find("faults.sensor_faults[0].duration_s"),
            std::string::npos);
  EXPECT_NE(errorOf("faults: {sensor_faults: [{sensor: imu, mode: off, colour: red}]}")
                .find("faults.sensor_faults[0].colour"),
            std::string::npos);
  EXPECT_NE(errorOf("faults: {node_restarts: [{node: rviz, at_s: 1}]}")
                .find("faults.node_restarts[0].node"),
            std::string::npos);
  EXPECT_NE(errorOf("faults: {clock_jumps: [{at_s: 1, jump_s: 0}]}")
                .find("faults.clock_jumps[0].jump_s"),
            std::string::npos);
  EXPECT_NE(errorOf("drone: {command_link: {loss_hover_s: -1}}")
                .find("drone.command_link.loss_hover_s"),
            std::string::npos);
}
