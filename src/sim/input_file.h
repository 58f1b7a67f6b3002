#pragma once
// Opening an input path: a regular file under a size limit, or a clear
// refusal naming it.
//
// /dev/zero would be read until memory runs out, a FIFO would block the
// open forever, a directory reads as empty. So the path is opened with
// O_NONBLOCK (a FIFO opens at once), checked with fstat on the open
// descriptor (no window between check and read), refused unless it is a
// regular file no larger than the limit, and read in full.
#include <cstddef>
#include <filesystem>
#include <string>

#include "sim/input_error.h"

namespace pheagle {

// Limits of the program's inputs (docs/reliability.md).
inline constexpr std::size_t kMaxTomlInputBytes = 4u << 20;    // scenario, include, subsystem, scenery, calibration
inline constexpr std::size_t kMaxSadInputBytes = 1u << 20;     // a SAD is a few hundred bytes
inline constexpr std::size_t kMaxCsvInputBytes = 512u << 20;   // a replayed or plotted recording
inline constexpr std::size_t kMaxModelInputBytes = 64u << 20;  // an OBJ aircraft model

// The whole content of `path`. `what` says what the file is for ("SAD
// file", "scenario"); `named_at` is where the path was written (file:line
// of the key, a command-line option), used in the message when known.
// Throws InputError otherwise.
std::string read_input_file(const std::filesystem::path& path, const std::string& what, std::size_t max_bytes,
                            const SourcePlace& named_at = {});

}  // namespace pheagle
