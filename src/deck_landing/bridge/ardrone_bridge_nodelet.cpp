// Nodelet shell around deck_landing::ArdroneBridge.
#include <memory>
#include <stdexcept>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "deck_landing/bridge/ardrone_bridge_ros.h"

namespace deck_landing {

class ArdroneBridgeNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      impl_ = std::make_unique<ArdroneBridge>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& error) {
      NODELET_FATAL("%s", error.what());
      throw;
    }
  }
  std::unique_ptr<ArdroneBridge> impl_;
};

}  // namespace deck_landing

PLUGINLIB_EXPORT_CLASS(deck_landing::ArdroneBridgeNodelet, nodelet::Nodelet)
