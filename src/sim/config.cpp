#include "sim/config.h"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <spdlog/spdlog.h>
#include <toml++/toml.h>

#include "sim/input_file.h"
#include "sim/nearest_key.h"
#include "sim/toml_bounds.h"
#include "sim/units.h"

namespace pheagle {

// Owns the parsed tree; Configs share it and point at tables inside it.
class TomlDocument {
 public:
  toml::table root;
  // Values a --set put in: dotted path -> the argument, so an error in one
  // names the --set, not the file it overrode.
  std::map<std::string, std::string> set_origins;
  // Places already warned about (a bare angle): a table read twice, by a
  // trim and by the block it trims, warns once.
  std::set<std::string> warned;
};

namespace {

const toml::table* as_table(const void* p) { return static_cast<const toml::table*>(p); }
const toml::node* as_node(const void* p) { return static_cast<const toml::node*>(p); }

SourcePlace place_of(const toml::node& n, const std::string& file) {
  const auto& s = n.source();
  // A value merged in from another file (include, [initial]) names its own.
  const std::string& origin = s.path && !s.path->empty() ? *s.path : file;
  return SourcePlace{origin, static_cast<int>(s.begin.line), static_cast<int>(s.begin.column)};
}

std::string node_text(const toml::node& n) {
  if (n.is_table()) return "a table";
  if (auto s = n.value<std::string>()) return "\"" + *s + "\"";
  std::ostringstream os;
  n.visit([&](auto&& v) { os << v; });
  return os.str();
}

std::string join_path(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

// toml++ copies a node without its source region (by design, toml++ issue
// 49), so a copied table would lose every file:line. The copy is ours and
// not const, so its regions are written back from the original's.
void copy_sources(const toml::node& from, toml::node& to) {
  const_cast<toml::source_region&>(to.source()) = from.source();
  if (const auto* ft = from.as_table()) {
    auto* tt = to.as_table();
    for (const auto& [k, v] : *ft)
      if (auto* w = tt ? tt->get(k.str()) : nullptr) copy_sources(v, *w);
  } else if (const auto* fa = from.as_array()) {
    auto* ta = to.as_array();
    for (std::size_t i = 0; ta && i < fa->size() && i < ta->size(); ++i) copy_sources(*fa->get(i), *ta->get(i));
  }
}

// The --set origins under table `from_path`, as they would be under `to_path`.
void copy_set_origins(const std::map<std::string, std::string>& from, const std::string& from_path,
                      std::map<std::string, std::string>& to, const std::string& to_path) {
  const std::string prefix = from_path.empty() ? "" : from_path + ".";
  for (const auto& [path, origin] : from)
    if (path.compare(0, prefix.size(), prefix) == 0) to[join_path(to_path, path.substr(prefix.size()))] = origin;
}

}  // namespace

Config::Config() : doc_(std::make_shared<TomlDocument>()) { table_ = &doc_->root; }

Config::Config(std::shared_ptr<TomlDocument> doc, const void* table, std::string file,
               std::string path)
    : doc_(std::move(doc)), table_(table), file_(std::move(file)), path_(std::move(path)) {}

Config Config::parse(std::string_view text, const std::string& origin) {
  check_toml_bounds(text, origin);
  auto doc = std::make_shared<TomlDocument>();
  try {
    doc->root = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    const auto& s = e.source();
    throw InputError(SourcePlace{origin, static_cast<int>(s.begin.line),
                                 static_cast<int>(s.begin.column)},
                     std::string("TOML syntax: ") + std::string(e.description()));
  }
  const void* t = &doc->root;
  return Config(doc, t, origin, "");
}

Config Config::load_file(const std::filesystem::path& path, const SourcePlace& named_at) {
  return parse(read_input_file(path, "TOML file", kMaxTomlInputBytes, named_at), path.string());
}

std::filesystem::path Config::directory() const {
  if (file_.empty()) return std::filesystem::current_path();
  return std::filesystem::absolute(std::filesystem::path(file_)).parent_path();
}

bool Config::has(std::string_view key) const { return as_table(table_)->contains(key); }

std::vector<std::string> Config::keys() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : *as_table(table_)) out.emplace_back(k.str());
  return out;
}

const void* Config::node(std::string_view key) const {
  used_.insert(std::string(key));
  return as_table(table_)->get(key);
}

void Config::mark_used(std::string_view key) const { used_.insert(std::string(key)); }

SourcePlace Config::place(std::string_view key) const {
  if (!key.empty())
    if (auto it = doc_->set_origins.find(join_path(path_, key)); it != doc_->set_origins.end())
      return SourcePlace{it->second, 0, 0};
  if (!key.empty())
    if (const auto* n = as_table(table_)->get(key)) return place_of(*n, file_);
  return place_of(*as_table(table_), file_);
}

