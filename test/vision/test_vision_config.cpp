// The detectors' one field lists (vision::fieldList for HSignDetectorParams and
// LedDetectorParams): config/h_sign_detector.yaml and config/led_detector.yaml hold exactly their
// fields, each with the struct's default, beside the wrapper's own keys, so that the documented
// defaults cannot drift from the code and a misspelt key in a file fails here; and every bound of
// the lists is what isValid() checks, naming the field. No roscore: the lists are plain data.
#include <cmath>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "../common/field_yaml_checks.h"
#include "deck_landing/vision/h_sign_detector.h"
#include "deck_landing/vision/led_detector.h"

namespace dv = deck_landing::vision;
namespace dp = deck_landing::params;
namespace field_yaml = deck_landing::field_yaml;
using Type = dp::Field::Type;

namespace {
const std::string kConfig = DECK_LANDING_CONFIG_DIR;
// The keys DetectorRos reads beside the detector's list (detector_ros.h).
const std::set<std::string> kWrapperKeys = {"image_width", "image_height", "reject_frozen_frames"};

// Each number of the list set outside its bounds (NaN for a real, one below the lowest for an
// integer) makes isValid() false, naming that field; returns how many were checked.
template <typename Params>
int expectEachBoundChecked() {
  const Params defaults;
  std::string why;
  EXPECT_TRUE(defaults.isValid(&why)) << why;
  Params sizing;
  const std::size_t count = dv::fieldList(sizing).size();
  int checked = 0;
  for (std::size_t i = 0; i < count; ++i) {
    Params p = defaults;
    const dp::Field field = dv::fieldList(p)[i];
    if (field.type == Type::kReal) {
      *field.real = NAN;
    } else if (field.type == Type::kInteger) {
      EXPECT_TRUE(std::isfinite(field.bounds.low)) << field.name;
      field.setInteger(static_cast<int>(field.bounds.low) - 1);
    } else {
      continue;
    }
    ++checked;
    EXPECT_FALSE(p.isValid(&why)) << field.name;
    EXPECT_EQ(why.rfind(field.name + " ", 0), 0u) << field.name << ": " << why;
  }
  return checked;
}

template <typename Params>
void expectUnitsAndDocs() {
  Params p;
  for (const dp::Field& field : dv::fieldList(p)) {
    const bool number = field.type == Type::kReal || field.type == Type::kInteger;
    EXPECT_EQ(std::string(field.unit).empty(), !number) << field.name;
    EXPECT_FALSE(std::string(field.doc).empty()) << field.name;
  }
}
}  // namespace

TEST(VisionConfig, HSignDetectorFileHoldsExactlyTheFieldsWithTheirDefaults) {
  const auto leaves = field_yaml::loadLeaves(kConfig + "/h_sign_detector.yaml");
  dv::HSignDetectorParams defaults;
  const std::set<std::string> names = field_yaml::expectHoldsExactly(
      leaves, dv::fieldList(defaults), kWrapperKeys, "h_sign_detector.yaml");
  EXPECT_EQ(names.size(), 26u);  // the list was read, not an empty one
  // Any size: camera_info gives it.
  EXPECT_EQ(leaves.at("image_width").as<int>(), 0);
  EXPECT_EQ(leaves.at("image_height").as<int>(), 0);
  EXPECT_TRUE(leaves.at("reject_frozen_frames").as<bool>());  // the wrapper's default
}

TEST(VisionConfig, LedDetectorFileHoldsExactlyTheFieldsWithTheirDefaults) {
  const auto leaves = field_yaml::loadLeaves(kConfig + "/led_detector.yaml");
  dv::LedDetectorParams defaults;
  const std::set<std::string> names = field_yaml::expectHoldsExactly(
      leaves, dv::fieldList(defaults), kWrapperKeys, "led_detector.yaml");
  EXPECT_EQ(names.size(), 18u);
  EXPECT_EQ(leaves.at("image_width").as<int>(), 640);  // the wrapper's default (detector_ros.h)
  EXPECT_EQ(leaves.at("image_height").as<int>(), 360);
  EXPECT_TRUE(leaves.at("reject_frozen_frames").as<bool>());
}

