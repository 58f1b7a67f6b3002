// Cab files (cab/cab_file.h): any text, parsed and checked as
// `pheagle cab` and the cab blocks load it.
#include "cab/cab_file.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return pheagle::fuzz::expect_only_input_errors(
      [&] { (void)pheagle::cab::parse_cab(pheagle::fuzz::text_of(data, size), "fuzz_cab.toml"); });
}