std::string Config::describe(std::string_view key) const {
  const auto* n = as_table(table_)->get(key);
  return n ? node_text(*n) : std::string("nothing");
}

void Config::fail(std::string_view key, const std::string& expected, const std::string& found) const {
  throw InputError(place(key), "'" + join_path(path_, key) + "'", expected, found);
}

namespace {

// A number from a TOML number or "value unit" string, converted to `unit`.
std::optional<double> quantity_of(const toml::node& n, std::string_view unit, std::string* why) {
  if (auto d = n.value<double>()) {  // toml++ converts integers too
    if (!std::isfinite(*d)) {
      *why = "a finite number";
      return std::nullopt;
    }
    return *d;
  }
  if (auto s = n.value<std::string>()) {
    auto q = parse_quantity(*s);
    if (!q && starts_with_number(*s)) {
      *why = "a number with a known unit (" + known_units() + ")";
      return std::nullopt;
    }
    if (!q) {
      *why = unit.empty() ? std::string("a number") : "a number, optionally with a unit (in " + std::string(unit) + ")";
      return std::nullopt;
    }
    if (q->unit.empty() || unit.empty() || q->unit == unit) {
      if (!q->unit.empty() && unit.empty() && q->unit != "1") {
        *why = "a plain number (this value has no unit)";
        return std::nullopt;
      }
      return q->value;
    }
    auto v = convert_units(q->value, q->unit, unit);
    if (!v) {
      *why = "a value in " + std::string(unit) + " or a unit convertible to it";
      return std::nullopt;
    }
    return *v;
  }
  *why = unit.empty() ? std::string("a number") : "a number (in " + std::string(unit) + ")";
  return std::nullopt;
}

}  // namespace

// A number with no unit where an angle is read is radians; beyond 0.5 rad
// (28.6 deg) it was more likely meant in degrees (`amplitude = -2` flew
// -114.6 deg of elevator): say so once, where it was written.
static void warn_if_bare_angle(const toml::node& n, std::string_view key, double rad, const SourcePlace& where,
                        std::set<std::string>& warned) {
  if (!(std::abs(rad) > 0.5)) return;
  // A key that names its unit (phase_rad, theta_cmd_rad) means radians.
  if (key.ends_with("_rad")) return;
  std::string text;
  if (n.is_number()) {
    text = node_text(n);
  } else if (auto s = n.value<std::string>()) {
    const auto q = parse_quantity(*s);
    if (!q || !q->unit.empty()) return;
    text = *s;
  } else {
    return;
  }
  if (!warned.insert(where.str() + std::string(key)).second) return;
  spdlog::warn("{}: {} = {} is a bare angle in rad ({:.1f} deg); write \"{} deg\" if degrees were meant",
               where.str(), key, text, rad * 57.29577951308232, text);
}

double Config::number(std::string_view key, std::string_view unit) const {
  const auto* n = as_node(node(key));
  if (!n) fail_missing(key, unit.empty() ? "a number" : "a number in " + std::string(unit));
  std::string why;
  auto v = quantity_of(*n, unit, &why);
  if (!v) fail(key, why, node_text(*n));
  if (unit == "rad") warn_if_bare_angle(*n, key, *v, place(key), doc_->warned);
  return *v;
}

double Config::number(std::string_view key, double fallback, std::string_view unit) const {
  if (!has(key)) {
    mark_used(key);
    return fallback;
  }
  return number(key, unit);
}

int Config::integer(std::string_view key) const {
  const auto* n = as_node(node(key));
  if (!n) fail_missing(key, "a whole number");
  auto v = n->value_exact<int64_t>();
  if (!v || *v < INT32_MIN || *v > INT32_MAX) fail(key, "a whole number", node_text(*n));
  return static_cast<int>(*v);
}

int Config::integer(std::string_view key, int fallback) const {
  if (!has(key)) {
    mark_used(key);
    return fallback;
  }
  return integer(key);
}

bool Config::boolean(std::string_view key, bool fallback) const {
  const auto* n = as_node(node(key));
  if (!n) return fallback;
  auto v = n->value_exact<bool>();
  if (!v) fail(key, "true or false", node_text(*n));
  return *v;
}

std::string Config::string(std::string_view key) const {
  const auto* n = as_node(node(key));
  if (!n) fail_missing(key, "a string");
  auto v = n->value_exact<std::string>();
  if (!v) fail(key, "a string", node_text(*n));
  return *v;
}

std::string Config::string(std::string_view key, const std::string& fallback) const {
  if (!has(key)) {
    mark_used(key);
    return fallback;
  }
  return string(key);
}

