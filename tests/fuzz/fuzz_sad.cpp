// SAD files (fdm/sad_file.h): any text, parsed and validated.
#include "fdm/sad_file.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return pheagle::fuzz::expect_only_input_errors(
      [&] { (void)pheagle::parse_sad(pheagle::fuzz::text_of(data, size), "fuzz.sad"); });
}
