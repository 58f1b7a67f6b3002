#include "sim/stop_request.h"

#include <csignal>

namespace pheagle {

namespace {
std::atomic<int> g_stop{0};
extern "C" void on_stop_signal(int sig) { g_stop.store(sig, std::memory_order_relaxed); }
}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  // A closed terminal (SIGHUP) and Ctrl-\ (SIGQUIT) stop like Ctrl-C: the
  // recording closes with every row instead of the default kill or core.
  sigaction(SIGHUP, &sa, nullptr);
  sigaction(SIGQUIT, &sa, nullptr);
}

const std::atomic<int>& stop_flag() { return g_stop; }
void request_stop(int signal_number) { g_stop.store(signal_number, std::memory_order_relaxed); }

}  // namespace pheagle
