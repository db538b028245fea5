// The Simulation: every sensor at its rate, frames delayed and dropped by the faults, the initial
// draw within its ranges, and determinism (the same scenario and seed give bit-identical sensor
// streams; another seed does not).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "deck_sim/simulation.h"

using namespace deck_sim;

namespace {

const std::string kDir = DECK_SIM_SCENARIO_DIR;

// A recording of every output of a run, copied (frames included).
struct Recording {
  std::vector<ImuSample> imu;
  std::vector<SonarSample> sonar;
  std::vector<TruthSample> truth;
  std::vector<std::pair<double, cv::Mat>> frames;
};

// Takes off, flies a fixed command pattern, lands: a run that exercises everything.
Recording run(const Scenario& scenario, double duration_s, bool render_ahead = true) {
  Simulation sim(scenario);
  sim.setRenderAhead(render_ahead);
  Recording rec;
  SensorOutputs out;
  sim.takeoff();
  const int periods = static_cast<int>(duration_s / sim.cameraPeriodS());
  for (int k = 0; k < periods; ++k) {
    AttitudeSetpoint cmd;
    cmd.pitch_rad = 0.05 * std::sin(0.3 * k);
    cmd.roll_rad = 0.04 * std::cos(0.2 * k);
    cmd.yaw_rate_radps = 0.2;
    cmd.vertical_speed_mps = k < 60 ? 0.3 : -0.3;
    sim.command(cmd);
    out.clear();
    sim.advanceSteps(sim.stepsPerCameraFrame(), &out);
    rec.imu.insert(rec.imu.end(), out.imu.begin(), out.imu.end());
    rec.sonar.insert(rec.sonar.end(), out.sonar.begin(), out.sonar.end());
    rec.truth.insert(rec.truth.end(), out.truth.begin(), out.truth.end());
    for (const CameraFrame& f : out.frames)
      rec.frames.emplace_back(f.stamp_s, f.image.clone());
  }
  return rec;
}

Scenario noisyScenario() {
  Scenario s = loadScenario(kDir + "/landing_moving.yaml");
  s.faults.latency_s = 0.0;  // every frame out by the end of the run (latency has its own test)
  s.faults.frame_drop_probability = 0.2;
  s.sonar.outlier_probability = 0.1;
  s.wind.gust_rate_per_s = 0.5;
  s.faults.distractor_lights.push_back({Eigen::Vector3d(0.5, -0.5, -0.15), 0.02});
  return s;
}

}  // namespace

TEST(Simulation, EverySensorAtItsRate) {
  Scenario s = loadScenario(kDir + "/hover_stationary.yaml");
  s.faults.latency_s = 0.0;  // frames out at their capture time (latency has its own test)
  Simulation sim(s);
  SensorOutputs out;
  sim.advance(2.0, &out);
  EXPECT_DOUBLE_EQ(sim.timeS(), 2.0);
  // The file's rates (the paper's 20 Hz navdata), not the built-in defaults.
  EXPECT_EQ(out.imu.size(), static_cast<size_t>(std::lround(2.0 * s.imu.rate_hz)));
  EXPECT_EQ(out.truth.size(), out.imu.size());  // ground truth comes with each IMU sample
  EXPECT_EQ(out.sonar.size(), static_cast<size_t>(std::lround(2.0 * s.sonar.rate_hz)));
  ASSERT_EQ(out.frames.size(), 80u);  // 20 Hz from each camera
  int front = 0;
  for (size_t i = 0; i < out.frames.size(); ++i) {
    const CameraFrame& f = out.frames[i];
    EXPECT_NEAR(f.stamp_s, 0.05 * (i / 2 + 1), 1e-12);
    EXPECT_EQ(f.image.cols, 640);
    EXPECT_EQ(f.image.rows, 360);
    EXPECT_EQ(f.image.type(), CV_8UC3);
    if (f.camera == Camera::kFront)
      ++front;
  }
  EXPECT_EQ(front, 40);
  EXPECT_NEAR(out.imu.back().stamp_s, 2.0, 1e-12);
  EXPECT_NEAR(out.sonar.front().stamp_s, 1.0 / s.sonar.rate_hz, 1e-12);
  // Hovering 1 m above the H: the sonar sees the deck about 1 m below.
  EXPECT_EQ(out.sonar.back().surface, Surface::kDeck);
  EXPECT_NEAR(out.sonar.back().range_m, 1.0, 0.03);
  // The firmware's flow velocity comes with each sonar reading (navdata): hovering, about zero.
  ASSERT_EQ(out.flow.size(), out.sonar.size());
  EXPECT_NEAR(out.flow.back().stamp_s, out.sonar.back().stamp_s, 1e-12);
  EXPECT_LT(out.flow.back().velocity_mps.norm(), 0.05);
}

