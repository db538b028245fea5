// The mission state machine, driven by scripted inputs at 20 Hz: every transition of the nominal
// mission, each failure path (LEDs lost, H lost -> go-around, go-around limit with both safe
// ends, stale estimate, takeoff and search timeouts), the requests and the parameters.
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "deck_landing/mission/state_machine.h"

namespace dm = deck_landing::mission;
using dm::Phase;

namespace {

constexpr double kDt = 0.05;

// A scripted world: what the estimator and the detectors report, stamped with the current time
// while they are live.
class Script {
 public:
  explicit Script(const dm::MissionParams& params = dm::MissionParams()) : machine(params) {}

  dm::MissionStateMachine machine;
  double t = 100.0;
  bool estimate_live = true;
  double estimate_lead_s = 0.0;  ///< the estimate stamped this far ahead of the time [s]
  double h_lead_s = 0.0;         ///< the H detection stamped this far ahead [s]
  double altitude_m = 0.0;
  bool altitude_valid = true;  ///< false: the sonar has no reading (the estimate says so)
  bool approach_valid = false;
  bool position_valid = false;
  bool approach_stage = false;                               ///< the estimate's stage is the LEDs'
  double approach_distance_m = 0.0;                          ///< l [m]
  double approach_heading_rad = 0.0;                         ///< psi [rad]
  double relative_north_mps = 0.0, relative_east_mps = 0.0;  ///< (vx_l, vy_l) [m/s]
  double yaw_rad = 0.0;                                      ///< the estimated heading [rad]
  bool flow_live = false;  ///< the firmware's flow velocity arrives, stamped now
  double flow_forward_mps = 0.0, flow_right_mps = 0.0;
  double offset_m = 0.0;
  bool leds_visible = false;
  bool h_visible = false;
  bool approach_finished = false;  ///< the approach controller reports l < 0 when it flies
  bool land_requested = false;     ///< the landing controller asks for land when it flies
  dm::MissionOutput last;
  int takeoffs_sent = 0;
  int lands_sent = 0;

  dm::MissionOutput step() {
    t += kDt;
    if (estimate_live) {
      input_.estimate.stamp_s = t + estimate_lead_s;
      input_.estimate.altitude_valid = altitude_valid;
      input_.estimate.altitude_m = altitude_m;
      input_.estimate.approach_valid = approach_valid;
      input_.estimate.position_valid = position_valid;
      input_.estimate.horizontal_offset_m = offset_m;
      input_.estimate.attitude_valid = true;
      input_.estimate.yaw_rad = yaw_rad;
      input_.estimate.approach_stage = approach_stage;
      input_.estimate.approach_distance_m = approach_distance_m;
      input_.estimate.approach_heading_rad = approach_heading_rad;
      input_.estimate.relative_velocity_north_mps = relative_north_mps;
      input_.estimate.relative_velocity_east_mps = relative_east_mps;
    }
    input_.time_s = t;
    if (flow_live)
      input_.flow = {t, flow_forward_mps, flow_right_mps};
    input_.leds = {t, leds_visible};  // the detectors publish every frame, found or not
    input_.h = {t + h_lead_s, h_visible};
    last = machine.step(input_);
    // As MissionRos does: the controller that flew the step reports, and that acts at once.
    const bool finished = (last.source == dm::CommandSource::kApproach && approach_finished) ||
                          (last.source == dm::CommandSource::kLanding && land_requested);
    if (finished && machine.controllerFinished(last.source, input_)) {
      last.phase = machine.phase();
      last.reason = machine.reason();
      last.camera = machine.camera();
      last.changed = true;
    }
    takeoffs_sent += last.send_takeoff;
    lands_sent += last.send_land;
    return last;
  }

  /// Steps until `done` or `timeout_s` of script time; true when done.
  bool runUntil(const std::function<bool()>& done, double timeout_s) {
    const double end = t + timeout_s;
    while (t < end) {
      step();
      if (done())
        return true;
    }
    return false;
  }
  bool runUntilPhase(Phase phase, double timeout_s) {
    return runUntil([&] { return last.phase == phase; }, timeout_s);
  }
  /// Steps for `duration_s`, checking `check` at each step.
  void runFor(
      double duration_s, const std::function<void()>& check = [] {}) {
    const double end = t + duration_s - 1e-9;
    while (t < end) {
      step();
      check();
    }
  }

  void toSearch() {
    ASSERT_TRUE(machine.requestStart(t));
    step();
    altitude_m = 0.6;
    ASSERT_TRUE(runUntilPhase(Phase::kClimb, 1.0));
    altitude_m = 2.0;
    ASSERT_TRUE(runUntilPhase(Phase::kSearch, 1.0));
  }
  void toApproach() {
    toSearch();
    leds_visible = approach_valid = true;
    ASSERT_TRUE(runUntilPhase(Phase::kApproach, 1.0));
  }
  void toHover() {
    toApproach();
    altitude_m = 1.0;
    approach_finished = true;
    ASSERT_TRUE(runUntilPhase(Phase::kHover, 1.0));
    approach_finished = false;
    approach_valid = false;
    leds_visible = false;
    h_visible = position_valid = true;
    offset_m = 0.05;
  }
  void toLand() {
    toHover();
    ASSERT_TRUE(runUntilPhase(Phase::kLand, 3.0));
  }

 private:
  dm::MissionInput input_;
};

dm::MissionParams params() {
  return dm::MissionParams();
}

}  // namespace

TEST(MissionStateMachine, StartsIdleAndOnlyStartsFromIdle) {
  Script s;
  EXPECT_EQ(s.step().phase, Phase::kIdle);
  EXPECT_EQ(s.last.source, dm::CommandSource::kMission);
  EXPECT_FALSE(s.last.send_takeoff);
  std::string why;
  EXPECT_FALSE(s.machine.requestAbort(s.t, &why));
  EXPECT_NE(why.find("idle"), std::string::npos) << why;
  EXPECT_TRUE(s.machine.requestStart(s.t));
  EXPECT_EQ(s.step().phase, Phase::kTakeoff);
  EXPECT_TRUE(s.last.changed);
  EXPECT_EQ(s.last.reason, "start_requested");
  EXPECT_FALSE(s.machine.requestStart(s.t, &why));
  EXPECT_NE(why.find("takeoff"), std::string::npos) << why;
  EXPECT_FALSE(s.step().changed);
}

TEST(MissionStateMachine, TakeoffRepeatsTheCallThenClimbsToTheSearchAltitude) {
  Script s;
  ASSERT_TRUE(s.machine.requestStart(s.t));
  s.runFor(2.5);  // on the ground: takeoff at 0, 1 and 2 s
  EXPECT_EQ(s.last.phase, Phase::kTakeoff);
  EXPECT_EQ(s.takeoffs_sent, 3);
  s.altitude_m = 0.5;
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kClimb);
  EXPECT_EQ(s.last.reason, "airborne");
  s.altitude_m = 1.0;
  s.step();
  EXPECT_GT(s.last.command.vertical_speed_mps, 0.0);  // climbing toward 2 m
  EXPECT_DOUBLE_EQ(s.last.altitude_target_m, 2.0);
  EXPECT_EQ(s.last.command.pitch_rad, 0.0);
  s.altitude_m = 1.85;
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kClimb);
  s.altitude_m = 1.95;
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kSearch);
  EXPECT_EQ(s.last.reason, "search_altitude_reached");
  EXPECT_EQ(s.takeoffs_sent, 3);
}

