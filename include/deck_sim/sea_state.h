// A ship's deck at sea: a long-crested wave spectrum (Pierson-Moskowitz or JONSWAP) for a WMO sea
// state, split into sinusoids with seeded random phases, each carried through simple heave, pitch
// and roll transfer functions of a ship of the given length and roll period, at the frequency of
// encounter of a ship under way. The result is ShipParams' heave, roll and pitch sums, which
// ShipDeck plays back.
//
// Spectra (Hs significant wave height, w_p = 2 pi / Tp the peak frequency):
//   Pierson-Moskowitz (Bretschneider form): S(w) = 5/16 Hs^2 w_p^4 w^-5 exp(-5/4 (w_p / w)^4)
//   JONSWAP: (1 - 0.287 ln gamma) S_PM(w) gamma^exp(-(w - w_p)^2 / (2 sigma^2 w_p^2)),
//            sigma = 0.07 below the peak, 0.09 above.
// Sea states 2-6 (WMO code 3700): Hs at the middle of each band (0.3, 0.875, 1.875, 3.25, 5 m);
// Tp of a fully developed sea, 15.63 sqrt(Hs / g) (from Pierson-Moskowitz's w_p = 0.877 g / U19.5
// and Hs = 0.21 U19.5^2 / g).
// Transfer functions (deep water, k = w^2 / g; mu the waves' direction from the bow, 0 head seas):
//   heave: the wave averaged over the hull, |sin(x) / x|, x = k L cos(mu) / 2;
//   pitch: the wave slope k a |cos mu| averaged over the hull, 3 |sin x - x cos x| / x^3;
//   roll:  the slope k a |sin mu| through a damped resonance at the roll period.
// Simplifications, named as such: long-crested seas, no ship-specific hydrodynamics (added mass,
// radiation damping, the coupling of heave and pitch), no sway, surge or yaw.
//
// ROS-free: std only.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "deck_sim/deck_motion.h"
#include "deck_landing/params/field_list.h"

namespace deck_sim {

enum class WaveSpectrum : std::uint8_t { kPiersonMoskowitz, kJonswap };

struct SeaStateParams {
  int sea_state = 0;  ///< WMO sea state 2-6; 0: no sea (the ship's own sinusoid lists only)
  WaveSpectrum spectrum = WaveSpectrum::kPiersonMoskowitz;
  double jonswap_gamma = 3.3;   ///< JONSWAP's peak enhancement [-]
  double wave_heading_rad = 0.0;  ///< the waves' direction from the bow: 0 head seas, pi/2 beam [rad]
  int components = 40;          ///< sinusoids the spectrum is split into [-]
  double ship_length_m = 30.0;  ///< between perpendiculars [m]
  double roll_period_s = 8.0;   ///< natural roll period [s]
  double roll_damping = 0.1;    ///< damping ratio of the roll resonance [-]

  bool isValid(std::string* why = nullptr) const;
};
/// The fields with their units and bounds (isValid() checks them, and how they relate), each
/// named `prefix` + its key ("deck.ship.sea." in a scenario).
deck_landing::params::FieldList fieldList(SeaStateParams& params, const std::string& prefix = "");

/// Significant wave height [m] and peak period [s] of a WMO sea state (2-6).
double seaStateSignificantHeightM(int sea_state);
double seaStatePeakPeriodS(int sea_state);

/// One-sided wave spectrum [m^2 s / rad] at `omega_radps` for `params`' sea state.
double waveSpectrum(const SeaStateParams& params, double omega_radps);

/// Appends the sea's heave, roll and pitch sinusoids for a ship at `forward_speed_mps` to
/// `ship`; phases drawn from `rng`. Nothing for sea_state 0.
void addSeaStateMotion(const SeaStateParams& params, double forward_speed_mps,
                       std::mt19937_64* rng, ShipParams* ship);

}  // namespace deck_sim
