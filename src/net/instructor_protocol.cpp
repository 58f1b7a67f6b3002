#include "net/instructor_protocol.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

namespace pheagle::net {
namespace {

using nlohmann::json;

struct Name {
  const char* text;
  InstructorCommand command;
};
constexpr std::array<Name, 19> kNames{{
    {"pause", InstructorCommand::pause},
    {"resume", InstructorCommand::resume},
    {"toggle_pause", InstructorCommand::toggle_pause},
    {"reset", InstructorCommand::reset},
    {"reset_params", InstructorCommand::reset_params},
    {"stop", InstructorCommand::stop},
    {"record_start", InstructorCommand::record_start},
    {"record_stop", InstructorCommand::record_stop},
    {"snapshot", InstructorCommand::snapshot},
    {"restore", InstructorCommand::restore},
    {"set_param", InstructorCommand::set_param},
    {"reposition", InstructorCommand::reposition},
    {"time_scale", InstructorCommand::time_scale},
    {"flight", InstructorCommand::flight},
    {"forces_off", InstructorCommand::forces_off},
    {"subscribe", InstructorCommand::subscribe},
    {"unsubscribe", InstructorCommand::unsubscribe},
    {"auth", InstructorCommand::auth},
    {"describe", InstructorCommand::describe},
}};

// Bad request: thrown inside the parser only, turned into the error text.
struct Bad {
  std::string message;
};

std::string type_of(const json& v) { return v.type_name(); }

const json& need(const json& o, const char* cmd, const char* key, const char* expected) {
  const auto it = o.find(key);
  if (it == o.end()) throw Bad{fmt::format("{}: \"{}\" is missing (expected {})", cmd, key, expected)};
  return *it;
}

double number(const json& o, const char* cmd, const char* key) {
  const json& v = need(o, cmd, key, "a number");
  if (!v.is_number()) throw Bad{fmt::format("{}: \"{}\" must be a number, found {}", cmd, key, type_of(v))};
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw Bad{fmt::format("{}: \"{}\" must be finite", cmd, key)};
  return d;
}

std::optional<double> optional_number(const json& o, const char* cmd, const char* key) {
  if (!o.contains(key)) return std::nullopt;
  return number(o, cmd, key);
}

std::string text(const json& o, const char* cmd, const char* key) {
  const json& v = need(o, cmd, key, "a non-empty string");
  if (!v.is_string() || v.get_ref<const std::string&>().empty())
    throw Bad{fmt::format("{}: \"{}\" must be a non-empty string, found {}", cmd, key, v.dump())};
  return v.get<std::string>();
}

int slot(const json& o, const char* cmd) {
  const json& v = need(o, cmd, "slot", "an integer slot");
  if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() > kMaxSnapshotSlot)
    throw Bad{fmt::format("{}: \"slot\" must be an integer 0..{}, found {}", cmd, kMaxSnapshotSlot, v.dump())};
  return v.get<int>();
}

void read_arguments(const json& o, InstructorRequest& r) {
  const char* cmd = to_string(r.command);
  switch (r.command) {
    case InstructorCommand::snapshot:
    case InstructorCommand::restore: r.slot = slot(o, cmd); break;
    case InstructorCommand::set_param: {
      r.block = text(o, cmd, "block");
      r.param = text(o, cmd, "param");
      const json& v = need(o, cmd, "values", "an array of numbers");
      if (!v.is_array() || v.empty() || v.size() > kMaxSetValues)
        throw Bad{fmt::format("set_param: \"values\" must be an array of 1..{} numbers, found {}", kMaxSetValues,
                              v.dump())};
      for (const json& x : v) {
        if (!x.is_number() || !std::isfinite(x.get<double>()))
          throw Bad{fmt::format("set_param: \"values\" must hold finite numbers, found {}", x.dump())};
        r.values.push_back(x.get<double>());
      }
      break;
    }
    case InstructorCommand::reposition:
      r.alt_ft = optional_number(o, cmd, "alt_ft");
      r.vt_fps = optional_number(o, cmd, "vt_fps");
      r.heading_deg = optional_number(o, cmd, "heading_deg");
      if (r.vt_fps && *r.vt_fps < 0) throw Bad{"reposition: \"vt_fps\" must be >= 0"};
      break;
    case InstructorCommand::time_scale:
      r.scale = number(o, cmd, "scale");
      if (!(r.scale > 0 && r.scale <= 100))
        throw Bad{fmt::format("time_scale: \"scale\" must be in (0, 100], found {}", r.scale)};
      break;
    case InstructorCommand::flight: r.name = text(o, cmd, "name"); break;
    case InstructorCommand::forces_off: {
      const json& v = need(o, cmd, "on", "true or false");
      if (!v.is_boolean()) throw Bad{fmt::format("forces_off: \"on\" must be true or false, found {}", v.dump())};
      r.on = v.get<bool>();
      break;
    }
    case InstructorCommand::subscribe: {
      const json& v = need(o, cmd, "signals", "an array of signal names");
      if (!v.is_array() || v.empty() || v.size() > kMaxSubscribedSignals)
        throw Bad{fmt::format("subscribe: \"signals\" must be an array of 1..{} names", kMaxSubscribedSignals)};
      for (const json& s : v) {
        if (!s.is_string() || s.get_ref<const std::string&>().empty())
          throw Bad{fmt::format("subscribe: every signal must be a non-empty string, found {}", s.dump())};
        r.signals.push_back(s.get<std::string>());
      }
      r.rate_hz = number(o, cmd, "rate_hz");
      if (!(r.rate_hz > 0 && r.rate_hz <= kMaxSubscribeRateHz))
        throw Bad{fmt::format("subscribe: \"rate_hz\" must be in (0, {}], found {}", kMaxSubscribeRateHz, r.rate_hz)};
      break;
    }
    case InstructorCommand::auth: r.token = text(o, cmd, "token"); break;
    default: break;  // no arguments
  }
}

}  // namespace