TEST(Simulation, TheFlowVelocityIsTheGroundSpeedInTheLevelBodyFrame) {
  Scenario s = loadScenario(kDir + "/hover_stationary.yaml");
  s.initial.yaw_rad = M_PI_2;  // facing east
  s.initial.yaw_spread_rad = 0.0;
  Simulation sim(s);
  SensorOutputs out;
  sim.advance(0.5, &out);
  // Pitched forward 0.1 rad for a second: the drone speeds up along its heading (east).
  AttitudeSetpoint forward;
  forward.pitch_rad = -0.1;
  for (int i = 0; i < 20; ++i) {
    sim.command(forward);
    out.clear();
    sim.advance(0.05, &out);
  }
  ASSERT_FALSE(out.flow.empty());
  ASSERT_FALSE(out.truth.empty());
  const Eigen::Vector3d v_n = out.truth.back().drone.velocity_mps;  // N: east, north, up
  const Eigen::Vector2d flow = out.flow.back().velocity_mps;
  EXPECT_GT(v_n.x(), 0.3);
  EXPECT_NEAR(flow.x(), v_n.x(), 0.05);   // forward: east
  EXPECT_NEAR(flow.y(), -v_n.y(), 0.05);  // right of east: south
}

TEST(Simulation, InitialDrawsStayInTheirRanges) {
  Scenario s = loadScenario(kDir + "/approach.yaml");
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    s.seed = seed;
    Simulation sim(s);
    const Eigen::Vector3d p = sim.start().position_m;
    EXPECT_LE(std::fabs(p.x() - 0.0), 0.9);
    EXPECT_LE(std::fabs(p.y() + 2.0), 0.3);
    EXPECT_EQ(sim.flightMode(), FlightMode::kLanded);
    // On the floor, at the drawn place.
    const DroneState d = sim.droneTruth();
    EXPECT_NEAR(d.pose.translation().x(), p.x(), 1e-5);
    EXPECT_NEAR(d.pose.translation().z(), s.deck.floor_height_m + s.drone.lens_above_bottom_m,
                2e-3);
    EXPECT_NEAR(d.attitude.yaw_rad, sim.start().yaw_rad, 1e-5);
  }
  s.seed = 1;
  const double yaw1 = Simulation(s).start().yaw_rad;
  s.seed = 2;
  EXPECT_NE(Simulation(s).start().yaw_rad, yaw1);
}

TEST(Simulation, SameSeedGivesBitIdenticalSensorStreams) {
  const Scenario s = noisyScenario();
  const Recording a = run(s, 6.0), b = run(s, 6.0);
  ASSERT_EQ(a.imu.size(), b.imu.size());
  ASSERT_EQ(a.sonar.size(), b.sonar.size());
  ASSERT_EQ(a.frames.size(), b.frames.size());
  ASSERT_GT(a.frames.size(), 100u);
  ASSERT_LT(a.frames.size(), 240u);  // some were dropped
  for (size_t i = 0; i < a.imu.size(); ++i) {
    ASSERT_EQ(a.imu[i].attitude.roll_rad, b.imu[i].attitude.roll_rad) << i;
    ASSERT_EQ(a.imu[i].attitude.yaw_rad, b.imu[i].attitude.yaw_rad) << i;
    ASSERT_EQ(a.imu[i].linear_acceleration_mps2, b.imu[i].linear_acceleration_mps2) << i;
    ASSERT_EQ(a.imu[i].angular_velocity_radps, b.imu[i].angular_velocity_radps) << i;
    ASSERT_EQ(a.truth[i].drone.pose.matrix(), b.truth[i].drone.pose.matrix()) << i;
  }
  bool any_outlier = false;
  for (size_t i = 0; i < a.sonar.size(); ++i) {
    ASSERT_EQ(std::memcmp(&a.sonar[i].range_m, &b.sonar[i].range_m, sizeof(double)), 0) << i;
    any_outlier = any_outlier || a.sonar[i].outlier;
  }
  EXPECT_TRUE(any_outlier);
  for (size_t i = 0; i < a.frames.size(); ++i) {
    ASSERT_EQ(a.frames[i].first, b.frames[i].first);
    ASSERT_EQ(cv::norm(a.frames[i].second, b.frames[i].second, cv::NORM_INF), 0.0) << "frame " << i;
  }
  // A different seed changes the streams.
  Scenario other = s;
  other.seed = s.seed + 1;
  const Recording c = run(other, 2.0);
  bool differs = false;
  for (size_t i = 0; i < c.imu.size() && !differs; ++i)
    differs = c.imu[i].attitude.roll_rad != a.imu[i].attitude.roll_rad;
  EXPECT_TRUE(differs);
}

