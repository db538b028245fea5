// The mission state machine (paper Figs. 14 and 20, plus the failure paths the paper leaves out).
//
//   idle --start--> takeoff --airborne--> climb --at search altitude--> search --LEDs found-->
//   approach --l < 0 (controller) or H found--> hover --settled over the H--> land
//   --committed, touched down--> landed
//
// Failure paths:
// - approach: LEDs lost for leds_lost_timeout_s -> search again ("leds_lost").
// - hover / land: H lost for h_lost_timeout_s above the commit height -> go-around: climb to the
//   hover altitude with zero roll and pitch, back to hover once the H is seen there
//   ("h_reacquired"); not seen within reacquire_timeout_s at that altitude -> search again
//   ("h_not_reacquired"). More than max_go_arounds go-arounds -> aborted ("go_around_limit"),
//   with the safe end chosen by `safe_end`: kHover holds zero attitude and zero vertical speed
//   where it is; kLandInPlace descends with zero attitude and calls land once at or below the
//   commit height.
// - land: drifted more than land_drift_m off the H above the commit height -> hover again to
//   re-settle ("drifted"), not counted as a go-around.
// - land: at or below the commit height the H is expected to leave the image: its loss, the
//   landing controller's request, or the height itself commits ("land_committed"). While the
//   deck and wind feedforward keep a lean of at least land_call_min_lean_rad, the landing
//   controller flies on down on the estimate, that lean included, to land_call_height_m; there (or
//   at once on a stale or implausible estimate, or when the estimate has no position) the
//   platform's land function is called (repeated every land_repeat_s) until touchdown. The
//   firmware's land drops the lean that keeps pace with a deck under way or holds against the wind,
//   so the less of the descent it flies, the less the drone falls behind
//   (docs/control-and-mission.md). The mission never calls land above the commit height unless the
//   H is in view (the landing controller may ask earlier while it sees the H), and never on a stale
//   estimate.
// - the estimate older than stale_timeout_s (0.2 s) in flight -> the hover command (zero attitude,
//   zero vertical speed) whatever the phase; transitions that need the altitude wait. An estimate
//   or detection stamped more than future_tolerance_s ahead of the step is not fresh either, and
//   an altitude outside [min_plausible_altitude_m, max_plausible_altitude_m] is not valid: land
//   is never called on a garbage estimate.
// - takeoff not airborne within takeoff_timeout_s, or the LEDs not found within
//   search_timeout_s (> 0) -> aborted.
// - no valid altitude for altitude_lost_timeout_s in flight (climb to go-around, not committed):
//   the sonar or the IMU lost for good -> aborted ("altitude_lost"), hovering where it is.
// - requests: start (idle only), abort (in flight -> aborted, hover where it is), reset (any
//   phase -> idle, counters cleared).
//
// Camera: each phase names the one camera it looks through (MissionOutput::camera), for a platform
// that streams one video channel at a time like the AR.Drone: the front camera until the approach
// ends, then the bottom camera ("switches to the bottom camera mode", Sec. 4.4.2); a search after a
// go-around looks ahead again, and an aborted mission keeps the camera it had.
//
// Inputs are plain structs with timestamps; time is passed in (seconds on any one clock).
//
// ROS-free: std only.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

#include "deck_landing/control/attitude_setpoint.h"
#include "deck_landing/control/pid.h"
#include "deck_landing/control/velocity_hold.h"
#include "deck_landing/mission/area_search.h"
#include "deck_landing/mission/deck_pursuit.h"
#include "deck_landing/mission/deck_velocity.h"
#include "deck_landing/params/field_list.h"

