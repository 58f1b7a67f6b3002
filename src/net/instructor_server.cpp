#include "net/instructor_server.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <asio.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <list>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numbers>
#include <thread>
#include <vector>

#include "net/instructor_protocol.h"
#include "net/udp.h"
#include "sim/input_error.h"

namespace pheagle::net {

using asio::ip::tcp;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::size_t kMaxLineBytes = 4096;
// The kernel's send buffer, kept small so a client that stops reading shows
// up in our own pending count within a second instead of after megabytes.
constexpr int kSocketSendBufferBytes = 64 * 1024;

std::string dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace) + "\n"; }

tcp::endpoint endpoint_of(asio::io_context& io, std::string_view listen) {
  HostPort hp;
  try {
    hp = parse_host_port(listen);
  } catch (const std::invalid_argument& e) {
    throw InputError(SourcePlace{}, e.what());
  }
  if (hp.host.empty()) return {tcp::v4(), hp.port};
  asio::error_code ec;
  const asio::ip::address a = asio::ip::make_address(hp.host, ec);
  if (!ec) return {a, hp.port};
  tcp::resolver r(io);
  const auto results = r.resolve(tcp::v4(), hp.host, "", ec);
  if (ec || results.empty())
    throw InputError(SourcePlace{}, "instructor address '" + std::string(listen) + "'", "a host that resolves",
                     ec ? ec.message() : "no address");
  return {results.begin()->endpoint().address(), hp.port};
}

// A request the flight can act on, checked here against the immutable
// diagram so the client hears "no such parameter" at once instead of the
// sim thread finding out later.
std::string check_set_param(const Diagram& d, const InstructorRequest& r) {
  const Block* b = d.find_block(r.block);
  if (!b) return fmt::format("set_param: no block named '{}'", r.block);
  const int i = b->param_index(r.param);
  if (i < 0) {
    std::string known;
    for (const auto& p : b->params())
      if (p.tunable) known += (known.empty() ? "" : ", ") + p.name;
    return fmt::format("set_param: '{}' has no parameter '{}' (tunable: {})", r.block, r.param,
                       known.empty() ? "none" : known);
  }
  const ParamInfo& p = b->params()[static_cast<std::size_t>(i)];
  if (!p.tunable) return fmt::format("set_param: {}.{} is fixed at load (not tunable in flight)", r.block, r.param);
  if (static_cast<int>(r.values.size()) != p.size())
    return fmt::format("set_param: {}.{} takes {} value(s), found {}", r.block, r.param, p.size(), r.values.size());
  return "";
}

json describe_flight(const InstructorFlight& f) {
  json j;
  j["title"] = f.title;
  json params = json::array();
  for (const auto& b : f.diagram->blocks())
    for (const ParamInfo& p : b->params())
      if (p.tunable)
        params.push_back({{"block", b->name()}, {"param", p.name}, {"unit", p.unit}, {"doc", p.doc}, {"values", p.initial}});
  j["params"] = std::move(params);
  j["signals"] = f.diagram->signal_names();
  return j;
}

}  // namespace

// ---------------------------------------------------------------------------
struct InstructorServer::Impl {
  struct Client;

  InstructorServerOptions opt;
  CommandQueue& commands;
  bool needs_token = false;
  asio::io_context io;
  tcp::acceptor acceptor{io};
  std::thread thread;
  std::list<std::shared_ptr<Client>> clients;  // server thread only
  InstructorFlight flight;                      // server thread only
  std::string bound;
  std::uint16_t bound_port = 0;
  struct AtomicCounts {
    std::atomic<std::uint64_t> connections{0}, refused{0}, dropped_slow{0}, requests{0}, errors{0}, oversized{0},
        stream_lines{0};
  } n;

  Impl(InstructorServerOptions o, CommandQueue& q) : opt(std::move(o)), commands(q) {}

  void accept();
  void install_flight(InstructorFlight f);
  std::string apply(Client& c, const InstructorRequest& r, json& reply);
};

