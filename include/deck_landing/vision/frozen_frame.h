// A frozen camera: a driver that goes on sending its last frame with new stamps (the fault
// matrix's "stuck" camera, docs/hostile_input.md). A real sensor's noise changes every pixel from
// frame to frame, so a frame whose pixels equal the previous frame's under another stamp shows
// nothing new; a detection in it would report the deck where it was, not where it is.
//
// The pixels are compared through a fingerprint of kSamples bytes spread evenly over the data
// (plus the frame's size): microseconds per frame, and a noisy frame differs in nearly every
// sampled byte. The same frame again under the same stamp is a duplicate delivery, not a frozen
// camera.
//
// ROS-free: std only.
#pragma once

#include <cstddef>
#include <cstdint>

namespace deck_landing {
namespace vision {

class FrozenFrameCheck {
 public:
  static constexpr std::size_t kSamples = 4096;

  /// True when the frame (`size` bytes at `data`, `rows` x `cols`, stamped `stamp_s`) has the
  /// previous frame's pixels under another stamp. Every frame becomes the previous one.
  bool frozen(const std::uint8_t* data, std::size_t size, int rows, int cols, double stamp_s) {
    const std::uint64_t print = fingerprint(data, size, rows, cols);
    const bool same_pixels = have_previous_ && print == previous_print_;
    const bool new_stamp = stamp_s != previous_stamp_s_;
    have_previous_ = true;
    previous_print_ = print;
    previous_stamp_s_ = stamp_s;
    return same_pixels && new_stamp;
  }

  /// FNV-1a over the size and kSamples evenly spaced bytes.
  static std::uint64_t fingerprint(const std::uint8_t* data, std::size_t size, int rows, int cols) {
    std::uint64_t hash = 14695981039346656037ULL;
    auto mix = [&hash](std::uint64_t byte) {
      hash ^= byte;
      hash *= 1099511628211ULL;
    };
    mix(static_cast<std::uint64_t>(rows));
    mix(static_cast<std::uint64_t>(cols));
    mix(size);
    if (size == 0 || data == nullptr)
      return hash;
    const std::size_t stride = size > kSamples ? size / kSamples : 1;
    for (std::size_t i = 0; i < size; i += stride)
      mix(data[i]);
    return hash;
  }

 private:
  bool have_previous_ = false;
  std::uint64_t previous_print_ = 0;
  double previous_stamp_s_ = 0.0;
};

}  // namespace vision
}  // namespace deck_landing
