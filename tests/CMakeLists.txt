find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per area keeps link time low on two cores.
function(pheagle_area_tests area)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  # Every test executable counts heap allocations (support/allocation_counter.h).
  add_executable(${area}_tests ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/allocation_counter.cpp ${ARGN})
  target_link_libraries(${area}_tests PRIVATE pheagle_core GTest::gtest GTest::gtest_main pheagle_warnings)
  target_include_directories(${area}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${area}_tests PRIVATE
    PHEAGLE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    PHEAGLE_BINARY="$<TARGET_FILE:pheagle>")
  if(area STREQUAL "cli" OR area STREQUAL "analysis" OR area STREQUAL "batch" OR area STREQUAL "safety")
    add_dependencies(${area}_tests pheagle)  # these tests run the executable
  endif()
  set(props LABELS ${area})
  if(area STREQUAL "render" OR area STREQUAL "cli")
    # Their windows share one X display (xvfb-run): a window opening over
    # another puts the pointer over it and sends it real motion events (the
    # mouse-yoke test saw them), so these run one at a time.
    list(APPEND props RESOURCE_LOCK x_display)
  endif()
  gtest_discover_tests(${area}_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
endfunction()

pheagle_area_tests(sim)
pheagle_area_tests(fdm)
pheagle_area_tests(weather)
pheagle_area_tests(control)
pheagle_area_tests(feel)
pheagle_area_tests(sources)
pheagle_area_tests(io)
pheagle_area_tests(analysis)
pheagle_area_tests(cli)
pheagle_area_tests(cab)
pheagle_area_tests(safety)
if(TARGET cab_tests)
  target_link_libraries(cab_tests PRIVATE pheagle_cab)
  add_dependencies(cab_tests pheagle)  # the CLI tests run the executable
endif()
pheagle_area_tests(batch)
pheagle_area_tests(instructor)
if(TARGET pheagle_render)
  pheagle_area_tests(render)
  if(TARGET render_tests)
    target_link_libraries(render_tests PRIVATE pheagle_render)
  endif()
  # The networked views and replay (pheagle view's source, DIS traffic, the
  # replay clock): real sockets feeding OSMesa frames.
  pheagle_area_tests(views)
  if(TARGET views_tests)
    target_link_libraries(views_tests PRIVATE pheagle_render)
  endif()
endif()

# [net] The network library stands alone (no pheagle_core), so its tests link
# only pheagle_net and build in seconds. The DIS interop test runs Node with
# the open-dis package installed under tests/net/node (scripts/setup.sh).
file(GLOB net_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/net/*_test.cpp)
if(net_test_sources)
  add_executable(net_tests ${net_test_sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/allocation_counter.cpp)
  target_link_libraries(net_tests PRIVATE pheagle_net nlohmann_json::nlohmann_json
    GTest::gtest GTest::gtest_main pheagle_warnings)
  target_include_directories(net_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(net_tests PRIVATE
    PHEAGLE_NET_NODE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/net/node")
  gtest_discover_tests(net_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS net)
endif()

# [inceptors] An LD_PRELOAD library that makes SDL's joystick subsystem fail
# to start, for the command-line tests of the keyboard fallback
# (tests/cli/joystick_cli_test.cpp).
if(TARGET cli_tests)
  add_library(sdl_joystick_fault MODULE support/sdl_joystick_fault_preload.cpp)
  target_link_libraries(sdl_joystick_fault PRIVATE ${CMAKE_DL_LIBS})
  add_dependencies(cli_tests sdl_joystick_fault)
  target_compile_definitions(cli_tests PRIVATE PHEAGLE_SDL_JOYSTICK_FAULT_LIB="$<TARGET_FILE:sdl_joystick_fault>")
endif()