TEST(MissionStateMachine, TheMissionsOwnCommandsHoldTheDroneStillOnTheFlowVelocity) {
  dm::MissionParams with_hold;
  with_hold.velocity_hold.kp_rad_per_mps = 0.1;
  with_hold.velocity_hold.ki_rad_per_m = 0.15;
  Script s(with_hold);
  s.toSearch();
  EXPECT_EQ(s.last.command.pitch_rad, 0.0);  // no flow velocity: level, as the paper's
  // Drifting right (east, facing north) at 0.25 m/s: the search leans left against it while it
  // turns.
  s.flow_live = true;
  s.flow_right_mps = 0.25;
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kSearch);
  EXPECT_NE(s.last.command.yaw_rate_radps, 0.0);
  EXPECT_LT(s.last.command.roll_rad, -0.02);
  EXPECT_NEAR(s.last.command.pitch_rad, 0.0, 1e-9);
  const double first_roll = s.last.command.roll_rad;
  s.runFor(1.0);
  EXPECT_LT(s.last.command.roll_rad, first_roll);  // the drift adds up: the integral leans more
  // Stopped: what the integral learnt holds the lean against the wind, and that lean is the wind's.
  s.flow_right_mps = 0.0;
  s.step();
  EXPECT_LT(s.last.command.roll_rad, -0.03);
  s.runFor(3.0 * with_hold.velocity_hold.wind_time_constant_s);
  EXPECT_NEAR(s.last.command.roll_rad, s.machine.windFeedforward().roll_rad, 0.01);
  // The flow velocity lost (older than flow_timeout_s): level again.
  s.flow_live = false;
  s.runFor(with_hold.flow_timeout_s + 0.1);
  EXPECT_EQ(s.last.command.roll_rad, 0.0);
  EXPECT_EQ(s.last.command.pitch_rad, 0.0);
  // The lean the hold flew stays the laws' feedforward: against the wind, to the west.
  EXPECT_LT(s.machine.windFeedforward().roll_rad, 0.0);
  // A stale estimate: the hover command, all zero, whatever the flow says.
  s.flow_live = true;
  s.flow_right_mps = 0.5;
  s.estimate_live = false;
  s.runFor(with_hold.stale_timeout_s + 0.1);
  EXPECT_TRUE(s.last.estimate_stale);
  EXPECT_TRUE(deck_landing::control::isHoverCommand(s.last.command));
  // Off (the default, both gains 0): the search flies level whatever the flow says.
  dm::MissionParams without_hold;
  without_hold.velocity_hold.kp_rad_per_mps = 0.0;
  without_hold.velocity_hold.ki_rad_per_m = 0.0;
  Script off(without_hold);
  off.toSearch();
  off.flow_live = true;
  off.flow_right_mps = 0.5;
  off.runFor(1.0);
  EXPECT_EQ(off.last.command.roll_rad, 0.0);
  EXPECT_EQ(off.machine.windFeedforward().roll_rad, 0.0);
}

TEST(MissionStateMachine, TheApproachLearnsTheDecksVelocityAndTheControllersFlyAlongWithIt) {
  dm::MissionParams p;
  Script s(p);
  s.flow_live = true;
  s.toApproach();
  EXPECT_EQ(s.machine.deckFeedforward().pitch_rad, 0.0);  // nothing learnt yet
  // Facing east, flying at 0.3 m/s; the platform 2.5 m ahead pulls away at 0.5 m/s: the deck
  // steams east at 0.8 m/s.
  s.yaw_rad = M_PI_2;
  s.approach_stage = true;
  s.approach_distance_m = 2.5;
  s.flow_forward_mps = 0.3;
  s.relative_east_mps = 0.5;
  s.runFor(p.deck_velocity.settle_s + p.deck_velocity.min_learning_s + 0.2);
  EXPECT_NEAR(s.machine.deckVelocity().velocityInLocal().y(), 0.8, 1e-6);
  const double lean = std::atan(p.deck_velocity.feedforward_drag_per_s * 0.8 / 9.81);
  EXPECT_NEAR(s.machine.deckFeedforward().pitch_rad, -lean, 1e-3);  // nose down: forward
  EXPECT_NEAR(s.machine.deckFeedforward().roll_rad, 0.0, 1e-3);
  // Near the platform the drone may fly over the deck, whose flow is relative to it: kept.
  s.approach_distance_m = 0.5;
  s.flow_forward_mps = 0.0;
  s.relative_east_mps = 0.0;
  s.runFor(2.0);
  EXPECT_NEAR(s.machine.deckVelocity().velocityInLocal().y(), 0.8, 1e-6);
  // Searching, the mission's own command flies: no feedforward.
  s.leds_visible = s.approach_valid = false;
  ASSERT_TRUE(s.runUntilPhase(Phase::kSearch, 1.0));
  EXPECT_EQ(s.machine.deckFeedforward().pitch_rad, 0.0);
  EXPECT_EQ(s.machine.deckFeedforward().roll_rad, 0.0);
}

// The firmware's land drops the lean that keeps pace with the deck: the controllers keep it below
// the commit height, down to the land call.
TEST(MissionStateMachine, TheDeckFeedforwardFliesOnBelowTheCommitHeightUntilLandIsCalled) {
  dm::MissionParams p;
  Script s(p);
  s.flow_live = true;
  s.toApproach();
  s.approach_stage = true;
  s.approach_distance_m = 2.5;
  s.flow_forward_mps = 0.5;  // facing north, keeping pace with a deck steaming north
  s.runFor(p.deck_velocity.settle_s + p.deck_velocity.min_learning_s + 0.2);
  const double lean = s.machine.deckFeedforward().pitch_rad;
  ASSERT_LT(lean, -1e-3);
  s.approach_stage = s.approach_valid = s.leds_visible = false;
  s.altitude_m = 1.0;
  s.approach_finished = true;
  ASSERT_TRUE(s.runUntilPhase(Phase::kHover, 1.0));
  s.approach_finished = false;
  s.h_visible = s.position_valid = true;
  s.offset_m = 0.05;
  ASSERT_TRUE(s.runUntilPhase(Phase::kLand, 3.0));
  s.altitude_m = 0.2;
  s.h_visible = false;
  s.step();
  ASSERT_EQ(s.last.reason, "land_committed");
  EXPECT_EQ(s.last.source, dm::CommandSource::kLanding);
  EXPECT_DOUBLE_EQ(s.machine.deckFeedforward().pitch_rad, lean);
  s.altitude_m = 0.1;
  s.step();
  ASSERT_TRUE(s.last.send_land);
  EXPECT_EQ(s.machine.deckFeedforward().pitch_rad, 0.0);
}

