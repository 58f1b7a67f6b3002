#pragma once
// The exit status of `pheagle run` and `pheagle fly` (docs/reliability.md):
//   0  the flight ran to its end and every recording is complete on disk
//   2  bad input (a file, a key, a --set, a path): nothing was flown
//   3  the simulation froze (a state became NaN or infinite)
//   4  a recording failed (a write, flush or close error, e.g. a full disk):
//      the file holds only the whole rows reported
//   5  the vehicle crashed or went below the ground (sim/crash_watch.h): the
//      run stopped there, the recording holds every row up to that step
//   128 + N  stopped by signal N (SIGINT, SIGTERM, SIGHUP, SIGQUIT), the
//      recording closed with every row before it
namespace pheagle {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInputError = 2;
inline constexpr int kExitFrozen = 3;
inline constexpr int kExitRecordingFailed = 4;
inline constexpr int kExitCrashed = 5;

// Lost data outranks a freeze, which outranks a crash, which outranks a
// signal: the code names the worst thing that happened (each is also logged).
constexpr int flight_exit_code(bool recording_failed, bool frozen, bool crashed, int stop_signal) {
  if (recording_failed) return kExitRecordingFailed;
  if (frozen) return kExitFrozen;
  if (crashed) return kExitCrashed;
  if (stop_signal > 0) return 128 + stop_signal;
  return kExitOk;
}

}  // namespace pheagle
