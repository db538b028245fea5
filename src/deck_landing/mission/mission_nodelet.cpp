// Nodelet shell around deck_landing::MissionRos.
#include <memory>
#include <stdexcept>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "deck_landing/mission/mission_ros.h"

namespace deck_landing {

class MissionNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      impl_ = std::make_unique<MissionRos>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& error) {
      NODELET_FATAL("%s", error.what());
      throw;
    }
  }
  std::unique_ptr<MissionRos> impl_;
};

}  // namespace deck_landing

PLUGINLIB_EXPORT_CLASS(deck_landing::MissionNodelet, nodelet::Nodelet)