namespace deck_landing {
namespace mission {

/// The phases; the values are msg/MissionStatus.msg's PHASE_* constants.
enum class Phase : std::uint8_t {
  kIdle = 0,
  kTakeoff = 1,
  kClimb = 2,
  kSearch = 3,
  kApproach = 4,
  kHover = 5,
  kLand = 6,
  kGoAround = 7,
  kLanded = 8,
  kAborted = 9,
};

/// "idle", "takeoff", ..., as in MissionStatus.phase_name.
const char* phaseName(Phase phase);

/// Which command the mission applies at a step.
enum class CommandSource : std::uint8_t {
  kMission = 0,   ///< MissionOutput::command (hold, climb, search, go-around, ...)
  kApproach = 1,  ///< the approach controller
  kLanding = 2,   ///< the landing controller, with MissionOutput::descend
};

/// A camera of the drone; the values are msg/CameraChannel.msg's FRONT and BOTTOM.
enum class Camera : std::uint8_t {
  kFront = 0,   ///< forward-looking: the LEDs (takeoff to approach)
  kBottom = 1,  ///< downward-looking: the H (hover to landed)
};

/// "front", "bottom".
const char* cameraName(Camera camera);

enum class SafeEnd : std::uint8_t {
  kHover = 0,        ///< hold where it is (zero attitude, zero vertical speed)
  kLandInPlace = 1,  ///< descend with zero attitude, call land at or below the commit height
};

struct MissionParams {
  double search_altitude_m = 2.0;       ///< climb to and search at [m] (Sec. 4.4.2)
  double hover_altitude_m = 1.0;        ///< c of the planner, go-around target [m]
  double commit_height_m = 0.26;        ///< at or below: the H may leave the image, land [m]
  double altitude_tolerance_m = 0.1;    ///< "at" an altitude within this [m]
  double takeoff_altitude_m = 0.3;      ///< airborne above this [m]
  double takeoff_timeout_s = 10.0;      ///< not airborne by then -> aborted [s], > 0
  double search_yaw_rate_radps = 0.35;  ///< yaw in place while searching, positive right [rad/s]
  double search_timeout_s = 0.0;        ///< LEDs not found by then -> aborted [s] (0: never)
  /// After each full turn's worth of searching (all searches of the mission together, so that
  /// LEDs glimpsed at the far edge of the view and lost again count), search this much higher
  /// [m] (0: stay): the front
  /// camera sees the ground at most one altitude ahead (its view's upper edge is 45 degrees down),
  /// so a platform farther than the search altitude needs a higher search.
  double search_climb_step_m = 0.5;
  double max_search_altitude_m = 3.0;  ///< the widening search's ceiling [m], >= search_altitude_m
  /// Once the search has turned a full turn in place (all searches of the mission together), it
  /// flies an expanding spiral over this area (area_search.h), with the velocity hold, still
  /// climbing a step per turn to its ceiling, and comes back; home again without the LEDs ->
  /// aborted ("search_area_exhausted"), with the safe end of `safe_end`. Without the
  /// hold (both its gains 0) or a flow velocity, or with area_search.radius_m 0, the search turns
  /// in place as long as it lasts.
  AreaSearchParams area_search;
  /// A search that begins because the LEDs were lost in the approach first flies to where the
  /// deck was last seen, moved on at its learnt velocity (deck_pursuit.h), for up to
  /// deck_pursuit.duration_s, at the search's ceiling; then it turns in place as above.
  DeckPursuitParams deck_pursuit;
  double leds_lost_timeout_s = 0.5;  ///< approach: LEDs unseen this long -> search [s]
  double h_lost_timeout_s = 0.5;     ///< hover/land: H unseen this long -> go-around [s]
  double hover_tolerance_m = 0.1;    ///< settled: horizontal offset to the H below this [m]
  double hover_settle_s = 2.0;       ///< settled this long -> land [s]
  double land_drift_m = 0.3;  ///< land: offset beyond this above the commit height -> hover [m]
  double reacquire_timeout_s =
      3.0;                 ///< go-around: H unseen this long at hover altitude -> search [s]
  int max_go_arounds = 3;  ///< go-arounds allowed in one mission, >= 0
  SafeEnd safe_end = SafeEnd::kHover;    ///< after too many go-arounds
  double land_in_place_speed_mps = 0.3;  ///< safe end kLandInPlace descent speed [m/s], > 0
  double stale_timeout_s = 0.2;          ///< estimate older than this -> hover command [s]
  double detection_timeout_s = 0.3;      ///< a detection older than this does not count [s]
  /// An estimate or detection stamped later than the step's time by more than this is not
  /// fresh: a stamp from the future is a wrong clock or a hostile message, never news [s].
  double future_tolerance_s = 0.1;
  /// An altitude (z_l) outside [min_plausible_altitude_m, max_plausible_altitude_m] is not an
  /// altitude: the mission treats the estimate's altitude as invalid (no commit, no touchdown,
  /// no transition that needs it) [m]. The sonar reads 0.02-6 m.
  double min_plausible_altitude_m = -0.2;
  double max_plausible_altitude_m = 10.0;
  double takeoff_repeat_s = 1.0;  ///< re-send takeoff this often until airborne [s]
  double land_repeat_s = 1.0;     ///< re-send land this often until touchdown [s]
  /// After the commit the landing controller flies down to this height, then land is called [m];
  /// at commit_height_m, land is called at the commit (the paper). In (touchdown_height_m,
  /// commit_height_m].
  double land_call_height_m = 0.12;
  double land_call_timeout_s = 2.0;  ///< committed: land is called by then at the latest [s]
  /// ...and the controllers fly on down only while the feedforward lean they keep (deck under way,
  /// wind) is at least this [rad]; with less, land is called at the commit: the firmware's land,
  /// which holds the flow at zero, then loses nothing and drifts less than a descent on the
  /// estimate without the H.
  double land_call_min_lean_rad = 0.01;
  double touchdown_height_m = 0.08;  ///< after land: at or below this is touched down [m]
  double touchdown_timeout_s = 5.0;  ///< after land: touched down by then at the latest [s]
  /// In flight (climb to go-around, before a commit), no valid altitude for this long (the sonar
  /// or the IMU lost, the estimate stale) -> aborted ("altitude_lost"), hovering: longer than the
  /// outages the mission rides out (a 5 s link cut) [s] (0: never).
  double altitude_lost_timeout_s = 10.0;
  control::CommandLimits limits;  ///< every command sent is saturated to these
  /// The mission's own commands in flight (climb, search, go-around, a landing in place) hold the
  /// drone still over the ground from the firmware's flow velocity (control/velocity_hold.h),
  /// rather than flying level with the wind; without a flow velocity, or with both gains 0, they
  /// fly level, as the paper's do (both gains 0: the hold off).
  control::VelocityHoldParams velocity_hold;
  double flow_timeout_s = 0.3;  ///< a flow velocity older than this does not count [s]
  /// The deck's velocity over the ground, learnt in the approach (deck_velocity.h): the approach
  /// and landing controllers' commands fly on top of the lean that keeps pace with it.
  DeckVelocityParams deck_velocity;
  control::PidGains altitude_hold{1.0, 0.0, 0.1, 0.7, 0.0, 0.1};  ///< the mission's own altitude
                                                                  ///< hold: error [m] -> [m/s]