TEST(Simulation, LatencyDelaysFramesAndKeepsTheirCaptureStamp) {
  Scenario s;
  s.faults.latency_s = 0.12;
  Simulation sim(s);
  SensorOutputs out;
  sim.advance(0.05 + 0.12 - 0.0025, &out);
  EXPECT_TRUE(out.frames.empty());
  sim.advance(0.0025, &out);
  ASSERT_EQ(out.frames.size(), 2u);
  EXPECT_NEAR(out.frames[0].stamp_s, 0.05, 1e-12);
  // Delayed frames keep their pixels although newer frames were rendered meanwhile.
  out.clear();
  sim.advance(1.0, &out);
  EXPECT_EQ(out.frames.size(), 40u);
  for (size_t i = 2; i < out.frames.size(); ++i) {
    EXPECT_NE(out.frames[i].image.data, out.frames[i - 2].image.data);
  }
}

TEST(Simulation, FramesRenderedAheadAreTheFramesRenderedAtTheCapture) {
  // With a latency, a frame is drawn on the render thread between its capture and its release;
  // the pixels (noise included) must not depend on it, for two frames in flight or six.
  for (const double latency_s : {0.1, 0.3}) {
    Scenario s = noisyScenario();
    s.faults.latency_s = latency_s;
    const Recording ahead = run(s, 3.0), here = run(s, 3.0, false);
    ASSERT_EQ(ahead.frames.size(), here.frames.size());
    ASSERT_GT(ahead.frames.size(), 60u);
    for (size_t i = 0; i < ahead.frames.size(); ++i) {
      ASSERT_EQ(ahead.frames[i].first, here.frames[i].first);
      ASSERT_EQ(cv::norm(ahead.frames[i].second, here.frames[i].second, cv::NORM_INF), 0.0)
          << "latency " << latency_s << " s, frame " << i;
    }
  }
  EXPECT_TRUE(Simulation(Scenario()).renderAhead());  // the default
}

TEST(Simulation, FrameDropsAreCountedAndLeaveGapsInTheSequence) {
  Scenario s;
  s.faults.frame_drop_probability = 0.5;
  Simulation sim(s);
  SensorOutputs out;
  sim.advance(10.0, &out);
  const SimulationCounters& c = sim.counters();
  EXPECT_EQ(c.frames_rendered + c.frames_dropped, 400u);
  EXPECT_GT(c.frames_dropped, 150u);
  EXPECT_LT(c.frames_dropped, 250u);
  EXPECT_EQ(out.frames.size(), c.frames_rendered);
  // Both cameras lose the same ticks.
  for (size_t i = 0; i + 1 < out.frames.size(); i += 2) {
    EXPECT_EQ(out.frames[i].sequence, out.frames[i + 1].sequence);
    EXPECT_NE(out.frames[i].camera, out.frames[i + 1].camera);
  }
}