// A drone under the mission's own commands: the lean accelerates it (small angles, linear drag),
// the yaw rate turns it; it reports its flow velocity to the script.
struct LeaningDrone {
  Eigen::Vector2d position_local_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_local_mps = Eigen::Vector2d::Zero();
  double yaw_rad = 0.4;

  void fly(const deck_landing::control::AttitudeSetpoint& command, Script* s) {
    const Eigen::Rotation2Dd body_to_local(yaw_rad);
    const Eigen::Vector2d lean_local =
        body_to_local * Eigen::Vector2d(-command.pitch_rad, command.roll_rad);
    velocity_local_mps += (9.81 * lean_local - 0.5 * velocity_local_mps) * kDt;
    position_local_m += velocity_local_mps * kDt;
    yaw_rad = std::remainder(yaw_rad + command.yaw_rate_radps * kDt, 2.0 * M_PI);
    const Eigen::Vector2d flow = body_to_local.inverse() * velocity_local_mps;
    s->yaw_rad = yaw_rad;
    s->flow_forward_mps = flow.x();
    s->flow_right_mps = flow.y();
  }
};

TEST(MissionStateMachine, TheSearchCoversItsAreaThenEndsExhaustedWhereItBegan) {
  dm::MissionParams p;          // the velocity hold on, its default
  p.search_climb_step_m = 0.0;  // the pattern at once
  p.area_search.radius_m = 3.0;
  Script s(p);
  LeaningDrone drone;
  s.yaw_rad = drone.yaw_rad;
  s.flow_live = true;
  s.toSearch();
  double farthest_m = 0.0;
  const bool ended = s.runUntil(
      [&] {
        drone.fly(s.last.command, &s);
        farthest_m = std::max(farthest_m, drone.position_local_m.norm());
        return s.last.phase != Phase::kSearch;
      },
      600.0);
  ASSERT_TRUE(ended);
  EXPECT_EQ(s.last.phase, Phase::kAborted);
  EXPECT_EQ(s.last.reason, "search_area_exhausted");
  EXPECT_GT(farthest_m, p.area_search.radius_m - 0.5);
  EXPECT_LT(farthest_m, p.area_search.radius_m + 0.6);
  EXPECT_LT(drone.position_local_m.norm(), p.area_search.home_tolerance_m + 0.3);
  s.step();  // the safe end: the hover command, where it is
  EXPECT_TRUE(deck_landing::control::isHoverCommand(s.last.command));
}

TEST(MissionStateMachine, WithoutTheHoldTheSearchTurnsInPlaceForever) {
  dm::MissionParams p;
  p.velocity_hold.kp_rad_per_mps = p.velocity_hold.ki_rad_per_m = 0.0;
  p.search_climb_step_m = 0.0;
  p.area_search.radius_m = 3.0;
  Script s(p);
  s.flow_live = true;
  s.toSearch();
  s.runFor(300.0, [&] {
    ASSERT_EQ(s.last.phase, Phase::kSearch);
    ASSERT_EQ(s.last.command.roll_rad, 0.0);
    ASSERT_EQ(s.last.command.pitch_rad, 0.0);
  });
}

TEST(MissionStateMachine, VelocityHoldParametersAreValidated) {
  std::string why;
  dm::MissionParams p;
  p.velocity_hold.ki_rad_per_m = -0.1;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_NE(why.find("velocity_hold_ki_rad_per_m"), std::string::npos) << why;
  p = dm::MissionParams();
  p.flow_timeout_s = 0.0;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_NE(why.find("flow_timeout_s"), std::string::npos) << why;
}

TEST(MissionStateMachine, TakeoffTimesOut) {
  Script s;
  ASSERT_TRUE(s.machine.requestStart(s.t));
  ASSERT_TRUE(s.runUntilPhase(Phase::kAborted, 11.0));
  EXPECT_EQ(s.last.reason, "takeoff_timeout");
}

TEST(MissionStateMachine, SearchYawsInPlaceUntilTheLedsAreFound) {
  Script s;
  s.toSearch();
  s.runFor(3.0, [&] {
    EXPECT_EQ(s.last.phase, Phase::kSearch);
    EXPECT_DOUBLE_EQ(s.last.command.yaw_rate_radps, params().search_yaw_rate_radps);
    EXPECT_EQ(s.last.command.pitch_rad, 0.0);
    EXPECT_EQ(s.last.command.roll_rad, 0.0);
  });
  s.altitude_m = 1.8;
  s.step();
  EXPECT_GT(s.last.command.vertical_speed_mps, 0.0);  // holds 2 m
  // LEDs seen but no approach estimate yet: keep searching.
  s.leds_visible = true;
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kSearch);
  s.approach_valid = true;
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kApproach);
  EXPECT_EQ(s.last.reason, "leds_found");
  EXPECT_EQ(s.last.source, dm::CommandSource::kApproach);
  EXPECT_TRUE(std::isnan(s.last.altitude_target_m));  // the controller's own
  EXPECT_TRUE(s.last.reset_controller);
  s.step();
  EXPECT_FALSE(s.last.reset_controller);
}

TEST(MissionStateMachine, SearchWidensAfterEachFullTurnUpToItsCeiling) {
  dm::MissionParams p;
  p.search_climb_step_m = 0.5;
  p.max_search_altitude_m = 2.8;
  Script s(p);
  s.toSearch();
  const double turn_s = 2.0 * M_PI / p.search_yaw_rate_radps;
  s.runFor(turn_s - 0.2);
  EXPECT_DOUBLE_EQ(s.last.altitude_target_m, 2.0);  // the first turn at the paper's 2 m
  s.runFor(0.4);
  EXPECT_DOUBLE_EQ(s.last.altitude_target_m, 2.5);
  EXPECT_GT(s.last.command.vertical_speed_mps, 0.0);  // climbs toward it
  s.runFor(turn_s);
  EXPECT_DOUBLE_EQ(s.last.altitude_target_m, 2.8);  // capped
  s.runFor(3 * turn_s);
  EXPECT_DOUBLE_EQ(s.last.altitude_target_m, 2.8);
  EXPECT_EQ(s.last.phase, Phase::kSearch);
}

TEST(MissionStateMachine, SearchAfterLosingTheLedsResumesAtTheAltitudeThatFoundThem) {
  dm::MissionParams p;
  p.search_climb_step_m = 0.5;
  p.max_search_altitude_m = 3.0;
  Script s(p);
  s.toSearch();
  s.runFor(2.0 * M_PI / p.search_yaw_rate_radps + 0.1);
  ASSERT_DOUBLE_EQ(s.last.altitude_target_m, 2.5);
  s.leds_visible = s.approach_valid = true;
  ASSERT_TRUE(s.runUntilPhase(Phase::kApproach, 1.0));
  s.leds_visible = false;
  ASSERT_TRUE(s.runUntilPhase(Phase::kSearch, 2.0));
  EXPECT_EQ(s.last.reason, "leds_lost");
  EXPECT_DOUBLE_EQ(s.last.altitude_target_m, 2.5);  // not back down to 2 m
}

