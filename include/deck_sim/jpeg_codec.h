// JPEG compression of a rendered frame and its decoding, in memory, through libjpeg-turbo: the
// video channel's compression artefacts (renderer.h, ImageEffects::jpeg_quality).
//
// libjpeg directly, not cv::imencode: OpenCV's imgcodecs pulls in GDAL, GDCM and about a hundred
// more libraries, which cost every process that links it about 38 MB of memory and 0.1 s of
// start-up (docs/building-and-testing.md, "Memory"). The settings are OpenCV's (libjpeg's defaults:
// 4:2:0 chroma, no optimised Huffman tables, the integer DCT), so the pixels are those of imencode
// and imdecode at the same quality.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace deck_sim {

class JpegCodec {
 public:
  /// Compresses the 8-bit BGR image `bgr` at `quality` (1-100) and decodes it into `*out`
  /// (reallocated only when its size or type differs; `out` may be `&bgr`). Returns false with
  /// `*why` set on a bad input or when libjpeg reports an error.
  bool roundTrip(const cv::Mat& bgr, int quality, cv::Mat* out, std::string* why = nullptr);

  /// The compressed bytes of the last roundTrip.
  const std::vector<unsigned char>& bytes() const { return bytes_; }

 private:
  std::vector<unsigned char> bytes_;
};

}  // namespace deck_sim
