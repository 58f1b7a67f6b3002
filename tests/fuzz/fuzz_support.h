#pragma once
// Shared by the libFuzzer harnesses: the only failure an input may cause is
// the project's own InputError. Anything else (another exception, a crash,
// a sanitizer report, a hang) is a finding, and libFuzzer stops on it.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/input_error.h"

namespace pheagle::fuzz {

template <class F>
int expect_only_input_errors(F&& f) {
  try {
    f();
  } catch (const InputError&) {
    // the program's answer to bad input: fine
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: an exception that is not an InputError: %s\n", e.what());
    std::abort();
  }
  return 0;
}

inline std::string text_of(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A file of this process's own (harnesses whose loaders take paths).
inline std::filesystem::path scratch_file(const std::string& name) {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("pheagle_fuzz_" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir / name;
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

}  // namespace pheagle::fuzz
