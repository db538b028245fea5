# deck_landing/HSignDetector (paper Sec. 5.1). Every key is also live-tunable (cfg/HSignDetector.cfg).
# reference_image: not set here; the default is $(find deck_landing)/data/h_reference.png. It gives
# match_score only: any common H is found (docs/vision.md).
threshold_mode: 1                 # first pass: 0 fixed (the paper's), 1 otsu (default), 2 adaptive
fixed_threshold: 100              # fixed mode: gray levels below this are H [gray level, 1-255]
adaptive_block_px: 151            # adaptive mode: neighbourhood side, odd [px]
adaptive_offset: 10.0             # adaptive mode: a pixel darker than mean - offset is H [gray level]
morph_kernel_px: 3                # first pass's de-noising opening, odd; 1 disables [px]
search_all_passes: true           # no H in the first pass: light H, local thresholds, line removal
min_contour_area_px: 40.0         # smaller contours cannot be the H [px^2] (a 15 px tall H is ~90)
max_contour_area_fraction: 0.5    # larger contours (over the frame's area) cannot be the H [-]
border_margin_px: 1               # a candidate this close to the image border is cut [px]
# What is still an H, measured in the H's plane (fractions of its own width or height):
min_bar_fraction: 0.06            # each bar's width over the H's width, least [-]
max_bar_fraction: 0.45            # ... most [-]
min_crossbar_fraction: 0.03       # the crossbar's height over the H's height, least [-]
max_crossbar_fraction: 0.42       # ... most [-]
max_crossbar_offset: 0.3          # crossbar centre from the H's middle over its height [-]
max_bar_ratio: 2.0                # wider bar over narrower [-]
min_aspect: 0.6                   # bar length over H width in the image (1.0-1.8 foreshortened) [-]
max_aspect: 2.8                   # [-]
max_shape_residual: 0.1           # largest corner distance from the H model over the H's size [-]
corner_noise_px: 1.0              # plus this over the H's size in the image (a small H's corners) [px]
track: true                       # look for the H around the last frames' first, whole frame if not there
track_min_age_frames: 2           # ... once found in this many frames in a row [frames]
track_full_search_every_frames: 10  # ... and the whole frame at least every this many frames [frames]
all_passes_every_frames_after_miss: 4  # after a frame without the H, every pass only this often [frames]
image_width: 0                    # until bottom_camera/camera_info gives the size, frames of another
image_height: 0                   # size are bad input [px]; 0: any size. Then camera_info's size.
reject_frozen_frames: true        # a frame with the previous frame's pixels under a new stamp (a
                                  # stuck camera) is answered not found, counted on ~frozen_frames
