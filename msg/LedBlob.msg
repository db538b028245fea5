# One red blob found by the LED detector in the front camera image (image frame I: origin top-left,
# u along the 640-pixel side, v along the 360-pixel side).
float64 u     # blob centre, column [px]
float64 v     # blob centre, row [px]
float64 area  # blob area [px^2]
