#include "app/batch_table.h"

#include <charconv>
#include <fmt/format.h>
#include <fstream>
#include <set>
#include <sstream>

namespace pheagle {

namespace {

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '\n' || c == '\r') c = ' ';
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

// Commas outside quotes + 1.
size_t count_cells(const std::string& line) {
  size_t n = 1;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) ++n;
  }
  return n;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw InputError(SourcePlace{p.string(), 0, 0}, "cannot read the file");
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

nlohmann::json read_sidecar(const std::filesystem::path& table) {
  const auto p = sidecar_path(table);
  if (!std::filesystem::exists(p))
    throw InputError(SourcePlace{table.string(), 0, 0}, "a batch table", "its sidecar " + p.string() + " beside it",
                     "no such file");
  try {
    return nlohmann::json::parse(read_text(p));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(SourcePlace{p.string(), 0, 0}, "sidecar", "JSON written by pheagle batch", e.what());
  }
}

}  // namespace

const char* to_string(RunResult::Status s) {
  switch (s) {
    case RunResult::Status::ok: return "ok";
    case RunResult::Status::frozen: return "frozen";
    case RunResult::Status::crashed: return "crashed";
    case RunResult::Status::error: return "error";
    case RunResult::Status::stopped: return "stopped";
  }
  return "?";
}

std::string table_header(const BatchStudy& study) {
  std::string h = "run";
  for (const auto& k : study.keys) h += "," + csv_cell(k.column);
  for (const auto& o : study.outputs) h += "," + csv_cell(o.column);
  return h + ",status,message";
}

std::string format_row(const BatchStudy& study, const RunInputs& in, const RunResult& r) {
  PHEAGLE_ASSERT(in.cells.size() == study.keys.size());
  PHEAGLE_ASSERT(r.values.empty() || r.values.size() == study.outputs.size());
  std::string row = std::to_string(in.index);
  for (const auto& c : in.cells) row += "," + csv_cell(c);
  for (size_t i = 0; i < study.outputs.size(); ++i) row += "," + (r.values.empty() ? "" : format_number(r.values[i]));
  return row + "," + to_string(r.status) + "," + csv_cell(r.message);
}

std::map<long, std::string> read_table_rows(const std::filesystem::path& table, const std::string& header,
                                            bool repair) {
  const std::string text = read_text(table);
  std::map<long, std::string> rows;
  const size_t cells = count_cells(header);
  size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    const size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {  // torn: the run is flown again
      if (repair) std::filesystem::resize_file(table, pos);
      break;
    }
    const std::string line = text.substr(pos, nl - pos);
    ++line_no;
    const SourcePlace where{table.string(), line_no, 0};
    if (line_no == 1) {
      if (line != header)
        throw InputError(where, "table header", "the header of this study: " + header,
                         line + " (the table is of another study; choose another --out)");
    } else {
      long index = -1;
      const auto r = std::from_chars(line.data(), line.data() + line.size(), index);
      if (r.ec != std::errc() || r.ptr == line.data() + line.size() || *r.ptr != ',' || index < 0)
        throw InputError(where, "table row", "a run index, then the cells", line);
      if (count_cells(line) != cells)
        throw InputError(where, "table row", std::to_string(cells) + " cells", std::to_string(count_cells(line)));
      if (!rows.emplace(index, line).second) throw InputError(where, "table row", "each run once", "run " + std::to_string(index) + " again");
    }
    pos = nl + 1;
  }
  if (line_no == 0 && repair && !text.empty()) std::filesystem::resize_file(table, 0);
  return rows;
}

void write_table(const std::filesystem::path& table, const std::string& header,
                 const std::map<long, std::string>& rows) {
  const auto tmp = std::filesystem::path(table.string() + ".tmp");
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw InputError(SourcePlace{tmp.string(), 0, 0}, "cannot write the file");
    f << header << '\n';
    for (const auto& [index, row] : rows) f << row << '\n';
    if (!f.flush()) throw InputError(SourcePlace{tmp.string(), 0, 0}, "cannot write the file");
  }
  std::filesystem::rename(tmp, table);
}

std::filesystem::path sidecar_path(const std::filesystem::path& table) {
  auto p = table;
  return p.replace_extension(".json");
}