const char* to_string(InstructorCommand c) {
  for (const Name& n : kNames)
    if (n.command == c) return n.text;
  return "?";
}

InstructorParse parse_instructor_line(std::string_view line) {
  InstructorParse out;
  const json o = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (o.is_discarded()) {
    out.error = "not JSON (one JSON object per line expected)";
    return out;
  }
  if (!o.is_object()) {
    out.error = fmt::format("expected a JSON object, found {}", o.type_name());
    return out;
  }
  if (const auto id = o.find("id"); id != o.end()) {
    if (!id->is_number_integer()) {
      out.error = fmt::format("\"id\" must be an integer, found {}", id->dump());
      return out;
    }
    out.id = id->get<std::int64_t>();
  }
  const auto cmd = o.find("cmd");
  if (cmd == o.end() || !cmd->is_string()) {
    out.error = "\"cmd\" is missing or not a string";
    return out;
  }
  InstructorRequest r;
  r.id = out.id;
  const std::string& name = cmd->get_ref<const std::string&>();
  bool known = false;
  for (const Name& n : kNames)
    if (name == n.text) {
      r.command = n.command;
      known = true;
    }
  if (!known) {
    std::string all;
    for (const Name& n : kNames) all += (all.empty() ? "" : ", ") + std::string(n.text);
    out.error = fmt::format("unknown cmd \"{}\" (known: {})", name, all);
    return out;
  }
  try {
    read_arguments(o, r);
  } catch (const Bad& b) {
    out.error = b.message;
    return out;
  }
  out.request = std::move(r);
  return out;
}

std::string ok_reply(std::optional<std::int64_t> id) {
  json j;
  j["id"] = id ? json(*id) : json(nullptr);
  j["ok"] = true;
  return j.dump() + "\n";
}

std::string error_reply(std::optional<std::int64_t> id, std::string_view message) {
  json j;
  j["id"] = id ? json(*id) : json(nullptr);
  j["ok"] = false;
  j["error"] = std::string(message);
  // Replace invalid UTF-8 (a client's garbage echoed in a message) instead of throwing.
  return j.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
}

std::string encode_command(const Command& c, std::optional<std::int64_t> id) {
  json j;
  if (id) j["id"] = *id;
  const auto cmd = [&](InstructorCommand k) { j["cmd"] = to_string(k); };
  switch (c.kind) {
    case CommandKind::kPause: cmd(InstructorCommand::pause); break;
    case CommandKind::kResume: cmd(InstructorCommand::resume); break;
    case CommandKind::kTogglePause: cmd(InstructorCommand::toggle_pause); break;
    case CommandKind::kReset: cmd(InstructorCommand::reset); break;
    case CommandKind::kResetParams: cmd(InstructorCommand::reset_params); break;
    case CommandKind::kStop: cmd(InstructorCommand::stop); break;
    case CommandKind::kRecordStart: cmd(InstructorCommand::record_start); break;
    case CommandKind::kRecordStop: cmd(InstructorCommand::record_stop); break;
    case CommandKind::kRecordToggle: return "";
    case CommandKind::kSnapshot:
    case CommandKind::kRestore:
      cmd(c.kind == CommandKind::kSnapshot ? InstructorCommand::snapshot : InstructorCommand::restore);
      j["slot"] = c.slot;
      break;
    case CommandKind::kSetParam:
      if (c.num_values < 0) return "";
      cmd(InstructorCommand::set_param);
      j["block"] = std::string(c.block_name());
      j["param"] = std::string(c.param_name());
      j["values"] = std::vector<double>(c.values.begin(), c.values.begin() + c.num_values);
      break;
    case CommandKind::kReposition:
      cmd(InstructorCommand::reposition);
      if (std::isfinite(c.alt_ft)) j["alt_ft"] = c.alt_ft;
      if (std::isfinite(c.vt_fps)) j["vt_fps"] = c.vt_fps;
      if (std::isfinite(c.heading_rad)) j["heading_deg"] = c.heading_rad * 180 / std::numbers::pi;
      break;
    case CommandKind::kTimeScale:
      cmd(InstructorCommand::time_scale);
      j["scale"] = c.time_scale;
      break;
    case CommandKind::kForcesOff:
    case CommandKind::kForcesOn:
      cmd(InstructorCommand::forces_off);
      j["on"] = c.kind == CommandKind::kForcesOff;
      break;
  }
  return j.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
}

bool constant_time_equal(std::string_view a, std::string_view b) {
  // Every byte of the longer string is visited whatever the contents; a
  // length difference is folded in rather than returned early.
  const std::size_t n = std::max(a.size(), b.size());
  std::size_t diff = a.size() ^ b.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = static_cast<unsigned char>(i < a.size() ? a[i] : 0);
    const auto y = static_cast<unsigned char>(i < b.size() ? b[i] : 0);
    diff |= static_cast<std::size_t>(x ^ y);
  }
  return diff == 0;
}

LineFramer::LineFramer(std::size_t max_line_bytes) : max_(max_line_bytes) { line_.reserve(max_line_bytes); }

}  // namespace pheagle::net