// The LEDs glimpsed at the far edge of the front camera's view and lost again, over and over (a
// platform just beyond what the camera sees from 2 m): the short searches add up to a climb.
TEST(MissionStateMachine, ShortSearchesBetweenLostApproachesAddUpToAClimb) {
  dm::MissionParams p;
  p.search_climb_step_m = 0.5;
  p.max_search_altitude_m = 3.0;
  Script s(p);
  s.toSearch();
  const double turn_s = 2.0 * M_PI / p.search_yaw_rate_radps;
  double searched_s = 0.0;
  while (searched_s < turn_s + 1.0) {
    s.leds_visible = s.approach_valid = false;
    EXPECT_DOUBLE_EQ(s.last.altitude_target_m, searched_s < turn_s ? 2.0 : 2.5);
    s.runFor(3.0);  // a short search...
    searched_s += 3.0;
    s.leds_visible = s.approach_valid = true;  // ...finds the LEDs...
    ASSERT_TRUE(s.runUntilPhase(Phase::kApproach, 1.0));
    s.leds_visible = false;  // ...and loses them again
    ASSERT_TRUE(s.runUntilPhase(Phase::kSearch, 2.0));
  }
  EXPECT_DOUBLE_EQ(s.last.altitude_target_m, 2.5);
  // A new mission starts from the paper's 2 m again.
  s.machine.requestReset(s.t);
  s.toSearch();
  EXPECT_DOUBLE_EQ(s.last.altitude_target_m, 2.0);
}

TEST(MissionStateMachine, SearchAltitudeParametersAreValidated) {
  dm::MissionParams p;
  std::string why;
  p.max_search_altitude_m = 1.5;  // below the search altitude
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_NE(why.find("max_search_altitude_m"), std::string::npos);
  p = dm::MissionParams();
  p.search_climb_step_m = -0.1;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_NE(why.find("search_climb_step_m"), std::string::npos);
}

TEST(MissionStateMachine, SearchTimesOutWhenAsked) {
  dm::MissionParams p;
  p.search_timeout_s = 5.0;
  Script s(p);
  s.toSearch();
  s.runFor(4.9);
  EXPECT_EQ(s.last.phase, Phase::kSearch);
  ASSERT_TRUE(s.runUntilPhase(Phase::kAborted, 0.5));
  EXPECT_EQ(s.last.reason, "search_timeout");
}

TEST(MissionStateMachine, LedsLostDuringApproachSearchesAgain) {
  Script s;
  s.toApproach();
  s.runFor(1.0);
  s.leds_visible = false;
  s.runFor(0.45, [&] { EXPECT_EQ(s.last.phase, Phase::kApproach); });
  ASSERT_TRUE(s.runUntilPhase(Phase::kSearch, 0.2));
  EXPECT_EQ(s.last.reason, "leds_lost");
  EXPECT_EQ(s.last.source, dm::CommandSource::kMission);
  EXPECT_DOUBLE_EQ(s.last.command.yaw_rate_radps, params().search_yaw_rate_radps);
  // Found again: a fresh approach, controller reset.
  s.leds_visible = true;
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kApproach);
  EXPECT_TRUE(s.last.reset_controller);
}

// A deck under way that ran out of view: the search first flies after it, at the ceiling, toward
// where it was seen moved on at its learnt velocity, then turns in place.
TEST(MissionStateMachine, LedsLostDuringApproachPursueTheDeckFirst) {
  dm::MissionParams p;
  Script s(p);
  s.flow_live = true;
  s.toApproach();
  // Facing east, at rest; the platform 2.5 m ahead pulls away east at 1 m/s.
  s.yaw_rad = M_PI_2;
  s.approach_stage = true;
  s.approach_distance_m = 2.5;
  s.relative_east_mps = 1.0;
  s.runFor(p.deck_velocity.settle_s + p.deck_velocity.min_learning_s);
  ASSERT_NEAR(s.machine.deckVelocity().velocityInLocal().y(), 1.0, 1e-6);
  s.leds_visible = s.approach_valid = s.approach_stage = false;
  ASSERT_TRUE(s.runUntilPhase(Phase::kSearch, 1.0));
  EXPECT_EQ(s.last.reason, "leds_lost");
  // The deck is straight ahead: no turn; the hold flies east (nose down), toward the ceiling.
  s.step();
  EXPECT_NEAR(s.last.command.yaw_rate_radps, 0.0, 1e-6);
  EXPECT_LT(s.last.command.pitch_rad, 0.0);
  EXPECT_NEAR(s.last.command.roll_rad, 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(s.last.altitude_target_m, p.max_search_altitude_m);
  // Once the pursuit has lasted its time, the paper's turn in place.
  s.runFor(p.deck_pursuit.duration_s);
  EXPECT_DOUBLE_EQ(s.last.command.yaw_rate_radps, p.search_yaw_rate_radps);
}

TEST(MissionStateMachine, WithoutAPursuitTheSearchTurnsInPlaceAtOnce) {
  dm::MissionParams p;
  p.deck_pursuit.duration_s = 0.0;
  Script s(p);
  s.flow_live = true;
  s.toApproach();
  s.approach_stage = true;
  s.approach_distance_m = 2.5;
  s.runFor(0.5);
  s.leds_visible = s.approach_valid = s.approach_stage = false;
  ASSERT_TRUE(s.runUntilPhase(Phase::kSearch, 1.0));
  s.step();
  EXPECT_DOUBLE_EQ(s.last.command.yaw_rate_radps, p.search_yaw_rate_radps);
}

TEST(MissionStateMachine, ApproachHandsOverWhenTheControllerSaysLBelowZero) {
  Script s;
  s.toApproach();
  s.approach_finished = true;
  s.step();  // the approach flew it, and its report hands over at once
  EXPECT_EQ(s.last.phase, Phase::kHover);
  EXPECT_EQ(s.last.reason, "switch_to_bottom_camera");
  EXPECT_EQ(s.last.camera, dm::Camera::kBottom);
  EXPECT_EQ(s.last.source, dm::CommandSource::kApproach);
  s.step();                      // the landing controller flies the next, from a reset
  EXPECT_FALSE(s.last.changed);  // announced with the report, not again
  EXPECT_EQ(s.last.source, dm::CommandSource::kLanding);
  EXPECT_FALSE(s.last.descend);
  EXPECT_TRUE(s.last.reset_controller);
  EXPECT_DOUBLE_EQ(s.last.hover_altitude_m, params().hover_altitude_m);
}

TEST(MissionStateMachine, ApproachHandsOverWhenTheHIsSeen) {
  Script s;
  s.toApproach();
  s.h_visible = true;  // seen, but not yet estimated
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kApproach);
  s.position_valid = true;
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kHover);
  EXPECT_EQ(s.last.reason, "h_found");
}

