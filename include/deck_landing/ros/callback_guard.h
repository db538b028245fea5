// Contains an exception thrown in a ROS callback. Uncaught, it unwinds through roscpp's spinner
// and ends the process: in a nodelet manager, every nodelet in it. A guarded callback instead
// counts the exception, reports it (throttled) and returns; the node goes on with its next message.
#pragma once

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <string>
#include <utility>

#include <ros/console.h>
#include <ros/node_handle.h>
#include <boost/shared_ptr.hpp>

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

/// Subscribes `owner->*handler` run inside `guard`; `on_exception` (may be empty) is called after
/// each exception it contained, e.g. to publish the count.
template <typename Message, typename Owner>
ros::Subscriber subscribeGuarded(ros::NodeHandle& nh, CallbackGuard& guard,
                                 const std::string& topic, std::uint32_t queue_size,
                                 void (Owner::*handler)(const boost::shared_ptr<const Message>&),
                                 Owner* owner,
                                 const ros::TransportHints& hints = ros::TransportHints(),
                                 std::function<void()> on_exception = {}) {
  const std::function<void(const boost::shared_ptr<const Message>&)> callback =
      [&guard, topic, handler, owner, on_exception](const boost::shared_ptr<const Message>& msg) {
        if (!guard.run(topic.c_str(), [&] { (owner->*handler)(msg); }) && on_exception)
          on_exception();
      };
  return nh.subscribe<Message>(topic, queue_size, callback, ros::VoidConstPtr(), hints);
}

}  // namespace deck_landing
