// Nodelet shell around deck_landing::EstimatorRos.
#include <memory>
#include <stdexcept>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "deck_landing/estimation/estimator_ros.h"

namespace deck_landing {

class EstimatorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      impl_ = std::make_unique<EstimatorRos>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& error) {
      NODELET_FATAL("%s", error.what());
      throw;
    }
  }
  std::unique_ptr<EstimatorRos> impl_;
};

}  // namespace deck_landing

PLUGINLIB_EXPORT_CLASS(deck_landing::EstimatorNodelet, nodelet::Nodelet)