TEST(MissionStateMachine, HoverLandsOnceSettledOverTheH) {
  Script s;
  s.toHover();
  s.runFor(1.5, [&] { EXPECT_EQ(s.last.phase, Phase::kHover); });
  s.offset_m = 0.2;  // drifted off: the settle timer starts again
  s.step();
  s.offset_m = 0.05;
  s.runFor(1.9, [&] { EXPECT_EQ(s.last.phase, Phase::kHover); });
  ASSERT_TRUE(s.runUntilPhase(Phase::kLand, 0.2));
  EXPECT_EQ(s.last.reason, "hover_settled");
  EXPECT_EQ(s.last.source, dm::CommandSource::kLanding);
  EXPECT_TRUE(s.last.descend);
  EXPECT_FALSE(s.last.reset_controller);  // same controller: no bump between hover and land
}

TEST(MissionStateMachine, LandCommitsAtTheCommitHeightAndLands) {
  Script s;
  s.toLand();
  s.altitude_m = 0.5;
  s.runFor(1.0, [&] {
    EXPECT_EQ(s.last.phase, Phase::kLand);
    EXPECT_FALSE(s.last.send_land);
  });
  s.altitude_m = 0.25;
  s.h_visible = false;  // the H no longer fits the image
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kLand);
  EXPECT_EQ(s.last.reason, "land_committed");
  EXPECT_TRUE(s.last.changed);
  EXPECT_TRUE(s.last.send_land);
  EXPECT_EQ(s.last.source, dm::CommandSource::kMission);
  EXPECT_EQ(s.last.command.vertical_speed_mps, 0.0);
  s.runFor(1.05);  // land repeated until touchdown; no go-around although the H is gone
  EXPECT_EQ(s.lands_sent, 2);
  EXPECT_EQ(s.last.phase, Phase::kLand);
  s.altitude_m = 0.05;
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kLanded);
  EXPECT_EQ(s.last.reason, "touchdown");
  EXPECT_EQ(s.last.go_arounds, 0u);
  s.runFor(2.0);
  EXPECT_EQ(s.lands_sent, 2);
}

// With a lean to keep (a deck under way, the wind; here any lean at all), the landing controller
// flies on down below the commit height on the estimate, and calls land at land_call_height_m.
dm::MissionParams flyingDownToTheLandCall() {
  dm::MissionParams p;
  p.land_call_min_lean_rad = 0.0;
  return p;
}

TEST(MissionStateMachine, CommittedWithALeanToKeepTheControllerFliesDownToTheLandCall) {
  Script s(flyingDownToTheLandCall());
  s.toLand();
  s.altitude_m = 0.25;
  s.h_visible = false;
  s.step();
  EXPECT_EQ(s.last.reason, "land_committed");
  s.runFor(0.5, [&] {
    EXPECT_FALSE(s.last.send_land);
    EXPECT_EQ(s.last.source, dm::CommandSource::kLanding);
    EXPECT_TRUE(s.last.descend);
    EXPECT_EQ(s.last.phase, Phase::kLand);
  });
  EXPECT_EQ(s.last.go_arounds, 0u);  // the H is gone, below the commit height: no go-around
  s.altitude_m = 0.11;
  s.step();
  EXPECT_TRUE(s.last.send_land);
  EXPECT_EQ(s.last.source, dm::CommandSource::kMission);
  s.altitude_m = 0.05;
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kLanded);
  EXPECT_EQ(s.last.reason, "touchdown");
  EXPECT_EQ(s.lands_sent, 1);
}

// Touched down is only ever after land is called: an altitude at touchdown height before it calls
// land first.
TEST(MissionStateMachine, NoTouchdownBeforeLandIsCalled) {
  Script s(flyingDownToTheLandCall());
  s.toLand();
  s.altitude_m = 0.2;
  s.step();
  ASSERT_EQ(s.lands_sent, 0);
  s.altitude_m = 0.05;  // the deck heaved up to meet the drone
  s.step();
  EXPECT_TRUE(s.last.send_land);
  EXPECT_EQ(s.last.phase, Phase::kLand);
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kLanded);
}

// ...but only on an estimate that can steer: one that goes stale or loses its position, or a
// descent that does not get down in time, calls land at once.
TEST(MissionStateMachine, CommittedLandingCallsLandAtOnceOnAnEstimateThatCannotSteer) {
  Script stale(flyingDownToTheLandCall());
  stale.toLand();
  stale.altitude_m = 0.2;
  stale.step();
  ASSERT_EQ(stale.last.reason, "land_committed");
  ASSERT_EQ(stale.lands_sent, 0);
  stale.estimate_live = false;
  ASSERT_TRUE(
      stale.runUntil([&] { return stale.lands_sent == 1; }, params().stale_timeout_s + 2 * kDt));
  EXPECT_TRUE(stale.last.estimate_stale);
  stale.estimate_live = true;  // fresh again: the land stays called
  stale.runFor(0.5, [&] { EXPECT_EQ(stale.last.source, dm::CommandSource::kMission); });

  Script lost(flyingDownToTheLandCall());
  lost.toLand();
  lost.altitude_m = 0.2;
  lost.step();
  ASSERT_EQ(lost.lands_sent, 0);
  lost.position_valid = false;
  lost.step();
  EXPECT_TRUE(lost.last.send_land);

  Script stuck(flyingDownToTheLandCall());
  stuck.toLand();
  stuck.altitude_m = 0.2;  // and the descent never gets to the land call
  stuck.step();
  stuck.runFor(params().land_call_timeout_s - 0.1, [&] { EXPECT_EQ(stuck.lands_sent, 0); });
  stuck.runFor(0.2);
  EXPECT_EQ(stuck.lands_sent, 1);
  ASSERT_TRUE(stuck.runUntilPhase(Phase::kLanded, params().touchdown_timeout_s + 0.1));
  EXPECT_EQ(stuck.last.reason, "touchdown_timeout");
}

TEST(MissionStateMachine, DriftingOffTheHWhileLandingHoversAgain) {
  Script s;
  s.toLand();
  s.altitude_m = 0.6;
  s.offset_m = 0.25;  // within the drift bound: keep landing
  s.runFor(0.5, [&] { EXPECT_EQ(s.last.phase, Phase::kLand); });
  s.offset_m = 0.35;
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kHover);
  EXPECT_EQ(s.last.reason, "drifted");
  EXPECT_FALSE(s.last.descend);
  EXPECT_EQ(s.last.go_arounds, 0u);
  EXPECT_EQ(s.lands_sent, 0);
  // Below the commit height a drift no longer matters: the landing is committed.
  s.offset_m = 0.05;
  ASSERT_TRUE(s.runUntilPhase(Phase::kLand, 3.0));
  s.altitude_m = 0.2;
  s.offset_m = 0.35;
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kLand);
  EXPECT_TRUE(s.last.send_land);
}

