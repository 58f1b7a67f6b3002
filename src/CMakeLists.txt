# pheagle_core: everything that has no GL or window dependency (blocks, solver,
# executive, scenarios, flight models, I/O, analysis). One library keeps the
# block registry explicit without link-order games.
file(GLOB PHEAGLE_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fdm/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fdm/weather/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/control/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sources/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp)
add_library(pheagle_core STATIC ${PHEAGLE_CORE_SOURCES})
target_include_directories(pheagle_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pheagle_core PUBLIC Eigen3::Eigen fmt::fmt spdlog::spdlog
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE pheagle_warnings)
include(${PROJECT_SOURCE_DIR}/cmake/analysis_deps.cmake OPTIONAL)
if(TARGET pheagle_analysis_deps)
  target_link_libraries(pheagle_core PUBLIC pheagle_analysis_deps)
endif()

# pheagle_render: GL context backends, scene, HUD, instructor UI.
file(GLOB PHEAGLE_RENDER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hud/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ui/*.cpp)
if(PHEAGLE_RENDER_SOURCES)
  include(${PROJECT_SOURCE_DIR}/cmake/render_deps.cmake OPTIONAL)
  add_library(pheagle_render STATIC ${PHEAGLE_RENDER_SOURCES})
  target_include_directories(pheagle_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(pheagle_render PUBLIC pheagle_core PRIVATE pheagle_warnings)
  if(COMMAND pheagle_render_link)
    pheagle_render_link(pheagle_render)
  endif()
endif()

file(GLOB PHEAGLE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(pheagle main.cpp ${PHEAGLE_CLI_SOURCES})
target_link_libraries(pheagle PRIVATE pheagle_core CLI11::CLI11 pheagle_warnings)
if(TARGET pheagle_render)
  target_link_libraries(pheagle PRIVATE pheagle_render)
  target_compile_definitions(pheagle PRIVATE PHEAGLE_HAVE_RENDER=1)
endif()
