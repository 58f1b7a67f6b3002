// Scenery TOML -> Scenery, with every bad key or value reported as
// file:line:col, what it is, what was expected and what was found.
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <toml++/toml.h>

#include "render/scenery.h"
#include "sim/data_dir.h"
#include "sim/finite_cast.h"
#include "sim/input_file.h"
#include "sim/nearest_key.h"
#include "sim/toml_bounds.h"
#include "sim/input_error.h"

namespace pheagle {
namespace {

SourcePlace place_of(const toml::source_region& r, const std::string& file) {
  return SourcePlace{file, static_cast<int>(r.begin.line), static_cast<int>(r.begin.column)};
}

std::string found_text(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "the string \"" + n.as_string()->get() + "\"";
    case toml::node_type::integer: return std::to_string(n.as_integer()->get());
    case toml::node_type::floating_point: return std::to_string(n.as_floating_point()->get());
    case toml::node_type::boolean: return n.as_boolean()->get() ? "true" : "false";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a value of another type";
  }
}

// Reads one table's keys into fields; keys it was not asked for are errors
// (a misspelled key would otherwise be ignored silently).
class TableReader {
 public:
  TableReader(const toml::table& t, std::string file, std::string context)
      : t_(t), file_(std::move(file)), context_(std::move(context)) {}

  void number(const char* key, double* out, double min, double max) {
    const toml::node* n = take(key);
    if (n == nullptr) return;
    const std::optional<double> v = n->value<double>();
    if (!n->is_number() || !v || !std::isfinite(*v) || *v < min || *v > max)
      throw InputError(place_of(n->source(), file_), context_ + "." + key,
                       "a number in [" + fmt(min) + ", " + fmt(max) + "]", found_text(*n));
    *out = *v;
  }
  void integer(const char* key, int* out, int min, int max) {
    const toml::node* n = take(key);
    if (n == nullptr) return;
    if (!n->is_integer() || n->as_integer()->get() < min || n->as_integer()->get() > max)
      throw InputError(place_of(n->source(), file_), context_ + "." + key,
                       "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]",
                       found_text(*n));
    *out = static_cast<int>(n->as_integer()->get());
  }
  void string(const char* key, std::string* out) {
    const toml::node* n = take(key);
    if (n == nullptr) return;
    if (!n->is_string())
      throw InputError(place_of(n->source(), file_), context_ + "." + key, "a string", found_text(*n));
    *out = n->as_string()->get();
  }
  void color(const char* key, Rgb* out) {
    const toml::node* n = take(key);
    if (n == nullptr) return;
    const toml::array* a = n->as_array();
    float c[3] = {0, 0, 0};
    bool ok = a != nullptr && a->size() == 3;
    for (std::size_t i = 0; ok && i < 3; ++i) {
      const std::optional<double> v = (*a)[i].value<double>();
      ok = (*a)[i].is_number() && v && *v >= 0 && *v <= 1;
      if (ok) c[i] = static_cast<float>(*v);
    }
    if (!ok)
      throw InputError(place_of(n->source(), file_), context_ + "." + key,
                       "an array of three numbers 0..1 [r, g, b]", found_text(*n));
    *out = Rgb{c[0], c[1], c[2]};
  }
  void allow(const char* key) { (void)take(key); }
  [[noreturn]] void fail_at(const char* key, const std::string& expected, const std::string& found) const {
    const toml::node* n = t_.get(key);
    throw InputError(place_of(n ? n->source() : t_.source(), file_), context_ + "." + key, expected, found);
  }
  void finish() const {
    for (auto&& [k, v] : t_) {
      if (!used_.count(std::string(k.str())))
        throw InputError(place_of(k.source(), file_), "key in " + context_,
                         "one of: " + known_,
                         "unknown key \"" + std::string(k.str()) + "\"" + did_you_mean(k.str(), known_keys()));
    }
  }

 private:
  std::vector<std::string> known_keys() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : used_) out.push_back(k);
    return out;
  }
  const toml::node* take(const char* key) {
    used_.insert({key, true});
    known_ += (known_.empty() ? "" : ", ") + std::string(key);
    return t_.get(key);
  }
  static std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }
  const toml::table& t_;
  std::string file_, context_, known_;
  std::map<std::string, bool> used_;
};

constexpr double kBig = 1e7;  // 1,900 miles: nothing in a scenery is farther