TEST(Simulation, NonFiniteCommandsAreCountedAndTheDroneHovers) {
  Simulation sim(loadScenario(kDir + "/hover_stationary.yaml"));
  SensorOutputs out;
  AttitudeSetpoint bad;
  bad.pitch_rad = NAN;
  for (int i = 0; i < 40; ++i) {
    EXPECT_EQ(sim.command(bad), CommandResult::kRejected);
    sim.advanceSteps(sim.stepsPerCameraFrame(), &out);
  }
  EXPECT_EQ(sim.counters().commands_rejected, 40u);
  EXPECT_NEAR(sim.droneTruth().pose.translation().z(), 1.0, 0.02);
  AttitudeSetpoint big;
  big.roll_rad = 2.0;
  EXPECT_EQ(sim.command(big), CommandResult::kClamped);
  EXPECT_EQ(sim.counters().commands_clamped, 1u);
}

TEST(Simulation, GustsPushTheDrone) {
  Scenario s = loadScenario(kDir + "/hover_stationary.yaml");
  s.wind.gust_rate_per_s = 2.0;
  s.wind.gust_speed_mps = 3.0;
  Simulation sim(s);
  SensorOutputs out;
  double max_wind = 0.0;
  for (int i = 0; i < 200; ++i) {
    sim.advanceSteps(sim.stepsPerCameraFrame(), &out);
    max_wind = std::max(max_wind, sim.windMps().norm());
  }
  EXPECT_GE(sim.counters().gusts, 3u);  // 2 s each, one at a time: about 4 in 10 s
  EXPECT_GT(max_wind, 2.0);
  EXPECT_LE(max_wind, 3.0 + 1e-9);
  EXPECT_GT((sim.droneTruth().pose.translation() - sim.start().position_m).head<2>().norm(), 0.1);
}

namespace {

// Every output of a run over the noisy scenario in which the front camera is active only while
// `front_active(t)` holds (t: the time at the start of the control period).
template <typename Active>
SensorOutputs runWithFront(Active front_active, Simulation* sim) {
  SensorOutputs all, out;
  while (sim->timeS() < 2.5 - 1e-9) {
    sim->setCameraEnabled(Camera::kFront, front_active(sim->timeS()));
    out.clear();
    sim->advanceSteps(sim->stepsPerCameraFrame(), &out);
    all.imu.insert(all.imu.end(), out.imu.begin(), out.imu.end());
    all.sonar.insert(all.sonar.end(), out.sonar.begin(), out.sonar.end());
    all.truth.insert(all.truth.end(), out.truth.begin(), out.truth.end());
    for (const CameraFrame& f : out.frames) {
      all.frames.push_back(f);
      all.frames.back().image = f.image.clone();
    }
    all.idle_frames.insert(all.idle_frames.end(), out.idle_frames.begin(), out.idle_frames.end());
  }
  return all;
}

std::vector<CameraFrame> framesOf(const std::vector<CameraFrame>& frames, Camera camera) {
  std::vector<CameraFrame> out;
  for (const CameraFrame& f : frames)
    if (f.camera == camera)
      out.push_back(f);
  return out;
}

void expectSameNonCameraStreams(const SensorOutputs& a, const SensorOutputs& b) {
  ASSERT_EQ(a.imu.size(), b.imu.size());
  for (size_t i = 0; i < a.imu.size(); ++i) {
    ASSERT_EQ(a.imu[i].attitude.roll_rad, b.imu[i].attitude.roll_rad) << i;
    ASSERT_EQ(a.imu[i].attitude.yaw_rad, b.imu[i].attitude.yaw_rad) << i;
    ASSERT_EQ(a.imu[i].linear_acceleration_mps2, b.imu[i].linear_acceleration_mps2) << i;
    ASSERT_EQ(a.truth[i].drone.pose.matrix(), b.truth[i].drone.pose.matrix()) << i;
  }
  ASSERT_EQ(a.sonar.size(), b.sonar.size());
  for (size_t i = 0; i < a.sonar.size(); ++i)
    ASSERT_EQ(std::memcmp(&a.sonar[i].range_m, &b.sonar[i].range_m, sizeof(double)), 0) << i;
}

}  // namespace

