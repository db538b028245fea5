#include "deck_sim/sea_state.h"

#include <algorithm>
#include <cmath>

#include "deck_landing/params/validation.h"

namespace deck_sim {

namespace dp = deck_landing::params;
using dp::Bounds;
using dp::fail;
using dp::FieldList;

namespace {

constexpr double kGravityMps2 = 9.81;

// The hull's average of the wave (heave) and of its slope (pitch) over x = k L cos(mu) / 2.
double heaveAveraging(double x) {
  return std::fabs(x) < 1e-6 ? 1.0 : std::fabs(std::sin(x) / x);
}
double slopeAveraging(double x) {
  if (std::fabs(x) < 1e-3)
    return 1.0;
  return std::fabs(3.0 * (std::sin(x) - x * std::cos(x)) / (x * x * x));
}

}  // namespace

FieldList fieldList(SeaStateParams& p, const std::string& prefix) {
  return {
      dp::integer(prefix + "sea_state", p.sea_state, "-", Bounds::within(0, 6),
                  "WMO sea state 2-6; 0: no sea"),
      dp::choice<WaveSpectrum>(prefix + "spectrum", p.spectrum,
                               {{"pierson_moskowitz", WaveSpectrum::kPiersonMoskowitz},
                                {"jonswap", WaveSpectrum::kJonswap}},
                               "the waves' spectrum"),
      dp::real(prefix + "jonswap_gamma", p.jonswap_gamma, "-", Bounds::within(1.0, 7.0),
               "JONSWAP's peak enhancement"),
      dp::real(prefix + "wave_heading_rad", p.wave_heading_rad, "rad",
               Bounds::within(-2.0 * M_PI, 2.0 * M_PI),
               "the waves' direction from the bow: 0 head seas"),
      dp::integer(prefix + "components", p.components, "-", Bounds::within(1, 500),
                  "sinusoids the spectrum is split into"),
      dp::real(prefix + "ship_length_m", p.ship_length_m, "m", Bounds::within(2.0, 400.0),
               "sets the heave and pitch transfer functions"),
      dp::real(prefix + "roll_period_s", p.roll_period_s, "s", Bounds::within(1.0, 40.0),
               "natural roll period"),
      dp::real(prefix + "roll_damping", p.roll_damping, "-", Bounds::aboveUpTo(0.0, 1.0),
               "damping ratio of the roll resonance"),
  };
}

bool SeaStateParams::isValid(std::string* why) const {
  SeaStateParams copy = *this;
  if (!dp::checkFields(fieldList(copy), why))
    return false;
  if (sea_state == 1)
    return fail(why, "sea_state must be 0 (none) or a WMO sea state 2-6");
  return true;
}

double seaStateSignificantHeightM(int sea_state) {
  static const double kHs[] = {0.0, 0.05, 0.3, 0.875, 1.875, 3.25, 5.0};
  return sea_state >= 0 && sea_state <= 6 ? kHs[sea_state] : 0.0;
}

double seaStatePeakPeriodS(int sea_state) {
  return 15.63 * std::sqrt(seaStateSignificantHeightM(sea_state) / kGravityMps2);
}

double waveSpectrum(const SeaStateParams& params, double omega) {
  const double hs = seaStateSignificantHeightM(params.sea_state);
  if (!(omega > 0.0) || hs <= 0.0)
    return 0.0;
  const double wp = 2.0 * M_PI / seaStatePeakPeriodS(params.sea_state);
  const double r = wp / omega;
  const double pm = 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(omega, -5) *
                    std::exp(-1.25 * r * r * r * r);
  if (params.spectrum == WaveSpectrum::kPiersonMoskowitz)
    return pm;
  const double sigma = omega <= wp ? 0.07 : 0.09;
  const double peak = std::exp(-(omega - wp) * (omega - wp) / (2.0 * sigma * sigma * wp * wp));
  return (1.0 - 0.287 * std::log(params.jonswap_gamma)) * pm * std::pow(params.jonswap_gamma, peak);
}

void addSeaStateMotion(const SeaStateParams& params, double forward_speed_mps,
                       std::mt19937_64* rng, ShipParams* ship) {
  if (params.sea_state == 0)
    return;
  const double wp = 2.0 * M_PI / seaStatePeakPeriodS(params.sea_state);
  // From half to four times the peak frequency: all but a fraction of a percent of the energy.
  const double w0 = 0.5 * wp, w1 = 4.0 * wp;
  const double dw = (w1 - w0) / params.components;
  const double cos_mu = std::cos(params.wave_heading_rad);
  const double sin_mu = std::fabs(std::sin(params.wave_heading_rad));
  const double roll_natural = 2.0 * M_PI / params.roll_period_s;
  std::uniform_real_distribution<double> phase(0.0, 2.0 * M_PI);
  for (int i = 0; i < params.components; ++i) {
    // A frequency within each bin (not its centre): no exact repeat of the sum.
    const double w = w0 + (i + std::uniform_real_distribution<double>(0.1, 0.9)(*rng)) * dw;
    const double a = std::sqrt(2.0 * waveSpectrum(params, w) * dw);  // the wave's amplitude [m]
    const double k = w * w / kGravityMps2;
    // Encounter: head seas (mu = 0) meet the ship sooner.
    const double we = std::fabs(w + k * forward_speed_mps * cos_mu);
    const double x = 0.5 * k * params.ship_length_m * cos_mu;
    const double period = we > 1e-3 ? 2.0 * M_PI / we : 1e4;
    const double p = phase(*rng);
    ship->heave.push_back({a * heaveAveraging(x), period, p});
    ship->pitch.push_back({k * a * std::fabs(cos_mu) * slopeAveraging(x), period, p + 0.5 * M_PI});
    const double ratio = we / roll_natural;
    const double resonance = 1.0 / std::sqrt((1.0 - ratio * ratio) * (1.0 - ratio * ratio) +
                                             4.0 * params.roll_damping * params.roll_damping *
                                                 ratio * ratio);
    ship->roll.push_back({k * a * sin_mu * resonance, period, p + 0.5 * M_PI});
  }
}

}  // namespace deck_sim