std::string Config::choice(std::string_view key, const std::vector<std::string>& choices,
                           const std::string& fallback) const {
  std::string v = string(key, fallback);
  for (const auto& c : choices)
    if (c == v) return v;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(key, "one of " + list, "\"" + v + "\"");
}

bool Config::is_table(std::string_view key) const {
  const auto* n = as_table(table_)->get(key);
  return n && n->is_table();
}
bool Config::is_string(std::string_view key) const {
  const auto* n = as_table(table_)->get(key);
  return n && n->is_string();
}
bool Config::is_array(std::string_view key) const {
  const auto* n = as_table(table_)->get(key);
  return n && n->is_array();
}

std::vector<double> Config::numbers(std::string_view key, std::string_view unit) const {
  const auto* n = as_node(node(key));
  if (!n) fail_missing(key, "an array of numbers");
  std::vector<double> out;
  std::string why;
  if (const auto* arr = n->as_array()) {
    for (const auto& e : *arr) {
      auto v = quantity_of(e, unit, &why);
      if (!v) throw InputError(place_of(e, file_), "'" + join_path(path_, key) + "' element " + std::to_string(out.size()), why, node_text(e));
      out.push_back(*v);
    }
    return out;
  }
  auto v = quantity_of(*n, unit, &why);
  if (!v) fail(key, "an array of numbers", node_text(*n));
  out.push_back(*v);
  return out;
}

std::vector<std::string> Config::strings(std::string_view key) const {
  const auto* n = as_node(node(key));
  if (!n) fail_missing(key, "an array of strings");
  std::vector<std::string> out;
  if (auto s = n->value_exact<std::string>()) return {*s};
  const auto* arr = n->as_array();
  if (!arr) fail(key, "an array of strings", node_text(*n));
  for (const auto& e : *arr) {
    auto s = e.value_exact<std::string>();
    if (!s) throw InputError(place_of(e, file_), "'" + join_path(path_, key) + "' element " + std::to_string(out.size()), "a string", node_text(e));
    out.push_back(*s);
  }
  return out;
}

Eigen::MatrixXd Config::matrix(std::string_view key) const {
  const auto* n = as_node(node(key));
  if (!n) fail_missing(key, "a matrix (an array of rows)");
  std::string why;
  if (!n->is_array()) {
    auto v = quantity_of(*n, "", &why);
    if (!v) fail(key, "a matrix (an array of rows)", node_text(*n));
    return Eigen::MatrixXd::Constant(1, 1, *v);
  }
  const auto& rows = *n->as_array();
  if (rows.empty()) return Eigen::MatrixXd(0, 0);
  // A flat array of numbers is one row.
  const bool flat = !rows[0].is_array();
  const size_t nr = flat ? 1 : rows.size();
  const size_t nc = flat ? rows.size() : rows[0].as_array()->size();
  Eigen::MatrixXd m(static_cast<Eigen::Index>(nr), static_cast<Eigen::Index>(nc));
  for (size_t i = 0; i < nr; ++i) {
    const toml::array* row = flat ? &rows : rows[i].as_array();
    if (!row) throw InputError(place_of(rows[i], file_), "'" + join_path(path_, key) + "' row " + std::to_string(i + 1), "an array of numbers", node_text(rows[i]));
    if (row->size() != nc)
      throw InputError(place_of(flat ? *n : rows[i], file_), "'" + join_path(path_, key) + "' row " + std::to_string(i + 1),
                       std::to_string(nc) + " numbers (as in row 1)", std::to_string(row->size()));
    for (size_t j = 0; j < nc; ++j) {
      auto v = quantity_of((*row)[j], "", &why);
      if (!v) throw InputError(place_of((*row)[j], file_), "'" + join_path(path_, key) + "' row " + std::to_string(i + 1) + " column " + std::to_string(j + 1), "a finite number", node_text((*row)[j]));
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = *v;
    }
  }
  return m;
}

Config Config::table(std::string_view key) const {
  const auto* n = as_node(node(key));
  if (!n) {
    // An empty table owned by this document, so places still name the file.
    static const toml::table empty;
    return Config(doc_, &empty, file_, join_path(path_, key));
  }
  if (!n->is_table()) fail(key, "a table", node_text(*n));
  return Config(doc_, n->as_table(), file_, join_path(path_, key));
}

std::vector<Config> Config::tables(std::string_view key) const {
  const auto* n = as_node(node(key));
  if (!n) return {};
  const auto* arr = n->as_array();
  if (!arr) fail(key, "an array of tables", node_text(*n));
  std::vector<Config> out;
  for (const auto& e : *arr) {
    const std::string where = join_path(path_, key) + "[" + std::to_string(out.size()) + "]";
    if (!e.is_table()) throw InputError(place_of(e, file_), "'" + where + "'", "a table", node_text(e));
    out.push_back(Config(doc_, e.as_table(), file_, where));
  }
  return out;
}

