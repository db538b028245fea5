"""Frame conversions and error statistics shared by the trial recorder, the demo and the campaign.

Conventions are the paper's (Sec. 2.2) and the package's (docs/design.md, Frames):
  N  east-north-up, L north-east-down at the drone, B x forward, y right, z down.
Ground truth comes as poses in N (the simulator's Vicon analogue); the estimate is the H centre
relative to the drone in L and the Euler angles of B relative to L (Eq. 6).
"""
import math
import os

import numpy as np
import yaml

# C_L^N of Eq. 5: a vector in L (north, east, down) to N (east, north, up).
C_L_N = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])


def wrap(angle):
    """Angle wrapped to (-pi, pi]."""
    wrapped = math.remainder(angle, 2.0 * math.pi)
    return math.pi if wrapped <= -math.pi else wrapped


def wrap_array(angles):
    """Angles (an array) wrapped to [-pi, pi), element by element: wrap() for whole columns."""
    return (np.asarray(angles) + np.pi) % (2.0 * np.pi) - np.pi


def quaternion_to_matrix(x, y, z, w):
    """Rotation matrix of a unit quaternion (x, y, z, w)."""
    n = math.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x / n, y / n, z / n, w / n
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def euler_from_body_to_local(c):
    """(roll, pitch, yaw) of Eq. 6 from C_B^L."""
    pitch = -math.asin(max(-1.0, min(1.0, c[2, 0])))
    roll = math.atan2(c[2, 1], c[2, 2])
    yaw = math.atan2(c[1, 0], c[0, 0])
    return roll, pitch, yaw


def truth_in_local(drone_position_n, drone_rotation_b_n, h_centre_n):
    """The estimator's quantities from ground truth.

    drone_position_n: the drone's (bottom-camera lens's) position in N [m]
    drone_rotation_b_n: C_B^N, the body frame's rotation in N
    h_centre_n: the H centre's position in N [m]
    Returns (x_l, y_l, z_l, roll, pitch, yaw).
    """
    rel_local = C_L_N.T.dot(np.asarray(h_centre_n) - np.asarray(drone_position_n))
    roll, pitch, yaw = euler_from_body_to_local(C_L_N.T.dot(drone_rotation_b_n))
    return rel_local[0], rel_local[1], rel_local[2], roll, pitch, yaw


def approach_heading_truth(drone_position_n, drone_rotation_b_n, platform_n):
    """Yaw of x_B relative to the line from the drone to the platform, positive clockwise seen from
    above (the platform to the left of x_B), as StateEstimate.approach_heading [rad]."""
    _, _, yaw = euler_from_body_to_local(C_L_N.T.dot(drone_rotation_b_n))
    d = np.asarray(platform_n) - np.asarray(drone_position_n)
    bearing = math.atan2(d[0], d[1])  # from north, clockwise: atan2(east, north)
    return wrap(yaw - bearing)


# A landing succeeds when the mission ends landed with the drone at rest on the 60 cm plate: its
# centre within the plate's half size of the plate's centre, its height above the deck below
# RESTING_HEIGHT_M. The two numbers are config/landing_success.yaml's, which the closed-loop
# rostests read too.
def _landing_success_limits():
    here = os.path.dirname(os.path.realpath(__file__))
    # The repository's scripts/ (devel space), or an install's lib/deck_landing/.
    candidates = [os.path.join(here, os.pardir, "config"),
                  os.path.join(here, os.pardir, os.pardir, "share", "deck_landing", "config")]
    for config in candidates:
        path = os.path.join(config, "landing_success.yaml")
        if os.path.exists(path):
            with open(path) as f:
                limits = yaml.safe_load(f)
            return float(limits["plate_half_size_m"]), float(limits["resting_height_m"])
    raise FileNotFoundError("deck_landing_metrics: no config/landing_success.yaml beside " + here)


PLATE_HALF_SIZE_M, RESTING_HEIGHT_M = _landing_success_limits()


def landing_succeeded(status, drone_minus_deck_m):
    """The one definition of a successful landing, used by the campaign, the demo and the trial
    recorder's trial.json: `status` is the trial's ("landed" or another), `drone_minus_deck_m`
    the drone's position less the plate centre's in N at the end (x, y, z) [m], None unknown."""
    if status != "landed" or drone_minus_deck_m is None:
        return False
    dx, dy, dz = (float(v) for v in drone_minus_deck_m)
    return abs(dz) < RESTING_HEIGHT_M and math.hypot(dx, dy) < PLATE_HALF_SIZE_M


def stats(values):
    """mean, std and max absolute value of a sequence (NaN when empty)."""
    a = np.asarray(list(values), dtype=float)
    if a.size == 0:
        return {"mean": float("nan"), "std": float("nan"), "max_abs": float("nan"), "n": 0}
    return {"mean": float(a.mean()), "std": float(a.std()), "max_abs": float(np.abs(a).max()),
            "n": int(a.size)}