  /// True when every field is valid; otherwise false and `why` names the field as the ROS
  /// parameter is named, e.g. "hover_altitude_m", "altitude_hold_kp".
  bool isValid(std::string* why = nullptr) const;
};

/// Every field of `params` with its bounds, by its ROS parameter name (config/mission.yaml): the
/// loading, isValid() and the YAML test read it.
params::FieldList fieldList(MissionParams& params);

/// What the mission needs of the latest state estimate.
struct EstimateSample {
  double stamp_s = -std::numeric_limits<double>::infinity();  ///< time it refers to [s]
  bool altitude_valid = false;
  double altitude_m = 0.0;           ///< z_l: height above the surface below [m]
  bool approach_valid = false;       ///< the approach stage's heading and distance are estimated
  bool position_valid = false;       ///< x_l, y_l are estimated
  double horizontal_offset_m = 0.0;  ///< hypot(x_l, y_l): the H's horizontal distance [m]
  bool attitude_valid = false;       ///< roll and pitch are estimated (yaw always propagates)
  /// The approach stage (the LEDs in view, not yet the H): the platform's relative velocity
  /// below is the LEDs', and approach_distance_m its distance ahead.
  bool approach_stage = false;
  double approach_distance_m = 0.0;  ///< l [m]
  /// psi: the platform's bearing from x_B, positive to the left (Eq. 14) [rad].
  double approach_heading_rad = 0.0;
  /// d/dt of the H's position relative to the drone, in L (vx_l, vy_l) [m/s].
  double relative_velocity_north_mps = 0.0;
  double relative_velocity_east_mps = 0.0;
  double roll_rad = 0.0;  ///< B relative to L (Eq. 6) [rad]
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;  ///< heading of x_B from north, clockwise [rad]
};

/// The firmware's optical-flow velocity over the surface below (navdata vx, vy).
struct FlowSample {
  double stamp_s = -std::numeric_limits<double>::infinity();  ///< [s]
  double forward_mps = 0.0;  ///< along the heading, level body frame [m/s]
  double right_mps = 0.0;    ///< to the right [m/s]
};

/// The latest detection of one detector.
struct DetectionSample {
  double stamp_s = -std::numeric_limits<double>::infinity();  ///< the image's time [s]
  bool found = false;
};

struct MissionInput {
  double time_s = 0.0;      ///< now [s]
  EstimateSample estimate;  ///< the latest estimate (its stamp tells its age)
  DetectionSample leds;     ///< the latest LED detection
  DetectionSample h;        ///< the latest H detection
  FlowSample flow;          ///< the latest flow velocity (none: stamp -inf)
};

struct MissionOutput {
  Phase phase = Phase::kIdle;
  std::string reason;            ///< why the last transition (or commit) happened
  bool changed = false;          ///< phase or reason changed at this step or by a request since
  double time_in_phase_s = 0.0;  ///< [s]
  unsigned go_arounds = 0;       ///< in this mission

