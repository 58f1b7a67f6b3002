#include "cab/cab_scaling.h"

#include "cab/channel_math.h"
#include "sim/input_error.h"

namespace pheagle::cab {

CabInputScaler::CabInputScaler(const CabDefinition& cab, double dt_s) : cab_(cab) {
  PHEAGLE_ASSERT(cab.ad_channels.size() <= max_ad_channels);
  for (std::size_t i = 0; i < cab.ad_channels.size(); ++i)
    alpha_[i] = smoothing_alpha(cab.ad_channels[i].smoothing_cutoff_Hz, dt_s);
  reset();
}

void CabInputScaler::reset() {
  primed_.fill(false);
  for (std::size_t i = 0; i < cab_.ad_channels.size(); ++i) value_[i] = ad_value(0.0, cab_.ad_channels[i]);
}

void CabInputScaler::update(const AdValues& volts_V, const std::array<bool, max_ad_channels>& fresh) {
  for (std::size_t i = 0; i < cab_.ad_channels.size(); ++i) {
    if (!fresh[i]) continue;
    const double reading = ad_value(volts_V[i], cab_.ad_channels[i]);
    value_[i] = primed_[i] ? smooth(value_[i], reading, alpha_[i]) : reading;
    primed_[i] = true;
  }
}

DaValues rest_values(const CabDefinition& cab) {
  DaValues v{};
  for (std::size_t i = 0; i < cab.da_channels.size(); ++i) v[i] = cab.da_channels[i].rest;
  return v;
}

void gauge_outputs(const CabDefinition& cab, const DaValues& values, DaValues& volts_V) {
  for (std::size_t i = 0; i < cab.da_channels.size(); ++i) {
    const DaChannel& ch = cab.da_channels[i];
    volts_V[i] = ch.role == DaRole::force ? 0.0 : gauge_volts(values[i], ch);
  }
}

}  // namespace pheagle::cab
