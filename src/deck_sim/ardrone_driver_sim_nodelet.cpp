// Nodelet shell around deck_sim::ArdroneDriverSim.
#include <memory>
#include <stdexcept>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "deck_sim/ros/ardrone_driver_sim.h"

namespace deck_sim {

class ArdroneDriverSimNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      impl_ = std::make_unique<ArdroneDriverSim>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& error) {
      NODELET_FATAL("%s", error.what());
      throw;
    }
  }
  std::unique_ptr<ArdroneDriverSim> impl_;
};

}  // namespace deck_sim

PLUGINLIB_EXPORT_CLASS(deck_sim::ArdroneDriverSimNodelet, nodelet::Nodelet)
