// Benchmarks of the simulator core, one JSON object per line on stdout:
//   sim_rtf           simulated seconds per wall second as issue 3 defines it: lockstep (one
//                     control period per call, as the nodelet does), both cameras at 20 Hz,
//                     physics at 400 Hz, no consumers, one core (cv::setNumThreads(1)). With lazy
//                     cameras, no consumer means idle cameras: their ticks (and camera_info) go
//                     on, nothing is rendered. Baseline: the same run with every frame dropped
//                     (physics, IMU, sonar, ground truth only).
//   sim_rtf_rendering the same run with both cameras rendering every frame, i.e. what the
//                     simulator costs with a consumer on each image (the closed loop). Baseline:
//                     sim_rtf of the same run.
//   sim_rtf_streaming the simulator as the closed loop runs it over the H: a scenario file (default
//                     config/scenarios/landing_moving.yaml, with the paper's sensor envelope:
//                     noise, blur, 0.1 s latency, so frames are rendered ahead on their thread),
//                     the bottom camera alone streaming (the video channel of hover and landing),
//                     one OpenCV thread (as the nodelet sets it). Baseline: sim_rtf_rendering.
//   sim_rtf_streaming_real  the same with landing_moving_real.yaml (the ardrone_real envelope:
//                     hover mode, command link, biases, lens distortion, motion blur, JPEG).
//                     Baseline: sim_rtf_streaming.
//   render_ms_front   median milliseconds per 640x360 frame of the front camera over a moving deck.
//   render_ms_bottom  the same for the bottom camera.
//                     Baseline: a bare cv::warpPerspective of the pad texture into a 640x360 frame.
//   render_ms_bottom_real  the bottom camera with ardrone_real's camera (its true intrinsics,
//                     distortion, 2 px of motion blur, JPEG). Baseline: render_ms_bottom.
//
//   bench_sim [simulated_seconds [scenario.yaml]]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "deck_sim/renderer.h"
#include "deck_sim/simulation.h"

using namespace deck_sim;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

void print(const char* figure, double value, const char* unit, const char* baseline,
           double baseline_value, const char* goal) {
  std::printf(
      "{\"figure\": \"%s\", \"value\": %.4g, \"unit\": \"%s\", \"baseline\": \"%s\", "
      "\"baseline_value\": %.4g, "
      "\"ratio\": %.4g, \"goal\": \"%s\"}\n",
      figure, value, unit, baseline, baseline_value, value / baseline_value, goal);
  std::fflush(stdout);
}

enum class Cameras { kDropped, kIdle, kRendering, kBottomOnly };

// A hover over the moving deck at 1 m.
Scenario hoverScenario() {
  Scenario scenario;
  scenario.deck.model = DeckModelType::kEmulator;
  scenario.initial.position_m = Eigen::Vector3d(0.1, -0.1, 1.0);
  scenario.initial.flying = true;
  return scenario;
}

