#include "deck_sim/jpeg_codec.h"

#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <memory>

// jpeglib.h needs FILE and size_t declared first.
#include <jpeglib.h>

namespace deck_sim {

namespace {

// libjpeg's default error handler exits the process; this one jumps back to the call instead.
struct ErrorManager {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void onError(j_common_ptr info) {
  ErrorManager* errors = reinterpret_cast<ErrorManager*>(info->err);
  (*info->err->format_message)(info, errors->message);
  std::longjmp(errors->jump, 1);
}

// The two halves hold no object with a destructor between setjmp and longjmp: libjpeg's buffers
// are its own (jpeg_mem_dest's is freed here with free()).

bool compress(const cv::Mat& bgr, int quality, unsigned char** bytes, unsigned long* size,
              ErrorManager* errors) {
  jpeg_compress_struct info;
  info.err = jpeg_std_error(&errors->base);
  errors->base.error_exit = onError;
  if (setjmp(errors->jump)) {
    jpeg_destroy_compress(&info);
    return false;
  }
  jpeg_create_compress(&info);
  jpeg_mem_dest(&info, bytes, size);
  info.image_width = static_cast<JDIMENSION>(bgr.cols);
  info.image_height = static_cast<JDIMENSION>(bgr.rows);
  info.input_components = 3;
  info.in_color_space = JCS_EXT_BGR;  // libjpeg-turbo: OpenCV's byte order, no conversion pass
  jpeg_set_defaults(&info);
  jpeg_set_quality(&info, quality, TRUE);
  jpeg_start_compress(&info, TRUE);
  while (info.next_scanline < info.image_height) {
    JSAMPROW row =
        const_cast<JSAMPROW>(bgr.ptr<unsigned char>(static_cast<int>(info.next_scanline)));
    jpeg_write_scanlines(&info, &row, 1);
  }
  jpeg_finish_compress(&info);
  jpeg_destroy_compress(&info);
  return true;
}

bool decompress(const unsigned char* bytes, unsigned long size, cv::Mat* out,
                ErrorManager* errors) {
  jpeg_decompress_struct info;
  info.err = jpeg_std_error(&errors->base);
  errors->base.error_exit = onError;
  if (setjmp(errors->jump)) {
    jpeg_destroy_decompress(&info);
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, bytes, size);
  jpeg_read_header(&info, TRUE);
  info.out_color_space = JCS_EXT_BGR;
  jpeg_start_decompress(&info);
  // The caller made `out` the size of the image it compressed.
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = out->ptr<unsigned char>(static_cast<int>(info.output_scanline));
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return true;
}

}  // namespace

bool JpegCodec::roundTrip(const cv::Mat& bgr, int quality, cv::Mat* out, std::string* why) {
  auto failed = [why](const char* stage, const char* message) {
    if (why)
      *why = std::string("JPEG ") + stage + ": " + message;
    return false;
  };
  if (bgr.empty() || bgr.type() != CV_8UC3)
    return failed("input", "not an 8-bit BGR image");
  if (quality < 1 || quality > 100)
    return failed("input", "quality is not within 1-100");
  ErrorManager errors;
  unsigned char* encoded = nullptr;  // jpeg_mem_dest's buffer, freed with free()
  unsigned long encoded_size = 0;
  const bool compressed = compress(bgr, quality, &encoded, &encoded_size, &errors);
  const std::unique_ptr<unsigned char, decltype(&std::free)> owned(encoded, &std::free);
  if (!compressed)
    return failed("compression", errors.message);
  compressed_bytes_ = encoded_size;
  // Into `*out`'s own buffer, which others may share (`bgr` may be `*out`: it has been read).
  const int rows = bgr.rows, cols = bgr.cols;
  out->create(rows, cols, CV_8UC3);
  if (!decompress(encoded, encoded_size, out, &errors))
    return failed("decompression", errors.message);
  return true;
}

}  // namespace deck_sim
