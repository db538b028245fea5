#include "deck_sim/lockstep.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace deck_sim {

LockstepHandshake::LockstepHandshake(double timeout_s) : timeout_s_(timeout_s) {
  if (!std::isfinite(timeout_s) || !(timeout_s > 0.0))
    throw std::invalid_argument("lockstep: the timeout must be finite and positive");
}

void LockstepHandshake::openTick(double tick_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  last_tick_s_ = tick_s;
  answered_ = false;
}

bool LockstepHandshake::answer(double stamp_s) {
  bool answers = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // A command (valid or not) stamped at or after the last tick answers it.
    answers = stamp_s == 0.0 || stamp_s >= last_tick_s_ - 1e-9;
    if (answers)
      answered_ = true;
  }
  answered_cv_.notify_all();
  return answers;
}

LockstepHandshake::Wait LockstepHandshake::awaitAnswer(bool commanded) {
  std::unique_lock<std::mutex> lock(mutex_);
  // A controller that has just connected never saw the last tick: do not wait for it.
  const bool just_connected = commanded && !was_commanded_;
  was_commanded_ = commanded;
  if (answered_ || !commanded || just_connected)
    return Wait::kNotNeeded;
  const bool woken = answered_cv_.wait_for(lock, std::chrono::duration<double>(timeout_s_),
                                           [this] { return answered_ || stopped_; });
  if (!woken) {
    answered_ = true;  // give this tick up and step on to the next one
    ++timeouts_;
    return Wait::kTimedOut;
  }
  return answered_ ? Wait::kAnswered : Wait::kStopped;
}

void LockstepHandshake::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
  }
  answered_cv_.notify_all();
}

double LockstepHandshake::lastTickS() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_tick_s_;
}

std::uint64_t LockstepHandshake::timeouts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return timeouts_;
}

}  // namespace deck_sim
