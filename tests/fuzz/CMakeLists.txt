# libFuzzer harnesses (PHEAGLE_FUZZ=ON, clang only): one executable per input
# format, with AddressSanitizer and UBSan. scripts/fuzz.sh runs them;
# corpus/<harness>/ holds the seeds (the shipped files of each format).
set(PHEAGLE_FUZZ_HARNESSES sad scenario include calibration csv_replay)
if(TARGET pheagle_render)
  list(APPEND PHEAGLE_FUZZ_HARNESSES scenery obj)
endif()
foreach(h IN LISTS PHEAGLE_FUZZ_HARNESSES)
  add_executable(fuzz_${h} fuzz_${h}.cpp)
  target_link_libraries(fuzz_${h} PRIVATE pheagle_core pheagle_warnings)
  if(h STREQUAL "scenery" OR h STREQUAL "obj")
    target_link_libraries(fuzz_${h} PRIVATE pheagle_render)
  endif()
  target_include_directories(fuzz_${h} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
endforeach()
