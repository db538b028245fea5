// The bridge's watchdog and video channel tracker.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "deck_landing/bridge/link_monitor.h"

namespace db = deck_landing::bridge;

namespace {
void feedAll(db::Watchdog* w, double t) {
  w->feed(db::LinkInput::kEstimate, t);
  w->feed(db::LinkInput::kDriver, t);
  w->feed(db::LinkInput::kCommand, t);
}
}  // namespace

TEST(Watchdog, ExpiredUntilEveryInputHasBeenFed) {
  db::Watchdog w(0.5);
  EXPECT_TRUE(w.expired(0.0));
  w.feed(db::LinkInput::kEstimate, 1.0);
  w.feed(db::LinkInput::kCommand, 1.0);
  EXPECT_EQ(w.staleInput(1.0), db::LinkInput::kDriver);
  w.feed(db::LinkInput::kDriver, 1.0);
  EXPECT_FALSE(w.expired(1.0));
}

TEST(Watchdog, AnyInputOlderThanTheTimeoutExpiresIt) {
  db::Watchdog w(0.5);
  feedAll(&w, 10.0);
  EXPECT_FALSE(w.expired(10.5));
  w.feed(db::LinkInput::kEstimate, 10.4);
  w.feed(db::LinkInput::kCommand, 10.4);
  EXPECT_EQ(w.staleInput(10.6), db::LinkInput::kDriver);  // the navdata stopped at 10.0
  EXPECT_TRUE(w.expired(std::numeric_limits<double>::quiet_NaN()));
}

TEST(Watchdog, AnOlderFeedDoesNotRewindAndResetForgets) {
  db::Watchdog w(0.5);
  feedAll(&w, 10.0);
  w.feed(db::LinkInput::kDriver, 3.0);
  EXPECT_FALSE(w.expired(10.2));
  w.reset();
  EXPECT_TRUE(w.expired(10.2));
  EXPECT_THROW(db::Watchdog(0.0), std::invalid_argument);
  EXPECT_THROW(db::Watchdog(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(ChannelTracker, NeverTogglesBeforeTheFirstImageOrWhenTheWantedCameraStreams) {
  db::ChannelTracker t({1.0});
  t.want(db::VideoChannel::kBottom);
  EXPECT_FALSE(t.shouldToggle(0.0)) << "which camera streams is not known yet";
  t.onImage(db::VideoChannel::kBottom, 0.1);
  EXPECT_FALSE(t.shouldToggle(0.1));
  EXPECT_EQ(t.toggles(), 0u);
}

TEST(ChannelTracker, TogglesOnceAndWaitsForTheOtherCamerasImages) {
  db::ChannelTracker t({1.0});
  t.onImage(db::VideoChannel::kFront, 0.0);
  t.want(db::VideoChannel::kBottom);
  ASSERT_TRUE(t.shouldToggle(0.0));
  t.toggled(0.0);
  // The front camera's frames in flight still arrive: no second toggle within the timeout.
  t.onImage(db::VideoChannel::kFront, 0.3);
  EXPECT_FALSE(t.shouldToggle(0.5));
  t.onImage(db::VideoChannel::kBottom, 0.6);
  EXPECT_FALSE(t.shouldToggle(2.0));
  EXPECT_EQ(t.streaming(), db::VideoChannel::kBottom);
  EXPECT_EQ(t.toggles(), 1u);
  EXPECT_EQ(t.retries(), 0u);
}

TEST(ChannelTracker, ALostToggleIsRetriedAfterTheTimeout) {
  db::ChannelTracker t({1.0});
  t.onImage(db::VideoChannel::kFront, 0.0);
  t.want(db::VideoChannel::kBottom);
  t.toggled(0.0);
  t.onImage(db::VideoChannel::kFront, 0.9);
  EXPECT_FALSE(t.shouldToggle(0.99));
  t.onImage(db::VideoChannel::kFront, 1.0);
  ASSERT_TRUE(t.shouldToggle(1.0));
  t.toggled(1.0);
  EXPECT_EQ(t.retries(), 1u);
  t.onImage(db::VideoChannel::kBottom, 1.2);
  EXPECT_FALSE(t.shouldToggle(5.0));
  // Back to the front camera later: a new toggle, not a retry.
  t.want(db::VideoChannel::kFront);
  ASSERT_TRUE(t.shouldToggle(5.0));
  t.toggled(5.0);
  EXPECT_EQ(t.toggles(), 3u);
  EXPECT_EQ(t.retries(), 1u);
  EXPECT_THROW(db::ChannelTracker({0.0}), std::invalid_argument);
}

// A call that takes longer than the timeout to return (a busy driver; a lockstep clock running on
// meanwhile) has not failed: the timeout counts from its return, so the camera is not toggled a
// second time, back to where it was, before the new camera's first image could arrive.
TEST(ChannelTracker, ASlowCallIsNotRetriedBeforeItsImagesCouldCome) {
  db::ChannelTracker t({1.0});
  t.onImage(db::VideoChannel::kFront, 0.0);
  t.want(db::VideoChannel::kBottom);
  ASSERT_TRUE(t.shouldToggle(0.0));
  t.toggled(0.0);
  t.callReturned(1.35);
  EXPECT_FALSE(t.shouldToggle(1.4));
  EXPECT_FALSE(t.shouldToggle(2.3));
  t.onImage(db::VideoChannel::kBottom, 1.5);
  EXPECT_FALSE(t.shouldToggle(3.0));
  EXPECT_EQ(t.toggles(), 1u);
  EXPECT_EQ(t.retries(), 0u);
  // Lost after all: retried once the timeout has passed since the return.
  db::ChannelTracker lost({1.0});
  lost.onImage(db::VideoChannel::kFront, 0.0);
  lost.want(db::VideoChannel::kBottom);
  lost.toggled(0.0);
  lost.callReturned(1.35);
  EXPECT_TRUE(lost.shouldToggle(2.35));
  // A return reported before the call's own stamp never moves the timeout back.
  lost.toggled(2.35);
  lost.callReturned(2.0);
  EXPECT_FALSE(lost.shouldToggle(3.3));
  EXPECT_TRUE(lost.shouldToggle(3.35));
}
