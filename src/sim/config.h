#pragma once
// A read-only view of one TOML table of a scenario (or any TOML file), with
// the checks every block needs: typed getters with units, and errors that
// name the file, line, key, what was expected and what was found.
//
// Every key read is remembered; check_all_used() then rejects keys nobody
// read (a typo such as `amplitdue` is an error, not a silent default).
#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "sim/input_error.h"

namespace pheagle {

class TomlDocument;  // owns a parsed file (config.cpp)

class Config {
 public:
  // An empty table (every getter falls back to its default).
  Config();
  // Parses a TOML file; throws InputError with the parser's line and column.
  // named_at: where the path was written (an include or file key), for messages.
  static Config load_file(const std::filesystem::path& path, const SourcePlace& named_at = {});
  // Parses TOML text; `origin` names it in messages.
  static Config parse(std::string_view text, const std::string& origin);

  // Where this table came from ("scenarios/x.toml", table path "blocks.pid").
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  std::filesystem::path directory() const;  // folder of the file, for relative paths

  bool has(std::string_view key) const;
  std::vector<std::string> keys() const;

  // Numbers. A value may be a TOML number or a string with a unit ("-2 deg");
  // `unit` is the unit wanted back; a bare number is taken to be in `unit`.
  double number(std::string_view key, std::string_view unit = "") const;
  double number(std::string_view key, double fallback, std::string_view unit = "") const;
  int integer(std::string_view key) const;
  int integer(std::string_view key, int fallback) const;
  bool boolean(std::string_view key, bool fallback) const;
  std::string string(std::string_view key) const;
  std::string string(std::string_view key, const std::string& fallback) const;
  // One of `choices`; the error lists them.
  std::string choice(std::string_view key, const std::vector<std::string>& choices,
                     const std::string& fallback) const;
  // An array of numbers (a single number is an array of one).
  std::vector<double> numbers(std::string_view key, std::string_view unit = "") const;
  std::vector<std::string> strings(std::string_view key) const;
  // A matrix: an array of rows (arrays of numbers). A number is a 1x1 matrix.
  Eigen::MatrixXd matrix(std::string_view key) const;
  // Sub-tables.
  Config table(std::string_view key) const;  // empty Config when absent
  // An array of tables ([[key]] or key = [{...}, ...]); empty when absent.
  std::vector<Config> tables(std::string_view key) const;
  bool is_table(std::string_view key) const;
  bool is_string(std::string_view key) const;
  bool is_array(std::string_view key) const;

  // The place of a key's value (or of the table when the key is absent).
  SourcePlace place(std::string_view key = "") const;
  [[noreturn]] void fail(std::string_view key, const std::string& expected,
                         const std::string& found) const;
  // A required key is absent: the unknown key nearest to it (a misspelling)
  // when there is one, else "found nothing".
  [[noreturn]] void fail_missing(std::string_view key, const std::string& expected) const;
  // Text of a value for messages ("-2 deg", "[1, 2]", "a table").
  std::string describe(std::string_view key) const;

  // Throws for the first key that no getter read; lists the keys that were.
  void check_all_used() const;
  // Marks a key as read without reading it (handled elsewhere).
  void mark_used(std::string_view key) const;

  // Sets a value from text, creating tables along a dotted path
  // ("sim.dt_s", "0.005"): the text is parsed as a TOML value, or taken as a
  // string when it is not one. Used by --set.
  void set_from_text(std::string_view dotted_path, std::string_view value_text,
                     const std::string& origin);

  // A deep copy in a tree of its own (places still name the original file),
  // so a loader can add to it without changing the scenario as written.
  Config detached_copy() const;
  // Copies every entry of `other` into this table (replacing same keys), so
  // one table can be built from several places of a scenario.
  void merge_from(const Config& other);

  // Writes the table back as TOML (for a run's record of what it flew).
  std::string to_toml() const;

 private:
  Config(std::shared_ptr<TomlDocument> doc, const void* table, std::string file, std::string path);
  const void* node(std::string_view key) const;  // toml::node*, marks used

  std::shared_ptr<TomlDocument> doc_;
  const void* table_ = nullptr;  // toml::table*
  std::string file_;
  std::string path_;
  mutable std::set<std::string, std::less<>> used_;
};

}  // namespace pheagle
