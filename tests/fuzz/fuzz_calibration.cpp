// Joystick calibration files (io/calibration.h).
#include "fuzz_support.h"
#include "io/calibration.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = pheagle::fuzz::scratch_file("joysticks.toml");
  pheagle::fuzz::write_file(file, pheagle::fuzz::text_of(data, size));
  return pheagle::fuzz::expect_only_input_errors([&] { (void)pheagle::CalibrationFile::load(file); });
}
