// The detect_image tool: one JSON line per image with the detection, on files and directories
// written from frames with known ground truth; errors for unreadable files and bad usage.
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <opencv2/imgcodecs.hpp>

#include "pad_renderer.h"

namespace vt = deck_landing::vision_test;
namespace fs = std::filesystem;

namespace {
struct ToolRun {
  int status = -1;
  std::vector<std::string> lines;
};

ToolRun runTool(const std::string& arguments) {
  ToolRun run;
  const std::string command = std::string(DETECT_IMAGE_PATH) + " " + arguments + " 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr)
    return run;
  char buffer[4096];
  while (fgets(buffer, sizeof(buffer), pipe) != nullptr) {
    std::string line(buffer);
    if (!line.empty() && line.back() == '\n')
      line.pop_back();
    run.lines.push_back(line);
  }
  const int raw = pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return run;
}

double number(const std::string& line, const std::string& key) {
  std::smatch match;
  const std::regex pattern("\"" + key + "\": (-?[0-9.]+)");
  if (!std::regex_search(line, match, pattern))
    return NAN;
  return std::stod(match[1].str());
}

class DetectImage : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) / "detect_image_test";
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  fs::path dir_;
};
}  // namespace

TEST_F(DetectImage, HOnADirectory) {
  vt::PadRenderer renderer;
  vt::Scene scene;
  scene.pad_centre_in_local_m = Eigen::Vector3d(0.1, 0.05, 0.9);
  scene.pad_yaw_rad = 1.0;
  cv::Mat image;
  const vt::GroundTruth truth = renderer.render(scene, &image);
  ASSERT_TRUE(cv::imwrite((dir_ / "a_pad.png").string(), image));
  scene.draw_pad = false;
  renderer.render(scene, &image);
  ASSERT_TRUE(cv::imwrite((dir_ / "b_background.png").string(), image));
  std::FILE* notes = std::fopen((dir_ / "notes.txt").c_str(), "w");
  std::fputs("not an image", notes);
  std::fclose(notes);

  const ToolRun run = runTool("--detector h " + dir_.string());
  EXPECT_EQ(run.status, 0);
  ASSERT_EQ(run.lines.size(), 2u);  // notes.txt is skipped
  EXPECT_NE(run.lines[0].find("a_pad.png"), std::string::npos);
  EXPECT_NE(run.lines[0].find("\"found\": true"), std::string::npos) << run.lines[0];
  EXPECT_NEAR(number(run.lines[0], "u"), truth.h_centre_px.x(), 0.5);
  EXPECT_NEAR(number(run.lines[0], "v"), truth.h_centre_px.y(), 0.5);
  EXPECT_NEAR(std::remainder(number(run.lines[0], "angle") - truth.h_angle_rad, M_PI), 0.0, 0.01);
  EXPECT_GE(number(run.lines[0], "time_ms"), 0.0);
  EXPECT_NE(run.lines[1].find("\"found\": false"), std::string::npos) << run.lines[1];
}

TEST_F(DetectImage, LedOnFilesInBothModes) {
  vt::PadRenderer renderer;
  vt::Scene scene;
  scene.camera = vt::Camera::kFront;
  scene.pad_centre_in_local_m = Eigen::Vector3d(1.2, 0.0, 2.0);
  cv::Mat image;
  const vt::GroundTruth truth = renderer.render(scene, &image);
  const std::string file = (dir_ / "front.png").string();
  ASSERT_TRUE(cv::imwrite(file, image));
  for (const std::string mode : {"pattern", "paper"}) {
    const ToolRun run = runTool("--detector led --mode " + mode + " " + file);
    EXPECT_EQ(run.status, 0);
    ASSERT_EQ(run.lines.size(), 1u);
    EXPECT_NEAR(number(run.lines[0], "u"), truth.h_centre_px.x(), 2.0) << mode;
    EXPECT_NEAR(number(run.lines[0], "v"), truth.h_centre_px.y(), 2.0) << mode;
    EXPECT_NE(run.lines[0].find("\"angle\": null"), std::string::npos);
  }
}

TEST_F(DetectImage, ErrorsAreReported) {
  const ToolRun missing = runTool("--detector h " + (dir_ / "missing.png").string());
  EXPECT_EQ(missing.status, 1);
  ASSERT_EQ(missing.lines.size(), 1u);
  EXPECT_NE(missing.lines[0].find("\"error\""), std::string::npos);
  EXPECT_EQ(runTool("").status, 2);
  EXPECT_EQ(runTool("--detector x file.png").status, 2);
  EXPECT_EQ(runTool("--detector h --reference /nonexistent/h.png file.png").status, 2);
}
