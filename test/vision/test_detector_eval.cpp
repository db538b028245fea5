// The evaluation behind eval_detector and the real-h-dev test: the label file format (quoted
// fields, columns in any order, errors naming the file and line) and the figures (hits within
// max(8 px, a quarter of the H's height), false positives on negatives and away from the H,
// partial images in neither recall nor misses, nearest-rank percentiles).
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "deck_landing/vision/detector_eval.h"

namespace dv = deck_landing::vision;

namespace {
std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

dv::HOutcome outcome(dv::HVisibility visibility, bool found, double error_px, double height_px,
                     const std::string& source = "a") {
  dv::HOutcome o;
  o.label.file = "f" + std::to_string(static_cast<int>(error_px * 10)) + ".jpg";
  o.label.source = source;
  o.label.visibility = visibility;
  o.label.height_px = height_px;
  o.found = found;
  o.centre_error_px = error_px;
  o.correct = found && visibility != dv::HVisibility::kNo &&
              error_px <= dv::centreTolerancePx(o.label);
  return o;
}
}  // namespace

TEST(DetectorEval, ReadsTheLabelFormat) {
  const std::string path = writeFile(
      "labels.csv",
      "notes,file,h_visible,center_u,center_v,h_height_px,source_repo,synthetic\n"
      "\"a note, with a comma and \"\"quotes\"\"\",one.jpg,yes,10.5,20,40,org/repo,no\n"
      "\"negative\",two.png,no,,,,org/other,\n"
      "x,three.jpg,partial,1,2,300,org/repo,yes\r\n");
  const std::vector<dv::HLabel> labels = dv::readHLabels(path);
  ASSERT_EQ(labels.size(), 3u);
  EXPECT_EQ(labels[0].file, "one.jpg");
  EXPECT_EQ(labels[0].source, "org/repo");
  EXPECT_EQ(labels[0].visibility, dv::HVisibility::kYes);
  EXPECT_DOUBLE_EQ(labels[0].centre_u_px, 10.5);
  EXPECT_DOUBLE_EQ(labels[0].height_px, 40.0);
  EXPECT_EQ(labels[1].visibility, dv::HVisibility::kNo);
  EXPECT_EQ(labels[2].visibility, dv::HVisibility::kPartial);
  EXPECT_TRUE(labels[2].synthetic);
  EXPECT_DOUBLE_EQ(dv::centreTolerancePx(labels[0]), 10.0);  // a quarter of 40 px
  EXPECT_DOUBLE_EQ(dv::centreTolerancePx(labels[1]), 8.0);   // at least 8 px
}

TEST(DetectorEval, BadLabelFilesNameTheProblem) {
  const auto message = [](const std::string& path) {
    try {
      dv::readHLabels(path);
    } catch (const std::runtime_error& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("/nonexistent/labels.csv").find("/nonexistent/labels.csv"), std::string::npos);
  const std::string no_column = writeFile("no_column.csv", "file,h_visible\none.jpg,yes\n");
  EXPECT_NE(message(no_column).find("source_repo"), std::string::npos);
  const std::string bad_value = writeFile(
      "bad_value.csv",
      "file,source_repo,h_visible,center_u,center_v,h_height_px\none.jpg,r,yes,ten,2,3\n");
  EXPECT_NE(message(bad_value).find("line 2"), std::string::npos) << message(bad_value);
  const std::string bad_visible = writeFile(
      "bad_visible.csv",
      "file,source_repo,h_visible,center_u,center_v,h_height_px\none.jpg,r,maybe,1,2,3\n");
  EXPECT_NE(message(bad_visible).find("maybe"), std::string::npos);
}

TEST(DetectorEval, Figures) {
  const std::vector<dv::HOutcome> outcomes = {
      outcome(dv::HVisibility::kYes, true, 1.0, 40),     // hit
      outcome(dv::HVisibility::kYes, true, 3.0, 40),     // hit
      outcome(dv::HVisibility::kYes, true, 12.0, 40),    // found away from the H: miss and FP
      outcome(dv::HVisibility::kYes, false, 0.0, 40),    // miss
      outcome(dv::HVisibility::kPartial, false, 0.0, 300),
      outcome(dv::HVisibility::kNo, true, 0.0, 0, "b"),  // FP
      outcome(dv::HVisibility::kNo, false, 0.0, 0, "b"),
  };
  const dv::HFigures f = dv::summarise(outcomes);
  EXPECT_EQ(f.positives, 4);
  EXPECT_EQ(f.partials, 1);
  EXPECT_EQ(f.negatives, 2);
  EXPECT_EQ(f.hits, 2);
  EXPECT_DOUBLE_EQ(f.recall, 0.5);
  EXPECT_EQ(f.false_positives, 2);
  EXPECT_DOUBLE_EQ(f.precision, 2.0 / 4.0);
  EXPECT_EQ(f.misses.size(), 2u);
  // Centre errors over the yes images found: 1, 3, 12.
  EXPECT_DOUBLE_EQ(f.centre_median_px, 3.0);
  EXPECT_DOUBLE_EQ(f.centre_p95_px, 12.0);
  const auto by_source = dv::summariseBySource(outcomes);
  ASSERT_EQ(by_source.size(), 2u);
  EXPECT_EQ(by_source.at("b").false_positives, 1);
  EXPECT_EQ(by_source.at("a").hits, 2);
}

TEST(DetectorEval, Percentile) {
  EXPECT_DOUBLE_EQ(dv::percentile({}, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(dv::percentile({5.0}, 0.95), 5.0);
  std::vector<double> twenty;
  for (int i = 1; i <= 20; ++i)
    twenty.push_back(i);
  EXPECT_DOUBLE_EQ(dv::percentile(twenty, 0.95), 19.0);  // nearest rank: ceil(0.95 * 20) = 19
  EXPECT_DOUBLE_EQ(dv::percentile(twenty, 0.5), 10.0);
}
