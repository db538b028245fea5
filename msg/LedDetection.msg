# Red-LED detection in one front-camera frame (paper Sec. 4.2). Published for every frame, found or not.
Header header               # stamp: the image's stamp; frame_id: the image's optical frame

uint8 MODE_PAPER = 0        # the paper's rule: centroid of all pixels with R > 150, G < 80, B < 80
uint8 MODE_PATTERN = 1      # blobs, then the group that fits the pad's four-LED square
uint8 mode                  # which of the modes above produced this detection

bool found                  # true when (u, v) below is an estimate of the platform
float64 u                   # platform centroid, column [px] (image frame I)
float64 v                   # platform centroid, row [px] (image frame I)
deck_landing/LedBlob[] blobs  # the red blobs used for (u, v) (in paper mode: the red regions)
bool pattern_matched        # true when four blobs fit the pad's LED square; false for a partial fall-back
float64 score               # pattern mode: fit of the four blobs to a square, 0 (perfect) to 1 (threshold);
                            # paper mode: fraction of the image that is red [0, 1]
