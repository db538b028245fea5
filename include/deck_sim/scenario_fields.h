// The scenario's one field list: every key of a scenario file with the member it sets, its unit,
// what it means and its bounds (deck_landing/params/field_list.h), in the order of
// config/scenarios/reference.yaml. The strict YAML reading (parseScenario), the writing
// (scenarioToYaml), the range checks of Scenario::validate() and the test that the reference file
// holds the defaults all walk this list; a key is spelt here and nowhere else.
//
// Besides fields, a scenario has lists of items (faults.link_cuts, deck.ship.heave, ...): an
// ItemList names the list and gives each item's own field list.
//
// ROS-free: std and the structs only.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "deck_landing/params/field_list.h"
#include "deck_sim/scenario.h"

namespace deck_sim {

/// A list of maps in a scenario file, each item with the same keys.
struct ItemList {
  std::string name;                   ///< full dotted key, e.g. "faults.link_cuts"
  std::size_t fixed_size = 0;         ///< the list must have this many items; 0: any number
  std::vector<std::string> required;  ///< keys each item must set (the others keep defaults)
  std::function<std::size_t()> size;
  /// Replaces the list by `count` default items.
  std::function<void(std::size_t count)> reset;
  /// Item `index`'s fields, named by their key within the item ("start_s").
  std::function<deck_landing::params::FieldList(std::size_t index)> item;
};

/// One key of a scenario file: a field, or (when `list` is set) a list of items.
struct ScenarioEntry {
  deck_landing::params::Field field;
  std::shared_ptr<const ItemList> list;
  const std::string& name() const { return list ? list->name : field.name; }
};

using ScenarioFields = std::vector<ScenarioEntry>;

/// Every key of `scenario`, pointing into it, in the files' order (a section's keys together).
ScenarioFields scenarioFields(Scenario& scenario);

// The lists of the parts whose structs are the scenario's own or have no isValid() (the others
// are declared beside their structs: deck_motion.h, sea_state.h, world.h, sensors.h, renderer.h),
// each key named `prefix` + its key.
deck_landing::params::FieldList fieldList(deck_landing::pad::LandingPad& p,
                                          const std::string& prefix);
deck_landing::params::FieldList fieldList(CommandLinkConfig& p, const std::string& prefix);

/// Item lists' fields (one item each).
deck_landing::params::FieldList fieldList(OcclusionWindow& p);
deck_landing::params::FieldList fieldList(SensorFault& p);
deck_landing::params::FieldList fieldList(LinkCut& p);
deck_landing::params::FieldList fieldList(ClockJump& p);
deck_landing::params::FieldList fieldList(NodeRestart& p);

}  // namespace deck_sim
