#pragma once
// [network.visual], [network.flightgear] and [network.dis]: each table adds
// one publishing block (visual_out, flightgear_out, dis; its keys are the
// block's parameters, `pheagle help TYPE`) named network_visual,
// network_flightgear, network_dis, with every vehicle input wired to what the
// vehicle has of the same name (its outputs, and the controls wired to its
// inputs), and the speed of sound from the atmosphere.
#include <functional>
#include <string>

#include "sim/config.h"
#include "sim/diagram.h"

namespace pheagle {

// add(name, table, type) adds a block from its table (the loader's own
// function); input_source(input) is the signal the vehicle's input is wired
// to ("" = none), for the controls as the vehicle sees them.
using AddBlockFromTable = std::function<void(const std::string& name, const Config& table, const std::string& type)>;
using VehicleInputSource = std::function<std::string(const std::string& input)>;

void add_network_blocks(const Config& network, const std::string& vehicle, DiagramBuilder& builder,
                        const AddBlockFromTable& add, const VehicleInputSource& input_source);

}  // namespace pheagle
