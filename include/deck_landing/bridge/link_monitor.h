// The bridge's two pieces of state that outlive a message: the watchdog (is the ground side's
// picture of the drone fresh enough to fly on?) and the video channel tracker (is the camera the
// mission asked for the one streaming, and must the driver's togglecam be called again?).
//
// Time is passed in: seconds on the caller's clock. ROS-free: std only.
#pragma once

#include <cstdint>
#include <string>

namespace deck_landing {
namespace bridge {

/// What the watchdog watches.
enum class LinkInput : std::uint8_t { kEstimate = 0, kDriver, kCommand, kCount };
const char* linkInputName(LinkInput input);

/// Expired when any input has not been fed for `timeout_s` (or never was): then the drone must
/// hover. An input fed with a time earlier than its last feed keeps the later one.
class Watchdog {
 public:
  explicit Watchdog(double timeout_s);
  void feed(LinkInput input, double time_s);
  bool expired(double now_s) const;
  /// The first input that is stale at `now_s` (kCount when none).
  LinkInput staleInput(double now_s) const;
  double timeoutS() const { return timeout_s_; }
  /// Whether `input` has ever been fed (a stale input that never came is a start, not a loss).
  bool seen(LinkInput input) const {
    return input != LinkInput::kCount && seen_[static_cast<int>(input)];
  }
  /// Forgets every feed (a clock that went backward: the times no longer compare).
  void reset();

 private:
  double timeout_s_;
  double last_s_[static_cast<int>(LinkInput::kCount)];
  bool seen_[static_cast<int>(LinkInput::kCount)];
};

/// The AR.Drone streams one camera at a time; togglecam flips it.
enum class VideoChannel : std::uint8_t { kFront = 0, kBottom = 1, kUnknown = 2 };
const char* videoChannelName(VideoChannel channel);

struct ChannelTrackerParams {
  /// After a toggle, the wanted camera's images must arrive within this, else it is retried [s].
  double toggle_timeout_s = 1.0;
  bool isValid(std::string* why = nullptr) const;
};

/// Follows which camera streams from the images that arrive, and decides when to toggle: when the
/// wanted camera is known, the streaming one is known and differs, and no toggle is pending (or
/// the pending one has had toggle_timeout_s without effect: lost, so retried). It never toggles
/// before the first image: togglecam flips, and a flip from an unknown state may go either way.
class ChannelTracker {
 public:
  explicit ChannelTracker(const ChannelTrackerParams& params);
  void want(VideoChannel channel);
  void onImage(VideoChannel channel, double time_s);
  /// True when a togglecam call should be made at `now_s`; the caller then makes it and calls
  /// toggled().
  bool shouldToggle(double now_s) const;
  void toggled(double now_s);
  /// The togglecam call made at toggled() has returned at `now_s`: the images of its effect can
  /// only come from now on, so toggle_timeout_s counts from here (a call slower than the timeout,
  /// to a busy driver or under a lockstep clock that runs on meanwhile, has not failed).
  void callReturned(double now_s);

  VideoChannel wanted() const { return wanted_; }
  VideoChannel streaming() const { return streaming_; }
  std::uint64_t toggles() const { return toggles_; }
  /// Toggles made because an earlier one had no effect in time.
  std::uint64_t retries() const { return retries_; }

 private:
  ChannelTrackerParams params_;
  VideoChannel wanted_ = VideoChannel::kUnknown;
  VideoChannel streaming_ = VideoChannel::kUnknown;
  bool pending_ = false;  ///< a toggle was made and has not shown in the images yet
  double pending_since_s_ = 0.0;
  VideoChannel streaming_at_toggle_ = VideoChannel::kUnknown;
  std::uint64_t toggles_ = 0, retries_ = 0;
};

}  // namespace bridge
}  // namespace deck_landing
