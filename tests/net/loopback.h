#pragma once
// Loopback test helpers: offer what arrives on a real socket to a filter.
#include <chrono>
#include <thread>

#include "net/udp.h"

namespace pheagle::net::test {

// Offers datagrams until `expected` arrived or 2 s passed; returns how many.
template <typename Filter>
int drain_until(UdpReceiver& rx, Filter& f, int expected, double now_s = 0.0) {
  using namespace std::chrono_literals;
  int got = 0;
  const auto deadline = std::chrono::steady_clock::now() + 2s;
  while (got < expected && std::chrono::steady_clock::now() < deadline) {
    const int n = drain_into(rx, f, now_s);
    got += n;
    if (n == 0) std::this_thread::sleep_for(1ms);
  }
  return got;
}

inline std::string loopback_to(const UdpReceiver& rx) { return "127.0.0.1:" + std::to_string(rx.port()); }

}  // namespace pheagle::net::test
