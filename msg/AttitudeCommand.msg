# The four control channels of an AR.Drone-like quadrotor (paper Sec. 2.1.1, Eqs. 1-4).
# Angles follow the body frame B of the paper: x_B forward (front camera), y_B right, z_B down.
# The drone's inner loops track these set-points; the simulator saturates them to its limits.
Header header           # stamp: time the command was computed; frame_id: "B"

float64 roll            # u1 (Eq. 1): roll set-point phi [rad]; positive rolls right (about x_B), moves toward +y_B
float64 pitch           # u2 (Eq. 2): pitch set-point theta [rad]; positive is nose up (about y_B), moves toward -x_B
float64 yaw_rate        # u3 (Eq. 3): yaw-rate set-point psi_dot [rad/s]; positive turns right (about z_B, down)
float64 vertical_speed  # u4 (Eq. 4): vertical speed set-point z_dot [m/s]; positive climbs (altitude grows)
