// The flight catalog (app/flight_catalog.h): any text as a catalog beside
// the shipped scenarios, loaded and queried as the instructor panel does.
#include "app/flight_catalog.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = pheagle::fuzz::beside_scenarios() / "fuzz_catalog.toml";
  pheagle::fuzz::write_file(file, pheagle::fuzz::text_of(data, size));
  return pheagle::fuzz::expect_only_input_errors([&] {
    const pheagle::FlightCatalog c = pheagle::FlightCatalog::load(file);
    for (const std::string& a : c.aircraft())
      for (const std::string& m : c.models(a))
        for (int i : c.starts(a, m))
          pheagle::fuzz::require(i >= 0 && static_cast<std::size_t>(i) < c.flights().size(), "a start is a flight");
    for (const pheagle::CatalogFlight& f : c.flights())
      pheagle::fuzz::require(c.find(f.file) >= 0, "every flight is found by its file");
  });
}
