// Failure injection: FaultInjector applies a scenario's sensor faults and link cuts
// (deck_sim/faults.h) to what the simulation emits, reading by reading at its stamp; Simulation
// drops the commands sent during a cut itself. The clock jumps and the node restarts act on the ROS
// side (the simulator nodelet's stamps, the nodelet manager's services).
//
// Determinism: the garbage comes from generators seeded from the scenario's seed, one stream per
// sensor, so that the same scenario and seed give the same garbage.
//
// ROS-free: OpenCV, Eigen and std only.
#pragma once

#include <cstdint>
#include <deque>
#include <random>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "deck_sim/faults.h"
#include "deck_sim/sensor_outputs.h"

namespace deck_sim {

struct FaultCounters {
  std::uint64_t readings_suppressed = 0;  ///< off, intermittent or lost in a link cut
  std::uint64_t readings_stuck = 0;
  std::uint64_t readings_garbage = 0;
  std::uint64_t readings_delayed = 0;
};

/// Applies the sensor faults and the link cuts to a simulation's outputs as they fall due.
class FaultInjector {
 public:
  FaultInjector(std::vector<SensorFault> faults, std::vector<LinkCut> cuts, std::uint64_t seed);

  /// True when there is anything to inject (otherwise apply() only moves `fresh` into `out`).
  bool active() const { return !faults_.empty() || !cuts_.empty(); }

  /// Moves what `fresh` holds (one advance's readings, stamped at most `now_s`) into `out` as the
  /// faults leave it, then the delayed readings due by `now_s`; `fresh` is left empty. The truth
  /// passes untouched: it is the simulator's, not the drone's.
  void apply(double now_s, SensorOutputs* fresh, SensorOutputs* out);

  const FaultCounters& counters() const { return counters_; }

 private:
  enum class Verdict : std::uint8_t { kPass, kDrop, kStuck, kGarbage, kDelay };
  /// What happens to a reading of `sensor` stamped `time_s`; *delay_s is set for kDelay.
  Verdict verdict(FaultSensor sensor, double time_s, double* delay_s) const;
  /// One sensor's readings: the last delivered (what it repeats when stuck) and the delayed ones
  /// with the time each is released [s], in stamp order.
  template <typename Sample>
  struct Readings {
    bool have_last = false;
    Sample last;
    std::deque<std::pair<double, Sample>> delayed;
  };
  template <typename Sample>
  void applyReadings(FaultSensor sensor, const std::vector<Sample>& fresh,
                     Readings<Sample>* readings, std::vector<Sample>* out);
  void applyFrame(CameraFrame frame, SensorOutputs* out);
  void releaseDue(double now_s, SensorOutputs* out);
  ImuSample garbage(const ImuSample& real);
  SonarSample garbage(const SonarSample& real);
  cv::Mat garbageImage(const cv::Mat& like, std::mt19937_64* rng) const;

  std::vector<SensorFault> faults_;
  std::vector<LinkCut> cuts_;
  std::mt19937_64 rng_imu_, rng_sonar_, rng_front_, rng_bottom_;
  Readings<ImuSample> imu_;
  Readings<SonarSample> sonar_;
  // The cameras': the last image each delivered, the delayed frames of both (one video link).
  cv::Mat last_front_, last_bottom_;
  std::deque<std::pair<double, CameraFrame>> delayed_frames_;
  FaultCounters counters_;
};

}  // namespace deck_sim
