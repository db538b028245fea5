// deck_landing/PidApproachController: the FlightController plugin of the approach stage, a thin
// wrapper over control::ApproachLaw (paper Sec. 4.4.2). Parameters under ~<name>/ (see
// config/controllers.yaml), live-tunable through dynamic_reconfigure
// (cfg/PidApproachController.cfg).
#pragma once

#include <memory>

#include <dynamic_reconfigure/server.h>
#include <boost/thread/recursive_mutex.hpp>

#include "deck_landing/PidApproachControllerConfig.h"
#include "deck_landing/control/approach_law.h"
#include "deck_landing/control/flight_controller.h"

namespace deck_landing {

class PidApproachController : public FlightController {
 public:
  PidApproachController() = default;

  /// The parameters in effect.
  control::ApproachParams params() const;

 protected:
  void onInitialize() override;
  void onReset() override;
  AttitudeCommand computeCommand(const ros::Time& time, const ros::Duration& dt,
                                 const StateEstimate& estimate,
                                 const ControlTarget& target) override;

 private:
  void onReconfigure(PidApproachControllerConfig& config, uint32_t level);

  mutable boost::recursive_mutex mutex_;  // the law, shared with the reconfigure callback
  control::ApproachLaw law_;
  std::unique_ptr<dynamic_reconfigure::Server<PidApproachControllerConfig>> reconfigure_;
};

}  // namespace deck_landing
