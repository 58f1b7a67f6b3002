#pragma once
// A scenario's [cab] table: how the cab station (cab/cab_station.h) reaches
// the cab. Read and checked at load; the station itself is opened by the
// program that runs the scenario (app/cab_station_setup.h), only when a
// block binds it.
//   backend    = "sim" | "port" | "comedi"   (default "sim"; --set cab.backend=port)
//   node       = "host:port"   a `pheagle io-node` owns the cards (backend ignored)
//   replay_csv = "file.csv"    sim backend: time_s, ad0_V .. ad15_V drive the A/D inputs
//   timeout_ms = 50            node silence that raises the fault (1 .. 1000)
#include <filesystem>
#include <string>

#include "sim/config.h"
#include "sim/input_error.h"

namespace pheagle {

struct CabSettings {
  std::string backend = "sim";
  std::string node;
  std::filesystem::path replay_csv;
  double timeout_s = 0.050;
  SourcePlace place;  // the [cab] table (or the scenario), for errors when the station opens
};

// `dir`: the scenario's folder (a relative replay_csv is beside the scenario).
CabSettings read_cab_settings(const Config& cab, const std::filesystem::path& dir, const std::string& origin);

}  // namespace pheagle
