// Test support: the "a bad parameter is rejected by name" check both detector tests make.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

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

}  // namespace vision_test
}  // namespace deck_landing
