// The backends that cannot work here refuse clearly: the port backend
// without CAP_SYS_RAWIO (checked in a child that gives up root), the comedi
// backend without a /dev/comedi device.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "cab/cab_cards.h"
#include "cab/cab_file.h"
#include "cab/comedi_cards.h"

namespace pheagle::cab {
namespace {

std::string refusal(const CabDefinition& cab, const std::string& backend) {
  try {
    open_cab_cards(cab, backend);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(PortBackend, RefusedWithoutRawIoPermissionSaysHowToGrantIt) {
  const CabDefinition cab = load_cab_file(default_cab_file());
  int pipe_fd[2];
  ASSERT_EQ(pipe(pipe_fd), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    // As nobody the process has no CAP_SYS_RAWIO, whoever runs the test.
    close(pipe_fd[0]);
    if (getuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) _exit(3);
    const std::string msg = refusal(cab, "port");
    if (write(pipe_fd[1], msg.data(), msg.size()) < 0) _exit(4);
    _exit(msg.empty() ? 1 : 0);
  }
  close(pipe_fd[1]);
  std::string msg;
  char buf[512];
  for (ssize_t n; (n = read(pipe_fd[0], buf, sizeof buf)) > 0;) msg.append(buf, static_cast<std::size_t>(n));
  close(pipe_fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0) << "the port backend opened without permission";
  EXPECT_NE(msg.find("ioperm(0x220, 16) failed"), std::string::npos) << msg;
  EXPECT_NE(msg.find("CAP_SYS_RAWIO"), std::string::npos) << msg;
  EXPECT_NE(msg.find("setcap cap_sys_rawio+ep"), std::string::npos) << msg;
}

TEST(ComediBackend, NoDeviceIsAClearError) {
  CabDefinition cab = load_cab_file(default_cab_file());
  cab.comedi.device = "/dev/comedi_pheagle_test_absent";
  const std::string msg = refusal(cab, "comedi");
  EXPECT_NE(msg.find("cannot open /dev/comedi_pheagle_test_absent"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no comedi device"), std::string::npos) << msg;
  if (!std::filesystem::exists("/dev/comedi0")) {
    EXPECT_NE(describe_comedi_devices().find("no /dev/comedi"), std::string::npos);
  }
}

TEST(Backends, UnknownNameListsTheKnownOnes) {
  const CabDefinition cab = load_cab_file(default_cab_file());
  EXPECT_NE(refusal(cab, "isa").find("expected sim, port or comedi"), std::string::npos);
}

}  // namespace
}  // namespace pheagle::cab