TEST(MissionStateMachine, LandedByTimeoutWhenTheAltitudeNeverReadsTouchdown) {
  Script s;
  s.toLand();
  s.altitude_m = 0.2;
  s.step();
  ASSERT_EQ(s.last.reason, "land_committed");
  ASSERT_TRUE(s.runUntilPhase(Phase::kLanded, params().touchdown_timeout_s + 0.1));
  EXPECT_EQ(s.last.reason, "touchdown_timeout");
}

TEST(MissionStateMachine, TheLandingControllerMayCommitWhileItSeesTheH) {
  Script s;
  s.toLand();
  s.altitude_m = 0.35;
  s.land_requested = true;
  s.step();
  EXPECT_EQ(s.last.reason, "land_requested");
  EXPECT_FALSE(s.last.send_land);  // the report came after this step's command
  s.step();
  EXPECT_TRUE(s.last.send_land);
}

TEST(MissionStateMachine, NeverLandsBlindAboveTheCommitHeight) {
  Script s;
  s.toLand();
  s.altitude_m = 0.6;
  s.h_visible = false;
  s.land_requested = true;  // even if a controller asks
  s.runFor(0.45, [&] {
    EXPECT_EQ(s.last.phase, Phase::kLand);
    EXPECT_FALSE(s.last.send_land);
  });
  ASSERT_TRUE(s.runUntilPhase(Phase::kGoAround, 0.2));
  EXPECT_EQ(s.lands_sent, 0);
  EXPECT_EQ(s.last.reason, "h_lost");
  EXPECT_EQ(s.last.go_arounds, 1u);
  // Go-around: level, climbing back to the hover altitude.
  EXPECT_EQ(s.last.source, dm::CommandSource::kMission);
  EXPECT_EQ(s.last.command.roll_rad, 0.0);
  EXPECT_EQ(s.last.command.pitch_rad, 0.0);
  s.step();
  EXPECT_GT(s.last.command.vertical_speed_mps, 0.0);
  EXPECT_DOUBLE_EQ(s.last.altitude_target_m, params().hover_altitude_m);
}

TEST(MissionStateMachine, GoAroundReacquiresTheHAtHoverAltitude) {
  Script s;
  s.toLand();
  s.altitude_m = 0.6;
  s.h_visible = false;
  ASSERT_TRUE(s.runUntilPhase(Phase::kGoAround, 1.0));
  s.h_visible = true;  // seen again on the way up: not yet at the hover altitude
  s.altitude_m = 0.7;
  s.runFor(0.5, [&] { EXPECT_EQ(s.last.phase, Phase::kGoAround); });
  s.altitude_m = 0.95;
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kHover);
  EXPECT_EQ(s.last.reason, "h_reacquired");
  EXPECT_TRUE(s.last.reset_controller);
  // And lands this time.
  s.altitude_m = 1.0;
  ASSERT_TRUE(s.runUntilPhase(Phase::kLand, 3.0));
  s.altitude_m = 0.2;
  s.step();
  EXPECT_TRUE(s.last.send_land);
  EXPECT_EQ(s.last.go_arounds, 1u);
}

TEST(MissionStateMachine, HoverLosingTheHGoesAroundToo) {
  Script s;
  s.toHover();
  s.h_visible = false;
  ASSERT_TRUE(s.runUntilPhase(Phase::kGoAround, 0.6));
  EXPECT_EQ(s.last.reason, "h_lost");
}

TEST(MissionStateMachine, HLostBelowTheCommitHeightWhileHoveringLands) {
  Script s;
  s.toHover();
  s.altitude_m = 0.2;  // the deck heaved up under the hovering drone
  s.h_visible = false;
  ASSERT_TRUE(s.runUntilPhase(Phase::kLand, 0.6));
  EXPECT_EQ(s.last.reason, "h_lost_below_commit_height");
  EXPECT_TRUE(s.last.send_land);
}

TEST(MissionStateMachine, AGarbageAltitudeNeverCommitsALanding) {
  // Estimates a fuzzer got through the estimator once: finite, impossible, all below the commit
  // height. Losing the H over them is a go-around, never land.
  for (const double garbage_m : {-6.9e94, -458.0, -78.0, -0.25}) {
    Script s;
    s.toHover();
    s.altitude_m = garbage_m;
    s.h_visible = false;
    ASSERT_TRUE(s.runUntilPhase(Phase::kGoAround, 0.6)) << garbage_m;
    EXPECT_EQ(s.lands_sent, 0) << garbage_m;
  }
  // Nor is an altitude beyond any sensor one: the drone is never taken to be airborne on it.
  Script s;
  ASSERT_TRUE(s.machine.requestStart(s.t));
  s.altitude_m = 1e6;
  ASSERT_TRUE(s.runUntilPhase(Phase::kAborted, dm::MissionParams().takeoff_timeout_s + 1.0));
  EXPECT_EQ(s.last.reason, "takeoff_timeout");
}

TEST(MissionStateMachine, AnEstimateFromTheFutureIsNotFresh) {
  Script s;
  s.toHover();
  s.altitude_m = 0.2;  // below the commit height: with a fresh estimate, losing the H lands
  s.estimate_lead_s = 9.3e8;
  s.h_visible = false;
  s.runFor(1.0, [&] { EXPECT_TRUE(s.last.estimate_stale); });
  EXPECT_EQ(s.lands_sent, 0);
  EXPECT_NE(s.last.phase, Phase::kLand);
  // Within the tolerance it is the same estimate as any other.
  Script near;
  near.toHover();
  near.altitude_m = 0.2;
  near.estimate_lead_s = 0.5 * dm::MissionParams().future_tolerance_s;
  near.h_visible = false;
  ASSERT_TRUE(near.runUntilPhase(Phase::kLand, 0.6));
  EXPECT_EQ(near.last.reason, "h_lost_below_commit_height");
}

TEST(MissionStateMachine, AnHDetectionFromTheFutureIsNotSeen) {
  Script s;
  s.toHover();
  s.h_lead_s = 3600.0;  // "seen" an hour from now: not seen now
  ASSERT_TRUE(s.runUntilPhase(Phase::kGoAround, 0.6));
  EXPECT_EQ(s.lands_sent, 0);
}

TEST(MissionStateMachine, GoAroundWithoutTheHSearchesAgain) {
  Script s;
  s.toHover();
  s.h_visible = false;
  ASSERT_TRUE(s.runUntilPhase(Phase::kGoAround, 1.0));
  s.altitude_m = 1.0;
  s.runFor(2.9, [&] { EXPECT_EQ(s.last.phase, Phase::kGoAround); });
  ASSERT_TRUE(s.runUntilPhase(Phase::kSearch, 0.2));
  EXPECT_EQ(s.last.reason, "h_not_reacquired");
  EXPECT_EQ(s.last.go_arounds, 1u);
}

