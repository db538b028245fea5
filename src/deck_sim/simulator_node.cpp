// Standalone simulator: loads the deck_landing/Simulator nodelet in this process. Exits with 1 when
// a parameter or the scenario is bad (the message names it).
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nodelet/loader.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "simulator");
  nodelet::Loader loader;
  const nodelet::M_string remappings(ros::names::getRemappings().begin(),
                                     ros::names::getRemappings().end());
  const nodelet::V_string args(argv + 1, argv + argc);
  try {
    if (!loader.load(ros::this_node::getName(), "deck_landing/Simulator", remappings, args)) {
      ROS_FATAL("simulator: could not load the deck_landing/Simulator nodelet");
      return 1;
    }
  } catch (const std::exception& error) {
    ROS_FATAL("simulator: %s", error.what());
    return 1;
  }
  ros::spin();
  return 0;
}