// [[name]] arrays of tables: each entry read by `read`.
// At most max_entries of them (the limits are in render/scenery.h).
void for_each_entry(const toml::table& root, const char* name, int max_entries, const std::string& file,
                    const std::function<void(TableReader&)>& read) {
  const toml::node* n = root.get(name);
  if (n == nullptr) return;
  const toml::array* arr = n->as_array();
  if (arr == nullptr)
    throw InputError(place_of(n->source(), file), name, std::string("[[") + name + "]] tables",
                     found_text(*n));
  if (arr->size() > static_cast<std::size_t>(max_entries))
    throw InputError(place_of((*arr)[static_cast<std::size_t>(max_entries)].source(), file), name,
                     "at most " + std::to_string(max_entries) + " [[" + name + "]] tables",
                     std::to_string(arr->size()));
  int index = 0;
  for (const toml::node& e : *arr) {
    ++index;
    const toml::table* t = e.as_table();
    if (t == nullptr)
      throw InputError(place_of(e.source(), file), name, "a table", found_text(e));
    TableReader r(*t, file, std::string(name) + "[" + std::to_string(index) + "]");
    read(r);
    r.finish();
  }
}

void read_place(TableReader& r, double* north, double* east) {
  r.number("north_ft", north, -kBig, kBig);
  r.number("east_ft", east, -kBig, kBig);
}

}  // namespace

std::string runway_designator(double heading_deg) {
  // A non-finite heading has no designator: "36" rather than an undefined conversion.
  int n = rounded_int(std::fmod(std::fmod(heading_deg, 360.0) + 360.0, 360.0) / 10.0, 36);
  if (n == 0) n = 36;
  char buf[8];
  std::snprintf(buf, sizeof buf, "%02d", n);
  return buf;
}