TEST(Simulation, AnInactiveCameraRendersNothingAndChangesNoOtherStream) {
  const Scenario s = noisyScenario();  // frame drops, sonar outliers, gusts, a distractor
  Simulation on(s), off(s);
  const SensorOutputs a = runWithFront([](double) { return true; }, &on);
  const SensorOutputs b = runWithFront([](double) { return false; }, &off);
  expectSameNonCameraStreams(a, b);
  // The bottom camera's frames are bit-identical.
  const std::vector<CameraFrame> bottom_a = framesOf(a.frames, Camera::kBottom);
  ASSERT_EQ(b.frames.size(), bottom_a.size());
  ASSERT_GT(bottom_a.size(), 20u);
  for (size_t i = 0; i < b.frames.size(); ++i) {
    ASSERT_EQ(b.frames[i].camera, Camera::kBottom);
    ASSERT_EQ(b.frames[i].sequence, bottom_a[i].sequence);
    ASSERT_EQ(cv::norm(b.frames[i].image, bottom_a[i].image, cv::NORM_INF), 0.0) << i;
  }
  // The front camera's ticks come out idle, where its frames would have been (drops included).
  const std::vector<CameraFrame> front_a = framesOf(a.frames, Camera::kFront);
  ASSERT_EQ(b.idle_frames.size(), front_a.size());
  for (size_t i = 0; i < front_a.size(); ++i) {
    EXPECT_EQ(b.idle_frames[i].camera, Camera::kFront);
    EXPECT_EQ(b.idle_frames[i].stamp_s, front_a[i].stamp_s);
    EXPECT_EQ(b.idle_frames[i].sequence, front_a[i].sequence);
    EXPECT_TRUE(b.idle_frames[i].image.empty());
  }
  EXPECT_TRUE(a.idle_frames.empty());
  EXPECT_EQ(off.counters().frames_rendered, bottom_a.size());
  EXPECT_EQ(off.counters().frames_idle, front_a.size());
  EXPECT_EQ(off.counters().frames_dropped, on.counters().frames_dropped);
}

TEST(Simulation, ACameraSwitchedBackOnRendersTheFramesItWouldHaveAnyway) {
  const Scenario s = noisyScenario();
  Simulation on(s), toggled(s);
  const SensorOutputs a = runWithFront([](double) { return true; }, &on);
  const SensorOutputs b =
      runWithFront([](double t) { return t < 0.5 - 1e-9 || t >= 1.2 - 1e-9; }, &toggled);
  expectSameNonCameraStreams(a, b);
  const std::vector<CameraFrame> front_a = framesOf(a.frames, Camera::kFront);
  const std::vector<CameraFrame> front_b = framesOf(b.frames, Camera::kFront);
  ASSERT_LT(front_b.size(), front_a.size());
  size_t after = 0;
  for (const CameraFrame& f : front_b) {
    const auto same = std::find_if(front_a.begin(), front_a.end(),
                                   [&](const CameraFrame& g) { return g.sequence == f.sequence; });
    ASSERT_NE(same, front_a.end());
    EXPECT_EQ(same->stamp_s, f.stamp_s);
    // Its noise pattern is keyed by the frame, not by how many frames were rendered before.
    EXPECT_EQ(cv::norm(same->image, f.image, cv::NORM_INF), 0.0) << "frame " << f.sequence;
    if (f.stamp_s > 1.2)
      ++after;
  }
  EXPECT_GT(after, 10u);
  ASSERT_EQ(front_b.size() + b.idle_frames.size(), front_a.size());
  for (const CameraFrame& f : b.idle_frames) {
    EXPECT_GT(f.stamp_s, 0.5);
    EXPECT_LE(f.stamp_s, 1.2 + 1e-9);
  }
}

