// scene_markers: publishes the pad and the drone as frame-locked markers for rviz, latched, once
// (deck_landing/ros/scene_markers.h). The launch files start it beside rviz.
//
// Publishes  scene_markers  (visualization_msgs/MarkerArray, latched)
// Parameters (private, strings): ~deck_frame (deck), ~drone_frame (B_truth). Any other private
// parameter is an error naming it (exit 1).
#include <string>
#include <vector>

#include <ros/ros.h>

#include "deck_landing/ros/scene_markers.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "scene_markers");
  ros::NodeHandle nh, private_nh("~");
  deck_landing::SceneMarkerParams params;
  const std::string prefix = private_nh.getNamespace() + "/";
  std::vector<std::string> names;
  ros::param::getParamNames(names);
  for (const std::string& name : names) {
    if (name.rfind(prefix, 0) != 0)
      continue;
    const std::string key = name.substr(prefix.size());
    std::string* field = key == "deck_frame"    ? &params.deck_frame
                         : key == "drone_frame" ? &params.drone_frame
                                                : nullptr;
    if (field == nullptr || !private_nh.getParam(key, *field) || field->empty()) {
      ROS_FATAL("scene_markers: parameter ~%s is %s", key.c_str(),
                field == nullptr ? "unknown (known: deck_frame, drone_frame)"
                                 : "not a frame name (a non-empty string)");
      return 1;
    }
  }
  ros::Publisher pub = nh.advertise<visualization_msgs::MarkerArray>("scene_markers", 1, true);
  pub.publish(deck_landing::sceneMarkers(params));
  ros::spin();
  return 0;
}
