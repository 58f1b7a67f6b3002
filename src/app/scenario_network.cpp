#include "app/scenario_network.h"

#include "net/network_out_block.h"

namespace pheagle {

namespace {

struct NetworkTable {
  const char* key;   // [network.KEY]
  const char* type;  // the block type it adds
};
constexpr NetworkTable kTables[] = {{"visual", "visual_out"}, {"flightgear", "flightgear_out"}, {"dis", "dis"}};

void wire_vehicle(DiagramBuilder& builder, const std::string& block, const std::string& vehicle,
                  const VehicleInputSource& input_source) {
  const Block* v = builder.find_block(vehicle);
  for (const std::string& port : net::NetworkOutBlock::vehicle_input_names()) {
    if (builder.is_connected(block, port)) continue;  // [network.X.inputs] chose a source
    if (v && v->output_index(port) >= 0) {
      builder.connect(block, port, vehicle + "." + port);
    } else if (v && v->input_index(port) >= 0) {
      // A control as the vehicle sees it: what its input is wired to.
      if (const std::string s = input_source(port); !s.empty()) builder.connect(block, port, s);
    }
  }
  if (const Block* air = builder.find_block("atmosphere"); air && air->output_index("sound_speed_fps") >= 0 &&
                                                            !builder.is_connected(block, "sound_speed_fps"))
    builder.connect(block, "sound_speed_fps", "atmosphere.sound_speed_fps");
}

}  // namespace

void add_network_blocks(const Config& network, const std::string& vehicle, DiagramBuilder& builder,
                        const AddBlockFromTable& add, const VehicleInputSource& input_source) {
  for (const std::string& key : network.keys()) {
    const NetworkTable* t = nullptr;
    for (const auto& k : kTables)
      if (key == k.key) t = &k;
    if (!t || !network.is_table(key))
      network.fail(key, "a table [network.visual], [network.flightgear] or [network.dis]", network.describe(key));
    const std::string name = std::string("network_") + t->key;
    add(name, network.table(key), t->type);
    if (vehicle.empty())
      network.fail(key, "a vehicle to publish ([aircraft], or [sim] vehicle = \"BLOCK\")", "none in this scenario");
    wire_vehicle(builder, name, vehicle, input_source);
  }
}

}  // namespace pheagle
