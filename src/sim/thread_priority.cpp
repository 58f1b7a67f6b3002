#include "sim/thread_priority.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>

namespace pheagle {

bool set_thread_fifo(int below_max) {
  sched_param sp{};
  sp.sched_priority = std::max(1, sched_get_priority_max(SCHED_FIFO) - below_max);
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0;
}

void set_thread_normal() {
  sched_param sp{};
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &sp);
}

bool thread_is_fifo() {
  int policy = 0;
  sched_param sp{};
  return pthread_getschedparam(pthread_self(), &policy, &sp) == 0 && policy == SCHED_FIFO;
}

bool set_thread_nice(int nice) {
  // PRIO_PROCESS with a thread id sets that one thread on Linux.
  return setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), nice) == 0;
}

int thread_nice() {
  errno = 0;
  return getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
}

bool lock_process_memory() {
  static std::once_flag once;
  static bool locked = false;
  std::call_once(once, [] { locked = mlockall(MCL_CURRENT | MCL_ONFAULT) == 0; });
  return locked;
}

long locked_memory_kb() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return -1;
  char line[256];
  long kb = -1;
  while (std::fgets(line, sizeof line, f))
    if (std::strncmp(line, "VmLck:", 6) == 0) kb = std::strtol(line + 6, nullptr, 10);
  std::fclose(f);
  return kb;
}

}  // namespace pheagle
