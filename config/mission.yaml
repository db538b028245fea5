# deck_landing/Mission: the mission state machine (see docs/control-and-mission.md). Load
# config/controllers.yaml into the same private namespace for the controllers' parameters.
approach_controller: deck_landing/PidApproachController  # plugin for the approach stage
landing_controller: deck_landing/PidLandingController    # plugin for hovering and landing
auto_start: false              # start at the first state estimate (else call ~start)
camera_switching: true         # publish camera_channel: one camera at a time, front until the approach
                               # ends, then bottom (the AR.Drone's video channel; Sec. 4.4.2)
status_rate_hz: 10.0           # mission_status also at this rate [Hz]
watchdog_rate_hz: 20.0         # stale-estimate check and hover command rate [Hz]
max_clock_lead_s: 5.0          # an estimate or detection stamped more than this ahead of this node's
                               # clock is rejected (counted on ~rejected_estimates) [s]; under load
                               # this process's /clock lags the stamps by seconds

search_altitude_m: 2.0         # climb to and search at [m] (Sec. 4.4.2)
hover_altitude_m: 1.0          # c of the altitude planner, and the go-around target [m]
commit_height_m: 0.26          # at or below, the H leaves the image: call land [m] (Fig. 29)
altitude_tolerance_m: 0.1      # "at" an altitude within this [m]
takeoff_altitude_m: 0.3        # airborne above this [m]
takeoff_timeout_s: 10.0        # not airborne by then: aborted [s]
search_yaw_rate_radps: 0.35    # yaw in place while searching, positive turns right [rad/s]
search_timeout_s: 0.0          # LEDs not found by then: aborted [s]; 0 searches forever
search_climb_step_m: 0.5       # after each full turn's worth of searching (all searches of the mission together), search this much higher [m]
                               # (the front camera sees at most one altitude ahead); 0 stays
max_search_altitude_m: 3.0     # ceiling of that widening search [m]
# Once the search has turned a full turn in place, it flies an expanding spiral about where it is,
# nose outward, still climbing a step per turn, and comes home (mission/area_search.h); home without
# the LEDs: aborted (search_area_exhausted) with the safe end. It needs the velocity hold below (and the flow); without
# it, or with the radius 0, the search turns in place.
area_search_radius_m: 8.0              # the area: a disc of this radius [m]
area_search_ring_spacing_m: 2.0        # the spiral widens this much per turn [m]
area_search_speed_mps: 0.8             # along the spiral and home, over the ground [m/s]
area_search_position_gain_per_s: 0.5   # velocity toward the pattern's point per m off it [1/s]
area_search_heading_gain_per_s: 1.0    # yaw rate per rad off the outward heading [1/s]
area_search_home_tolerance_m: 0.3      # home within this: the area is exhausted [m]
# A search that begins because the LEDs were lost in the approach first flies, at the ceiling, to
# where the deck was last seen, moved on at its learnt velocity (mission/deck_pursuit.h): a deck
# under way runs out of the front camera's view before the drone has its speed.
deck_pursuit_duration_s: 6.0           # at most this long, then the turn in place (0: never) [s]
deck_pursuit_position_gain_per_s: 1.0  # velocity toward the predicted deck per m off it [1/s]
deck_pursuit_max_speed_mps: 2.0        # over the ground at most [m/s]
deck_pursuit_heading_gain_per_s: 1.5   # yaw rate per rad off the deck's bearing [1/s]
deck_pursuit_min_track_s: 0.5          # only an LED track this long is pursued (a glimpse at the
                                       # view's far edge places the deck too poorly) [s]
deck_pursuit_min_deck_speed_mps: 0.25  # only a deck learnt to move this fast is pursued: a still
                                       # one is found again by the turn in place [m/s]
