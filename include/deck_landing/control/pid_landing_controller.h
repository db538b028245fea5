// deck_landing/PidLandingController: the FlightController plugin of the hovering and landing stage,
// a thin wrapper over control::LandingLaw (paper Sec. 5.3). Parameters under ~<name>/ (see
// config/controllers.yaml), live-tunable through dynamic_reconfigure
// (cfg/PidLandingController.cfg); the plumbing is LawController's.
#pragma once

#include "deck_landing/PidLandingControllerConfig.h"
#include "deck_landing/control/landing_law.h"
#include "deck_landing/control/law_controller.h"

namespace deck_landing {

class PidLandingController : public LawController<control::LandingLaw, PidLandingControllerConfig> {
 public:
  PidLandingController() = default;

 protected:
  AttitudeCommand computeCommand(const ros::Time& time, const ros::Duration& dt,
                                 const StateEstimate& estimate,
                                 const ControlTarget& target) override;
};

}  // namespace deck_landing
