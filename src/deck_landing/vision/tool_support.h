// What the command-line tools (detect_image, eval_detector) share: finding image files, the
// shipped reference H, and JSON text.
#pragma once

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace deck_landing {
namespace vision {
namespace tools {

/// `text` as a JSON string literal.
inline std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\u%04x", c);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

/// `value` as a JSON number (null when not finite).
inline std::string jsonNumber(double value) {
  if (!std::isfinite(value))
    return "null";
  char text[32];
  std::snprintf(text, sizeof(text), "%.4f", value);
  return text;
}

/// True for the image file extensions OpenCV reads here (png, jpg, jpeg, bmp, ppm, pgm, tif, tiff).
inline bool isImageFile(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  for (const char* known : {".png", ".jpg", ".jpeg", ".bmp", ".ppm", ".pgm", ".tif", ".tiff"})
    if (ext == known)
      return true;
  return false;
}

/// The files of `inputs`: a directory contributes its image files, sorted; a file itself.
inline std::vector<std::string> imageFiles(const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const std::string& input : inputs) {
    std::error_code error;
    if (fs::is_directory(input, error)) {
      std::vector<std::string> found;
      for (const fs::directory_entry& entry : fs::directory_iterator(input, error))
        if (entry.is_regular_file() && isImageFile(entry.path()))
          found.push_back(entry.path().string());
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else {
      files.push_back(input);
    }
  }
  return files;
}

/// data/h_reference.png from the source tree, else from the install tree.
inline std::string defaultReference(const std::string& source_data_dir,
                                    const std::string& install_data_dir) {
  namespace fs = std::filesystem;
  for (const std::string& dir : {source_data_dir, install_data_dir}) {
    const fs::path candidate = fs::path(dir) / "h_reference.png";
    if (fs::exists(candidate))
      return candidate.string();
  }
  return (fs::path(install_data_dir) / "h_reference.png").string();
}

}  // namespace tools
}  // namespace vision
}  // namespace deck_landing
