#pragma once
// A non-blocking UDP socket (asio) for the I/O node and its sim side:
// polled once a step, it never waits. Addresses are "ADDR:PORT" (an IPv4 or
// a bracketed IPv6 address, or a host name resolved once at construction).
#include <asio/ip/udp.hpp>
#include <asio/io_context.hpp>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace pheagle::cab {

asio::ip::udp::endpoint parse_endpoint(asio::io_context& io, const std::string& address);

class UdpEndpoint {
 public:
  // Binds to `local` ("0.0.0.0:0" for any port).
  explicit UdpEndpoint(const std::string& local);
  std::uint16_t local_port() const;

  // Bytes received into `buffer` (its sender in `from`), or nullopt when
  // nothing is waiting. A datagram longer than `buffer` is truncated; the
  // size then does not match its header and decode() drops it.
  std::optional<std::size_t> receive(std::span<std::uint8_t> buffer, asio::ip::udp::endpoint& from);
  // Sends without waiting; false when the kernel refused (counted by the caller).
  bool send(std::span<const std::uint8_t> bytes, const asio::ip::udp::endpoint& to);

  // Blocks until a datagram is waiting or `timeout_s` has passed (for a
  // node's loop, which has nothing else to do; never called in a sim step).
  bool wait_readable(double timeout_s);

  asio::io_context& context() { return io_; }

 private:
  asio::io_context io_;
  asio::ip::udp::socket socket_;
};

}  // namespace pheagle::cab
