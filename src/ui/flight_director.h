#pragma once
// `pheagle fly` in a window: one window for a sequence of flights. The
// director loads a scenario (app/scenario.h), builds its simulation, flight
// loop (app/flight_session.h) and recorder (io/switchable_recorder.h), tells
// the window what the panel needs of it (FlightInfo), and flies it on the
// calling thread, which becomes the sim thread. When the instructor chooses
// another flight (aircraft, model level, start, or trim and start), the
// window stops the flight and the director loads the next one in the same
// window. A chosen flight that fails to load leaves a notice in the panel
// and the previous flight is flown again from its start; the FIRST flight
// failing to load is an error for the caller (a bad file on the command
// line). The run ends when the window closes, Esc, Ctrl-C/SIGTERM (the stop
// flag), or the duration.
//
// Commands go through one queue that outlives the flights; what is left in
// it when a flight ends belonged to that flight and is dropped.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/flight_assembly.h"
#include "app/flight_session.h"
#include "io/haptic_force_sink.h"
#include "ui/fly_window.h"

namespace pheagle {

struct DirectorOptions {
  FlyWindowOptions window;  // view/hud/size empty or 0 = the first scenario's [display]
  std::filesystem::path out_dir;  // "" = runs/<scenario stem> per flight
  std::vector<std::string> charts;  // panel strip charts ("" = a default set)
  bool record = true;       // start the recorder at each flight's start ([record] enabled)
  double duration_s = 0;    // per flight; 0 = until stopped
  bool try_fifo = true;
  // Called on the sim thread as each flight is about to fly (the instructor
  // server takes its diagram and mirror here).
  std::function<void(AssembledFlight&)> on_flight;
};

struct DirectorReport {
  int flights = 0;          // flights flown (a reload after a bad choice counts)
  FlightStats last;         // of the last flight
  FrameLatency latency;     // stick-to-frame, over the whole window
  std::uint64_t frames = 0;
  int screenshots = 0;
  std::filesystem::path screenshot_dir;
  std::vector<std::string> recordings;  // every file written, in order
  bool frozen = false;      // the last flight froze (non-finite state)
};

class FlightDirector {
 public:
  explicit FlightDirector(DirectorOptions options);
  ~FlightDirector();

  // Flies `first`, then whatever the panel asks for, until the end. Throws
  // InputError when `first` does not load, runtime_error when the window
  // cannot open.
  DirectorReport run(FlightRequest first, const std::atomic<int>& stop);

  // For tests, from another thread: the window once open (null before),
  // and the flights begun so far.
  FlyWindow* window() const { return window_.load(); }
  // The queue every flight of this window drains (remote producers push here).
  CommandQueue& commands() { return commands_; }
  int flights_started() const { return flights_started_.load(); }
  // The scenario file now flying ("" between flights).
  std::string flying() const;

 private:
  struct Flight;
  std::unique_ptr<Flight> prepare(const FlightRequest& r, int index);
  FlightInfo info_for(const Flight& f) const;

  DirectorOptions opt_;
  CommandQueue commands_;
  // The desktop's force-feedback device, opened for the first flight with a
  // force_safety block; outlives every flight's safety stage.
  std::optional<HapticOpenResult> haptic_;
  std::unique_ptr<FlyWindow> owned_window_;
  std::atomic<FlyWindow*> window_{nullptr};
  std::atomic<int> flights_started_{0};
  mutable std::mutex mu_;
  std::string flying_;
};

}  // namespace pheagle