nlohmann::json study_description(const BatchStudy& s, int shard_k, int shard_n) {
  nlohmann::json j;
  j["pheagle_version"] = PHEAGLE_VERSION;
  j["study"] = s.file.filename().string();
  j["scenario"] = s.scenario_as_written;
  j["scenario_fnv1a"] = fmt::format("{:016x}", s.scenario_fnv1a);
  j["kind"] = s.kind == BatchStudy::Kind::grid ? "grid" : "monte_carlo";
  j["runs"] = s.runs;
  j["seed"] = s.seed;
  for (const auto& k : s.keys) {
    nlohmann::json jk{{"key", k.key}, {"column", k.column}, {"unit", k.unit}};
    if (s.kind == BatchStudy::Kind::grid) {
      jk["values"] = k.grid_texts;
    } else if (k.dist.kind == Distribution::Kind::uniform) {
      jk["distribution"] = "uniform";
      jk["low"] = k.dist.a;
      jk["high"] = k.dist.b;
    } else {
      jk["distribution"] = "normal";
      jk["mean"] = k.dist.a;
      jk["sd"] = k.dist.b;
    }
    j["keys"].push_back(jk);
  }
  for (const auto& o : s.outputs)
    j["outputs"].push_back({{"column", o.column}, {"stat", to_string(o.stat)}, {"signal", o.signal}, {"unit", o.unit}});
  j["header"] = table_header(s);
  if (shard_n > 1) j["shard"] = {{"k", shard_k}, {"n", shard_n}};
  return j;
}

void write_or_check_sidecar(const std::filesystem::path& table, const nlohmann::json& description) {
  const auto p = sidecar_path(table);
  if (std::filesystem::exists(p)) {
    const nlohmann::json old = read_sidecar(table);
    if (old != description)
      throw InputError(SourcePlace{p.string(), 0, 0}, "batch sidecar",
                       "the description of this study (resuming continues the same study)",
                       "another study's; choose another --out or remove " + table.string());
    return;
  }
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f << description.dump(2) << '\n';
  if (!f.flush()) throw InputError(SourcePlace{p.string(), 0, 0}, "cannot write the file");
}

void merge_tables(const std::filesystem::path& out, const std::vector<std::filesystem::path>& shards) {
  if (shards.empty()) throw InputError(SourcePlace{"merge", 0, 0}, "shard tables", "at least one", "none");
  nlohmann::json study;
  std::set<int> ks;
  int n = 0;
  std::map<long, std::string> rows;
  for (const auto& table : shards) {
    nlohmann::json j = read_sidecar(table);
    const int k = j.contains("shard") ? j["shard"].value("k", 1) : 1;
    const int this_n = j.contains("shard") ? j["shard"].value("n", 1) : 1;
    j.erase("shard");
    const SourcePlace where{sidecar_path(table).string(), 0, 0};
    if (study.is_null()) {
      study = j;
      n = this_n;
    } else if (j != study || this_n != n) {
      std::string field = this_n != n ? "shard count" : "";
      for (const auto& [key, value] : study.items())
        if (field.empty() && (!j.contains(key) || j[key] != value)) field = key;
      throw InputError(where, "shard", "a shard of the study of " + sidecar_path(shards.front()).string(),
                       "another study ('" + field + "' differs)");
    }
    if (!ks.insert(k).second) throw InputError(where, "shard", "each shard once", "shard " + std::to_string(k) + " again");
    const long runs = study.value("runs", 0L);
    const auto shard_rows = read_table_rows(table, study.value("header", ""), false);
    long expected = 0;
    for (long i = k - 1; i < runs; i += n) ++expected;
    for (const auto& [index, row] : shard_rows) {
      if (index >= runs || index % n != k - 1)
        throw InputError(SourcePlace{table.string(), 0, 0}, "table row",
                         fmt::format("runs of shard {}/{} (index % {} == {})", k, n, n, k - 1), "run " + std::to_string(index));
      rows.emplace(index, row);
    }
    if (static_cast<long>(shard_rows.size()) != expected)
      throw InputError(SourcePlace{table.string(), 0, 0}, fmt::format("shard {}/{}", k, n),
                       std::to_string(expected) + " runs (resume it with the same command first)",
                       std::to_string(shard_rows.size()));
  }
  for (int k = 1; k <= n; ++k)
    if (!ks.count(k))
      throw InputError(SourcePlace{"merge", 0, 0}, "shard tables", fmt::format("all {} shards", n),
                       fmt::format("no shard {}/{}", k, n));
  write_table(out, study.value("header", ""), rows);
  std::ofstream f(sidecar_path(out), std::ios::binary | std::ios::trunc);
  f << study.dump(2) << '\n';
}

}  // namespace pheagle
