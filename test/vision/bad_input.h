// Test support: the bad-input checks both detector tests make (parameters rejected by name,
// images of the wrong type rejected).
#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace deck_landing {
namespace vision_test {

/// A parameter set that must be rejected, and the field its `why` must name.
template <typename Params>
struct BadParams {
  std::string field;
  Params params;
};

/// The default parameters with `member` set to `value`, rejected naming `field`.
template <typename Params, typename T, typename V>
BadParams<Params> badParams(const std::string& field, T Params::*member, V value) {
  Params params;
  params.*member = static_cast<T>(value);
  return {field, params};
}

/// Expects the default parameters to be valid and each of `cases` to be invalid with `why`
/// naming its field; `detector.setParams()` must throw on each and keep valid parameters.
template <typename Detector, typename Params>
void expectRejectedByName(Detector& detector, const std::vector<BadParams<Params>>& cases) {
  EXPECT_TRUE(Params{}.isValid());
  for (const BadParams<Params>& bad : cases) {
    std::string why;
    EXPECT_FALSE(bad.params.isValid(&why)) << bad.field;
    EXPECT_NE(why.find(bad.field), std::string::npos) << why;
    EXPECT_THROW(detector.setParams(bad.params), std::invalid_argument) << bad.field;
  }
  EXPECT_TRUE(detector.params().isValid());  // the old parameters stay
}

/// Expects `detector.detect()` to throw std::invalid_argument on an empty image and on a 640x360
/// image of each of the OpenCV `types` (CV_8UC1, ...).
template <typename Detector>
void expectRejectsImageTypes(Detector& detector, std::initializer_list<int> types) {
  typename Detector::Result result;
  EXPECT_THROW(detector.detect(cv::Mat(), &result), std::invalid_argument);
  for (int type : types) {
    EXPECT_THROW(detector.detect(cv::Mat(360, 640, type, cv::Scalar(0)), &result),
                 std::invalid_argument)
        << cv::typeToString(type);
  }
}

}  // namespace vision_test
}  // namespace deck_landing