// The check itself: a file with a misspelt key beside the right ones, or without a field, fails.
TEST(VisionConfig, AMisspeltOrMissingKeyFailsTheFileCheck) {
  const auto shipped = field_yaml::loadLeaves(kConfig + "/led_detector.yaml");
  dv::LedDetectorParams defaults;
  const dp::FieldList list = dv::fieldList(defaults);
  auto misspelt = shipped;
  misspelt["red_minn"] = shipped.at("red_min");
  EXPECT_NONFATAL_FAILURE(field_yaml::expectHoldsExactly(misspelt, list, kWrapperKeys, "edited"),
                          "edited: red_minn is no field of the list");
  auto missing = shipped;
  missing.erase("red_min");
  EXPECT_NONFATAL_FAILURE(field_yaml::expectHoldsExactly(missing, list, kWrapperKeys, "edited"),
                          "edited has no red_min");
}

TEST(VisionConfig, EveryFieldHasAUnitOrIsNoNumber) {
  expectUnitsAndDocs<dv::HSignDetectorParams>();
  expectUnitsAndDocs<dv::LedDetectorParams>();
}

TEST(VisionConfig, EachBoundIsCheckedAndNamesItsField) {
  EXPECT_EQ(expectEachBoundChecked<dv::HSignDetectorParams>(), 21);  // all but the two booleans
  EXPECT_EQ(expectEachBoundChecked<dv::LedDetectorParams>(), 14);    // all but track
}

// The checks that relate fields, beyond the list's bounds, name their field too.
TEST(VisionConfig, TheRelationsNameTheirField) {
  std::string why;
  dv::HSignDetectorParams h;
  h.adaptive_block_px = 150;
  EXPECT_FALSE(h.isValid(&why));
  EXPECT_EQ(why, "adaptive_block_px must be odd");
  h = {};
  h.morph_kernel_px = 4;
  EXPECT_FALSE(h.isValid(&why));
  EXPECT_EQ(why, "morph_kernel_px must be odd");
  h = {};
  h.shape.min_aspect = 3.0;
  EXPECT_FALSE(h.isValid(&why));
  EXPECT_EQ(why, "min_aspect must be below max_aspect");
  h = {};
  h.shape.max_residual = 1.5;  // the parameter max_shape_residual
  EXPECT_FALSE(h.isValid(&why));
  EXPECT_EQ(why, "max_shape_residual must be within (0, 1]");

  dv::LedDetectorParams led;
  led.max_range_m = led.min_range_m;
  EXPECT_FALSE(led.isValid(&why));
  EXPECT_EQ(why, "max_range_m must be above min_range_m");
  led = {};
  led.max_blob_area_px = 0.5;
  EXPECT_FALSE(led.isValid(&why));
  EXPECT_EQ(why, "max_blob_area_px must not be below min_blob_area_px");
}

// An enumeration is a number in the files and in the cfg: the list reads and writes it as one.
TEST(VisionConfig, AnEnumerationIsItsNumber) {
  dv::HSignDetectorParams h;
  const dp::Field mode = dv::fieldList(h).front();
  ASSERT_EQ(mode.name, "threshold_mode");
  EXPECT_EQ(mode.type, Type::kInteger);
  EXPECT_EQ(mode.integerValue(), 1);
  mode.setInteger(2);
  EXPECT_EQ(h.threshold_mode, dv::ThresholdMode::kAdaptive);
  mode.setInteger(3);
  EXPECT_EQ(mode.problem(), "threshold_mode must be within [0, 2]");

  std::map<std::string, int> seen;
  dp::ParamVisitor visit;
  visit.integer = [&](const std::string& name, int& value) {
    ++seen[name];
    if (name == "mode")
      value = 0;
  };
  visit.real = [&](const std::string& name, double&) { ++seen[name]; };
  visit.boolean = [&](const std::string& name, bool&) { ++seen[name]; };
  dv::LedDetectorParams led;
  const dp::FieldList list = dv::fieldList(led);
  dp::visitFields(list, visit);
  EXPECT_EQ(seen.size(), list.size());
  EXPECT_EQ(led.mode, dv::LedMode::kPaper);
}
