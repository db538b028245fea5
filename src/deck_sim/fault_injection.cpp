#include "deck_sim/fault_injection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace deck_sim {

const char* const kFaultSensorNames[4] = {"imu", "sonar", "front_camera", "bottom_camera"};
const char* const kFaultModeNames[5] = {"off", "stuck", "garbage", "delayed", "intermittent"};
const char* const kRestartableNodes[5] = {"estimator", "h_sign_detector", "led_detector",
                                           "mission", "frame_broadcaster"};

double clockOffsetAt(const std::vector<ClockJump>& jumps, double time_s) {
  double offset_s = 0.0;
  for (const ClockJump& jump : jumps) {
    if (time_s >= jump.at_s)
      offset_s += jump.jump_s;
  }
  return offset_s;
}

bool linkCutAt(const std::vector<LinkCut>& cuts, double time_s) {
  for (const LinkCut& cut : cuts) {
    if (cut.covers(time_s))
      return true;
  }
  return false;
}

namespace {

// One stream per sensor, apart from the simulation's own (its streams are seeded from the seed
// directly; these from the seed mixed with the sensor).
std::mt19937_64 faultStream(std::uint64_t seed, FaultSensor sensor) {
  std::seed_seq seq{seed, static_cast<std::uint64_t>(0xfa017ULL),
                    static_cast<std::uint64_t>(sensor)};
  return std::mt19937_64(seq);
}

FaultSensor cameraSensor(Camera camera) {
  return camera == Camera::kFront ? FaultSensor::kFrontCamera : FaultSensor::kBottomCamera;
}

// A value a broken driver might send: NaN, +-inf, the largest double, or an absurd finite number.
double garbageValue(std::mt19937_64* rng) {
  switch (std::uniform_int_distribution<int>(0, 4)(*rng)) {
    case 0:
      return std::numeric_limits<double>::quiet_NaN();
    case 1:
      return std::numeric_limits<double>::infinity();
    case 2:
      return -std::numeric_limits<double>::max();
    case 3:
      return std::uniform_real_distribution<double>(-1e6, 1e6)(*rng);
    default:
      return std::uniform_real_distribution<double>(-10.0, 10.0)(*rng);
  }
}

// Moves the readings released by `until_s` from `delayed` to `out`.
template <typename Queue, typename Sample>
void releaseReadings(double until_s, Queue* delayed, std::vector<Sample>* out) {
  while (!delayed->empty() && delayed->front().first <= until_s) {
    out->push_back(delayed->front().second);
    delayed->pop_front();
  }
}

// When a reading due at `due_s` leaves a queue whose readings keep their order [s].
template <typename Queue>
double releaseAfter(const Queue& queue, double due_s) {
  return queue.empty() ? due_s : std::max(due_s, queue.back().first);
}

}  // namespace

FaultInjector::FaultInjector(std::vector<SensorFault> faults, std::vector<LinkCut> cuts,
                             std::uint64_t seed)
    : faults_(std::move(faults)),
      cuts_(std::move(cuts)),
      rng_imu_(faultStream(seed, FaultSensor::kImu)),
      rng_sonar_(faultStream(seed, FaultSensor::kSonar)),
      rng_front_(faultStream(seed, FaultSensor::kFrontCamera)),
      rng_bottom_(faultStream(seed, FaultSensor::kBottomCamera)) {}

FaultInjector::Verdict FaultInjector::verdict(FaultSensor sensor, double time_s,
                                              double* delay_s) const {
  if (linkCutAt(cuts_, time_s))
    return Verdict::kDrop;
  for (const SensorFault& fault : faults_) {
    if (fault.sensor != sensor || !fault.covers(time_s))
      continue;
    switch (fault.mode) {
      case FaultMode::kOff:
        return Verdict::kDrop;
      case FaultMode::kStuck:
        return Verdict::kStuck;
      case FaultMode::kGarbage:
        return Verdict::kGarbage;
      case FaultMode::kDelayed:
        *delay_s = fault.delay_s;
        return Verdict::kDelay;
      case FaultMode::kIntermittent: {
        const double phase = std::fmod(time_s - fault.start_s, fault.period_s) / fault.period_s;
        if (phase >= fault.on_fraction)
          return Verdict::kDrop;
        break;  // on: a later fault of the list may still apply
      }
    }
  }
  return Verdict::kPass;
}

void FaultInjector::apply(double now_s, SensorOutputs* fresh, SensorOutputs* out) {
  applyReadings(FaultSensor::kImu, fresh->imu, &imu_, &out->imu);
  applyReadings(FaultSensor::kSonar, fresh->sonar, &sonar_, &out->sonar);
  for (std::vector<CameraFrame>* frames : {&fresh->frames, &fresh->idle_frames}) {
    for (CameraFrame& frame : *frames)
      applyFrame(std::move(frame), out);
  }
  // The flow velocity comes down the link with the navdata: lost in a cut, untouched otherwise.
  for (const FlowSample& flow : fresh->flow) {
    if (!linkCutAt(cuts_, flow.stamp_s))
      out->flow.push_back(flow);
  }
  out->truth.insert(out->truth.end(), fresh->truth.begin(), fresh->truth.end());
  fresh->clear();
  releaseDue(now_s, out);
}

