# libFuzzer harnesses (PHEAGLE_FUZZ=ON, clang only): one executable per input
# format, in the sanitizer build (ASan + UBSan, libFuzzer's coverage in every
# library: the top-level CMakeLists.txt). scripts/fuzz.sh runs them;
# corpus/<harness>/ holds the seeds (the shipped files of each format, and
# encoded datagrams written by make_seeds.cpp).
set(PHEAGLE_FUZZ_HARNESSES
  # text files
  sad scenario include calibration csv_replay cab_file cab_calibration ad_replay flight_catalog batch_study
  # datagrams and network lines
  node_datagram fg_net_fdm fg_net_ctrls dis_entity_state visual_datagram instructor)
if(TARGET pheagle_gfx)  # the render layer alone: scenery and OBJ parsing, no window
  list(APPEND PHEAGLE_FUZZ_HARNESSES scenery obj)
endif()
# Each harness links the one layer its format lives in (and what that layer
# needs), so the datagram harnesses build and run before the whole core has.
set(fuzz_layer_sad pheagle_fdm)
set(fuzz_layer_calibration pheagle_io)
set(fuzz_layer_csv_replay pheagle_sources)
foreach(h cab_file cab_calibration ad_replay node_datagram)
  set(fuzz_layer_${h} pheagle_cab)
endforeach()
foreach(h fg_net_fdm fg_net_ctrls dis_entity_state visual_datagram instructor)
  set(fuzz_layer_${h} pheagle_net)
endforeach()
foreach(h scenery obj)
  set(fuzz_layer_${h} pheagle_gfx)
endforeach()
foreach(h IN LISTS PHEAGLE_FUZZ_HARNESSES)
  add_executable(fuzz_${h} fuzz_${h}.cpp)
  if(NOT DEFINED fuzz_layer_${h})
    set(fuzz_layer_${h} pheagle_app)  # scenarios, include and subsystem files, catalog, studies
  endif()
  target_link_libraries(fuzz_${h} PRIVATE ${fuzz_layer_${h}} pheagle_warnings)
  target_include_directories(fuzz_${h} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz_harnesses)
list(TRANSFORM PHEAGLE_FUZZ_HARNESSES PREPEND fuzz_ OUTPUT_VARIABLE fuzz_targets)
add_dependencies(fuzz_harnesses ${fuzz_targets})

add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE pheagle_net pheagle_cab pheagle_warnings)

# The harness list for scripts/fuzz.sh (one name a line), so the script and
# this file cannot disagree.
list(JOIN PHEAGLE_FUZZ_HARNESSES "\n" fuzz_list)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/harnesses.txt "${fuzz_list}\n")
