#include "cab/cab_definition.h"

namespace pheagle::cab {

int CabDefinition::ad_index(const std::string& channel_name) const {
  for (std::size_t i = 0; i < ad_channels.size(); ++i)
    if (ad_channels[i].name == channel_name) return static_cast<int>(i);
  return -1;
}

int CabDefinition::da_index(const std::string& gauge) const {
  for (std::size_t i = 0; i < da_channels.size(); ++i)
    if (da_channels[i].gauge == gauge) return static_cast<int>(i);
  return -1;
}

}  // namespace pheagle::cab
