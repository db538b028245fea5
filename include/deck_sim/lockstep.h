// The lockstep handshake between the simulator and the controller that answers its sensor ticks,
// without ROS: the simulator opens a tick when it publishes a camera frame (stamped at its capture
// time), a command stamped at or after that time (or unstamped) answers it, and before stepping on
// the simulator waits for the answer, at most a timeout of wall time. It does not wait when nobody
// commands the drone, nor for the first tick after a controller connects (that controller never
// saw the tick).
//
// Thread-safe: openTick() and awaitAnswer() from the simulation thread, answer() and stop() from
// any other. Times are the published stamps [s]; the timeout is wall time [s].
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace deck_sim {

class LockstepHandshake {
 public:
  /// What awaitAnswer() did.
  enum class Wait {
    kNotNeeded,  ///< the tick was answered, nobody commands, or the controller just connected
    kAnswered,   ///< waited, and an answer came
    kTimedOut,   ///< waited the whole timeout: the tick is given up (counted in timeouts())
    kStopped,    ///< stop() was called
  };

  /// Throws std::invalid_argument unless `timeout_s` is finite and positive.
  explicit LockstepHandshake(double timeout_s);

  /// A camera frame stamped `tick_s` was published: it waits for its answer from now on.
  void openTick(double tick_s);
  /// A command stamped `stamp_s` arrived (0: unstamped, which answers any tick). True when it
  /// answers the open tick: stamped at or after it (1 ns of rounding allowed).
  bool answer(double stamp_s);
  /// Waits for the answer to the open tick; `commanded` says whether a controller publishes
  /// commands now (the first call that sees one after none does not wait).
  Wait awaitAnswer(bool commanded);
  /// Wakes a waiting awaitAnswer() for good: the simulator shuts down.
  void stop();

  /// The stamp of the last tick opened [s]; -1 before the first.
  double lastTickS() const;
  std::uint64_t timeouts() const;
  double timeoutS() const { return timeout_s_; }

 private:
  const double timeout_s_;
  mutable std::mutex mutex_;
  std::condition_variable answered_cv_;
  double last_tick_s_ = -1.0;
  bool answered_ = true;        // nothing to answer before the first tick
  bool was_commanded_ = false;  // a controller published commands at the last wait
  bool stopped_ = false;
  std::uint64_t timeouts_ = 0;
};

}  // namespace deck_sim
