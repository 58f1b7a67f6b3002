#pragma once
// The message of the InputError a call throws, or "" when it throws none:
// tests of bad input compare what a student would read.
#include <functional>
#include <string>

#include "sim/input_error.h"

namespace pheagle::testing {

inline std::string input_error_text(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace pheagle::testing
