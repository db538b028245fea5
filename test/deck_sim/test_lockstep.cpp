// The lockstep handshake without ROS: which commands answer a tick, when the simulator waits and
// when not, a timeout given up and counted, and a waiter woken by an answer or by stop().
#include <cmath>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "deck_sim/lockstep.h"

using deck_sim::LockstepHandshake;
using Wait = LockstepHandshake::Wait;

namespace {
// Long enough that only an answer or stop() can end a wait in these tests [s].
constexpr double kNeverS = 600.0;

// The controller connected (its first wait passed, nothing open yet), then a tick at `tick_s`.
void connectAndOpen(LockstepHandshake* h, double tick_s) {
  EXPECT_EQ(h->awaitAnswer(true), Wait::kNotNeeded);
  h->openTick(tick_s);
}
}  // namespace

TEST(LockstepHandshake, RejectsATimeoutThatIsNotPositive) {
  EXPECT_THROW(LockstepHandshake{0.0}, std::invalid_argument);
  EXPECT_THROW(LockstepHandshake{-1.0}, std::invalid_argument);
  EXPECT_THROW(LockstepHandshake{NAN}, std::invalid_argument);
  EXPECT_THROW(LockstepHandshake{INFINITY}, std::invalid_argument);
  EXPECT_DOUBLE_EQ(LockstepHandshake(0.5).timeoutS(), 0.5);
}

TEST(LockstepHandshake, DoesNotWaitBeforeTheFirstTick) {
  LockstepHandshake h(kNeverS);
  EXPECT_DOUBLE_EQ(h.lastTickS(), -1.0);
  EXPECT_EQ(h.awaitAnswer(true), Wait::kNotNeeded);
  EXPECT_EQ(h.awaitAnswer(true), Wait::kNotNeeded);
}

TEST(LockstepHandshake, DoesNotWaitWhenNobodyCommands) {
  LockstepHandshake h(kNeverS);
  h.openTick(1.0);
  EXPECT_EQ(h.awaitAnswer(false), Wait::kNotNeeded);
  EXPECT_EQ(h.timeouts(), 0u);
}

TEST(LockstepHandshake, DoesNotWaitForAControllerThatJustConnected) {
  LockstepHandshake h(kNeverS);
  h.openTick(1.0);
  EXPECT_EQ(h.awaitAnswer(true), Wait::kNotNeeded);  // it never saw the tick at 1 s
  // Gone and back: again not waited for at its first tick.
  h.openTick(1.05);
  EXPECT_EQ(h.awaitAnswer(false), Wait::kNotNeeded);
  EXPECT_EQ(h.awaitAnswer(true), Wait::kNotNeeded);
  EXPECT_EQ(h.timeouts(), 0u);
}

TEST(LockstepHandshake, ACommandAtOrAfterTheTickAnswersIt) {
  LockstepHandshake h(kNeverS);
  connectAndOpen(&h, 2.0);
  EXPECT_DOUBLE_EQ(h.lastTickS(), 2.0);
  EXPECT_FALSE(h.answer(1.95));                      // stamped for the tick before
  EXPECT_TRUE(h.answer(2.0 - 1e-10));                // the stamp's rounding
  EXPECT_EQ(h.awaitAnswer(true), Wait::kNotNeeded);  // answered before the wait
  h.openTick(2.05);
  EXPECT_TRUE(h.answer(2.3));  // a later stamp answers too
  EXPECT_EQ(h.awaitAnswer(true), Wait::kNotNeeded);
}

TEST(LockstepHandshake, AnUnstampedCommandAnswersAnyTick) {
  LockstepHandshake h(kNeverS);
  connectAndOpen(&h, 5.0);
  EXPECT_TRUE(h.answer(0.0));
  EXPECT_EQ(h.awaitAnswer(true), Wait::kNotNeeded);
}

TEST(LockstepHandshake, AStaleCommandLeavesTheTickOpenUntilTheTimeout) {
  LockstepHandshake h(0.01);
  connectAndOpen(&h, 3.0);
  EXPECT_FALSE(h.answer(2.5));
  EXPECT_EQ(h.awaitAnswer(true), Wait::kTimedOut);
  EXPECT_EQ(h.timeouts(), 1u);
  // Given up: the next wait steps on at once, until the next tick.
  EXPECT_EQ(h.awaitAnswer(true), Wait::kNotNeeded);
  h.openTick(3.05);
  EXPECT_EQ(h.awaitAnswer(true), Wait::kTimedOut);
  EXPECT_EQ(h.timeouts(), 2u);
}

TEST(LockstepHandshake, AnAnswerFromAnotherThreadEndsTheWait) {
  LockstepHandshake h(kNeverS);
  connectAndOpen(&h, 1.0);
  std::thread controller([&h] { h.answer(1.0); });
  // Waited and answered, or answered before the wait began: never the timeout.
  const Wait result = h.awaitAnswer(true);
  controller.join();
  EXPECT_TRUE(result == Wait::kAnswered || result == Wait::kNotNeeded);
  EXPECT_EQ(h.timeouts(), 0u);
}

TEST(LockstepHandshake, StopEndsTheWaitForGood) {
  LockstepHandshake h(kNeverS);
  connectAndOpen(&h, 1.0);
  std::thread shutdown([&h] { h.stop(); });
  EXPECT_EQ(h.awaitAnswer(true), Wait::kStopped);
  shutdown.join();
  h.openTick(1.05);
  EXPECT_EQ(h.awaitAnswer(true), Wait::kStopped);
  EXPECT_EQ(h.timeouts(), 0u);
}
