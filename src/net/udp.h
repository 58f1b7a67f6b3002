#pragma once
// UDP for the visual channels, FlightGear and DIS, on asio. Both ends are
// non-blocking and polled from the caller's loop: a send that would block is
// dropped and counted (the loop never waits on the network), and a receive
// with nothing queued returns at once.
//
// Addresses are "host:port" (IPv4 or a name resolved once, at construction):
//   sender    "127.0.0.1:5500" unicast, "192.168.1.255:5500" or
//             "255.255.255.255:3000" broadcast, "239.1.2.3:3000" multicast
//             (TTL 1, loopback on, so other processes on this machine hear it)
//   receiver  ":5500" or "0.0.0.0:5500" any interface, "127.0.0.1:5500" one
//             interface, "239.1.2.3:3000" join that group on port 3000;
//             port 0 picks a free port (see port()).
// Bad addresses throw std::invalid_argument naming the text and what was
// expected. Construction allocates; send() and poll() do not.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace pheagle::net {

struct HostPort {
  std::string host;  // may be empty (any interface, receivers only)
  std::uint16_t port = 0;
};
// "host:port" -> parts; throws std::invalid_argument (what: the text, the
// expectation "HOST:PORT with PORT 0..65535", and what was found).
HostPort parse_host_port(std::string_view text);

struct UdpCounts {
  std::uint64_t sent = 0, send_dropped = 0;       // would block, or an error
  std::uint64_t received = 0, receive_errors = 0;
};

class UdpSender {
 public:
  explicit UdpSender(std::string_view destination);
  ~UdpSender();
  UdpSender(UdpSender&&) noexcept;
  UdpSender& operator=(UdpSender&&) noexcept;

  bool send(std::span<const std::byte> datagram);  // false = dropped (counted)
  const UdpCounts& counts() const;
  std::string destination() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class UdpReceiver {
 public:
  static constexpr std::size_t kMaxDatagramBytes = 65536;  // any UDP datagram fits: sizes are never truncated

  explicit UdpReceiver(std::string_view bind_address);
  ~UdpReceiver();
  UdpReceiver(UdpReceiver&&) noexcept;
  UdpReceiver& operator=(UdpReceiver&&) noexcept;

  // The next queued datagram (valid until the next poll), or nothing.
  std::optional<std::span<const std::byte>> poll();
  std::uint16_t port() const;  // the bound port (useful after port 0)
  const UdpCounts& counts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Drains every queued datagram into a filter (VisualStreamFilter, or any type
// with offer(span, now_s)); returns how many were offered. Like FlightGear,
// a view reads all that is queued each frame and the newest wins.
template <typename Filter>
int drain_into(UdpReceiver& rx, Filter& filter, double now_s) {
  int n = 0;
  while (auto d = rx.poll()) {
    filter.offer(*d, now_s);
    ++n;
  }
  return n;
}

}  // namespace pheagle::net
