// OBJ aircraft models (render/aircraft_model.h): checked and loaded into
// triangles, as the chase and tower views do.
#include "fuzz_support.h"
#include "render/aircraft_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = pheagle::fuzz::scratch_file("model.obj");
  pheagle::fuzz::write_file(file, pheagle::fuzz::text_of(data, size));
  return pheagle::fuzz::expect_only_input_errors([&] { (void)pheagle::load_aircraft_model(file.string()); });
}
