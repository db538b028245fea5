# deck_landing/LedDetector (paper Sec. 4.2). Every key but the image size is live-tunable
# (cfg/LedDetector.cfg). The camera model is the front camera's default (geometry/front_camera.h).
mode: 1                           # 0 paper (centroid of all red pixels), 1 pattern (default)
red_min: 150                      # a red pixel has R above this [0-255] (paper: 150)
green_max: 80                     # and G below this [0-255] (paper: 80)
blue_max: 80                      # and B below this [0-255] (paper: 80)
min_blob_area_px: 1.0             # smaller red blobs are noise [px^2]
max_blob_area_px: 5000.0          # larger red blobs are not an LED [px^2]
max_blobs: 10                     # pattern: only the largest blobs are grouped, 4-12 [-]
max_reprojection_error_px: 1.0    # pattern: largest residual of the four blobs against the best
                                  # pose of the LED rectangle; score 1 [px]
max_blob_area_ratio: 8.0          # pattern: largest over smallest blob of a group [-]
max_blob_size_fraction: 0.6       # pattern: blob diameter over the group's shortest side [-]
min_range_m: 0.3                  # pattern: nearest plausible distance to the pad [m]
max_range_m: 15.0                 # pattern: farthest plausible distance to the pad [m]
track: true                       # pattern: look for the LEDs around the last frames' first, whole frame if not there
track_min_age_frames: 2           # ... once matched in this many frames in a row [frames]
track_full_search_every_frames: 10  # ... and the whole frame at least every this many frames [frames]
image_width: 640                  # frames of another width are rejected as bad input [px]
image_height: 360                 # frames of another height are rejected as bad input [px]
reject_frozen_frames: true        # a frame with the previous frame's pixels under a new stamp (a
                                  # stuck camera) is answered not found, counted on ~frozen_frames