namespace {

// Pixels the paper's red rule (Sec. 4.2: R > 150, G < 80, B < 80) calls an LED.
int redPixels(const cv::Mat& bgr) {
  cv::Mat mask;
  cv::inRange(bgr, cv::Scalar(0, 0, 151), cv::Scalar(79, 79, 255), mask);
  return cv::countNonZero(mask);
}

// Pixels as dark as the H's ink (every channel below 60).
int darkPixels(const cv::Mat& bgr) {
  cv::Mat mask;
  cv::inRange(bgr, cv::Scalar(0, 0, 0), cv::Scalar(59, 59, 59), mask);
  return cv::countNonZero(mask);
}

// The frames of one camera over `duration_s` of hovering (no command: the watchdog's hover).
std::vector<CameraFrame> hoverFrames(const Scenario& s, Camera camera, double duration_s) {
  Simulation sim(s);
  SensorOutputs out;
  sim.advance(duration_s, &out);
  std::vector<CameraFrame> frames;
  for (const CameraFrame& f : out.frames) {
    if (f.camera == camera) {
      frames.push_back(f);
      frames.back().image = f.image.clone();
    }
  }
  return frames;
}

// Hovering 1 m south of the H, 1.5 m up, facing north: the front camera sees the four LEDs.
Scenario facingThePad() {
  Scenario s;
  s.initial.position_m = Eigen::Vector3d(0.0, -1.0, 1.5);
  s.initial.flying = true;
  return s;
}

}  // namespace

TEST(Simulation, FrontOcclusionHidesTheLedsOnlyInsideItsWindow) {
  Scenario s = facingThePad();
  s.faults.occlusions.push_back({Camera::kFront, 0.5, 0.4});
  const std::vector<CameraFrame> occluded = hoverFrames(s, Camera::kFront, 1.5);
  const std::vector<CameraFrame> clear = hoverFrames(facingThePad(), Camera::kFront, 1.5);
  // Still published at the camera's rate.
  ASSERT_EQ(occluded.size(), clear.size());
  ASSERT_EQ(occluded.size(), 30u);
  int inside = 0;
  for (size_t i = 0; i < occluded.size(); ++i) {
    const double t = occluded[i].stamp_s;
    SCOPED_TRACE(t);
    ASSERT_GT(redPixels(clear[i].image), 8);  // the scene does show the LEDs
    if (t >= 0.5 - 1e-9 && t < 0.9 - 1e-9) {
      ++inside;
      EXPECT_EQ(redPixels(occluded[i].image), 0);
      EXPECT_GT(cv::norm(occluded[i].image, clear[i].image, cv::NORM_L1), 0.0);
    } else {
      EXPECT_EQ(cv::norm(occluded[i].image, clear[i].image, cv::NORM_INF), 0.0);
    }
  }
  EXPECT_EQ(inside, 8);  // 0.40 s at 20 Hz
}

TEST(Simulation, BottomOcclusionHidesTheHAndLeavesTheFrontCameraAlone) {
  Scenario s = loadScenario(kDir + "/hover_stationary.yaml");
  const Scenario reference = s;
  s.faults.occlusions.push_back({Camera::kBottom, 0.3, 0.5});
  const std::vector<CameraFrame> occluded = hoverFrames(s, Camera::kBottom, 1.2);
  const std::vector<CameraFrame> clear = hoverFrames(reference, Camera::kBottom, 1.2);
  ASSERT_EQ(occluded.size(), clear.size());
  int inside = 0;
  for (size_t i = 0; i < occluded.size(); ++i) {
    const double t = occluded[i].stamp_s;
    SCOPED_TRACE(t);
    ASSERT_GT(darkPixels(clear[i].image), 500);  // the H's ink, 1 m below
    if (t >= 0.3 - 1e-9 && t < 0.8 - 1e-9) {
      ++inside;
      EXPECT_LT(darkPixels(occluded[i].image), 50);
    } else {
      EXPECT_EQ(cv::norm(occluded[i].image, clear[i].image, cv::NORM_INF), 0.0);
    }
  }
  EXPECT_EQ(inside, 10);
  // The front camera's frames are untouched by a bottom-camera occlusion.
  const std::vector<CameraFrame> front = hoverFrames(s, Camera::kFront, 1.2);
  const std::vector<CameraFrame> front_clear = hoverFrames(reference, Camera::kFront, 1.2);
  ASSERT_EQ(front.size(), front_clear.size());
  for (size_t i = 0; i < front.size(); ++i)
    EXPECT_EQ(cv::norm(front[i].image, front_clear[i].image, cv::NORM_INF), 0.0);
  Simulation sim(s);
  SensorOutputs out;
  sim.advance(1.2, &out);
  EXPECT_EQ(sim.counters().frames_occluded, 10u);
}
