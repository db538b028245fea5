// config/h_sign_detector.yaml and config/led_detector.yaml hold the detectors' defaults: every
// detector key is present, valid, and equal to the parameter struct's default, so the documented
// defaults cannot drift from the code.
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "deck_landing/vision/h_sign_detector.h"
#include "deck_landing/vision/led_detector.h"

namespace dv = deck_landing::vision;

namespace {
const std::string kConfig = DECK_LANDING_CONFIG_DIR;

std::set<std::string> keys(const YAML::Node& node) {
  std::set<std::string> names;
  for (const auto& entry : node)
    names.insert(entry.first.as<std::string>());
  return names;
}
}  // namespace

TEST(VisionConfig, HSignDetectorDefaults) {
  const YAML::Node c = YAML::LoadFile(kConfig + "/h_sign_detector.yaml");
  const dv::HSignDetectorParams d;
  EXPECT_EQ(c["threshold_mode"].as<int>(), static_cast<int>(d.threshold_mode));
  EXPECT_EQ(c["fixed_threshold"].as<int>(), d.fixed_threshold);
  EXPECT_EQ(c["adaptive_block_px"].as<int>(), d.adaptive_block_px);
  EXPECT_DOUBLE_EQ(c["adaptive_offset"].as<double>(), d.adaptive_offset);
  EXPECT_EQ(c["morph_kernel_px"].as<int>(), d.morph_kernel_px);
  EXPECT_DOUBLE_EQ(c["min_contour_area_px"].as<double>(), d.min_contour_area_px);
  EXPECT_DOUBLE_EQ(c["max_contour_area_fraction"].as<double>(), d.max_contour_area_fraction);
  EXPECT_EQ(c["search_all_passes"].as<bool>(), d.search_all_passes);
  EXPECT_EQ(c["border_margin_px"].as<int>(), d.border_margin_px);
  EXPECT_DOUBLE_EQ(c["min_bar_fraction"].as<double>(), d.shape.min_bar_fraction);
  EXPECT_DOUBLE_EQ(c["max_bar_fraction"].as<double>(), d.shape.max_bar_fraction);
  EXPECT_DOUBLE_EQ(c["min_crossbar_fraction"].as<double>(), d.shape.min_crossbar_fraction);
  EXPECT_DOUBLE_EQ(c["max_crossbar_fraction"].as<double>(), d.shape.max_crossbar_fraction);
  EXPECT_DOUBLE_EQ(c["max_crossbar_offset"].as<double>(), d.shape.max_crossbar_offset);
  EXPECT_DOUBLE_EQ(c["max_bar_ratio"].as<double>(), d.shape.max_bar_ratio);
  EXPECT_DOUBLE_EQ(c["min_aspect"].as<double>(), d.shape.min_aspect);
  EXPECT_DOUBLE_EQ(c["max_aspect"].as<double>(), d.shape.max_aspect);
  EXPECT_DOUBLE_EQ(c["max_shape_residual"].as<double>(), d.shape.max_residual);
  EXPECT_DOUBLE_EQ(c["corner_noise_px"].as<double>(), d.shape.corner_noise_px);
  EXPECT_EQ(c["track"].as<bool>(), d.track);
  EXPECT_EQ(c["track_min_age_frames"].as<int>(), d.track_min_age_frames);
  EXPECT_EQ(c["track_full_search_every_frames"].as<int>(), d.track_full_search_every_frames);
  EXPECT_EQ(c["image_width"].as<int>(), 0);  // any size: camera_info gives it
  EXPECT_EQ(c["image_height"].as<int>(), 0);
  EXPECT_TRUE(c["reject_frozen_frames"].as<bool>());  // the wrapper's default (detector_ros.h)
  EXPECT_EQ(keys(c).size(), 25u) << "a key without a check here";
}