Scenery parse_scenery(const std::string& text, const std::string& file) {
  check_toml_bounds(text, file);
  toml::table root;
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw InputError(place_of(e.source(), file), "TOML syntax", "valid TOML",
                     std::string(e.description()));
  }
  Scenery s;
  s.source_file = file;
  const std::filesystem::path dir = std::filesystem::path(file).parent_path();

  TableReader top(root, file, "scenery");
  int format = 1;
  top.integer("format", &format, 1, 1);
  top.string("name", &s.name);
  // Sections are read below; mark them as known at the top level.
  for (const char* section : {"sky", "ground", "tower_view", "runway", "pavement", "building",
                              "tower", "forest", "hill"}) {
    const toml::node* n = root.get(section);
    const bool is_array = std::string(section) != "sky" && std::string(section) != "ground" &&
                          std::string(section) != "tower_view";
    if (n != nullptr && !is_array && !n->is_table())
      throw InputError(place_of(n->source(), file), section,
                       std::string("a [") + section + "] table", found_text(*n));
  }

  if (const toml::table* t = root.get_as<toml::table>("sky")) {
    TableReader r(*t, file, "sky");
    r.color("zenith_rgb", &s.sky.zenith);
    r.color("horizon_rgb", &s.sky.horizon);
    r.color("haze_rgb", &s.sky.haze);
    r.number("visibility_ft", &s.sky.visibility_ft, 100, 1e9);
    r.number("sun_azimuth_deg", &s.sky.sun_azimuth_deg, -360, 360);
    r.number("sun_elevation_deg", &s.sky.sun_elevation_deg, 1, 90);
    r.finish();
  }
  if (const toml::table* t = root.get_as<toml::table>("ground")) {
    TableReader r(*t, file, "ground");
    r.string("texture", &s.ground.texture_file);
    r.number("detail_tile_ft", &s.ground.detail_tile_ft, 1, 1e5);
    r.number("field_tile_ft", &s.ground.field_tile_ft, 1, 1e6);
    r.finish();
    if (!s.ground.texture_file.empty()) {
      std::filesystem::path p(s.ground.texture_file);
      if (p.is_relative()) p = dir / p;
      if (!std::filesystem::exists(p))
        throw InputError(place_of(t->get("texture")->source(), file), "ground.texture",
                         "a PNG file (relative to the scenery file)", "\"" + p.string() + "\" (missing)");
      s.ground.texture_file = p.string();
    }
    // The two repeats must line up, or the eye-relative texture offsets drift.
    const double k = std::round(s.ground.field_tile_ft / s.ground.detail_tile_ft);
    s.ground.field_tile_ft = std::max(1.0, k) * s.ground.detail_tile_ft;
  }
  for_each_entry(root, "runway", kMaxSceneryRunways, file, [&](TableReader& r) {
    RunwayDef d;
    r.string("designator", &d.designator);
    r.number("threshold_north_ft", &d.threshold_north_ft, -kBig, kBig);
    r.number("threshold_east_ft", &d.threshold_east_ft, -kBig, kBig);
    r.number("heading_deg", &d.heading_deg, -360, 360);
    r.number("length_ft", &d.length_ft, 500, 30000);
    r.number("width_ft", &d.width_ft, 40, 400);
    if (d.designator.empty()) d.designator = runway_designator(d.heading_deg);
    s.runways.push_back(d);
  });
  for_each_entry(root, "pavement", kMaxSceneryPavements, file, [&](TableReader& r) {
    PavementDef d;
    read_place(r, &d.north_ft, &d.east_ft);
    r.number("length_ft", &d.length_ft, 1, 1e5);
    r.number("width_ft", &d.width_ft, 1, 1e5);
    r.number("heading_deg", &d.heading_deg, -360, 360);
    s.pavements.push_back(d);
  });
  for_each_entry(root, "building", kMaxSceneryBuildings, file, [&](TableReader& r) {
    BuildingDef d;
    read_place(r, &d.north_ft, &d.east_ft);
    r.number("length_ft", &d.length_ft, 1, 1e4);
    r.number("width_ft", &d.width_ft, 1, 1e4);
    r.number("height_ft", &d.height_ft, 1, 3000);
    r.number("heading_deg", &d.heading_deg, -360, 360);
    r.color("wall_rgb", &d.wall);
    r.color("roof_rgb", &d.roof);
    s.buildings.push_back(d);
  });
  for_each_entry(root, "tower", kMaxSceneryTowers, file, [&](TableReader& r) {
    TowerDef d;
    read_place(r, &d.north_ft, &d.east_ft);
    r.number("height_ft", &d.height_ft, 10, 1000);
    r.number("shaft_ft", &d.shaft_ft, 2, 200);
    r.number("cab_ft", &d.cab_ft, 4, 200);
    s.towers.push_back(d);
  });
  long trees = 0;
  for_each_entry(root, "forest", kMaxSceneryForests, file, [&](TableReader& r) {
    ForestDef d;
    read_place(r, &d.north_ft, &d.east_ft);
    r.number("radius_ft", &d.radius_ft, 0, 1e5);
    r.integer("count", &d.count, 1, kMaxSceneryTreesPerForest);
    trees += d.count;
    if (trees > kMaxSceneryTrees)
      r.fail_at("count", "at most " + std::to_string(kMaxSceneryTrees) + " trees in all forests together",
                std::to_string(trees) + " with this forest");
    r.number("height_ft", &d.height_ft, 2, 300);
    int seed = 1;
    r.integer("seed", &seed, 0, 1 << 30);
    d.seed = static_cast<unsigned>(seed);
    s.forests.push_back(d);
  });
  for_each_entry(root, "hill", kMaxSceneryHills, file, [&](TableReader& r) {
    HillDef d;
    read_place(r, &d.north_ft, &d.east_ft);
    r.number("radius_ft", &d.radius_ft, 10, 1e6);
    r.number("height_ft", &d.height_ft, 1, 20000);
    r.color("color_rgb", &d.color);
    s.hills.push_back(d);
  });
  if (!s.towers.empty()) {
    // Just outside the cab glass on the side facing the runway: an eye
    // inside the cab would see its walls.
    const TowerDef& t = s.towers.front();
    Eigen::Vector2d toward(-t.north_ft, -t.east_ft);
    if (!s.runways.empty())
      toward = Eigen::Vector2d(s.runways[0].threshold_north_ft - t.north_ft, s.runways[0].threshold_east_ft - t.east_ft);
    toward = toward.norm() > 1 ? toward.normalized() : Eigen::Vector2d(1, 0);
    const Eigen::Vector2d eye = Eigen::Vector2d(t.north_ft, t.east_ft) + 0.85 * t.cab_ft * toward;
    s.tower_eye_ned_ft = Eigen::Vector3d(eye.x(), eye.y(), -(t.height_ft + 6.0));
  }
  if (const toml::table* t = root.get_as<toml::table>("tower_view")) {
    TableReader r(*t, file, "tower_view");
    double n = s.tower_eye_ned_ft.x(), e = s.tower_eye_ned_ft.y(), h = -s.tower_eye_ned_ft.z();
    r.number("eye_north_ft", &n, -kBig, kBig);
    r.number("eye_east_ft", &e, -kBig, kBig);
    r.number("eye_height_ft", &h, 1, 1e5);
    r.finish();
    s.tower_eye_ned_ft = Eigen::Vector3d(n, e, -h);
  }
  // Top-level keys: the scalars read above plus the sections.
  for (const char* section : {"sky", "ground", "tower_view", "runway", "pavement", "building",
                              "tower", "forest", "hill"})
    top.allow(section);
  top.finish();
  return s;
}

Scenery load_scenery(const std::string& path) {
  return parse_scenery(read_input_file(path, "scenery file", kMaxTomlInputBytes), path);
}

std::string default_scenery_path() { return (find_data_dir().path / "scenery" / "default_airfield.toml").string(); }

}  // namespace pheagle