template <typename Sample>
void FaultInjector::applyReadings(FaultSensor sensor, const std::vector<Sample>& fresh,
                                  Readings<Sample>* readings, std::vector<Sample>* out) {
  for (const Sample& sample : fresh) {
    double delay_s = 0.0;
    switch (verdict(sensor, sample.stamp_s, &delay_s)) {
      case Verdict::kPass:
        readings->last = sample;
        readings->have_last = true;
        if (readings->delayed.empty())
          out->push_back(sample);
        else  // one link: a reading never overtakes a delayed one
          readings->delayed.emplace_back(readings->delayed.back().first, sample);
        break;
      case Verdict::kDrop:
        ++counters_.readings_suppressed;
        break;
      case Verdict::kStuck:
        if (readings->have_last) {
          Sample stuck = readings->last;
          stuck.stamp_s = sample.stamp_s;
          out->push_back(stuck);
          ++counters_.readings_stuck;
        } else {
          ++counters_.readings_suppressed;
        }
        break;
      case Verdict::kGarbage:
        out->push_back(garbage(sample));
        ++counters_.readings_garbage;
        break;
      case Verdict::kDelay:
        readings->delayed.emplace_back(releaseAfter(readings->delayed, sample.stamp_s + delay_s),
                                       sample);
        ++counters_.readings_delayed;
        break;
    }
  }
}

void FaultInjector::applyFrame(CameraFrame frame, SensorOutputs* out) {
  const bool front = frame.camera == Camera::kFront;
  cv::Mat& last = front ? last_front_ : last_bottom_;
  double delay_s = 0.0;
  std::vector<CameraFrame>& into = frame.image.empty() ? out->idle_frames : out->frames;
  switch (verdict(cameraSensor(frame.camera), frame.stamp_s, &delay_s)) {
    case Verdict::kPass:
      if (!frame.image.empty())
        last = frame.image;  // shares the buffer: the simulation renders into a new one meanwhile
      if (delayed_frames_.empty())
        into.push_back(std::move(frame));
      else
        delayed_frames_.emplace_back(delayed_frames_.back().first, std::move(frame));
      break;
    case Verdict::kDrop:
      ++counters_.readings_suppressed;
      break;
    case Verdict::kStuck:
      if (!frame.image.empty())
        frame.image = last.empty() ? cv::Mat::zeros(frame.image.size(), frame.image.type()) : last;
      into.push_back(std::move(frame));
      ++counters_.readings_stuck;
      break;
    case Verdict::kGarbage:
      if (!frame.image.empty())
        frame.image = garbageImage(frame.image, front ? &rng_front_ : &rng_bottom_);
      into.push_back(std::move(frame));
      ++counters_.readings_garbage;
      break;
    case Verdict::kDelay:
      delayed_frames_.emplace_back(releaseAfter(delayed_frames_, frame.stamp_s + delay_s),
                                   std::move(frame));
      ++counters_.readings_delayed;
      break;
  }
}

void FaultInjector::releaseDue(double now_s, SensorOutputs* out) {
  // A reading is due once the clock has reached its release time (within a physics step's rounding).
  constexpr double kEpsilonS = 1e-9;
  releaseReadings(now_s + kEpsilonS, &imu_.delayed, &out->imu);
  releaseReadings(now_s + kEpsilonS, &sonar_.delayed, &out->sonar);
  while (!delayed_frames_.empty() && delayed_frames_.front().first <= now_s + kEpsilonS) {
    CameraFrame& frame = delayed_frames_.front().second;
    (frame.image.empty() ? out->idle_frames : out->frames).push_back(std::move(frame));
    delayed_frames_.pop_front();
  }
}

ImuSample FaultInjector::garbage(const ImuSample& real) {
  ImuSample garbage = real;
  std::mt19937_64& rng = rng_imu_;
  garbage.orientation_body_to_inertial = Eigen::Quaterniond(
      garbageValue(&rng), garbageValue(&rng), garbageValue(&rng), garbageValue(&rng));
  garbage.attitude.roll_rad = garbageValue(&rng);
  garbage.attitude.pitch_rad = garbageValue(&rng);
  garbage.attitude.yaw_rad = garbageValue(&rng);
  for (int i = 0; i < 3; ++i) {
    garbage.angular_velocity_radps[i] = garbageValue(&rng);
    garbage.linear_acceleration_mps2[i] = garbageValue(&rng);
  }
  return garbage;
}

SonarSample FaultInjector::garbage(const SonarSample& real) {
  SonarSample garbage = real;
  garbage.range_m = garbageValue(&rng_sonar_);
  garbage.valid = false;
  return garbage;
}

cv::Mat FaultInjector::garbageImage(const cv::Mat& like, std::mt19937_64* rng) const {
  // Uniform noise, or a flat frame of one random colour (a camera that sends only its test
  // pattern, or nothing but a lost exposure).
  cv::Mat image(like.size(), like.type());
  cv::RNG cv_rng((*rng)());
  if (std::uniform_int_distribution<int>(0, 1)(*rng) == 0)
    cv_rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  else
    image.setTo(cv::Scalar(cv_rng.uniform(0, 256), cv_rng.uniform(0, 256), cv_rng.uniform(0, 256)));
  return image;
}

}  // namespace deck_sim
