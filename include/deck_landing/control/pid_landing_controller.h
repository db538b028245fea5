// deck_landing/PidLandingController: the FlightController plugin of the hovering and landing stage,
// a thin wrapper over control::LandingLaw (paper Sec. 5.3). Parameters under ~<name>/ (see
// config/controllers.yaml), live-tunable through dynamic_reconfigure
// (cfg/PidLandingController.cfg).
#pragma once

#include <memory>

#include <dynamic_reconfigure/server.h>
#include <boost/thread/recursive_mutex.hpp>

#include "deck_landing/PidLandingControllerConfig.h"
#include "deck_landing/control/flight_controller.h"
#include "deck_landing/control/landing_law.h"

namespace deck_landing {

class PidLandingController : public FlightController {
 public:
  PidLandingController() = default;

  /// The parameters in effect.
  control::LandingParams params() const;

 protected:
  void onInitialize() override;
  void onReset() override;
  AttitudeCommand computeCommand(const ros::Time& time, const ros::Duration& dt,
                                 const StateEstimate& estimate,
                                 const ControlTarget& target) override;

 private:
  void onReconfigure(PidLandingControllerConfig& config, uint32_t level);

  mutable boost::recursive_mutex mutex_;  // the law, shared with the reconfigure callback
  control::LandingLaw law_;
  std::unique_ptr<dynamic_reconfigure::Server<PidLandingControllerConfig>> reconfigure_;
};

}  // namespace deck_landing
