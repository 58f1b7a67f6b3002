#include "net/instructor_client.h"

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "net/instructor_protocol.h"
#include "net/udp.h"
#include "sim/input_error.h"

namespace pheagle::net {

using nlohmann::json;

namespace {

int connect_to(const std::string& text) {
  HostPort hp;
  try {
    hp = parse_host_port(text);
  } catch (const std::invalid_argument& e) {
    throw InputError(SourcePlace{}, e.what());
  }
  if (hp.host.empty()) hp.host = "127.0.0.1";
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  if (const int e = ::getaddrinfo(hp.host.c_str(), std::to_string(hp.port).c_str(), &hints, &res); e != 0)
    throw InputError(SourcePlace{}, "instructor address '" + text + "'", "a host that resolves", gai_strerror(e));
  int fd = -1;
  std::string why = "no address";
  for (addrinfo* a = res; a && fd < 0; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype, a->ai_protocol);
    if (fd >= 0 && ::connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
      why = std::strerror(errno);
      ::close(fd);
      fd = -1;
    }
  }
  ::freeaddrinfo(res);
  if (fd < 0) throw std::runtime_error(fmt::format("cannot connect to the instructor server at {}: {}", text, why));
  return fd;
}

}  // namespace

InstructorClient::InstructorClient(const std::string& host_port, const std::string& token) : fd_(connect_to(host_port)) {
  reader_ = std::thread([this] { read_loop(); });
  if (!token.empty()) {
    const json r = json::parse(request(json{{"cmd", "auth"}, {"token", token}}.dump(), 3));
    if (!r.value("ok", false)) throw std::runtime_error("the instructor server refused the token: " + r.value("error", ""));
  }
}

InstructorClient::~InstructorClient() {
  stop_ = true;
  ::shutdown(fd_, SHUT_RDWR);
  if (reader_.joinable()) reader_.join();
  ::close(fd_);
}

bool InstructorClient::send_line(const std::string& line) {
  std::lock_guard<std::mutex> lock(send_mu_);
  std::string_view rest = line;
  while (!rest.empty()) {
    const ssize_t n = ::send(fd_, rest.data(), rest.size(), MSG_NOSIGNAL);
    if (n <= 0) return false;
    rest.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

bool InstructorClient::push(const Command& c) {
  // Record toggles go as what they mean now (the protocol has start and stop).
  Command sent = c;
  if (c.kind == CommandKind::kRecordToggle)
    sent.kind = state().status.recording ? CommandKind::kRecordStop : CommandKind::kRecordStart;
  const std::string line = encode_command(sent);
  return !line.empty() && send_line(line);
}

std::string InstructorClient::request(const std::string& line_without_id, double timeout_s) {
  std::int64_t id = 0;
  {
    std::lock_guard<std::mutex> lock(mu_);
    id = next_id_++;
  }
  json j = json::parse(line_without_id);
  j["id"] = id;
  if (!send_line(j.dump() + "\n")) throw std::runtime_error("the instructor server closed the connection");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (auto it = replies_.find(id); it != replies_.end()) {
        std::string r = std::move(it->second);
        replies_.erase(it);
        return r;
      }
    }
    if (closed_) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  throw std::runtime_error(fmt::format("no reply from the instructor server to {}", line_without_id));
}

RemoteFlight InstructorClient::describe(double timeout_s) {
  const json r = json::parse(request(R"({"cmd":"describe"})", timeout_s));
  if (!r.value("ok", false)) throw std::runtime_error("describe: " + r.value("error", ""));
  const json& f = r["flight"];
  RemoteFlight out;
  out.title = f.value("title", "");
  for (const json& p : f["params"])
    out.params.push_back({p["block"], p["param"], p["unit"], p["doc"], p["values"].get<std::vector<double>>()});
  out.signals = f["signals"].get<std::vector<std::string>>();
  return out;
}

void InstructorClient::subscribe(const std::vector<std::string>& signals, double rate_hz) {
  const json r = json::parse(request(json{{"cmd", "subscribe"}, {"signals", signals}, {"rate_hz", rate_hz}}.dump(), 3));
  if (!r.value("ok", false)) throw std::runtime_error("subscribe: " + r.value("error", ""));
}

void InstructorClient::choose_flight(const std::string& name) {
  send_line(json{{"cmd", "flight"}, {"name", name}}.dump() + "\n");
}

RemoteState InstructorClient::state() const {
  std::lock_guard<std::mutex> lock(mu_);
  return state_;
}

void InstructorClient::read_loop() {
  std::string buf;
  char tmp[16384];
  while (!stop_) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    const ssize_t n = ::recv(fd_, tmp, sizeof tmp, 0);
    if (n <= 0) break;
    buf.append(tmp, static_cast<std::size_t>(n));
    for (std::size_t nl; (nl = buf.find('\n')) != std::string::npos;) {
      on_line(buf.substr(0, nl));
      buf.erase(0, nl + 1);
    }
  }
  closed_ = true;
}

void InstructorClient::on_line(const std::string& line) {
  const json j = json::parse(line, nullptr, false);
  if (!j.is_object()) return;
  std::lock_guard<std::mutex> lock(mu_);
  if (const auto s = j.find("stream"); s != j.end()) {
    MirrorStatus& m = state_.status;
    m.time_s = s->value("time_s", 0.0);
    m.step = s->value("step", 0L);
    m.paused = s->value("paused", false);
    m.frozen = s->value("frozen", false);
    m.crashed = s->value("crashed", false);
    m.recording = s->value("recording", false);
    m.record_rows = s->value("record_rows", 0L);
    m.time_scale = s->value("time_scale", 1.0);
    m.lateness_p99_us = s->value("lateness_p99_us", 0.0);
    m.overruns = s->value("overruns", 0L);
    m.commands_applied = s->value("commands_applied", 0L);
    m.command_errors = s->value("command_errors", 0L);
    const std::string msg = s->value("message", "");
    std::snprintf(m.message.data(), m.message.size(), "%s", msg.c_str());
    for (const auto& [name, v] : (*s)["values"].items())
      state_.values[name] = v.is_array() ? v.get<std::vector<double>>() : std::vector<double>{v.get<double>()};
    ++state_.lines;
    return;
  }
  if (j.contains("event")) {
    state_.last_event = j.dump();
    if (j.contains("error")) state_.last_error = j["error"];
    return;
  }
  if (!j.value("ok", true)) state_.last_error = j.value("error", "");
  if (const auto id = j.find("id"); id != j.end() && id->is_number_integer()) replies_[id->get<std::int64_t>()] = line;
}

}  // namespace pheagle::net
