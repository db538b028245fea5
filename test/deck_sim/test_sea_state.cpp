// A ship at sea: the sea states' heights and periods, the spectra's energy, the transfer
// functions' trends (a longer hull heaves less; beam seas roll, head seas pitch), the encounter
// frequency of a ship under way, the deck's heave over a long run, seeding and bad keys.
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "deck_sim/deck_motion.h"
#include "deck_sim/scenario.h"
#include "deck_sim/sea_state.h"
#include "deck_sim/simulation.h"

using namespace deck_sim;

namespace {

double rms(const std::vector<Sinusoid>& terms) {
  double var = 0.0;
  for (const Sinusoid& s : terms)
    var += 0.5 * s.amplitude * s.amplitude;
  return std::sqrt(var);
}

ShipParams at(const SeaStateParams& sea, double speed = 0.0, std::uint64_t seed = 1) {
  ShipParams ship;
  std::mt19937_64 rng(seed);
  addSeaStateMotion(sea, speed, &rng, &ship);
  return ship;
}

}  // namespace

TEST(SeaState, SpectraCarryTheSignificantHeightsEnergy) {
  EXPECT_DOUBLE_EQ(seaStateSignificantHeightM(4), 1.875);
  EXPECT_NEAR(seaStatePeakPeriodS(4), 6.83, 0.01);
  EXPECT_LT(seaStatePeakPeriodS(2), seaStatePeakPeriodS(6));
  for (WaveSpectrum spectrum : {WaveSpectrum::kPiersonMoskowitz, WaveSpectrum::kJonswap}) {
    SeaStateParams p;
    p.sea_state = 5;
    p.spectrum = spectrum;
    double m0 = 0.0;
    for (double w = 0.005; w < 20.0; w += 0.001)
      m0 += waveSpectrum(p, w) * 0.001;
    const double hs = seaStateSignificantHeightM(5);
    EXPECT_NEAR(4.0 * std::sqrt(m0), hs, 0.03 * hs);  // Hs = 4 sqrt(m0)
  }
}

TEST(SeaState, TransferFunctionsFollowTheHullAndTheHeading) {
  SeaStateParams small;
  small.sea_state = 4;
  small.ship_length_m = 3.0;  // waves of 70 m and more: it rides them
  const double hs = seaStateSignificantHeightM(4);
  EXPECT_NEAR(rms(at(small).heave), hs / 4.0, 0.1 * hs / 4.0);
  SeaStateParams large = small;
  large.ship_length_m = 150.0;
  EXPECT_LT(rms(at(large).heave), 0.6 * rms(at(small).heave));
  EXPECT_LT(rms(at(large).pitch), 0.5 * rms(at(small).pitch));
  SeaStateParams head = small, beam = small;
  head.ship_length_m = beam.ship_length_m = 30.0;
  beam.wave_heading_rad = 0.5 * M_PI;
  EXPECT_GT(rms(at(beam).roll), 5.0 * rms(at(head).roll));
  EXPECT_GT(rms(at(head).pitch), 5.0 * rms(at(beam).pitch));
  // A higher sea moves the deck more.
  SeaStateParams calm = head;
  calm.sea_state = 2;
  EXPECT_LT(rms(at(calm).heave), 0.3 * rms(at(head).heave));
}

TEST(SeaState, HeadSeasAreMetSoonerUnderWay) {
  SeaStateParams p;
  p.sea_state = 4;
  auto meanPeriod = [](const ShipParams& ship) {
    double sum = 0.0;
    for (const Sinusoid& s : ship.heave)
      sum += s.period_s;
    return sum / ship.heave.size();
  };
  EXPECT_LT(meanPeriod(at(p, 8.0)), 0.7 * meanPeriod(at(p, 0.0)));
  p.wave_heading_rad = M_PI;  // following seas: met later
  EXPECT_GT(meanPeriod(at(p, 2.0)), meanPeriod(at(p, 0.0)));
}

TEST(SeaState, TheDeckHeavesAsTheSeaOverALongRun) {
  Scenario s;
  s.deck.model = DeckModelType::kShip;
  s.deck.sea.sea_state = 3;
  s.deck.sea.ship_length_m = 3.0;
  s.deck.floor_height_m = -10.0;
  s.initial.position_m = Eigen::Vector3d(0.0, 0.0, 3.0);
  s.initial.flying = true;
  Simulation sim(s);
  double sum = 0.0, sum_sq = 0.0;
  int n = 0;
  for (double t = 0.0; t < 3600.0; t += 0.25, ++n) {
    const double z = sim.world().deckModel().poseAt(t).translation().z();
    sum += z;
    sum_sq += z * z;
  }
  const double std_m = std::sqrt(sum_sq / n - (sum / n) * (sum / n));
  const double hs = seaStateSignificantHeightM(3);
  EXPECT_NEAR(std_m, hs / 4.0, 0.15 * hs / 4.0);
  // Seeded: the same seed, the same sea; another seed, other phases.
  Simulation again(s);
  EXPECT_EQ(again.world().deckModel().poseAt(12.3).matrix(),
            sim.world().deckModel().poseAt(12.3).matrix());
  s.seed = 2;
  Simulation other(s);
  EXPECT_NE(other.world().deckModel().poseAt(12.3).translation().z(),
            sim.world().deckModel().poseAt(12.3).translation().z());
}

TEST(SeaState, BadKeysAreNamed) {
  auto errorOf = [](const std::string& yaml) -> std::string {
    try {
      parseScenario(yaml);
    } catch (const ScenarioError& error) {
      return error.what();
    }
    return "";
  };
  EXPECT_NE(errorOf("deck: {ship: {sea: {sea_state: 9}}}").find("'deck.ship.sea.sea_state'"),
            std::string::npos);
  EXPECT_NE(errorOf("deck: {ship: {sea: {spectrum: bretschneider}}}")
                .find("'deck.ship.sea.spectrum'"),
            std::string::npos);
  EXPECT_NE(errorOf("deck: {ship: {sea: {ship_length_m: 0}}}").find("'deck.ship.sea.ship_length_m'"),
            std::string::npos);
  EXPECT_NE(errorOf("deck: {ship: {sea: {roll_damping: 0}}}").find("'deck.ship.sea.roll_damping'"),
            std::string::npos);
  EXPECT_NE(errorOf("deck: {ship: {sea: {components: 0}}}").find("'deck.ship.sea.components'"),
            std::string::npos);
  EXPECT_NE(errorOf("deck: {ship: {sea: {jonswap_gamma: 0.5}}}")
                .find("'deck.ship.sea.jonswap_gamma'"),
            std::string::npos);
}
