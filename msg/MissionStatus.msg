# The mission state machine's phase (paper Figs. 14 and 20). Published on every transition and at a
# steady rate.
Header header

uint8 PHASE_IDLE = 0        # on the ground, waiting for a start
uint8 PHASE_TAKEOFF = 1     # taking off
uint8 PHASE_CLIMB = 2       # climbing to the search altitude (2 m)
uint8 PHASE_SEARCH = 3      # yawing in place until the LEDs are found
uint8 PHASE_APPROACH = 4    # flying toward the LEDs with the approach controller
uint8 PHASE_HOVER = 5       # holding over the H with the landing controller
uint8 PHASE_LAND = 6        # descending over the H (altitude planner z_d = c - q t)
uint8 PHASE_GO_AROUND = 7   # H lost above the commit height: climbing back to hover height
uint8 PHASE_LANDED = 8      # on the deck, rotors off
uint8 PHASE_ABORTED = 9     # stopped by request or after too many go-arounds (see reason)
uint8 phase
string phase_name           # the phase as text, e.g. "approach"

float64 time_in_phase       # [s] since the last transition
string active_controller    # name of the controller plugin in use ("" when none)
string reason               # why the last transition happened, e.g. "leds_found", "h_lost"
uint32 go_arounds           # go-arounds so far in this mission
