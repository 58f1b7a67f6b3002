#pragma once
// `pheagle instructor --connect HOST:PORT`: the fly window's instructor
// panel (ui/instructor_panel.h) in a window of its own, on another machine,
// over the instructor protocol (docs/network.md). The panel is the same
// code: its buttons push Commands into a CommandSink, here the network
// client, which sends them as request lines; what it shows (time, pause,
// recorder, timing, strip charts) comes from the subscription stream. A new
// flight chosen from the catalog is asked for by its scenario's name.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "app/flight_catalog.h"
#include "net/instructor_client.h"
#include "ui/fly_frame.h"

namespace pheagle {

struct RemoteInstructorOptions {
  std::vector<std::string> charts;  // signals to chart ("" = the vehicle's theta, q, alt, nz)
  double rate_hz = 20;              // the subscription's rate
  int width_px = 480, height_px = 760;
  double duration_s = 0;            // wall seconds; 0 = until the window closes
  FlightCatalog catalog;            // the panel's flights (this install's catalog)
};

class RemoteInstructorWindow {
 public:
  RemoteInstructorWindow(net::InstructorClient& client, RemoteInstructorOptions options);
  // Asks the flight's description, subscribes, and draws on the calling
  // thread until the window closes, Esc, `stop`, the duration, or the
  // server goes away (returns false then). runtime_error without a display.
  bool run(const std::atomic<int>& stop);

  // Any thread: the last frame drawn and how many.
  FlyFrame shown() const;
  std::uint64_t frames_drawn() const { return frames_.load(); }

 private:
  FlyFrame frame_from(const net::RemoteState& s) const;

  net::InstructorClient& client_;
  RemoteInstructorOptions opt_;
  std::vector<std::string> charts_;
  mutable std::mutex mu_;
  FlyFrame shown_;
  std::atomic<std::uint64_t> frames_{0};
};

}  // namespace pheagle