  Camera camera = Camera::kFront;  ///< the camera this phase looks through
  CommandSource source = CommandSource::kMission;
  bool reset_controller = false;      ///< the source's controller must be reset before this step
  bool descend = false;               ///< landing controller: false hover (z_d = c), true land
  double hover_altitude_m = 1.0;      ///< c, for the landing controller [m]
  double commit_height_m = 0.26;      ///< for the landing controller [m]
  control::AttitudeSetpoint command;  ///< the command when source == kMission
  /// The altitude the mission's own command holds [m] (climb, search, go-around); NaN otherwise.
  double altitude_target_m = std::numeric_limits<double>::quiet_NaN();

  bool send_takeoff = false;    ///< call the platform's takeoff now
  bool send_land = false;       ///< call the platform's land now
  bool estimate_stale = false;  ///< in flight with a stale estimate: the hover command applies
};

class MissionStateMachine {
 public:
  /// Throws std::invalid_argument naming the field when `params` is not valid.
  explicit MissionStateMachine(const MissionParams& params = MissionParams());

  const MissionParams& params() const { return params_; }
  /// The lean the velocity holds flew against the wind (VelocityHold::windLeanInLocal), as roll and
  /// pitch at the latest estimate's heading (zero before any hold): the approach and landing
  /// controllers' commands fly on top of it, so that the wind does not carry the drone off while
  /// they track the platform.
  control::AttitudeSetpoint windFeedforward() const;
  /// The lean that keeps pace with the deck (DeckVelocityEstimate::feedforwardLeanInLocal) as roll
  /// and pitch at the latest estimate's heading, in the phases the controllers fly (approach,
  /// hover, land until land is called); zero otherwise and before the deck's velocity is known.
  control::AttitudeSetpoint deckFeedforward() const;
  /// The lean the deck and wind feedforward keep together, in the level frame [rad].
  double feedforwardLeanRad() const;
  /// The deck's velocity as learnt so far.
  const DeckVelocityEstimate& deckVelocity() const { return deck_velocity_; }

  /// Starts a mission from idle; false (and `why`) in any other phase.
  bool requestStart(double time_s, std::string* why = nullptr);
  /// Aborts a mission in flight (-> aborted, hover where it is); false (and `why`) when idle,
  /// landed or already aborted.
  bool requestAbort(double time_s, std::string* why = nullptr);
  /// Back to idle from any phase, counters cleared.
  void requestReset(double time_s);

  /// One step: transitions, then the command to apply.
  MissionOutput step(const MissionInput& input);
  /// The controller that flew this step (the step's output's `source`), given the step's
  /// `input`, reports its stage done: the approach's l < 0 hands over to the hover
  /// ("switch_to_bottom_camera"), the landing's request commits while the H is in view and the
  /// estimate fresh ("land_requested"). True when that changed the phase or the reason (then the
  /// caller announces it; the next step's output does not again).
  bool controllerFinished(CommandSource source, const MissionInput& input);

  Phase phase() const { return phase_; }
  /// The camera the current phase looks through.
  Camera camera() const { return camera_; }
  const std::string& reason() const { return reason_; }
  unsigned goArounds() const { return go_arounds_; }

 private:
  // What a step's transition reads of its input, worked out once.
  struct Situation {
    double time_s = 0.0;
    bool estimate_fresh = false;  ///< the estimate is recent (stale_timeout_s)
    bool altitude_ok = false;     ///< and its altitude plausible
    double altitude_m = 0.0;
    bool below_commit = false;    ///< a plausible altitude at or below commit_height_m
    bool h_fresh = false;         ///< an H detection is recent
    bool position_fresh = false;  ///< a recent estimate with a valid position
    double time_in_phase_s = 0.0;
  };
  Situation situation(const MissionInput& in, bool estimate_fresh) const;
  void enter(Phase phase, const std::string& reason, double time_s);
  void commit(const std::string& reason, double time_s);
  void transition(const MissionInput& in, bool estimate_fresh);
  void transitionFromHover(const MissionInput& in, const Situation& now);
  void transitionFromLand(const MissionInput& in, const Situation& now);
  void transitionFromGoAround(const Situation& now);
  void commandForPhase(const MissionInput& in, bool estimate_fresh, MissionOutput* out);
  void sendLandIfDue(double time_s, MissionOutput* out);
  /// Committed, land not yet called, and the estimate good enough to fly on down on.
  bool fliesDownToLandCall(const MissionInput& in, bool estimate_fresh) const;
  bool fresh(const DetectionSample& sample, double time_s) const;
  /// `stamp_s` at most `timeout_s` old at `time_s` and not from the future (see
  /// future_tolerance_s); false for non-finite values.
  bool recent(double stamp_s, double time_s, double timeout_s) const;
  /// The estimate's altitude is valid and within the plausible range.
  bool altitudePlausible(const EstimateSample& estimate) const;
  double unseenFor(double last_seen_s, double time_s) const;
  /// True once the altitude has been invalid for altitude_lost_timeout_s in the phases it is
  /// watched in (climb to go-around, not committed); keeps the time it went.
  bool altitudeLost(bool altitude_ok, double time_s);
  void goAroundOrSafeEnd(double time_s);
  double altitudeHold(double target_m, const MissionInput& in, bool estimate_fresh);
  /// The mission's own command in flight: roll and pitch from the velocity hold when the flow
  /// velocity and the attitude are fresh.
  void holdVelocity(const MissionInput& in, MissionOutput* out);
  bool inFlight() const;

