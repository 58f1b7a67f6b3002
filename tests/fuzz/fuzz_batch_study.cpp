// Batch studies (app/batch_study.h): any text as a study beside the shipped
// scenarios, loaded (which loads and checks its scenario) and its first
// runs' inputs drawn, as `pheagle batch` does before it flies them.
#include <algorithm>

#include "app/batch_study.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = pheagle::fuzz::beside_scenarios() / "fuzz_study.toml";
  pheagle::fuzz::write_file(file, pheagle::fuzz::text_of(data, size));
  return pheagle::fuzz::expect_only_input_errors([&] {
    const pheagle::BatchStudy s = pheagle::load_study(file);
    for (long i = 0; i < std::min(s.runs, 4L); ++i) (void)pheagle::run_inputs(s, i);
  });
}
