#include "cli/instructor_option.h"

#include <fmt/format.h>

#include "sim/input_error.h"
#include "sim/signal_mirror.h"

namespace pheagle::cli {

void add_instructor_options(CLI::App* c, InstructorArgs& a) {
  c->add_option("--instructor", a.listen,
                "Serve the instructor protocol (docs/network.md) on ADDR:PORT, e.g. 127.0.0.1:5800; any address but "
                "loopback needs --instructor-token (default: off)");
  c->add_option("--instructor-token", a.token_file,
                "File holding the token instructor clients must send first (required off loopback; chmod 600 it)");
}

std::unique_ptr<net::InstructorServer> start_instructor(const InstructorArgs& a, CommandQueue& commands,
                                                        std::function<std::string(std::string_view)> choose_flight) {
  if (a.listen.empty()) {
    if (!a.token_file.empty()) throw InputError(SourcePlace{}, "--instructor-token", "--instructor ADDR:PORT beside it", "no --instructor");
    return nullptr;
  }
  net::InstructorServerOptions o;
  o.listen = a.listen;
  if (!a.token_file.empty()) o.token = net::read_instructor_token(a.token_file);
  o.snapshot_slots = FlightSession::kSnapshotSlots;
  o.choose_flight = std::move(choose_flight);
  return std::make_unique<net::InstructorServer>(std::move(o), commands);
}

void attach_instructor(net::InstructorServer& server, AssembledFlight& flight) {
  auto mirror = std::make_shared<SignalMirror>(flight.sim->context().signals.size());
  flight.session->set_mirror(mirror.get());
  server.set_flight({flight.sim->shared_diagram(), std::move(mirror), flight.scenario.title});
}

std::string catalog_flight_named(const FlightCatalog& catalog, std::string_view name, std::string* error) {
  std::string known;
  for (const CatalogFlight& f : catalog.flights()) {
    if (f.file.stem() == name) return f.file.string();
    known += (known.empty() ? "" : ", ") + f.file.stem().string();
  }
  *error = fmt::format("flight: no flight named '{}' in the catalog (known: {})", name, known.empty() ? "none" : known);
  return "";
}

}  // namespace pheagle::cli
