// Test support: the H detector's hard synthetic set. Independent of the simulator's renderer and of
// pad_renderer.h (which draw the project's own pad through the project's camera models): here a pad
// design of any common H (bars 15-35% of its width, crossbar 10-30% of its height, off the middle,
// height/width 1.0-1.8), dark on light or light on dark, alone or in a ring, disc, square or
// hexagon, is drawn flat into a texture of its own, and the texture warped into a pinhole camera of
// random size and focal length, up to 40 degrees off nadir. Then lighting (gain, gradient, a shadow
// across the pad), seams and lines across the plate, motion blur or defocus, sensor noise and JPEG
// blocking (cv::imencode). Negatives draw another glyph (E F T I U N X + A L, serif I, rectangles,
// court markings) where the H would be. Every draw from the scene's seed.
#pragma once

#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

namespace deck_landing {
namespace vision_test {

/// What one generated frame shows.
struct HSceneTruth {
  bool has_h = false;        ///< an H (positives) or another glyph (negatives)
  cv::Point2d centre_px;     ///< image of the H's outer-rectangle centre [px]
  double angle_rad = 0.0;    ///< gamma of the H's bars, (-pi/2, pi/2] [rad]
  double height_px = 0.0;    ///< image length of the bars through the centre [px]
  double tilt_deg = 0.0;     ///< the plate's angle off the camera's axis [deg]
  std::string description;   ///< design, surround, glyph and effects, for failure messages
};

/// Draws scene `index` of the set with `seed` into `image` (BGR). `negative`: another glyph.
HSceneTruth generateHScene(std::uint64_t seed, int index, bool negative, cv::Mat* image);

}  // namespace vision_test
}  // namespace deck_landing