// Simulated seconds per wall second of a flight of `scenario`, one control period (one camera
// frame) per call as in lockstep.
double realTimeFactor(double simulated_s, Cameras cameras, Scenario scenario = hoverScenario()) {
  if (cameras == Cameras::kDropped)
    scenario.faults.frame_drop_probability = 1.0;  // dropped before rendering
  Simulation sim(scenario);
  sim.setCameraEnabled(Camera::kFront, cameras == Cameras::kRendering);
  sim.setCameraEnabled(Camera::kBottom,
                       cameras == Cameras::kRendering || cameras == Cameras::kBottomOnly);
  SensorOutputs out;
  AttitudeSetpoint cmd;
  std::int64_t k = 0;
  const Clock::time_point start = Clock::now();
  while (sim.timeS() < simulated_s) {
    cmd.pitch_rad = 0.02 * std::sin(0.1 * static_cast<double>(k++));
    sim.command(cmd);
    out.clear();
    sim.advanceSteps(sim.stepsPerCameraFrame(), &out);
  }
  return sim.timeS() / seconds(Clock::now() - start);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const double simulated_s = argc > 1 ? std::atof(argv[1]) : 20.0;
  const std::string scenario_path =
      argc > 2 ? argv[2] : std::string(DECK_SIM_SCENARIO_DIR) + "/landing_moving.yaml";
  const Scenario streaming_scenario = loadScenario(scenario_path);
  cv::setNumThreads(1);

  const double baseline_rtf = realTimeFactor(simulated_s, Cameras::kDropped);
  const double rtf = realTimeFactor(simulated_s, Cameras::kIdle);
  const double rendering_rtf = realTimeFactor(simulated_s, Cameras::kRendering);
  print("sim_rtf", rtf, "sim s / wall s",
        "no consumers = idle lazy cameras (ticks, no rendering); baseline: every frame dropped",
        baseline_rtf, ">= 200");
  print("sim_rtf_rendering", rendering_rtf, "sim s / wall s",
        "both cameras rendered every frame (two consumers); baseline: sim_rtf, idle cameras", rtf,
        ">= 100 (issue 18)");
  const double streaming_rtf =
      realTimeFactor(simulated_s, Cameras::kBottomOnly, streaming_scenario);
  print("sim_rtf_streaming", streaming_rtf, "sim s / wall s",
        "the bottom camera alone streaming, the scenario's envelope; baseline: sim_rtf_rendering",
        rendering_rtf, "none (the ceiling of issue 6's loop_rtf)");
  const Scenario real_scenario =
      loadScenario(std::string(DECK_SIM_SCENARIO_DIR) + "/landing_moving_real.yaml");
  const double real_rtf = realTimeFactor(simulated_s, Cameras::kBottomOnly, real_scenario);
  print("sim_rtf_streaming_real", real_rtf, "sim s / wall s",
        "sim_rtf_streaming under the ardrone_real envelope; baseline: sim_rtf_streaming",
        streaming_rtf, ">= 30");

  // Rendering: frames of a drone circling the moving deck.
  Scenario scenario;
  auto textures = std::make_shared<SceneTextures>(scenario.sceneParams());
  CameraRenderer front(textures, 640, 360, 1), bottom(textures, 640, 360, 2);
  const EmulatorDeck deck(scenario.deck.emulator, Eigen::Vector3d::Zero(), 0.0);
  std::mt19937_64 rng(1);
  cv::Mat image(360, 640, CV_8UC3), baseline_image(360, 640, CV_8UC3);
  CameraRenderer bottom_real(textures, 640, 360, 3);
  std::vector<double> front_ms, bottom_ms, warp_ms, bottom_real_ms;
  const int frames = 400;
  for (int i = 0; i < frames; ++i) {
    const double t = 0.05 * i;
    deck_landing::geometry::EulerAngles a;
    a.roll_rad = 0.05 * std::sin(0.7 * t);
    a.pitch_rad = 0.05 * std::cos(0.5 * t);
    a.yaw_rad = 0.3 * t;
    Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
    body.linear() = bodyToInertial(a);
    body.translation() = Eigen::Vector3d(0.3 * std::sin(0.2 * t), -0.8 + 0.3 * std::cos(0.2 * t),
                                         1.0 + 0.5 * std::sin(0.1 * t));
    const Eigen::Isometry3d deck_pose = deck.poseAt(t);
    const CameraView front_view = frontCameraView(scenario.front_camera_model, body);
    const CameraView bottom_view = bottomCameraView(scenario.bottom_camera_model, body);
    Clock::time_point s = Clock::now();
    front.render(front_view, deck_pose, {}, scenario.front_camera, &rng, &image);
    front_ms.push_back(1e3 * seconds(Clock::now() - s));
    s = Clock::now();
    bottom.render(bottom_view, deck_pose, {}, scenario.bottom_camera, &rng, &image);
    bottom_ms.push_back(1e3 * seconds(Clock::now() - s));
    CameraView real_view = trueCameraView(bottom_view, real_scenario.bottom_camera);
    real_view.motion_blur_px = Eigen::Vector2d(0.0, 2.0);
    s = Clock::now();
    bottom_real.render(real_view, deck_pose, {}, real_scenario.bottom_camera, &rng, &image);
    bottom_real_ms.push_back(1e3 * seconds(Clock::now() - s));
    // The baseline: one bare warp of the same texture into a whole frame.
    const cv::Matx33d h(0.5, 0.1, 10.0, -0.05, 0.45, 5.0, 1e-5, 2e-5, 1.0);
    s = Clock::now();
    cv::warpPerspective(textures->pad(), baseline_image, h, baseline_image.size(), cv::INTER_LINEAR,
                        cv::BORDER_CONSTANT);
    warp_ms.push_back(1e3 * seconds(Clock::now() - s));
  }
  const double warp = median(warp_ms);
  print("render_ms_front", median(front_ms), "ms", "cv::warpPerspective 640x360", warp,
        "<= 0.3 (issue 18)");
  print("render_ms_bottom", median(bottom_ms), "ms", "cv::warpPerspective 640x360", warp,
        "<= 0.3 (issue 18)");
  print("render_ms_bottom_real", median(bottom_real_ms), "ms", "render_ms_bottom",
        median(bottom_ms), "<= 1.5");
  return 0;
}
