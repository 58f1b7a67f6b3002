#include "cab/udp_endpoint.h"

#include <asio/ip/address.hpp>
#include <asio/ip/udp.hpp>
#include <poll.h>

#include <cmath>
#include <stdexcept>

namespace pheagle::cab {

asio::ip::udp::endpoint parse_endpoint(asio::io_context& io, const std::string& address) {
  const auto colon = address.rfind(':');
  if (colon == std::string::npos || colon + 1 == address.size())
    throw std::runtime_error("'" + address + "' is not ADDR:PORT (e.g. 127.0.0.1:47800)");
  std::string host = address.substr(0, colon);
  const std::string port = address.substr(colon + 1);
  if (host.size() > 1 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  unsigned long port_number = 0;
  try {
    std::size_t used = 0;
    port_number = std::stoul(port, &used);
    if (used != port.size() || port_number > 65535) throw std::invalid_argument(port);
  } catch (const std::exception&) {
    throw std::runtime_error("'" + address + "': the port must be a number 0-65535, found '" + port + "'");
  }
  asio::error_code ec;
  const asio::ip::address ip = asio::ip::make_address(host, ec);
  if (!ec) return {ip, static_cast<unsigned short>(port_number)};
  asio::ip::udp::resolver resolver(io);
  const auto results = resolver.resolve(asio::ip::udp::v4(), host, port, ec);
  if (ec || results.empty()) throw std::runtime_error("cannot resolve '" + host + "': " + ec.message());
  return *results.begin();
}

UdpEndpoint::UdpEndpoint(const std::string& local) : socket_(io_) {
  const asio::ip::udp::endpoint at = parse_endpoint(io_, local);
  asio::error_code ec;
  socket_.open(at.protocol(), ec);
  if (!ec) socket_.bind(at, ec);
  if (ec) throw std::runtime_error("cannot listen on UDP " + local + ": " + ec.message());
  socket_.non_blocking(true);
}

std::uint16_t UdpEndpoint::local_port() const { return socket_.local_endpoint().port(); }

std::optional<std::size_t> UdpEndpoint::receive(std::span<std::uint8_t> buffer, asio::ip::udp::endpoint& from) {
  asio::error_code ec;
  const std::size_t n = socket_.receive_from(asio::buffer(buffer.data(), buffer.size()), from, 0, ec);
  if (ec == asio::error::message_size) return buffer.size();  // truncated: decode() drops it
  if (ec) return std::nullopt;  // would_block, or an ICMP refusal from a peer not yet up
  return n;
}

bool UdpEndpoint::send(std::span<const std::uint8_t> bytes, const asio::ip::udp::endpoint& to) {
  asio::error_code ec;
  socket_.send_to(asio::buffer(bytes.data(), bytes.size()), to, 0, ec);
  return !ec;
}

}  // namespace pheagle::cab

namespace pheagle::cab {

bool UdpEndpoint::wait_readable(double timeout_s) {
  pollfd p{socket_.native_handle(), POLLIN, 0};
  const int ms = static_cast<int>(std::ceil(std::max(0.0, timeout_s) * 1e3));
  return ::poll(&p, 1, ms) > 0;
}

}  // namespace pheagle::cab