struct InstructorServer::Impl::Client : std::enable_shared_from_this<Client> {
  Impl& server;
  tcp::socket socket;
  std::string peer;
  std::array<char, 4096> rbuf{};
  LineFramer framer{kMaxLineBytes};
  std::string outbox, writing;
  Clock::time_point write_started{};
  bool authed = false, closed = false, close_after_write = false;
  // Subscription.
  std::vector<std::string> names;
  std::vector<SignalSlot> slots;
  double rate_hz = 0;
  asio::steady_timer timer;
  Clock::time_point next_due{};
  asio::steady_timer stall_timer;

  Client(Impl& s, tcp::socket sock) : server(s), socket(std::move(sock)), timer(s.io), stall_timer(s.io) {
    asio::error_code ec;
    const auto ep = socket.remote_endpoint(ec);
    peer = ec ? "?" : fmt::format("{}:{}", ep.address().to_string(), ep.port());
    socket.set_option(asio::socket_base::send_buffer_size(kSocketSendBufferBytes), ec);
    socket.set_option(tcp::no_delay(true), ec);  // a reply is one small line: send it now
    authed = !server.needs_token;
  }

  void start() { read(); }

  void read() {
    auto self = shared_from_this();
    socket.async_read_some(asio::buffer(rbuf), [this, self](asio::error_code ec, std::size_t got) {
      if (closed) return;
      if (ec) return close(ec == asio::error::eof ? "" : ec.message());
      framer.feed(std::string_view(rbuf.data(), got), [this](LineFramer::Event e, std::string_view line) {
        if (closed || close_after_write) return;
        if (e == LineFramer::Event::oversized) {
          ++server.n.oversized;
          ++server.n.errors;
          send(error_reply(std::nullopt, fmt::format("line longer than {} bytes: skipped to its end", kMaxLineBytes)));
          if (!authed) refuse("an oversized first line");
          return;
        }
        on_line(line);
      });
      if (!closed && !close_after_write) read();
    });
  }

  void refuse(std::string_view why) {
    ++server.n.refused;
    spdlog::warn("instructor: refused {}: {}", peer, why);
    close_after_write = true;
    if (writing.empty() && outbox.empty()) close("");
  }

  void on_line(std::string_view line) {
    if (line.empty()) return;
    ++server.n.requests;
    const InstructorParse p = parse_instructor_line(line);
    if (!p.request) {
      ++server.n.errors;
      send(error_reply(p.id, p.error));
      if (!authed) refuse("not an auth request: " + p.error);
      return;
    }
    const InstructorRequest& r = *p.request;
    if (!authed) {
      if (r.command != InstructorCommand::auth) {
        ++server.n.errors;
        send(error_reply(r.id, R"(authenticate first: {"cmd":"auth","token":"..."})"));
        return refuse(fmt::format("\"{}\" before auth", to_string(r.command)));
      }
      if (!constant_time_equal(r.token, server.opt.token)) {
        ++server.n.errors;
        send(error_reply(r.id, "auth: wrong token"));
        return refuse("wrong token");
      }
      authed = true;
      spdlog::info("instructor: {} authenticated", peer);
      send(ok_reply(r.id));
      return;
    }
    json reply{{"id", r.id ? json(*r.id) : json(nullptr)}, {"ok", true}};
    const std::string error = server.apply(*this, r, reply);
    if (!error.empty()) {
      ++server.n.errors;
      send(error_reply(r.id, error));
      return;
    }
    send(dump(reply));
  }

  // Queues a line; a client whose unsent bytes pass the limit is dropped.
  void send(std::string_view line) {
    if (closed) return;
    if (outbox.size() + writing.size() + line.size() > server.opt.max_pending_bytes) {
      ++server.n.dropped_slow;
      spdlog::warn("instructor: dropped {}: it is not reading ({} bytes unsent)", peer, outbox.size() + writing.size());
      return close("");
    }
    outbox.append(line);
    if (writing.empty()) write();
  }

