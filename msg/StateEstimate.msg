# The shared estimator's output (paper Secs. 4.3 and 5.2), one message from first sight of the LEDs
# to touchdown. Positions are those of the H centre relative to the drone, in the local frame L
# (origin at the bottom camera's lens, x north, y east, z down; Sec. 2.2). Angles are the drone's
# Euler angles, B relative to L (Eq. 6).
Header header               # stamp: the time the estimate refers to; frame_id: "L"

uint8 STAGE_NONE = 0        # nothing estimated yet (no LEDs, no H)
uint8 STAGE_APPROACH = 1    # front camera: heading and horizontal distance from the LEDs (Sec. 4.3)
uint8 STAGE_LANDING = 2     # bottom camera: KF1 and KF2 (Sec. 5.2)
uint8 stage

float64 x_l                 # H centre relative to the drone, north [m] (frame L)
float64 y_l                 # H centre relative to the drone, east [m] (frame L)
float64 z_l                 # H centre relative to the drone, down [m] (frame L): the height above the deck
float64 vx_l                # rate of change of x_l [m/s]
float64 vy_l                # rate of change of y_l [m/s]
float64 vz_l                # rate of change of z_l [m/s]
float64 roll                # phi [rad]
float64 pitch               # theta [rad]
float64 yaw                 # psi [rad]: heading of x_B from north (x_L), positive clockwise seen from above

# Covariance of (x_l, y_l, z_l, roll, pitch, yaw), row-major, in m^2, m*rad and rad^2.
float64[36] covariance

bool position_valid         # x_l and y_l (and their rates) are estimated (the H has been seen)
bool altitude_valid         # z_l is estimated (sonar)
bool attitude_valid         # roll and pitch are estimated (IMU)
bool yaw_valid              # yaw is estimated (from the H, Eq. 24)

# Approach stage (front camera, Sec. 4.3), valid while approach_valid is true.
bool approach_valid
float64 approach_heading    # [rad] yaw of x_B relative to the line from the drone to the platform,
                            # positive clockwise seen from above (platform to the left of x_B); Eq. 14
float64 approach_distance   # l [m]: horizontal distance to the platform along x_B; negative when the
                            # platform is behind the front camera's axis (the switch condition); Eqs. 15-19

# Deck heave (added by the estimator; the sonar sees the deck, so z_l moves with it). z_l + deck_heave
# is the drone's own altitude above the deck's mean level, vz_l + deck_heave_rate its climb rate: a
# hover controller can hold that without chasing the heave.
float64 deck_heave          # [m] the deck surface under the drone above its mean level (up positive)
float64 deck_heave_rate     # [m/s] its rate
