#pragma once
// What FlyWindow keeps out of its header (fly_window.cpp builds it, the
// display thread of fly_window_display.cpp draws with it).
#include <memory>
#include <thread>

#include "render/aircraft_model.h"
#include "render/scenery.h"
#include "ui/fly_window.h"
#include "view/frame_renderer.h"

namespace pheagle {

struct FlyWindow::Impl {
  Scenery scenery;
  std::unique_ptr<AircraftModel> aircraft;
  RenderSettings settings;
  std::thread shot_writer;
};

}  // namespace pheagle
