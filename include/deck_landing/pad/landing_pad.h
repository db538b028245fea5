// The landing pad of the paper's deck emulator (Sec. 2.1.2, Figs. 1, 12 and 15): a white square
// plate with a black 'H' at its centre and four red LEDs at the H's corners. One description, used
// by the simulator to draw the pad, by the H detector's reference image (data/h_reference.png) and
// by the LED detector's pattern check.
//
// Pad coordinates are metres in the plate's plane, origin at the H centre: x along the H's vertical
// axis (the direction of its two bars), y across it. The pad's set angle delta (Eq. 24) is the
// angle from north to +x.
//
// ROS-free: Eigen, OpenCV and std only.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace deck_landing {
namespace pad {

struct LandingPad {
  double plate_size_m = 0.60;         ///< side of the square plate [m] (Sec. 3.1: 60 cm)
  double h_length_m = 0.12;           ///< the H along its vertical axis (bar length) [m]
  double h_width_m = 0.08;            ///< the H across its vertical axis [m]
  double h_bar_width_m = 0.02;        ///< width of each of the two bars [m]
  double h_crossbar_height_m = 0.02;  ///< height of the crossbar, along x [m]
  double led_offset_m = 0.015;  ///< each LED sits this far outside the H's corner, in x and y [m]
  double led_radius_m = 0.008;  ///< radius of an LED's lit disc [m]

  /// True when the sizes are finite, positive and fit together (bars narrower than half the H,
  /// the LEDs on the plate); otherwise false and `why` names the field.
  bool isValid(std::string* why = nullptr) const;

  /// The H's outline: 12 vertices, counter-clockwise seen from above with x up and y right in a
  /// drawing, in pad coordinates [m].
  std::vector<Eigen::Vector2d> hOutline() const;

  /// Centres of the four LEDs in pad coordinates [m], in the order (+x,+y), (+x,-y), (-x,-y),
  /// (-x,+y).
  std::array<Eigen::Vector2d, 4> ledCentres() const;

  /// Side lengths of the LED rectangle [m]: along x and along y.
  Eigen::Vector2d ledRectangleSize() const;
};

/// A binary reference image of the H (black H, value 0, on white, 255), the H's axis vertical in
/// the image, `pixels_per_metre` scale, `margin_px` of white around it (paper Fig. 15).
cv::Mat renderHReference(const LandingPad& pad, double pixels_per_metre, int margin_px);

}  // namespace pad
}  // namespace deck_landing
