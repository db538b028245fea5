// Contains an exception thrown in a ROS callback. Uncaught, it unwinds through roscpp's spinner
// and ends the process: in a nodelet manager, every nodelet in it. A guarded callback instead
// counts the exception, reports it (throttled) and returns; the node goes on with its next message.
#pragma once

#include <atomic>
#include <cstdint>
#include <exception>
#include <string>
#include <utility>

#include <ros/console.h>

namespace deck_landing {

class CallbackGuard {
 public:
  /// `node` names the reporter in the log, e.g. "estimator".
  explicit CallbackGuard(std::string node) : node_(std::move(node)) {}

  /// Runs `callback()`; an exception from it is counted and logged (at most once per 5 s) with
  /// `where` (the callback's name), never passed on. True when it returned normally.
  template <typename Callback>
  bool run(const char* where, Callback&& callback) noexcept {
    try {
      callback();
      return true;
    } catch (const std::exception& error) {
      report(where, error.what());
    } catch (...) {
      report(where, "an exception of unknown type");
    }
    return false;
  }

  /// Exceptions contained so far.
  std::uint64_t count() const { return count_.load(); }

 private:
  void report(const char* where, const char* what) noexcept {
    const std::uint64_t n = ++count_;
    try {
      ROS_ERROR_THROTTLE(5.0, "%s: %s threw and was contained (%lu so far): %s", node_.c_str(),
                         where, static_cast<unsigned long>(n), what);
    } catch (...) {
      // Logging itself failed (out of memory): the count still holds.
    }
  }

  std::string node_;
  std::atomic<std::uint64_t> count_{0};
};

}  // namespace deck_landing
