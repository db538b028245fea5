// The H detector on real photographs: ../shared/data/real-h-dev beside the repository (not part of
// it: the images may not be redistributed). Issue 13's bar: >= 90% of the images labelled
// h_visible=yes found with the centre within max(8 px, a quarter of the H's height), no detection
// on the h_visible=no images. Skipped, saying so, where the folder is absent.
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "deck_landing/vision/detector_eval.h"
#include "deck_landing/vision/h_sign_detector.h"

namespace dv = deck_landing::vision;

namespace {
const std::string kDevDir = DECK_LANDING_REAL_H_DEV_DIR;
const std::string kReference = std::string(DECK_LANDING_DATA_DIR) + "/h_reference.png";
}  // namespace

TEST(HSignDetectorRealDev, FindsTheRealHsAndNothingElse) {
  if (!std::filesystem::exists(kDevDir + "/labels.csv"))
    GTEST_SKIP() << "real-h-dev not found at " << kDevDir
                 << " (../shared/data/real-h-dev beside the repository): not tested";
  const std::vector<dv::HLabel> labels = dv::readHLabels(kDevDir + "/labels.csv");
  ASSERT_FALSE(labels.empty());
  dv::HSignDetector detector(kReference);
  const std::vector<dv::HOutcome> outcomes =
      dv::evaluateH(&detector, labels, kDevDir + "/images");
  const dv::HFigures f = dv::summarise(outcomes);
  std::string misses, false_detections;
  for (const std::string& name : f.misses)
    misses += " " + name;
  for (const std::string& name : f.false_detections)
    false_detections += " " + name;
  std::printf(
      "real-h-dev: %d/%d yes found (recall %.3f), precision %.3f, centre error median %.2f px, "
      "p95 %.2f px; partial %d/%d; misses:%s; false positives:%s\n",
      f.hits, f.positives, f.recall, f.precision, f.centre_median_px, f.centre_p95_px,
      f.partial_hits, f.partials, misses.c_str(), false_detections.c_str());
  EXPECT_EQ(f.unreadable, 0);
  EXPECT_GE(f.recall, 0.9) << "misses:" << misses;
  int negatives_found = 0;
  for (const dv::HOutcome& o : outcomes)
    negatives_found += o.label.visibility == dv::HVisibility::kNo && o.found;
  EXPECT_EQ(negatives_found, 0) << "false positives:" << false_detections;
  // A partly visible H is not found, or found at its centre: never elsewhere.
  EXPECT_EQ(f.false_positives, 0) << "false positives:" << false_detections;
}
