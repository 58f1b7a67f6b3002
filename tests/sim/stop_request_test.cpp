// SIGHUP (a closed terminal) and SIGQUIT (Ctrl-\) stop a run like SIGINT and
// SIGTERM (issue 12, item 7): before the fix they killed the process (SIGQUIT
// with a core) and the recording lost its buffer.
#include "sim/stop_request.h"

#include <gtest/gtest.h>

#include <csignal>

namespace pheagle {
namespace {

TEST(StopRequest, EveryTerminatingSignalOfATerminalSetsTheFlag) {
  install_stop_handlers();
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) {
    request_stop(0);
    ASSERT_EQ(std::raise(sig), 0);
    EXPECT_EQ(stop_flag().load(), sig) << "signal " << sig;  // and the process is still here
  }
  request_stop(0);
}

}  // namespace
}  // namespace pheagle