  /// The search altitude `time_in_search_s` into the current search: one climb step higher for
  /// each full turn's worth of searching in this mission, all searches together.
  double searchAltitude(double time_in_search_s) const;
  /// The search's command: the turn in place, or the area's pattern once it is due.
  void searchCommand(const MissionInput& in, bool estimate_fresh, MissionOutput* out);
  /// The area's pattern can be flown: the hold on, the flow and the heading fresh.
  bool canFlyPattern(const MissionInput& in, bool estimate_fresh) const;
  bool velocityHoldOn() const;
  /// Learns the deck's velocity from a new estimate of the approach stage and the latest flow.
  void learnDeckVelocity(const MissionInput& in, bool estimate_fresh);
  /// Keeps where a fresh estimate of the approach stage places the deck, for a pursuit.
  void fixDeckPosition(const MissionInput& in, bool estimate_fresh);

  MissionParams params_;
  /// Seconds spent searching in this mission before the current search, over all searches [s].
  /// The search widens with it, so a search after losing the LEDs resumes at least as high as
  /// the one that found them, and short searches that keep finding the LEDs at the edge of the
  /// view, then losing them, add up to a climb: the platform is farther than the camera sees
  /// well from this altitude.
  double searched_s_ = 0.0;
  control::VelocityHold velocity_hold_;
  FlowOdometry odometry_;  // the drone's position over the ground, for the area's pattern
  AreaSearch area_search_;
  DeckPursuit deck_pursuit_;
  /// Where the approach last placed the deck, in the odometry's frame [m], and when [s].
  Eigen::Vector2d last_deck_local_m_ = Eigen::Vector2d::Zero();
  double last_deck_fix_s_ = -std::numeric_limits<double>::infinity();
  DeckVelocityEstimate deck_velocity_;
  double deck_velocity_stamp_s_ = -std::numeric_limits<double>::infinity();   // last learnt from
  double approach_track_since_s_ = std::numeric_limits<double>::quiet_NaN();  // the LEDs' track
  /// The velocity over the ground the hold flies toward (the area's pattern) [m/s].
  Eigen::Vector2d hold_target_local_mps_ = Eigen::Vector2d::Zero();
  bool area_exhausted_ = false;  // the pattern came home without the LEDs
  bool holding_velocity_ = false;
  bool held_velocity_ = false;  // a hold has run: its integral is the wind's lean
  double last_yaw_rad_ = 0.0;   // the latest fresh estimate's heading [rad]
  double last_hold_s_ = 0.0;
  control::Pid altitude_hold_;

  Phase phase_ = Phase::kIdle;
  Camera camera_ = Camera::kFront;
  std::string reason_ = "initial";
  double phase_entry_s_ = 0.0;
  bool changed_ = true;
  bool reset_controller_ = false;
  unsigned go_arounds_ = 0;
  bool safe_end_active_ = false;

  double last_step_s_ = std::numeric_limits<double>::quiet_NaN();
  double last_leds_seen_s_ = -std::numeric_limits<double>::infinity();
  double last_h_seen_s_ = -std::numeric_limits<double>::infinity();
  double settled_since_s_ = std::numeric_limits<double>::quiet_NaN();
  double at_altitude_since_s_ = std::numeric_limits<double>::quiet_NaN();
  double altitude_lost_since_s_ = std::numeric_limits<double>::quiet_NaN();  // NaN: it is valid
  double last_takeoff_sent_s_ = -std::numeric_limits<double>::infinity();
  double last_land_sent_s_ = -std::numeric_limits<double>::infinity();
  bool committed_ = false;
  double committed_s_ = 0.0;
  bool land_called_ = false;  // land sent since the commit (or in the safe end)
  double land_called_s_ = 0.0;
};

}  // namespace mission
}  // namespace deck_landing
