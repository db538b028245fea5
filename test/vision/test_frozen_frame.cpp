// FrozenFrameCheck: the previous frame's pixels under a new stamp are frozen; a new frame, or the
// same frame delivered twice under its own stamp, is not; one noisy pixel makes a new frame.
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "deck_landing/vision/frozen_frame.h"

using deck_landing::vision::FrozenFrameCheck;

namespace {

std::vector<std::uint8_t> noisyFrame(std::uint64_t seed, std::size_t size = 640 * 360 * 3) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint8_t> frame(size);
  for (auto& byte : frame)
    byte = static_cast<std::uint8_t>(rng() & 0xff);
  return frame;
}

}  // namespace

TEST(FrozenFrame, TheSamePixelsUnderANewStampAreFrozen) {
  FrozenFrameCheck check;
  const std::vector<std::uint8_t> a = noisyFrame(1), b = noisyFrame(2);
  EXPECT_FALSE(check.frozen(a.data(), a.size(), 360, 640, 0.05));
  EXPECT_FALSE(check.frozen(a.data(), a.size(), 360, 640, 0.05));  // delivered twice
  EXPECT_TRUE(check.frozen(a.data(), a.size(), 360, 640, 0.10));   // stuck
  EXPECT_TRUE(check.frozen(a.data(), a.size(), 360, 640, 0.15));
  EXPECT_FALSE(check.frozen(b.data(), b.size(), 360, 640, 0.20));  // live again
  EXPECT_FALSE(check.frozen(a.data(), a.size(), 360, 640, 0.25));
}

TEST(FrozenFrame, SensorNoiseOnTheSampledBytesMakesANewFrame) {
  FrozenFrameCheck check;
  std::vector<std::uint8_t> frame = noisyFrame(3);
  EXPECT_FALSE(check.frozen(frame.data(), frame.size(), 360, 640, 1.0));
  // Noise of one grey level on every pixel, as a real sensor's.
  std::mt19937_64 rng(4);
  for (auto& byte : frame)
    byte = static_cast<std::uint8_t>(byte + (rng() % 3) - 1);
  EXPECT_FALSE(check.frozen(frame.data(), frame.size(), 360, 640, 1.05));
}

TEST(FrozenFrame, AnotherSizeIsAnotherFrame) {
  FrozenFrameCheck check;
  const std::vector<std::uint8_t> zeros(640 * 480 * 3, 0);
  EXPECT_FALSE(check.frozen(zeros.data(), zeros.size(), 480, 640, 1.0));
  EXPECT_FALSE(check.frozen(zeros.data(), 320 * 240 * 3, 240, 320, 1.1));
  EXPECT_FALSE(check.frozen(nullptr, 0, 0, 0, 1.2));  // empty: no crash
}
