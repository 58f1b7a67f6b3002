#pragma once
// Ctrl-C, SIGTERM, SIGHUP and SIGQUIT ask the executive to stop at the next step boundary, so
// every exit path closes recordings and zeroes stick forces normally. The
// handler only sets an atomic flag (async-signal-safe).
#include <atomic>

namespace pheagle {

// Installs SIGINT/SIGTERM/SIGHUP/SIGQUIT handlers that set the flag returned by stop_flag().
void install_stop_handlers();
const std::atomic<int>& stop_flag();  // 0, or the signal number received
void request_stop(int signal_number);  // for tests and the UI

}  // namespace pheagle