  void write() {
    writing.swap(outbox);
    write_started = Clock::now();
    arm_stall_timer();
    auto self = shared_from_this();
    asio::async_write(socket, asio::buffer(writing), [this, self](asio::error_code ec, std::size_t) {
      if (closed) return;
      writing.clear();
      stall_timer.cancel();
      if (ec) return close(ec.message());
      if (!outbox.empty()) return write();
      if (close_after_write) close("");
    });
  }

  // A write that makes no progress at all (the peer's window is shut) is a
  // client that stopped reading, even when it has not yet filled our limit.
  void arm_stall_timer() {
    stall_timer.expires_after(std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(server.opt.max_write_stall_s)));
    auto self = shared_from_this();
    stall_timer.async_wait([this, self](asio::error_code ec) {
      if (ec || closed || writing.empty()) return;
      ++server.n.dropped_slow;
      spdlog::warn("instructor: dropped {}: a write stalled {:g} s", peer, server.opt.max_write_stall_s);
      close("");
    });
  }

  void close(const std::string& why) {
    if (closed) return;
    closed = true;
    if (!why.empty()) spdlog::info("instructor: {} disconnected: {}", peer, why);
    asio::error_code ec;
    timer.cancel();
    stall_timer.cancel();
    socket.shutdown(tcp::socket::shutdown_both, ec);
    socket.close(ec);
    server.clients.remove_if([this](const std::shared_ptr<Client>& c) { return c.get() == this; });
  }

  // Subscriptions ----------------------------------------------------------
  std::string subscribe(const std::vector<std::string>& wanted, double hz) {
    if (!server.flight.diagram) return "subscribe: no flight is loaded yet";
    std::vector<SignalSlot> resolved;
    for (const std::string& s : wanted) {
      try {
        resolved.push_back(server.flight.diagram->find_signal(s));
      } catch (const InputError& e) {
        return std::string("subscribe: ") + e.what();
      }
    }
    names = wanted;
    slots = std::move(resolved);
    rate_hz = hz;
    next_due = Clock::now();
    timer.cancel();
    schedule();
    return "";
  }

  void unsubscribe() {
    names.clear();
    slots.clear();
    rate_hz = 0;
    timer.cancel();
  }

  // Absolute deadlines, so the stream's rate does not drift with the cost of
  // each line; after a stall (longer than a period) it restarts from now.
  void schedule() {
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
    next_due += period;
    const auto now = Clock::now();
    if (next_due + period < now) next_due = now;
    timer.expires_at(next_due);
    auto self = shared_from_this();
    timer.async_wait([this, self](asio::error_code ec) {
      if (ec || closed || slots.empty()) return;
      stream_once();
      if (!closed && !slots.empty()) schedule();
    });
  }

  void stream_once() {
    if (!server.flight.mirror) return;
    const SignalMirror::Frame& f = server.flight.mirror->read();
    if (f.serial == 0) return;  // the flight has not ticked yet
    const MirrorStatus& s = f.status;
    json values = json::object();
    for (std::size_t i = 0; i < slots.size(); ++i) {
      const SignalSlot& slot = slots[i];
      const auto at = [&](int k) { return f.values[static_cast<std::size_t>(slot.offset + k)]; };
      if (slot.size == 1) {
        values[names[i]] = at(0);
      } else {
        json a = json::array();
        for (int k = 0; k < slot.size; ++k) a.push_back(at(k));
        values[names[i]] = std::move(a);
      }
    }
    json line{{"stream",
               {{"time_s", s.time_s}, {"step", s.step}, {"paused", s.paused}, {"frozen", s.frozen},
                {"crashed", s.crashed}, {"recording", s.recording}, {"record_rows", s.record_rows},
                {"time_scale", s.time_scale}, {"lateness_p99_us", s.lateness_p99_us}, {"overruns", s.overruns},
                {"commands_applied", s.commands_applied}, {"command_errors", s.command_errors},
                {"message", std::string(s.message.data())}, {"values", std::move(values)}}}};
    ++server.n.stream_lines;
    send(dump(line));
  }
};

