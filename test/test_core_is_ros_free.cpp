// The core libraries are ROS-free: no source of theirs, nor any project header they include
// (followed transitively), includes a ROS header or a generated message header, or names ros::.
// CMake writes the core sources to DECK_LANDING_CORE_SOURCES_FILE and passes the include root.
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator)) {
    if (!part.empty())
      parts.push_back(part);
  }
  return parts;
}

bool readFile(const std::string& path, std::string* text) {
  std::ifstream file(path);
  if (!file)
    return false;
  std::stringstream buffer;
  buffer << file.rdbuf();
  *text = buffer.str();
  return true;
}

// Headers of ROS packages that must never reach the core.
const std::regex kRosInclude(
    R"re(#\s*include\s*[<"](ros|nodelet|pluginlib|tf2_ros|tf2_eigen|tf2_geometry_msgs|image_transport|cv_bridge|dynamic_reconfigure|std_msgs|sensor_msgs|geometry_msgs|nav_msgs|rosgraph_msgs|visualization_msgs)/)re");
const std::regex kProjectInclude(R"re(#\s*include\s*["<]((deck_landing|deck_sim)/[^">]+)[">])re");
const std::regex kRosNamespace(R"(\bros::)");

void check(const std::string& path, const std::string& include_root, std::set<std::string>* seen,
           std::vector<std::string>* problems) {
  if (!seen->insert(path).second)
    return;
  std::string text;
  if (!readFile(path, &text)) {
    problems->push_back(path + ": cannot be read (a generated message header?)");
    return;
  }
  if (std::regex_search(text, kRosInclude))
    problems->push_back(path + ": includes a ROS header");
  if (std::regex_search(text, kRosNamespace))
    problems->push_back(path + ": names ros::");
  for (std::sregex_iterator it(text.begin(), text.end(), kProjectInclude), end; it != end; ++it) {
    check(include_root + "/" + (*it)[1].str(), include_root, seen, problems);
  }
}

}  // namespace

TEST(CoreIsRosFree, NoRosHeaderReachesACoreLibrary) {
  std::string listing;
  ASSERT_TRUE(readFile(DECK_LANDING_CORE_SOURCES_FILE, &listing)) << DECK_LANDING_CORE_SOURCES_FILE;
  const std::vector<std::string> sources = split(listing, '\n');
  ASSERT_FALSE(sources.empty());
  std::set<std::string> seen;
  std::vector<std::string> problems;
  for (const std::string& source : sources)
    check(source, DECK_LANDING_INCLUDE_ROOT, &seen, &problems);
  for (const std::string& problem : problems)
    ADD_FAILURE() << problem;
  // `seen` holds the sources and the project headers reached from them: none beyond the sources
  // means the include walk followed nothing, and the check above proved nothing about headers.
  EXPECT_GT(seen.size(), sources.size()) << "no project header was followed from the sources";
}

// The walk itself: a ROS header two includes away from a source is found, and so is one reached
// through an angle-bracket project include.
TEST(CoreIsRosFree, TheWalkFindsARosHeaderIncludedIndirectly) {
  const std::string root = testing::TempDir() + "core_is_ros_free_include";
  const std::string dir = root + "/deck_landing/fake";
  std::filesystem::create_directories(dir);
  const auto write = [](const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
  };
  write(dir + "/inner.h", "#pragma once\n#include <sensor_msgs/Image.h>\n");
  write(dir + "/outer.h", "#pragma once\n#include <deck_landing/fake/inner.h>\n");
  write(dir + "/clean.h", "#pragma once\n#include <vector>\n");
  write(root + "/core.cpp", "#include \"deck_landing/fake/outer.h\"\n");
  write(root + "/clean.cpp", "#include \"deck_landing/fake/clean.h\"\n");

  std::set<std::string> seen;
  std::vector<std::string> problems;
  check(root + "/core.cpp", root, &seen, &problems);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], dir + "/inner.h: includes a ROS header");
  EXPECT_EQ(seen.size(), 3u);

  problems.clear();
  check(root + "/clean.cpp", root, &seen, &problems);
  EXPECT_TRUE(problems.empty());
}

TEST(CoreIsRosFree, TheCheckCatchesARosInclude) {
  // The check itself must be able to fail.
  EXPECT_TRUE(std::regex_search(std::string("#include <ros/ros.h>"), kRosInclude));
  EXPECT_TRUE(std::regex_search(std::string("#include \"sensor_msgs/Image.h\""), kRosInclude));
  EXPECT_TRUE(std::regex_search(std::string("ros::Time now;"), kRosNamespace));
  EXPECT_FALSE(std::regex_search(std::string("#include <Eigen/Core>"), kRosInclude));
  EXPECT_FALSE(std::regex_search(std::string("micros::x"), kRosNamespace));
}
