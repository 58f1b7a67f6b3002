// Registers this family's block types with the scenario language: the SAD
// 6-DOF ("sixdof"), the US 1976 atmosphere ("atmosphere"), the landing gear
// ("ground_contact"), the engine-propeller thrust ("propeller") and the
// weather ("steady_wind", "discrete_gust", "turbulence") and the watch that
// stops a vehicle going below the ground ("below_ground").
#include "fdm/atmosphere_block.h"
#include "fdm/below_ground.h"
#include "fdm/ground_contact.h"
#include "fdm/propeller.h"
#include "fdm/sixdof_block.h"
#include "fdm/weather/weather_blocks.h"
#include "sim/block_registry.h"

namespace pheagle {

void register_flight_model_blocks(BlockRegistry& registry) {
  registry.add(sixdof_block_type());
  registry.add(atmosphere_block_type());
  registry.add(ground_contact_block_type());
  registry.add(propeller_block_type());
  registry.add(steady_wind_block_type());
  registry.add(discrete_gust_block_type());
  registry.add(turbulence_block_type());
  registry.add(below_ground_block_type());
}

}  // namespace pheagle
