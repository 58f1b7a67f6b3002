// Scenery files (render/scenery.h): parsed and validated (no GL).
#include "fuzz_support.h"
#include "render/scenery.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return pheagle::fuzz::expect_only_input_errors(
      [&] { (void)pheagle::parse_scenery(pheagle::fuzz::text_of(data, size), "fuzz_scenery.toml"); });
}
