#include "deck_sim/render_queue.h"

#include <stdexcept>
#include <utility>

namespace deck_sim {

RenderQueue::RenderQueue(int capacity) {
  if (capacity <= 0)
    throw std::invalid_argument("RenderQueue: capacity must be positive");
  ring_.resize(static_cast<size_t>(capacity));
  thread_ = std::thread(&RenderQueue::run, this);
}

RenderQueue::~RenderQueue() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  queued_cv_.notify_all();
  thread_.join();
}

std::uint64_t RenderQueue::submit(RenderJob&& job) {
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [this] { return submitted_ - completed_ < ring_.size(); });
  const std::uint64_t ticket = ++submitted_;
  ring_[(ticket - 1) % ring_.size()] = std::move(job);
  lock.unlock();
  queued_cv_.notify_one();
  return ticket;
}

void RenderQueue::wait(std::uint64_t ticket) {
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [&] { return completed_ >= ticket; });
  if (error_)
    std::rethrow_exception(error_);
}

void RenderQueue::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    queued_cv_.wait(lock, [this] { return stop_ || completed_ < submitted_; });
    if (completed_ == submitted_)
      return;  // stopped, and nothing left to render
    RenderJob& job = ring_[completed_ % ring_.size()];
    lock.unlock();
    // The slot is not reused before completed_ moves past it: submit() waits for room.
    try {
      job.renderer->render(job.view, job.deck_pose, *job.distractors, *job.effects, &job.rng,
                           &job.target, job.pad_visible);
    } catch (...) {
      std::lock_guard<std::mutex> error_lock(mutex_);
      if (!error_)
        error_ = std::current_exception();
    }
    job.target = cv::Mat();  // the frame keeps the pixels; the ring keeps no reference
    lock.lock();
    ++completed_;
    done_cv_.notify_all();
  }
}

}  // namespace deck_sim
