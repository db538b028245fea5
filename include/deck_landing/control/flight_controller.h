// The plugin interface of the flight controllers (pluginlib base class
// "deck_landing::FlightController", exported as <deck_landing plugin="..."/>).
//
// A controller turns the state estimate and the mission's target into an AttitudeCommand. The
// mission loads one for the approach and one for the landing stage by name, for example
//   pluginlib::ClassLoader<deck_landing::FlightController> loader("deck_landing",
//                                                                "deck_landing::FlightController");
//   auto controller = loader.createUniqueInstance("deck_landing/PidApproachController");
//   controller->initialize("approach", private_nh);   // parameters from ~approach/
//   controller->reset();
//   AttitudeCommand cmd = controller->update(stamp, dt, estimate, target);
//
// Another package adds its own controller by deriving from this class, implementing
// onInitialize(), onReset() and computeCommand(), exporting it with PLUGINLIB_EXPORT_CLASS and
// listing it in a plugin XML exported as <export><deck_landing plugin="${prefix}/x.xml"/></export>.
//
// Header-only on purpose: a plugin needs nothing of this package to link.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include <ros/node_handle.h>
#include <ros/time.h>

#include "deck_landing/AttitudeCommand.h"
#include "deck_landing/StateEstimate.h"

namespace deck_landing {

/// What the mission asks of a controller at one step, beside the state estimate.
struct ControlTarget {
  /// Landing stage: false hovers at z_d = c, true lands along z_d = c - q t (Sec. 5.3).
  bool descend = false;
  double hover_altitude_m = 1.0;  ///< c: the hover height above the deck [m]
  double commit_height_m = 0.26;  ///< land requested at or below this while descending [m]
  /// Approach stage: the latest LED detection, fresh (the altitude law watches its column u).
  bool leds_found = false;
  double led_u_px = 0.0;  ///< the LED centroid's column [px] (image frame I)
};

/// What a controller reports about its last update, beside the command.
struct ControllerStatus {
  /// The controller's stage is done: approach, l < 0 (switch to the bottom camera); landing,
  /// descending at or below the commit height (call the platform's land function).
  bool finished = false;
  std::string detail;  ///< a short word for logs, e.g. "aligning", "descending"
  /// The altitude set-point (height above the surface below) of the last update [m]; NaN when
  /// the controller has none. The mission republishes it for plots (Figs. 23 and 29).
  double altitude_setpoint_m = std::nan("");
};

class FlightController {
 public:
  virtual ~FlightController() = default;
  FlightController(const FlightController&) = delete;
  FlightController& operator=(const FlightController&) = delete;
  FlightController(FlightController&&) = delete;
  FlightController& operator=(FlightController&&) = delete;

  /// Two-phase initialisation: reads the parameters from `<nh>/<name>` (nh is normally the
  /// owner's private handle, so `~<name>/`) through onInitialize(). Throws std::logic_error when
  /// called twice and std::invalid_argument (naming the parameter) on a bad parameter.
  void initialize(const std::string& name, const ros::NodeHandle& nh) {
    if (initialized_)
      throw std::logic_error("controller '" + name_ + "' initialised twice");
    if (name.empty())
      throw std::invalid_argument("a controller's name must not be empty");
    name_ = name;
    nh_ = ros::NodeHandle(nh, name);
    onInitialize();
    initialized_ = true;
    reset();
  }

  bool isInitialized() const { return initialized_; }
  /// The name given to initialize() (the parameter namespace under the owner).
  const std::string& name() const { return name_; }

  /// Forgets the controller's state (integrals, planners); call on engaging it.
  void reset() {
    status_ = ControllerStatus();
    onReset();
  }

  /// One control step. `time`: the estimate's time; `dt`: since the previous step (zero or
  /// negative on the first step after reset()). Returns the command stamped with `time` in
  /// frame "B"; a non-finite channel from computeCommand() is replaced by 0. Throws
  /// std::logic_error before initialize().
  AttitudeCommand update(const ros::Time& time, const ros::Duration& dt,
                         const StateEstimate& estimate, const ControlTarget& target) {
    if (!initialized_)
      throw std::logic_error("FlightController::update() before initialize()");
    AttitudeCommand command = computeCommand(time, dt, estimate, target);
    for (double* channel :
         {&command.roll, &command.pitch, &command.yaw_rate, &command.vertical_speed}) {
      if (!std::isfinite(*channel))
        *channel = 0.0;
    }
    command.header.stamp = time;
    command.header.frame_id = "B";
    return command;
  }

  /// What the last update() reported.
  const ControllerStatus& status() const { return status_; }

 protected:
  /// pluginlib needs a default constructor in the derived class.
  FlightController() = default;

  /// Reads and validates the parameters from nodeHandle(); throws std::invalid_argument naming a
  /// bad parameter.
  virtual void onInitialize() = 0;
  /// Forgets the state.
  virtual void onReset() = 0;
  /// The law: set status_ as well.
  virtual AttitudeCommand computeCommand(const ros::Time& time, const ros::Duration& dt,
                                         const StateEstimate& estimate,
                                         const ControlTarget& target) = 0;

  /// The controller's parameter namespace, `<owner>/<name>`.
  ros::NodeHandle& nodeHandle() { return nh_; }

  ControllerStatus status_;

 private:
  bool initialized_ = false;
  std::string name_;
  ros::NodeHandle nh_;
};

}  // namespace deck_landing