TEST(MissionStateMachine, EachPhaseLooksThroughItsCamera) {
  // One video channel at a time (the AR.Drone's): ahead until the approach ends, then down.
  using dm::Camera;
  Script s;
  EXPECT_EQ(s.machine.camera(), Camera::kFront);
  ASSERT_TRUE(s.machine.requestStart(s.t));
  s.step();
  auto lookingAheadUntil = [&](Phase phase) {
    return s.runUntil(
        [&] {
          EXPECT_EQ(s.last.camera, Camera::kFront) << dm::phaseName(s.last.phase);
          return s.last.phase == phase;
        },
        1.0);
  };
  s.altitude_m = 0.6;
  ASSERT_TRUE(lookingAheadUntil(Phase::kClimb));
  s.altitude_m = 2.0;
  ASSERT_TRUE(lookingAheadUntil(Phase::kSearch));
  s.leds_visible = s.approach_valid = true;
  ASSERT_TRUE(s.runUntilPhase(Phase::kApproach, 1.0));
  EXPECT_EQ(s.last.camera, Camera::kFront);
  s.altitude_m = 1.0;
  s.approach_finished = true;
  ASSERT_TRUE(s.runUntilPhase(Phase::kHover, 1.0));
  EXPECT_EQ(s.last.camera, Camera::kBottom);  // "switches to the bottom camera mode"
  s.approach_finished = false;
  s.h_visible = false;
  ASSERT_TRUE(s.runUntilPhase(Phase::kGoAround, 1.0));
  EXPECT_EQ(s.last.camera, Camera::kBottom);  // the H is looked for below
  ASSERT_TRUE(s.runUntilPhase(Phase::kSearch, 4.0));
  EXPECT_EQ(s.last.camera, Camera::kFront);  // the LEDs, ahead, again
  EXPECT_STREQ(dm::cameraName(s.last.camera), "front");
}

TEST(MissionStateMachine, AnAbortedMissionKeepsItsCamera) {
  using dm::Camera;
  Script approaching;
  approaching.toApproach();
  ASSERT_TRUE(approaching.machine.requestAbort(approaching.t));
  EXPECT_EQ(approaching.step().camera, Camera::kFront);
  Script hovering;
  hovering.toHover();
  ASSERT_TRUE(hovering.machine.requestAbort(hovering.t));
  EXPECT_EQ(hovering.step().camera, Camera::kBottom);
  EXPECT_STREQ(dm::cameraName(Camera::kBottom), "bottom");
  hovering.machine.requestReset(hovering.t);
  EXPECT_EQ(hovering.step().camera, Camera::kFront);
}

TEST(MissionStateMachine, TooManyGoAroundsEndInAHover) {
  dm::MissionParams p;
  p.max_go_arounds = 2;
  p.safe_end = dm::SafeEnd::kHover;
  Script s(p);
  s.toHover();
  for (unsigned round = 1; round <= 2; ++round) {
    s.h_visible = false;
    ASSERT_TRUE(s.runUntilPhase(Phase::kGoAround, 1.0));
    EXPECT_EQ(s.last.go_arounds, round);
    s.h_visible = true;
    ASSERT_TRUE(s.runUntilPhase(Phase::kHover, 1.0));
  }
  s.h_visible = false;
  ASSERT_TRUE(s.runUntilPhase(Phase::kAborted, 1.0));
  EXPECT_EQ(s.last.reason, "go_around_limit");
  EXPECT_EQ(s.last.go_arounds, 2u);
  s.runFor(3.0, [&] {
    EXPECT_EQ(s.last.phase, Phase::kAborted);
    EXPECT_EQ(s.last.command.vertical_speed_mps, 0.0);
    EXPECT_EQ(s.last.command.pitch_rad, 0.0);
    EXPECT_FALSE(s.last.send_land);
  });
}

TEST(MissionStateMachine, TooManyGoAroundsCanLandInPlaceBelowTheCommitHeightOnly) {
  dm::MissionParams p;
  p.max_go_arounds = 0;
  p.safe_end = dm::SafeEnd::kLandInPlace;
  Script s(p);
  s.toHover();
  s.h_visible = false;
  ASSERT_TRUE(s.runUntilPhase(Phase::kAborted, 1.0));
  EXPECT_EQ(s.last.reason, "go_around_limit");
  s.runFor(1.0, [&] {
    EXPECT_DOUBLE_EQ(s.last.command.vertical_speed_mps, -p.land_in_place_speed_mps);
    EXPECT_FALSE(s.last.send_land);
  });
  s.altitude_m = 0.2;
  s.step();
  EXPECT_TRUE(s.last.send_land);
  EXPECT_EQ(s.last.reason, "land_in_place_committed");
  EXPECT_EQ(s.last.phase, Phase::kAborted);
}

TEST(MissionStateMachine, StaleEstimateGivesTheHoverCommand) {
  Script s;
  s.toApproach();
  s.step();
  ASSERT_EQ(s.last.source, dm::CommandSource::kApproach);
  s.estimate_live = false;
  s.runFor(0.2, [&] { EXPECT_FALSE(s.last.estimate_stale); });
  s.step();  // 0.25 s old
  EXPECT_TRUE(s.last.estimate_stale);
  EXPECT_EQ(s.last.source, dm::CommandSource::kMission);
  EXPECT_EQ(s.last.command.pitch_rad, 0.0);
  EXPECT_EQ(s.last.command.yaw_rate_radps, 0.0);
  EXPECT_EQ(s.last.command.vertical_speed_mps, 0.0);
  EXPECT_EQ(s.last.phase, Phase::kApproach);  // the phase stays
  s.estimate_live = true;
  s.step();
  EXPECT_FALSE(s.last.estimate_stale);
  EXPECT_EQ(s.last.source, dm::CommandSource::kApproach);
}

TEST(MissionStateMachine, StaleEstimateNeverCommitsNorClimbsOnOldAltitude) {
  Script s;
  s.toLand();
  s.altitude_m = 0.2;       // the last estimate would say "below the commit height"...
  s.estimate_live = false;  // ...but it is never delivered fresh
  s.runFor(0.4, [&] { EXPECT_FALSE(s.last.send_land); });
  EXPECT_TRUE(s.last.estimate_stale);
  // Stale in the climb: no transition on an old altitude.
  Script c;
  ASSERT_TRUE(c.machine.requestStart(c.t));
  c.altitude_m = 0.6;
  ASSERT_TRUE(c.runUntilPhase(Phase::kClimb, 1.0));
  c.estimate_live = false;
  c.altitude_m = 2.0;
  c.runFor(1.0, [&] { EXPECT_EQ(c.last.phase, Phase::kClimb); });
}