leds_lost_timeout_s: 0.5       # approach: LEDs unseen this long: search again [s]
h_lost_timeout_s: 0.5          # hover/land: H unseen this long above the commit height: go-around [s]
hover_tolerance_m: 0.1         # settled over the H within this horizontal offset [m]
hover_settle_s: 2.0            # settled this long: land [s]
land_drift_m: 0.3              # landing: this far off the H above the commit height: hover again [m]
reacquire_timeout_s: 3.0       # go-around: H unseen this long at hover altitude: search again [s]
max_go_arounds: 3              # go-arounds allowed per mission [count]
safe_end: hover                # after too many go-arounds: "hover" where it is, or "land" in place
land_in_place_speed_mps: 0.3   # safe_end land: descent speed until the commit height [m/s]
stale_timeout_s: 0.2           # estimate older than this: hover command [s]
detection_timeout_s: 0.3       # a detection older than this does not count [s]
future_tolerance_s: 0.1        # an estimate or detection stamped this much ahead of the step is not fresh [s]
min_plausible_altitude_m: -0.2 # an estimated height z_l outside [min, max] is no altitude: never
max_plausible_altitude_m: 10.0 # commits a landing or counts as touchdown [m] (the sonar reads 0.02-6 m)
takeoff_repeat_s: 1.0          # re-send takeoff this often until airborne [s]
land_repeat_s: 1.0             # re-send land this often until touchdown [s]
land_call_height_m: 0.12       # after the commit the landing controller flies on down to here, then calls
                               # land [m]; commit_height_m calls land at the commit (the paper)
land_call_timeout_s: 2.0       # committed: land is called by then at the latest [s]
land_call_min_lean_rad: 0.01   # ...and the controllers fly on down only while the deck and wind feedforward
                               # keep at least this lean; with less, land is called at the commit [rad]
touchdown_height_m: 0.08       # after land: at or below this is touched down [m]
touchdown_timeout_s: 5.0       # after land: landed by then at the latest [s]
altitude_lost_timeout_s: 10.0  # in flight, no valid altitude this long (sonar or IMU lost) ->
                               # aborted, hovering; longer than a 5 s link cut [s] (0: never)
max_tilt_rad: 0.35             # every command's |roll| and |pitch| saturated to this [rad] (20 deg)
max_yaw_rate_radps: 1.5        # and |yaw rate| to this [rad/s]
max_vertical_speed_mps: 1.0    # and |vertical speed| to this [m/s]
altitude_hold_kp: 1.0          # the mission's own altitude hold (climb, search, go-around): [m/s per m]
altitude_hold_ki: 0.0          # [m/s per m s]
altitude_hold_kd: 0.1          # [m/s per m/s]
altitude_hold_output_limit: 0.7  # |vertical speed| [m/s]
altitude_hold_integral_limit: 0.0  # [m/s]
altitude_hold_derivative_filter_s: 0.1  # [s]
# The mission's own commands in flight (climb, search, go-around, a landing in place) hold the drone
# still over the ground from the firmware's flow velocity (topic flow_velocity; control/velocity_hold.h);
# kp and ki both 0 turn the hold off (the commands fly level, as the paper's; launch argument
# velocity_hold:=false), and the area search with it (docs/control-and-mission.md)
velocity_hold_kp_rad_per_mps: 0.1  # lean per m/s of velocity [rad s/m]
velocity_hold_ki_rad_per_m: 0.15   # lean per m of drift since the hold began [rad/m]
velocity_hold_max_tilt_rad: 0.2    # bound on the lean [rad]
velocity_hold_yaw_jump_rad: 0.3    # a heading step above this is a re-fixed yaw, not a turn [rad]
velocity_hold_wind_time_constant_s: 0.7  # low-pass of the lean the holds fly: the wind's lean, on
                                   # top of which the approach and landing laws fly [s]
velocity_hold_wind_learning_max_speed_mps: 0.3  # a hold that begins faster [m/s] learns nothing
                                                # of the wind (it brakes a flight)
flow_timeout_s: 0.3                # a flow velocity older than this does not count [s]
# The deck's velocity over the ground, learnt in the approach from the flow and the LEDs' relative
# velocity (mission/deck_velocity.h): the approach and landing controllers fly on top of the lean
# that keeps pace with it; deck_velocity_feedforward_drag_per_s 0 turns that off.
deck_velocity_feedforward_drag_per_s: 0.58  # drag per unit mass [1/s] (tum_ardrone's AR.Drone)
deck_velocity_time_constant_s: 2.0          # low-pass after the first samples' mean [s]
deck_velocity_learn_beyond_m: 1.0           # learns while the platform is farther ahead [m]
deck_velocity_settle_s: 0.5                 # a younger LED track is not learnt from [s]
deck_velocity_min_learning_s: 1.0           # counts once learnt this long [s]
deck_velocity_max_speed_mps: 5.0            # a faster sample is a glitch [m/s]
