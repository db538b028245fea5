# deck_landing/HSignDetector (paper Sec. 5.1). Every key is also live-tunable (cfg/HSignDetector.cfg).
# reference_image: not set here; the default is $(find deck_landing)/data/h_reference.png.
threshold_mode: 1                 # binarisation: 0 fixed (the paper's), 1 otsu (default), 2 adaptive
fixed_threshold: 100              # fixed mode: gray levels below this are H [gray level, 1-255]
adaptive_block_px: 151            # adaptive mode: neighbourhood side, odd [px]
adaptive_offset: 10.0             # adaptive mode: a pixel darker than mean - offset is H [gray level]
morph_kernel_px: 3                # de-noising opening kernel side, odd; 1 disables [px]
min_contour_area_px: 150.0        # smaller contours cannot be the H [px^2] (2 m up the H is ~1100)
max_contour_area_fraction: 0.5    # larger contours (over the frame's area) cannot be the H [-]
match_threshold: 0.5              # cv::matchShapes (I1) distance to the reference for a match [-]
max_corner_error_fraction: 0.04   # largest corner residual of the H's homography fit over the H's
                                  # diagonal [-]; rejects 12-cornered clutter (E, X, +)
border_margin_px: 1               # a candidate this close to the image border is cut [px]
image_width: 640                  # frames of another width are rejected as bad input [px]
image_height: 360                 # frames of another height are rejected as bad input [px]
