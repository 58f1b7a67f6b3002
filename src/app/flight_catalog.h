#pragma once
// The flights the instructor panel offers: scenarios/fly_catalog.toml lists
// fly scenarios by aircraft, model level and start state, so an instructor
// picks "Navion / state space / cruise" from menus instead of a file name,
// and a student adds a flight by adding a table, without a programmer.
//
//   [[flight]]
//   aircraft = "Navion"
//   model = "nonlinear 6-DOF (SAD)"
//   start = "cruise, 5000 ft"
//   file = "fly_navion.toml"      # beside the catalog
//
// Every file must exist when the catalog loads (InputError naming the
// catalog's line otherwise); the scenarios themselves load when chosen.
#include <filesystem>
#include <string>
#include <vector>

namespace pheagle {

struct CatalogFlight {
  std::string aircraft, model, start;
  std::filesystem::path file;  // absolute
};

class FlightCatalog {
 public:
  static FlightCatalog load(const std::filesystem::path& catalog_file);
  // scenarios/fly_catalog.toml of the source tree.
  static std::filesystem::path default_path();

  const std::vector<CatalogFlight>& flights() const { return flights_; }
  bool empty() const { return flights_.empty(); }
  // In the order the catalog first names them.
  std::vector<std::string> aircraft() const;
  std::vector<std::string> models(const std::string& aircraft) const;
  // Indices into flights() of the starts of one aircraft and model.
  std::vector<int> starts(const std::string& aircraft, const std::string& model) const;
  // The entry flying this scenario file, -1 when none does.
  int find(const std::filesystem::path& file) const;

 private:
  std::vector<CatalogFlight> flights_;
};

}  // namespace pheagle
