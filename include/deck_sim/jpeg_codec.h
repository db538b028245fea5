// JPEG compression of a rendered frame and its decoding, in memory, through libjpeg-turbo: the
// video channel's compression artefacts (renderer.h, ImageEffects::jpeg_quality).
//
// libjpeg directly, not cv::imencode: OpenCV's imgcodecs pulls in GDAL, GDCM and about a hundred
// more libraries, which cost every process that links it about 38 MB of memory and 0.1 s of
// start-up (docs/building-and-testing.md, "Memory"). The settings are OpenCV's (libjpeg's defaults:
// 4:2:0 chroma, no optimised Huffman tables, the integer DCT), so the pixels are those of imencode
// and imdecode at the same quality.
#pragma once

#include <cstddef>
#include <string>

#include <opencv2/core.hpp>

namespace deck_sim {

class JpegCodec {
 public:
  /// Compresses the 8-bit BGR image `bgr` at `quality` (1-100) and decodes it into `*out`
  /// (reallocated only when its size or type differs; `out` may be `&bgr`). Returns false with
  /// `*why` set on a bad input or when libjpeg reports an error.
  bool roundTrip(const cv::Mat& bgr, int quality, cv::Mat* out, std::string* why = nullptr);

  /// The size of the last roundTrip's compressed image [bytes].
  std::size_t compressedBytes() const { return compressed_bytes_; }

 private:
  std::size_t compressed_bytes_ = 0;
};

}  // namespace deck_sim
