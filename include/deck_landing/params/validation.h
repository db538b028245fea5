// The small pieces every parameter struct's isValid(std::string* why) is written with: one
// definition instead of one per file.
//
// ROS-free: std only.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace deck_landing {
namespace params {

/// Sets `*why` (when given) to `text` and returns false: the failing branch of an isValid().
inline bool fail(std::string* why, const std::string& text) {
  if (why)
    *why = text;
  return false;
}

/// True for a finite value > 0 (false for NaN).
inline bool positiveFinite(double value) {
  return std::isfinite(value) && value > 0.0;
}

/// True for a finite value >= 0 (false for NaN).
inline bool nonNegativeFinite(double value) {
  return std::isfinite(value) && value >= 0.0;
}

/// Throws std::invalid_argument "<what>: <why>" when `params.isValid(&why)` is false: the check a
/// core's constructor or setter starts with, so that a bad set never replaces a good one.
template <typename Params>
void requireValid(const Params& params, const std::string& what) {
  std::string why;
  if (!params.isValid(&why))
    throw std::invalid_argument(what + ": " + why);
}

}  // namespace params
}  // namespace deck_landing
