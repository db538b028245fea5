// The faults a scenario can inject (faults.sensor_faults, faults.link_cuts, faults.clock_jumps,
// faults.node_restarts; config/scenarios/reference.yaml), each a window of simulated time: a
// sensor that goes off, sticks, sends garbage, arrives late or comes and goes; the Wi-Fi link
// between drone and ground computer cut both ways; the clock jumping; a ground node killed and
// respawned. docs/hostile_input.md, "The fault matrix", says what each must end in.
//
// ROS-free: std only.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace deck_sim {

/// The sensors a fault can hit; the cameras one by one.
enum class FaultSensor : std::uint8_t { kImu, kSonar, kFrontCamera, kBottomCamera };

/// What a faulty sensor does while its fault lasts (PX4's failure injection names the same modes).
enum class FaultMode : std::uint8_t {
  kOff,           ///< publishes nothing
  kStuck,         ///< repeats the last reading before the fault, with new stamps (a frozen driver)
  kGarbage,       ///< readings of random content: NaN, inf, absurd and non-unit values, noise images
  kDelayed,       ///< every reading arrives delay_s after its stamp (order kept)
  kIntermittent,  ///< on for on_fraction of every period_s, off for the rest
};

/// The scenario's names of the sensors and the modes, in the enums' order.
extern const char* const kFaultSensorNames[4];  // imu, sonar, front_camera, bottom_camera
extern const char* const kFaultModeNames[5];    // off, stuck, garbage, delayed, intermittent
inline const char* faultSensorName(FaultSensor sensor) {
  return kFaultSensorNames[static_cast<int>(sensor)];
}
inline const char* faultModeName(FaultMode mode) { return kFaultModeNames[static_cast<int>(mode)]; }

struct SensorFault {
  FaultSensor sensor = FaultSensor::kImu;
  FaultMode mode = FaultMode::kOff;
  double start_s = 0.0;     ///< simulated time the fault begins [s]
  double duration_s = 1.0;  ///< how long it lasts [s], > 0
  double delay_s = 0.5;     ///< kDelayed: how late each reading arrives [s]
  double period_s = 1.0;    ///< kIntermittent: one on-off cycle [s]
  double on_fraction = 0.5; ///< kIntermittent: the part of each cycle the sensor delivers [-]

  /// True for a reading stamped `time_s` in [start_s, start_s + duration_s).
  bool covers(double time_s) const {
    return time_s >= start_s && time_s < start_s + duration_s;
  }
};

/// The drone-ground link cut both ways: no sensor reading reaches the ground, no command the drone.
struct LinkCut {
  double start_s = 0.0;     ///< [s]
  double duration_s = 1.0;  ///< [s], > 0
  bool covers(double time_s) const {
    return time_s >= start_s && time_s < start_s + duration_s;
  }
};

/// The clock (/clock and every stamp the simulator publishes) steps by jump_s at at_s: forward
/// (an NTP step, a suspended machine) or backward.
struct ClockJump {
  double at_s = 0.0;    ///< simulated time of the step [s]
  double jump_s = 0.0;  ///< the step, either sign [s], non-zero
};

/// A ground nodelet unloaded from its manager at at_s and loaded again down_s later: a node that
/// crashed and was respawned, with none of its state.
struct NodeRestart {
  std::string node;  ///< one of kRestartableNodes
  double at_s = 0.0;    ///< [s]
  double down_s = 1.0;  ///< [s], > 0
};

/// The ground nodelets a NodeRestart may name (their names in launch/ground.launch).
extern const char* const kRestartableNodes[5];

/// The sum of the jumps at or before `time_s`: what the published clock is ahead of simulated time.
double clockOffsetAt(const std::vector<ClockJump>& jumps, double time_s);

/// True when `time_s` falls in one of the cuts.
bool linkCutAt(const std::vector<LinkCut>& cuts, double time_s);

}  // namespace deck_sim
