// Checks scenario files: prints each one's values in effect (every key, as YAML) or the error that
// names the bad key, and exits with 1 when any file is bad.
//
//   check_scenario file.yaml [file.yaml ...]
#include <cstdio>
#include <string>

#include "deck_sim/scenario.h"
#include "deck_sim/simulation.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: check_scenario file.yaml [file.yaml ...]\n");
    return 2;
  }
  int bad = 0;
  for (int i = 1; i < argc; ++i) {
    try {
      const deck_sim::Scenario scenario = deck_sim::loadScenario(argv[i]);
      const deck_sim::Simulation simulation(scenario);  // the world can be built too
      const deck_sim::DroneStart& start = simulation.start();
      std::printf("# %s: ok; the drone starts at (%.3f, %.3f, %.3f) m, yaw %.3f rad, %s\n%s\n",
                  argv[i], start.position_m.x(), start.position_m.y(), start.position_m.z(),
                  start.yaw_rad, start.flying ? "flying" : "landed",
                  deck_sim::scenarioToYaml(scenario).c_str());
    } catch (const std::exception& error) {
      std::fprintf(stderr, "%s\n", error.what());
      ++bad;
    }
  }
  return bad == 0 ? 0 : 1;
}
