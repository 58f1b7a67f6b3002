#pragma once
// The instructor panel's Cab page: what the cab station did in its last
// cycle (FlyFrame::cab), for a class with or without the cockpit: the link
// (cards here or an I/O node), faults, the cycle's cost inside the step,
// every A/D channel in volts and engineering units, and every D/A channel
// as a dial (ui/gauge_dial.h): the simulated cab's instruments.
#include <string>
#include <vector>

#include "cab/cab_definition.h"
#include "cab/cab_station.h"

namespace pheagle {

// The page's text, one line each: status, cost, faults, then one line per
// A/D channel ("pitch_command_nd  +2.500 V  +0.500"). The page prints these.
std::vector<std::string> cab_page_lines(const cab::CabDefinition& cab, const cab::CabStationView& v);

// Inside an ImGui window: the lines, then a dial per D/A channel, `columns`
// to a row. Returns the number of dials drawn.
int draw_cab_page(const cab::CabDefinition& cab, const cab::CabStationView& v, int columns = 4);

}  // namespace pheagle
