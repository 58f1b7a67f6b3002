#include "app/flight_catalog.h"

#include <algorithm>

#include "sim/config.h"
#include "sim/data_dir.h"
#include "sim/input_error.h"

namespace pheagle {

namespace {

void add_unique(std::vector<std::string>* list, const std::string& s) {
  if (std::find(list->begin(), list->end(), s) == list->end()) list->push_back(s);
}

}  // namespace

std::filesystem::path FlightCatalog::default_path() {
  return find_data_dir().path / "scenarios" / "fly_catalog.toml";
}

FlightCatalog FlightCatalog::load(const std::filesystem::path& catalog_file) {
  const Config doc = Config::load_file(catalog_file);
  FlightCatalog c;
  for (const Config& t : doc.tables("flight")) {
    CatalogFlight f;
    f.aircraft = t.string("aircraft");
    f.model = t.string("model");
    f.start = t.string("start");
    const std::string file = t.string("file");
    f.file = std::filesystem::absolute(doc.directory() / file).lexically_normal();
    if (!std::filesystem::is_regular_file(f.file))
      throw InputError(t.place("file"), "flight catalog entry '" + f.aircraft + " / " + f.model + " / " + f.start + "'",
                       "a scenario file beside the catalog", "'" + file + "' (no such file)");
    if (c.find(f.file) >= 0)
      throw InputError(t.place("file"), "flight catalog", "each scenario listed once", "'" + file + "' again");
    t.check_all_used();
    c.flights_.push_back(std::move(f));
  }
  doc.check_all_used();
  if (c.flights_.empty())
    throw InputError(doc.place(), "flight catalog", "at least one [[flight]] table", "none");
  return c;
}

std::vector<std::string> FlightCatalog::aircraft() const {
  std::vector<std::string> out;
  for (const auto& f : flights_) add_unique(&out, f.aircraft);
  return out;
}

std::vector<std::string> FlightCatalog::models(const std::string& aircraft) const {
  std::vector<std::string> out;
  for (const auto& f : flights_)
    if (f.aircraft == aircraft) add_unique(&out, f.model);
  return out;
}

std::vector<int> FlightCatalog::starts(const std::string& aircraft, const std::string& model) const {
  std::vector<int> out;
  for (std::size_t i = 0; i < flights_.size(); ++i)
    if (flights_[i].aircraft == aircraft && flights_[i].model == model) out.push_back(static_cast<int>(i));
  return out;
}

int FlightCatalog::find(const std::filesystem::path& file) const {
  std::error_code ec;
  for (std::size_t i = 0; i < flights_.size(); ++i)
    if (std::filesystem::equivalent(flights_[i].file, file, ec)) return static_cast<int>(i);
  return -1;
}

}  // namespace pheagle
