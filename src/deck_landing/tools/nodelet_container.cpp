// nodelet_container: a nodelet manager that also loads, at start-up and in its own process, the
// nodelets its ~nodelets parameter lists -- the way a ROS 2 component container takes its
// components -- instead of one `nodelet load` process per nodelet (each a roscpp node of its own,
// ~15 MB, registering with the master and following /clock). The manager's services
// (~load_nodelet, ~unload_nodelet, ~list) are the standard ones: `nodelet load` works into it.
//
// Parameters (private):
//   ~nodelets            {name: type}: loaded in the order of their names. A name is resolved in
//                        this node's namespace, as a `nodelet load` node of that name would be: its
//                        private parameters are NAME/... either way.
//   ~num_worker_threads  as for `nodelet manager`
// This node's remappings apply to every nodelet it loads, as a loader's apply to its nodelet.
// Exits with 1 (the cause logged) when an entry is malformed, a type is unknown, or a nodelet's
// onInit throws (a bad parameter): a required="true" container then ends the launch, as a failing
// loader does.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nodelet/loader.h>
#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcValue.h>

namespace {

// The ~nodelets parameter as (resolved name, type); throws std::invalid_argument naming the entry.
std::map<std::string, std::string> listedNodelets(const ros::NodeHandle& private_nh) {
  std::map<std::string, std::string> nodelets;
  XmlRpc::XmlRpcValue listed;
  if (!private_nh.getParam("nodelets", listed))
    return nodelets;  // a plain manager
  if (listed.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    throw std::invalid_argument(private_nh.resolveName("nodelets") +
                                " must be a map of nodelet name: type");
  for (XmlRpc::XmlRpcValue::iterator entry = listed.begin(); entry != listed.end(); ++entry) {
    if (entry->second.getType() != XmlRpc::XmlRpcValue::TypeString)
      throw std::invalid_argument(private_nh.resolveName("nodelets") + "/" + entry->first +
                                  " must be a nodelet type (a string)");
    nodelets[ros::names::resolve(entry->first)] = static_cast<std::string>(entry->second);
  }
  return nodelets;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "nodelet_container");
  nodelet::Loader loader(
      true);  // the manager's services in ~, its workers from ~num_worker_threads
  const nodelet::M_string remappings(ros::names::getRemappings().begin(),
                                     ros::names::getRemappings().end());
  const nodelet::V_string args(argv + 1, argv + argc);
  try {
    for (const auto& nodelet : listedNodelets(ros::NodeHandle("~"))) {
      if (!loader.load(nodelet.first, nodelet.second, remappings, args)) {
        ROS_FATAL("%s: could not load %s (%s)", ros::this_node::getName().c_str(),
                  nodelet.first.c_str(), nodelet.second.c_str());
        return 1;
      }
    }
  } catch (const std::exception& error) {
    ROS_FATAL("%s: %s", ros::this_node::getName().c_str(), error.what());
    return 1;
  }
  ros::spin();
  return 0;
}