TEST(MissionStateMachine, AnAltitudeLostForGoodEndsInAHoverAndOutagesDoNot) {
  const double timeout_s = params().altitude_lost_timeout_s;
  Script s;
  s.toLand();
  // An outage shorter than the timeout, twice: the count starts again once the altitude is back.
  for (int outage = 0; outage < 2; ++outage) {
    s.altitude_valid = false;
    s.runFor(timeout_s - 1.0, [&] { EXPECT_EQ(s.last.phase, Phase::kLand); });
    s.altitude_valid = true;
    s.runFor(0.5);
  }
  EXPECT_EQ(s.last.phase, Phase::kLand);
  // The sonar lost for good: aborted, with the hover command, and never a land.
  s.altitude_valid = false;
  ASSERT_TRUE(s.runUntilPhase(Phase::kAborted, timeout_s + 0.1));
  EXPECT_EQ(s.last.reason, "altitude_lost");
  s.runFor(2.0, [&] {
    EXPECT_FALSE(s.last.send_land);
    EXPECT_EQ(s.last.command.vertical_speed_mps, 0.0);
    EXPECT_EQ(s.last.command.pitch_rad, 0.0);
  });
  // The IMU lost (no estimate at all) in the approach: the same end, counted from the estimate
  // going stale.
  Script a;
  a.toApproach();
  a.estimate_live = false;
  ASSERT_TRUE(a.runUntilPhase(Phase::kAborted, params().stale_timeout_s + timeout_s + 0.1))
      << dm::phaseName(a.last.phase) << " " << a.last.reason;
  EXPECT_EQ(a.last.reason, "altitude_lost");
}

TEST(MissionStateMachine, AbortAndReset) {
  Script s;
  s.toApproach();
  ASSERT_TRUE(s.machine.requestAbort(s.t));
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kAborted);
  EXPECT_EQ(s.last.reason, "abort_requested");
  EXPECT_TRUE(s.last.changed);
  EXPECT_EQ(s.last.source, dm::CommandSource::kMission);
  EXPECT_EQ(s.last.command.pitch_rad, 0.0);
  EXPECT_EQ(s.last.command.vertical_speed_mps, 0.0);
  std::string why;
  EXPECT_FALSE(s.machine.requestAbort(s.t, &why));
  EXPECT_FALSE(s.machine.requestStart(s.t, &why));  // reset first
  s.machine.requestReset(s.t);
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kIdle);
  EXPECT_EQ(s.last.reason, "reset_requested");
  // Restarted in the air (reset after an abort): airborne already, straight to the climb.
  EXPECT_TRUE(s.machine.requestStart(s.t));
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kClimb);
  EXPECT_EQ(s.last.reason, "airborne");
  // From the ground, the takeoff is called.
  s.machine.requestReset(s.t);
  s.altitude_m = 0.0;
  s.step();
  EXPECT_TRUE(s.machine.requestStart(s.t));
  s.step();
  EXPECT_EQ(s.last.phase, Phase::kTakeoff);
  EXPECT_TRUE(s.last.send_takeoff);
}

TEST(MissionStateMachine, ResetClearsTheGoAroundCount) {
  Script s;
  s.toHover();
  s.h_visible = false;
  ASSERT_TRUE(s.runUntilPhase(Phase::kGoAround, 1.0));
  EXPECT_EQ(s.last.go_arounds, 1u);
  s.machine.requestReset(s.t);
  EXPECT_EQ(s.step().go_arounds, 0u);
}

TEST(MissionStateMachine, ItsOwnCommandsRespectTheLimits) {
  dm::MissionParams p;
  p.search_yaw_rate_radps = -3.0;  // beyond max_yaw_rate_radps
  p.limits.max_vertical_speed_mps = 0.2;
  Script s(p);
  s.toSearch();
  s.altitude_m = 1.0;  // far below the search altitude: the altitude hold asks for 0.7 m/s
  s.step();
  EXPECT_DOUBLE_EQ(s.last.command.yaw_rate_radps, -p.limits.max_yaw_rate_radps);
  EXPECT_DOUBLE_EQ(s.last.command.vertical_speed_mps, 0.2);
}

TEST(CommandLimits, SaturateClampsEachChannelAndZeroesNaN) {
  deck_landing::control::CommandLimits limits;
  limits.max_tilt_rad = 0.1;
  limits.max_yaw_rate_radps = 0.5;
  limits.max_vertical_speed_mps = 0.3;
  deck_landing::control::AttitudeSetpoint c;
  c.roll_rad = -0.4;
  c.pitch_rad = 0.05;
  c.yaw_rate_radps = std::nan("");
  c.vertical_speed_mps = 2.0;
  const auto out = deck_landing::control::saturate(c, limits);
  EXPECT_DOUBLE_EQ(out.roll_rad, -0.1);
  EXPECT_DOUBLE_EQ(out.pitch_rad, 0.05);
  EXPECT_EQ(out.yaw_rate_radps, 0.0);
  EXPECT_DOUBLE_EQ(out.vertical_speed_mps, 0.3);
}

TEST(MissionStateMachine, PhaseValuesAndNamesMatchMissionStatus) {
  EXPECT_EQ(static_cast<int>(Phase::kIdle), 0);
  EXPECT_EQ(static_cast<int>(Phase::kGoAround), 7);
  EXPECT_EQ(static_cast<int>(Phase::kAborted), 9);
  EXPECT_STREQ(dm::phaseName(Phase::kApproach), "approach");
  EXPECT_STREQ(dm::phaseName(Phase::kGoAround), "go_around");
  // msg/CameraChannel.msg: FRONT = 0, BOTTOM = 1.
  EXPECT_EQ(static_cast<int>(dm::Camera::kFront), 0);
  EXPECT_EQ(static_cast<int>(dm::Camera::kBottom), 1);
}

TEST(MissionStateMachine, ParametersAreValidatedByTheirNames) {
  std::string why;
  EXPECT_TRUE(params().isValid(&why)) << why;
  dm::MissionParams p;
  p.hover_altitude_m = -1.0;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("hover_altitude_m", 0), 0u) << why;
  p = params();
  p.commit_height_m = 1.5;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("commit_height_m", 0), 0u) << why;
  p = params();
  p.max_go_arounds = -1;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("max_go_arounds", 0), 0u) << why;
  p = params();
  p.altitude_hold.kp = -0.5;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("altitude_hold_kp", 0), 0u) << why;
  p = params();
  p.land_drift_m = 0.05;  // below the hover tolerance: it would bounce between hover and land
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("land_drift_m", 0), 0u) << why;
  p = params();
  p.limits.max_tilt_rad = 0.0;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("max_tilt_rad", 0), 0u) << why;
  p = params();
  p.stale_timeout_s = std::nan("");
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("stale_timeout_s", 0), 0u) << why;
  p = params();
  p.future_tolerance_s = -0.1;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("future_tolerance_s", 0), 0u) << why;
  p = params();
  p.land_call_height_m = p.commit_height_m + 0.01;  // land called before the commit
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("land_call_height_m", 0), 0u) << why;
  p = params();
  p.touchdown_height_m = p.land_call_height_m;  // touched down before land is called
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("touchdown_height_m", 0), 0u) << why;
  p = params();
  p.land_call_min_lean_rad = -0.1;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("land_call_min_lean_rad", 0), 0u) << why;
  p = params();
  p.min_plausible_altitude_m = 0.5;  // would call the ground under a landed drone no altitude
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why.rfind("min_plausible_altitude_m", 0), 0u) << why;
  p = params();
  p.stale_timeout_s = std::nan("");
  EXPECT_THROW(dm::MissionStateMachine{p}, std::invalid_argument);
}