void Config::check_all_used() const {
  for (const auto& [k, v] : *as_table(table_)) {
    if (used_.count(k.str())) continue;
    std::string known;
    for (const auto& u : used_) known += (known.empty() ? "" : ", ") + u;
    const std::vector<std::string> candidates(used_.begin(), used_.end());
    throw InputError(place_of(v, file_), "unknown key '" + join_path(path_, k.str()) + "'",
                     known.empty() ? std::string("no keys here") : "one of: " + known,
                     "'" + std::string(k.str()) + "'" + did_you_mean(k.str(), candidates));
  }
}

void Config::fail_missing(std::string_view key, const std::string& expected) const {
  // A required key that is absent is often present misspelt ("amplitdue"):
  // then the misspelling is the error, at its own line.
  for (const auto& [k, v] : *as_table(table_)) {
    if (used_.count(k.str()) || k.str() == key) continue;
    // Short keys are left alone: "ki" beside a missing "kp" is a key of its own.
    if (key.size() >= 4 && nearest_key(k.str(), {std::string(key)}))
      throw InputError(place_of(v, file_), "unknown key '" + join_path(path_, k.str()) + "'",
                       "'" + std::string(key) + "' (required here)",
                       "'" + std::string(k.str()) + "' (did you mean '" + std::string(key) + "'?)");
  }
  fail(key, expected, "nothing (the key is required)");
}

namespace {
// "a.b.\"c.d\"" -> {a, b, c.d}: TOML's dotted keys, where a quoted part may
// hold dots. Empty parts and unclosed quotes are nullopt.
std::optional<std::vector<std::string>> split_dotted_key(std::string_view path) {
  std::vector<std::string> parts;
  std::string cur;
  bool quoted = false, was_quoted = false;
  for (char ch : path) {
    if (ch == '"') {
      quoted = !quoted;
      was_quoted = true;
    } else if (ch == '.' && !quoted) {
      if (cur.empty() && !was_quoted) return std::nullopt;
      parts.push_back(cur);
      cur.clear();
      was_quoted = false;
    } else {
      cur += ch;
    }
  }
  if (quoted || (cur.empty() && !was_quoted)) return std::nullopt;
  parts.push_back(cur);
  return parts;
}
}  // namespace

void Config::set_from_text(std::string_view dotted_path, std::string_view value_text,
                           const std::string& origin) {
  const auto parts = split_dotted_key(dotted_path);
  if (!parts)
    throw InputError(SourcePlace{origin, 0, 0}, "--set " + std::string(dotted_path),
                     "a dotted key such as sim.dt_s (quote parts holding dots: set.\"pid.kp\")",
                     "an empty part or an unclosed quote");
  auto* t = const_cast<toml::table*>(as_table(table_));
  for (size_t i = 0; i + 1 < parts->size(); ++i) {
    const std::string& part = (*parts)[i];
    auto* next = t->get(part);
    if (!next) {
      t->insert(part, toml::table{});
      next = t->get(part);
    }
    if (!next->is_table())
      throw InputError(SourcePlace{origin, 0, 0}, "--set " + std::string(dotted_path),
                       "'" + part + "' to be a table", node_text(*next));
    t = next->as_table();
  }
  const std::string& last = parts->back();
  std::string joined;
  for (const auto& p : *parts) joined = join_path(joined, p);
  doc_->set_origins[join_path(path_, joined)] = origin;
  // Parse the value as TOML; fall back to a string ("-2 deg").
  check_toml_bounds("v = " + std::string(value_text), "--set " + std::string(dotted_path));
  try {
    auto tmp = toml::parse("v = " + std::string(value_text));
    if (auto* v = tmp.get("v")) {
      t->insert_or_assign(last, *v);
      return;
    }
  } catch (const toml::parse_error&) {
  }
  t->insert_or_assign(last, std::string(value_text));
}

Config Config::detached_copy() const {
  auto doc = std::make_shared<TomlDocument>();
  doc->root = *as_table(table_);
  copy_sources(*as_table(table_), doc->root);
  copy_set_origins(doc_->set_origins, path_, doc->set_origins, path_);
  const void* t = &doc->root;
  return Config(doc, t, file_, path_);
}

void Config::merge_from(const Config& other) {
  auto* t = const_cast<toml::table*>(as_table(table_));
  for (const auto& [k, v] : *as_table(other.table_)) {
    t->insert_or_assign(k, v);
    copy_sources(v, *t->get(k.str()));  // each value keeps its own file and line
  }
  copy_set_origins(other.doc_->set_origins, other.path_, doc_->set_origins, path_);
}

std::string Config::to_toml() const {
  std::ostringstream os;
  os << *as_table(table_);
  return os.str();
}

}  // namespace pheagle
