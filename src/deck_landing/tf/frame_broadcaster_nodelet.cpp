// Nodelet shell around deck_landing::FrameBroadcaster.
#include <memory>
#include <stdexcept>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "deck_landing/frame_broadcaster.h"

namespace deck_landing {

class FrameBroadcasterNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      impl_ = std::make_unique<FrameBroadcaster>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& error) {
      NODELET_FATAL("%s", error.what());
      throw;
    }
  }
  std::unique_ptr<FrameBroadcaster> impl_;
};

}  // namespace deck_landing

PLUGINLIB_EXPORT_CLASS(deck_landing::FrameBroadcasterNodelet, nodelet::Nodelet)
