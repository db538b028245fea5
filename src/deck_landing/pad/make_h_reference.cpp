// Writes the H detector's reference image (paper Fig. 15) from the pad description, so the pad the
// simulator draws and the reference the detector loads are one design.
//   make_h_reference OUTPUT.png [pixels_per_metre=2000] [margin_px=20]
#include <cstdlib>
#include <iostream>

#include <opencv2/imgcodecs.hpp>

#include "deck_landing/pad/landing_pad.h"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::cerr << "usage: make_h_reference OUTPUT.png [pixels_per_metre] [margin_px]\n";
    return 2;
  }
  const double pixels_per_metre = argc > 2 ? std::atof(argv[2]) : 2000.0;
  const int margin_px = argc > 3 ? std::atoi(argv[3]) : 20;
  const deck_landing::pad::LandingPad pad;
  std::string why;
  if (!pad.isValid(&why) || !(pixels_per_metre > 0.0) || margin_px < 1) {
    std::cerr << "make_h_reference: bad arguments " << why << "\n";
    return 2;
  }
  const cv::Mat image = deck_landing::pad::renderHReference(pad, pixels_per_metre, margin_px);
  if (!cv::imwrite(argv[1], image)) {
    std::cerr << "make_h_reference: cannot write " << argv[1] << "\n";
    return 1;
  }
  std::cout << "make_h_reference: wrote " << argv[1] << " (" << image.cols << "x" << image.rows
            << ")\n";
  return 0;
}