// The one field list (visitFields()) and the YAML files agree both ways: every field is a key
// with the field's default, and every other key is one of the wrapper's own.
template <typename Params>
void expectFieldsMatch(const std::string& file, const std::set<std::string>& wrapper_keys) {
  const YAML::Node c = YAML::LoadFile(kConfig + "/" + file);
  Params defaults;
  std::set<std::string> fields;
  dv::ParamVisitor visit;
  visit.integer = [&](const std::string& key, int& value) {
    fields.insert(key);
    ASSERT_TRUE(c[key]) << file << ": no " << key;
    EXPECT_EQ(c[key].as<int>(), value) << key;
  };
  visit.real = [&](const std::string& key, double& value) {
    fields.insert(key);
    ASSERT_TRUE(c[key]) << file << ": no " << key;
    EXPECT_DOUBLE_EQ(c[key].as<double>(), value) << key;
  };
  visit.boolean = [&](const std::string& key, bool& value) {
    fields.insert(key);
    ASSERT_TRUE(c[key]) << file << ": no " << key;
    EXPECT_EQ(c[key].as<bool>(), value) << key;
  };
  dv::visitFields(defaults, visit);
  for (const std::string& key : keys(c))
    EXPECT_TRUE(fields.count(key) + wrapper_keys.count(key) == 1)
        << file << ": " << key << " is neither a field nor the wrapper's";
  for (const std::string& key : wrapper_keys)
    EXPECT_EQ(fields.count(key), 0u) << key << " is both";
}

TEST(VisionConfig, HSignDetectorFieldListIsTheFile) {
  expectFieldsMatch<dv::HSignDetectorParams>(
      "h_sign_detector.yaml", {"image_width", "image_height", "reject_frozen_frames"});
}

TEST(VisionConfig, LedDetectorFieldListIsTheFile) {
  expectFieldsMatch<dv::LedDetectorParams>(
      "led_detector.yaml", {"image_width", "image_height", "reject_frozen_frames"});
}

TEST(VisionConfig, LedDetectorDefaults) {
  const YAML::Node c = YAML::LoadFile(kConfig + "/led_detector.yaml");
  const dv::LedDetectorParams d;
  EXPECT_EQ(c["mode"].as<int>(), static_cast<int>(d.mode));
  EXPECT_EQ(c["red_min"].as<int>(), d.red_min);
  EXPECT_EQ(c["green_max"].as<int>(), d.green_max);
  EXPECT_EQ(c["blue_max"].as<int>(), d.blue_max);
  EXPECT_DOUBLE_EQ(c["min_blob_area_px"].as<double>(), d.min_blob_area_px);
  EXPECT_DOUBLE_EQ(c["max_blob_area_px"].as<double>(), d.max_blob_area_px);
  EXPECT_EQ(c["max_blobs"].as<int>(), d.max_blobs);
  EXPECT_DOUBLE_EQ(c["max_reprojection_error_px"].as<double>(), d.max_reprojection_error_px);
  EXPECT_DOUBLE_EQ(c["max_blob_area_ratio"].as<double>(), d.max_blob_area_ratio);
  EXPECT_DOUBLE_EQ(c["max_blob_size_fraction"].as<double>(), d.max_blob_size_fraction);
  EXPECT_DOUBLE_EQ(c["min_range_m"].as<double>(), d.min_range_m);
  EXPECT_DOUBLE_EQ(c["max_range_m"].as<double>(), d.max_range_m);
  EXPECT_EQ(c["track"].as<bool>(), d.track);
  EXPECT_EQ(c["track_min_age_frames"].as<int>(), d.track_min_age_frames);
  EXPECT_EQ(c["track_full_search_every_frames"].as<int>(), d.track_full_search_every_frames);
  EXPECT_EQ(c["image_width"].as<int>(), 640);
  EXPECT_EQ(c["image_height"].as<int>(), 360);
  EXPECT_TRUE(c["reject_frozen_frames"].as<bool>());
  EXPECT_EQ(keys(c).size(), 18u) << "a key without a check here";
}
