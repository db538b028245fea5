// Nodelet shell around deck_sim::SimulatorRos: deck_landing/Simulator.
#include <memory>
#include <stdexcept>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "deck_sim/ros/simulator.h"

namespace deck_sim {

class SimulatorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      impl_ = std::make_unique<SimulatorRos>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& error) {
      NODELET_FATAL("%s", error.what());
      throw;
    }
  }
  std::unique_ptr<SimulatorRos> impl_;
};

}  // namespace deck_sim

PLUGINLIB_EXPORT_CLASS(deck_sim::SimulatorNodelet, nodelet::Nodelet)
