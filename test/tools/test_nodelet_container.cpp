// rostest: nodelet_container loads its listed nodelets in-process with their private parameters
// in NAME/, serves the standard manager services, and exits 1 on an entry it cannot load.
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nodelet/NodeletList.h>
#include <nodelet/NodeletLoad.h>
#include <nodelet/NodeletUnload.h>
#include <ros/ros.h>
#include <tf2_ros/transform_listener.h>

#include "deck_landing/StateEstimate.h"

namespace {

// Calls `step` every 50 ms until `done` returns true or `timeout_s` of wall time has passed.
template <typename Step, typename Done>
bool waitFor(Step step, Done done, double timeout_s) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    step();
    ros::spinOnce();
    if (done())
      return true;
    ros::WallDuration(0.05).sleep();
  }
  return done();
}

std::vector<std::string> loadedNodelets() {
  nodelet::NodeletList list;
  if (!ros::service::call("container/list", list))
    return {};
  return list.response.nodelets;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// Publishes an estimate until tf has N -> body_frame (the broadcaster of that frame works).
bool broadcasts(const std::string& body_frame, double timeout_s) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<deck_landing::StateEstimate>("state_estimate", 10);
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  deck_landing::StateEstimate e;
  e.header.frame_id = "L";
  e.z_l = 1.0;
  e.position_valid = e.altitude_valid = e.attitude_valid = e.yaw_valid = true;
  return waitFor(
      [&] {
        e.header.stamp = ros::Time::now();
        pub.publish(e);
      },
      [&] { return buffer.canTransform("N", body_frame, ros::Time(0)); }, timeout_s);
}

}  // namespace

TEST(NodeletContainer, LoadsTheListedNodeletsWithTheirPrivateParameters) {
  ASSERT_TRUE(ros::service::waitForService("container/list", ros::Duration(20.0)));
  EXPECT_TRUE(contains(loadedNodelets(), "/vessel/frame_broadcaster"));
  // body_frame B_listed is set in /vessel/frame_broadcaster/ only.
  EXPECT_TRUE(broadcasts("B_listed", 20.0))
      << "no N -> B_listed: not loaded, or not its parameters";
}

TEST(NodeletContainer, TakesLoadAndUnloadRequestsLikeAManager) {
  ASSERT_TRUE(ros::service::waitForService("container/load_nodelet", ros::Duration(20.0)));
  nodelet::NodeletLoad load;
  load.request.name = ros::names::resolve("requested_broadcaster");
  load.request.type = "deck_landing/FrameBroadcaster";
  ASSERT_TRUE(ros::service::call("container/load_nodelet", load));
  EXPECT_TRUE(load.response.success);
  EXPECT_TRUE(contains(loadedNodelets(), "/vessel/requested_broadcaster"));
  EXPECT_TRUE(broadcasts("B_requested", 20.0));

  nodelet::NodeletUnload unload;
  unload.request.name = load.request.name;
  ASSERT_TRUE(ros::service::call("container/unload_nodelet", unload));
  EXPECT_TRUE(unload.response.success);
  EXPECT_FALSE(contains(loadedNodelets(), "/vessel/requested_broadcaster"));
  EXPECT_TRUE(contains(loadedNodelets(), "/vessel/frame_broadcaster"));
}

// Runs a second container named `name` in this test's namespace; its exit status (124: hung).
int runContainer(const std::string& name) {
  const std::string command = std::string("timeout 20 ") + NODELET_CONTAINER_PATH +
                              " __name:=" + name + " __ns:=" + ros::this_node::getNamespace() +
                              " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(NodeletContainer, ExitsWithOneOnANodeletItCannotLoad) {
  ros::NodeHandle nh;
  nh.setParam("unknown_type/nodelets/x", std::string("deck_landing/NoSuchNodelet"));
  EXPECT_EQ(runContainer("unknown_type"), 1);
  nh.setParam("not_a_type/nodelets/x", 3);
  EXPECT_EQ(runContainer("not_a_type"), 1);
  nh.setParam("not_a_map/nodelets", std::string("deck_landing/FrameBroadcaster"));
  EXPECT_EQ(runContainer("not_a_map"), 1);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "nodelet_container_tester");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
