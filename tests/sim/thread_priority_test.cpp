// The scheduling calls against what the kernel then reports for the thread
// (sched_getscheduler, getpriority, /proc/self/status), not against their
// own return values. Unprivileged runs skip: the kernel refuses, by design.
#include "sim/thread_priority.h"

#include <gtest/gtest.h>
#include <sched.h>

#include <thread>
#include <vector>

namespace pheagle {
namespace {

TEST(ThreadPriority, FifoIsSetAndUndoneForTheCallingThreadOnly) {
  bool granted = false, was_fifo = false, after = true;
  std::thread t([&] {
    granted = set_thread_fifo();
    if (!granted) return;
    was_fifo = sched_getscheduler(0) == SCHED_FIFO && thread_is_fifo();
    set_thread_normal();
    after = sched_getscheduler(0) == SCHED_FIFO;
  });
  t.join();
  if (!granted) GTEST_SKIP() << "SCHED_FIFO refused (not privileged)";
  EXPECT_TRUE(was_fifo);
  EXPECT_FALSE(after);
  EXPECT_FALSE(thread_is_fifo());  // this thread never asked
}

TEST(ThreadPriority, NiceIsPerThreadAndInheritedByThreadsCreatedAfterwards) {
  // The fly window relies on this: llvmpipe's rasterizer threads are created
  // by the display thread after it raised its own priority.
  const int main_before = thread_nice();
  bool granted = false;
  int set = 99, child = 99;
  std::thread t([&] {
    granted = set_thread_nice(-7);
    if (!granted) return;
    set = thread_nice();
    std::thread([&] { child = thread_nice(); }).join();
  });
  t.join();
  if (!granted) GTEST_SKIP() << "negative nice refused (not privileged)";
  EXPECT_EQ(set, -7);
  EXPECT_EQ(child, -7);
  EXPECT_EQ(thread_nice(), main_before);  // the caller's thread only
}

TEST(ThreadPriority, LockedMemoryCoversWhatTheProcessHadTouched) {
  // ctest runs each test in its own process; run with others, an earlier
  // real-time test may have locked first (once per process).
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer intercepts mlockall as a no-op";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)  // clang's spelling
  GTEST_SKIP() << "AddressSanitizer intercepts mlockall as a no-op";
#endif
#endif
  if (locked_memory_kb() > 0) GTEST_SKIP() << "memory was locked earlier in this process";
  std::vector<char> block(8 << 20);  // resident before the lock, as the flight's diagram is
  for (std::size_t i = 0; i < block.size(); i += 4096) block[i] = static_cast<char>(i);
  if (!lock_process_memory()) GTEST_SKIP() << "mlockall refused (RLIMIT_MEMLOCK, not privileged)";
  const long locked_kb = locked_memory_kb();
  EXPECT_GE(locked_kb, 8 * 1024) << "8 MB touched before the lock, " << locked_kb << " kB locked";
  EXPECT_TRUE(lock_process_memory());  // once per process, same answer
}

}  // namespace
}  // namespace pheagle
