#include "net/udp.h"

#include <fmt/format.h>

#include <asio.hpp>
#include <charconv>
#include <stdexcept>
#include <vector>

namespace pheagle::net {
namespace {

using asio::ip::udp;

[[noreturn]] void bad_address(std::string_view text, std::string_view found) {
  throw std::invalid_argument(fmt::format("network address \"{}\": expected HOST:PORT with PORT 0..65535 "
                                          "(e.g. 127.0.0.1:5500, :5500, 239.1.2.3:3000), found {}",
                                          text, found));
}

asio::ip::address resolve(asio::io_context& io, const std::string& host, std::string_view text) {
  asio::error_code ec;
  const asio::ip::address a = asio::ip::make_address(host, ec);
  if (!ec) return a;
  udp::resolver r(io);
  const auto results = r.resolve(udp::v4(), host, "", ec);
  if (ec || results.empty()) bad_address(text, fmt::format("a host name that does not resolve ({})", ec.message()));
  return results.begin()->endpoint().address();
}

bool is_broadcast(const asio::ip::address& a) {
  return a.is_v4() && (a.to_v4().to_uint() & 0xFFu) == 0xFFu;
}

}  // namespace

HostPort parse_host_port(std::string_view text) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string_view::npos) bad_address(text, "no ':'");
  const std::string_view port = text.substr(colon + 1);
  unsigned value = 0;
  const auto [end, err] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || err != std::errc{} || end != port.data() + port.size() || value > 65535)
    bad_address(text, fmt::format("port \"{}\"", port));
  return {std::string(text.substr(0, colon)), static_cast<std::uint16_t>(value)};
}

// ---------------------------------------------------------------------------
struct UdpSender::Impl {
  asio::io_context io;
  udp::socket socket{io};
  udp::endpoint to;
  UdpCounts counts;
};

UdpSender::UdpSender(std::string_view destination) : impl_(std::make_unique<Impl>()) {
  const HostPort hp = parse_host_port(destination);
  if (hp.host.empty()) bad_address(destination, "no host (a sender needs one)");
  if (hp.port == 0) bad_address(destination, "port 0 (a sender needs a real port)");
  impl_->to = udp::endpoint(resolve(impl_->io, hp.host, destination), hp.port);
  impl_->socket.open(impl_->to.protocol());
  impl_->socket.non_blocking(true);
  if (is_broadcast(impl_->to.address())) impl_->socket.set_option(asio::socket_base::broadcast(true));
  if (impl_->to.address().is_multicast()) {
    impl_->socket.set_option(asio::ip::multicast::hops(1));
    impl_->socket.set_option(asio::ip::multicast::enable_loopback(true));
  }
}

UdpSender::~UdpSender() = default;
UdpSender::UdpSender(UdpSender&&) noexcept = default;
UdpSender& UdpSender::operator=(UdpSender&&) noexcept = default;

bool UdpSender::send(std::span<const std::byte> datagram) {
  asio::error_code ec;
  const std::size_t n = impl_->socket.send_to(asio::buffer(datagram.data(), datagram.size()), impl_->to, 0, ec);
  if (ec || n != datagram.size()) {
    ++impl_->counts.send_dropped;
    return false;
  }
  ++impl_->counts.sent;
  return true;
}

const UdpCounts& UdpSender::counts() const { return impl_->counts; }

std::string UdpSender::destination() const {
  return fmt::format("{}:{}", impl_->to.address().to_string(), impl_->to.port());
}

// ---------------------------------------------------------------------------
struct UdpReceiver::Impl {
  asio::io_context io;
  udp::socket socket{io};
  udp::endpoint from;
  std::vector<std::byte> buffer = std::vector<std::byte>(kMaxDatagramBytes);
  UdpCounts counts;
};

UdpReceiver::UdpReceiver(std::string_view bind_address) : impl_(std::make_unique<Impl>()) {
  const HostPort hp = parse_host_port(bind_address);
  const asio::ip::address addr =
      hp.host.empty() ? asio::ip::address(asio::ip::address_v4::any()) : resolve(impl_->io, hp.host, bind_address);
  const bool group = addr.is_multicast();
  // A multicast member binds the group's port on every interface, shared
  // with the other listeners on this machine.
  const udp::endpoint local(group ? asio::ip::address(asio::ip::address_v4::any()) : addr, hp.port);
  impl_->socket.open(local.protocol());
  if (group) impl_->socket.set_option(asio::socket_base::reuse_address(true));
  // A view drains its socket once a frame; a frame that stalls 200 ms under
  // load (llvmpipe on a busy machine) overflowed the default 208 KiB buffer
  // at 1 kHz (172 of 60,000 lost). 4 MiB holds seconds of datagrams; the
  // kernel clamps it to net.core.rmem_max, and a refusal is not an error.
  asio::error_code ec;
  impl_->socket.set_option(asio::socket_base::receive_buffer_size(4 << 20), ec);
  impl_->socket.bind(local, ec);
  if (ec) throw std::invalid_argument(fmt::format("network address \"{}\": cannot listen there ({})", bind_address, ec.message()));
  if (group) impl_->socket.set_option(asio::ip::multicast::join_group(addr));
  impl_->socket.non_blocking(true);
}

UdpReceiver::~UdpReceiver() = default;
UdpReceiver::UdpReceiver(UdpReceiver&&) noexcept = default;
UdpReceiver& UdpReceiver::operator=(UdpReceiver&&) noexcept = default;

std::optional<std::span<const std::byte>> UdpReceiver::poll() {
  asio::error_code ec;
  const std::size_t n =
      impl_->socket.receive_from(asio::buffer(impl_->buffer.data(), impl_->buffer.size()), impl_->from, 0, ec);
  if (ec) {
    if (ec != asio::error::would_block && ec != asio::error::try_again) ++impl_->counts.receive_errors;
    return std::nullopt;
  }
  ++impl_->counts.received;
  return std::span<const std::byte>(impl_->buffer.data(), n);
}

std::uint16_t UdpReceiver::port() const { return impl_->socket.local_endpoint().port(); }
const UdpCounts& UdpReceiver::counts() const { return impl_->counts; }

}  // namespace pheagle::net
