#include "deck_landing/bridge/link_monitor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace bridge {

const char* linkInputName(LinkInput input) {
  switch (input) {
    case LinkInput::kEstimate:
      return "state estimate";
    case LinkInput::kDriver:
      return "driver navdata";
    case LinkInput::kCommand:
      return "mission command";
    case LinkInput::kCount:
      break;
  }
  return "none";
}

Watchdog::Watchdog(double timeout_s) : timeout_s_(timeout_s) {
  if (!(timeout_s > 0.0) || !std::isfinite(timeout_s))
    throw std::invalid_argument("watchdog timeout must be finite and positive [s]");
  reset();
}

void Watchdog::reset() {
  std::fill(std::begin(last_s_), std::end(last_s_), 0.0);
  std::fill(std::begin(seen_), std::end(seen_), false);
}

void Watchdog::feed(LinkInput input, double time_s) {
  if (input == LinkInput::kCount || !std::isfinite(time_s))
    return;
  const int i = static_cast<int>(input);
  last_s_[i] = seen_[i] ? std::max(last_s_[i], time_s) : time_s;
  seen_[i] = true;
}

LinkInput Watchdog::staleInput(double now_s) const {
  for (int i = 0; i < static_cast<int>(LinkInput::kCount); ++i) {
    // Not "now - last > timeout": that is false for a NaN now, which must count as stale.
    if (!seen_[i] || !(now_s - last_s_[i] <= timeout_s_))
      return static_cast<LinkInput>(i);
  }
  return LinkInput::kCount;
}

bool Watchdog::expired(double now_s) const {
  return staleInput(now_s) != LinkInput::kCount;
}

const char* videoChannelName(VideoChannel channel) {
  switch (channel) {
    case VideoChannel::kFront:
      return "front";
    case VideoChannel::kBottom:
      return "bottom";
    case VideoChannel::kUnknown:
      break;
  }
  return "unknown";
}

bool ChannelTrackerParams::isValid(std::string* why) const {
  if (!params::positiveFinite(toggle_timeout_s))
    return params::fail(why, "toggle_timeout_s must be finite and positive [s]");
  return true;
}

ChannelTracker::ChannelTracker(const ChannelTrackerParams& params) : params_(params) {
  std::string why;
  if (!params.isValid(&why))
    throw std::invalid_argument(why);
}

void ChannelTracker::want(VideoChannel channel) {
  wanted_ = channel;
}

void ChannelTracker::onImage(VideoChannel channel, double /*time_s*/) {
  if (channel == VideoChannel::kUnknown)
    return;
  // An image of the other camera than the one that streamed at the toggle: it took effect.
  if (pending_ && channel != streaming_at_toggle_)
    pending_ = false;
  streaming_ = channel;
}

bool ChannelTracker::shouldToggle(double now_s) const {
  if (wanted_ == VideoChannel::kUnknown || streaming_ == VideoChannel::kUnknown ||
      streaming_ == wanted_)
    return false;
  return !pending_ || !(now_s - pending_since_s_ < params_.toggle_timeout_s);
}

void ChannelTracker::toggled(double now_s) {
  if (pending_)
    ++retries_;
  ++toggles_;
  pending_ = true;
  pending_since_s_ = now_s;
  streaming_at_toggle_ = streaming_;
}

void ChannelTracker::callReturned(double now_s) {
  if (pending_)
    pending_since_s_ = std::max(pending_since_s_, now_s);
}

}  // namespace bridge
}  // namespace deck_landing
