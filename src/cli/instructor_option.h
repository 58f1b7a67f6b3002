#pragma once
// `pheagle fly --instructor ADDR:PORT [--instructor-token FILE]`: the
// instructor server (net/instructor_server.h) in front of the flight's
// command queue. Off unless asked for; 127.0.0.1 needs no token, any other
// address refuses to start without one (exit 2).
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "app/flight_assembly.h"
#include "app/flight_catalog.h"
#include "net/instructor_server.h"

namespace pheagle::cli {

struct InstructorArgs {
  std::string listen;      // "" = no server
  std::string token_file;  // "" = none
};

void add_instructor_options(CLI::App* c, InstructorArgs& a);

// Null when not asked for. InputError for a bad address, a missing token or
// token file.
std::unique_ptr<net::InstructorServer> start_instructor(const InstructorArgs& a, CommandQueue& commands,
                                                        std::function<std::string(std::string_view)> choose_flight = {});

// Gives the server this flight: its diagram and a mirror the flight loop
// publishes after every tick.
void attach_instructor(net::InstructorServer& server, AssembledFlight& flight);

// The catalog flight whose scenario file is named `name` (its stem, e.g.
// "navion_approach"): its path, or "" and the names there are in *error.
std::string catalog_flight_named(const FlightCatalog& catalog, std::string_view name, std::string* error);

}  // namespace pheagle::cli
