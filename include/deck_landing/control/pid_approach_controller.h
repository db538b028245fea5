// deck_landing/PidApproachController: the FlightController plugin of the approach stage, a thin
// wrapper over control::ApproachLaw (paper Sec. 4.4.2). Parameters under ~<name>/ (see
// config/controllers.yaml), live-tunable through dynamic_reconfigure
// (cfg/PidApproachController.cfg); the plumbing is LawController's.
#pragma once

#include "deck_landing/PidApproachControllerConfig.h"
#include "deck_landing/control/approach_law.h"
#include "deck_landing/control/law_controller.h"

namespace deck_landing {

class PidApproachController
    : public LawController<control::ApproachLaw, PidApproachControllerConfig> {
 public:
  PidApproachController() = default;

 protected:
  AttitudeCommand computeCommand(const ros::Time& time, const ros::Duration& dt,
                                 const StateEstimate& estimate,
                                 const ControlTarget& target) override;
};

}  // namespace deck_landing