// ---------------------------------------------------------------------------
void InstructorServer::Impl::accept() {
  acceptor.async_accept([this](asio::error_code ec, tcp::socket socket) {
    if (ec == asio::error::operation_aborted) return;
    if (!ec) {
      auto c = std::make_shared<Client>(*this, std::move(socket));
      ++n.connections;
      spdlog::info("instructor: {} connected{}", c->peer, needs_token ? " (must authenticate)" : "");
      clients.push_back(c);
      c->start();
    }
    accept();
  });
}

void InstructorServer::Impl::install_flight(InstructorFlight f) {
  flight = std::move(f);
  // Copies: re-subscribing or closing edits the list.
  const std::vector<std::shared_ptr<Client>> all(clients.begin(), clients.end());
  for (const auto& c : all) {
    if (c->closed) continue;
    json event{{"event", "flight"}, {"title", flight.title}};
    if (!c->slots.empty()) {
      const std::vector<std::string> names = c->names;
      const std::string error = c->subscribe(names, c->rate_hz);
      if (!error.empty()) {
        c->unsubscribe();
        event["error"] = error + "; subscription ended";
      }
    }
    if (c->authed) c->send(dump(event));
  }
}

std::string InstructorServer::Impl::apply(Client& c, const InstructorRequest& r, json& reply) {
  const auto push = [&](const Command& cmd) -> std::string {
    if (!commands.push(cmd))
      return fmt::format("{}: the command queue is full ({} waiting); retry", to_string(r.command), CommandQueue::kCapacity);
    return "";
  };
  switch (r.command) {
    case InstructorCommand::pause: return push(Command::simple(CommandKind::kPause));
    case InstructorCommand::resume: return push(Command::simple(CommandKind::kResume));
    case InstructorCommand::toggle_pause: return push(Command::simple(CommandKind::kTogglePause));
    case InstructorCommand::reset: return push(Command::simple(CommandKind::kReset));
    case InstructorCommand::reset_params: return push(Command::simple(CommandKind::kResetParams));
    case InstructorCommand::stop: return push(Command::simple(CommandKind::kStop));
    case InstructorCommand::record_start: return push(Command::simple(CommandKind::kRecordStart));
    case InstructorCommand::record_stop: return push(Command::simple(CommandKind::kRecordStop));
    case InstructorCommand::snapshot:
    case InstructorCommand::restore:
      if (r.slot >= opt.snapshot_slots)
        return fmt::format("{}: \"slot\" must be 0..{} here, found {}", to_string(r.command), opt.snapshot_slots - 1, r.slot);
      return push(r.command == InstructorCommand::snapshot ? Command::snapshot(r.slot) : Command::restore(r.slot));
    case InstructorCommand::set_param: {
      if (!flight.diagram) return "set_param: no flight is loaded yet";
      if (std::string e = check_set_param(*flight.diagram, r); !e.empty()) return e;
      const Command cmd = Command::set_param(r.block, r.param, r.values);
      if (cmd.num_values < 0) return fmt::format("set_param: names must be under {} characters", Command::kNameSize);
      return push(cmd);
    }
    case InstructorCommand::reposition:
      return push(Command::reposition(r.alt_ft.value_or(NAN), r.vt_fps.value_or(NAN),
                                      r.heading_deg ? *r.heading_deg * std::numbers::pi / 180 : NAN));
    case InstructorCommand::time_scale:
      if (r.scale < opt.min_time_scale || r.scale > opt.max_time_scale)
        return fmt::format("time_scale: \"scale\" must be {:g} to {:g} here, found {:g}", opt.min_time_scale,
                           opt.max_time_scale, r.scale);
      return push(Command::scale_time(r.scale));
    case InstructorCommand::flight:
      if (!opt.choose_flight) return "flight: this sim flies one scenario (no window, no catalog): nothing to choose";
      return opt.choose_flight(r.name);
    case InstructorCommand::forces_off:
      // The note travels with the reply; the flight's own note (in the
      // status message) says whether it has forces to switch.
      reply["note"] = r.on ? "queued: the stick forces ramp to zero within 100 ms and stay there "
                             "(a flight with no force outputs has nothing to switch)"
                           : "queued: the stick forces ramp in over 1 s "
                             "(a flight with no force outputs has nothing to switch)";
      return push(Command::simple(r.on ? CommandKind::kForcesOff : CommandKind::kForcesOn));
    case InstructorCommand::subscribe:
      if (std::string e = c.subscribe(r.signals, r.rate_hz); !e.empty()) return e;
      reply["signals"] = r.signals;
      reply["rate_hz"] = r.rate_hz;
      return "";
    case InstructorCommand::unsubscribe: c.unsubscribe(); return "";
    case InstructorCommand::describe:
      if (!flight.diagram) return "describe: no flight is loaded yet";
      reply["flight"] = describe_flight(flight);
      return "";
    case InstructorCommand::auth: return "";  // already authenticated (or none needed)
  }
  return "unhandled command";
}

