# 'H'-sign detection in one bottom-camera frame (paper Sec. 5.1). Published for every frame, found or not.
Header header               # stamp: the image's stamp; frame_id: the image's optical frame

bool found                  # true when a whole H (any common design, dark or light) is in the frame;
                            # an H cut by the image border is not reported
float64 u                   # centre of the H's outer rectangle (its image under perspective), column
                            # [px] (image frame I)
float64 v                   # the same, row [px] (image frame I)
float64 angle               # gamma [rad]: angle from the image's v axis (-x_B) to the H's vertical axis
                            # (its bars), positive toward +u (+y_B), in (-pi/2, pi/2]. The H is
                            # symmetric, so gamma + pi is equally valid: this is the raw angle and
                            # the estimator chooses between the two (paper Sec. 5.2, Eq. 24).
float64 match_score         # cv::matchShapes distance to the configured reference H (lower is more
                            # similar): informative, not a gate (the H is told by its shape)
float64 contour_area        # area of the matched contour [px^2]
float64 rect_length         # the rectangle's side along the H's vertical axis [px]
float64 rect_width          # the rectangle's side across the H's vertical axis [px]
