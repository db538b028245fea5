// Nodelet shell around deck_landing::FrameBroadcasterRos.
#include <memory>
#include <stdexcept>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "deck_landing/tf/frame_broadcaster_ros.h"

namespace deck_landing {

class FrameBroadcasterNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      impl_ = std::make_unique<FrameBroadcasterRos>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& error) {
      NODELET_FATAL("%s", error.what());
      throw;
    }
  }
  std::unique_ptr<FrameBroadcasterRos> impl_;
};

}  // namespace deck_landing

PLUGINLIB_EXPORT_CLASS(deck_landing::FrameBroadcasterNodelet, nodelet::Nodelet)
