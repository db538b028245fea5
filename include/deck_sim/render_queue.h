// Camera frames rendered on a thread of their own, in the order they were captured.
//
// A frame that comes out of the simulator after a latency (Scenario::faults.latency_s) is needed
// only when it is released, one or more control periods after its capture. Its picture depends on
// nothing but the poses at the capture (and its own seeded generator), so it can be drawn while
// the rest of the loop goes on: in a lockstep run, while the detectors work on the frame released
// before it. The pixels are the same as a render on the caller's thread, bit for bit.
//
// One thread, jobs run first in, first out: a renderer's scratch buffers are used by one job at a
// time. A fixed ring of jobs: no allocation per frame.
//
// ROS-free: std and OpenCV only.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "deck_sim/renderer.h"

namespace deck_sim {

/// Everything a CameraRenderer::render call needs, by value but for the renderer, the distractors
/// and the effects, which outlive the queue (they belong to the simulation and its scenario).
struct RenderJob {
  CameraRenderer* renderer = nullptr;
  CameraView view;
  Eigen::Isometry3d deck_pose = Eigen::Isometry3d::Identity();
  const std::vector<RedLight>* distractors = nullptr;
  const ImageEffects* effects = nullptr;
  std::mt19937_64 rng;
  cv::Mat target;  ///< shares its pixels with the frame that waits for them
  bool pad_visible = true;
};

class RenderQueue {
 public:
  /// At most `capacity` (> 0) jobs queued or running; submit() waits for room beyond that.
  explicit RenderQueue(int capacity);
  /// Runs what is queued, then stops the thread.
  ~RenderQueue();
  RenderQueue(const RenderQueue&) = delete;
  RenderQueue& operator=(const RenderQueue&) = delete;

  /// Queues `job` (moved from) and returns its ticket, 1 for the first job and counting up.
  std::uint64_t submit(RenderJob&& job);
  /// Blocks until the job of `ticket` has been rendered; rethrows what its render threw.
  void wait(std::uint64_t ticket);

 private:
  void run();

  std::vector<RenderJob> ring_;
  std::mutex mutex_;
  std::condition_variable queued_cv_, done_cv_;
  std::uint64_t submitted_ = 0;  ///< tickets handed out
  std::uint64_t completed_ = 0;  ///< jobs rendered (tickets 1..completed_)
  std::exception_ptr error_;     ///< the first render that threw
  bool stop_ = false;
  std::thread thread_;  // last: started once the rest is ready
};

}  // namespace deck_sim