// ---------------------------------------------------------------------------
InstructorServer::InstructorServer(InstructorServerOptions options, CommandQueue& commands)
    : impl_(std::make_unique<Impl>(std::move(options), commands)) {
  Impl& m = *impl_;
  const tcp::endpoint ep = endpoint_of(m.io, m.opt.listen);
  m.needs_token = !ep.address().is_loopback();
  if (m.needs_token && m.opt.token.empty())
    throw InputError(SourcePlace{}, "instructor address '" + m.opt.listen + "'",
                     "127.0.0.1:PORT, or a token (--instructor-token FILE) for any other address",
                     "a non-loopback address and no token");
  if (!m.needs_token && !m.opt.token.empty()) m.needs_token = true;  // a token given is always asked for
  asio::error_code ec;
  m.acceptor.open(ep.protocol(), ec);
  if (!ec) m.acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) m.acceptor.bind(ep, ec);
  if (!ec) m.acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) throw InputError(SourcePlace{}, "instructor address '" + m.opt.listen + "'", "a port this process may bind", ec.message());
  const tcp::endpoint local = m.acceptor.local_endpoint();
  m.bound = fmt::format("{}:{}", local.address().to_string(), local.port());
  m.bound_port = local.port();
  m.accept();
  m.thread = std::thread([&m] { m.io.run(); });
  spdlog::info("instructor: listening on {}{}", m.bound, m.needs_token ? " (token required)" : "");
}

InstructorServer::~InstructorServer() {
  Impl& m = *impl_;
  asio::post(m.io, [&m] {
    asio::error_code ec;
    m.acceptor.close(ec);
    const std::vector<std::shared_ptr<Impl::Client>> all(m.clients.begin(), m.clients.end());
    for (const auto& c : all) c->close("");
  });
  m.thread.join();
}

void InstructorServer::set_flight(InstructorFlight flight) {
  asio::post(impl_->io, [this, f = std::move(flight)]() mutable { impl_->install_flight(std::move(f)); });
}

std::uint16_t InstructorServer::port() const { return impl_->bound_port; }
std::string InstructorServer::address() const { return impl_->bound; }

InstructorCounts InstructorServer::counts() const {
  const auto& n = impl_->n;
  return {n.connections.load(), n.refused.load(), n.dropped_slow.load(), n.requests.load(),
          n.errors.load(),      n.oversized.load(), n.stream_lines.load()};
}

bool instructor_needs_token(std::string_view listen) {
  asio::io_context io;
  return !endpoint_of(io, listen).address().is_loopback();
}

}  // namespace pheagle::net
