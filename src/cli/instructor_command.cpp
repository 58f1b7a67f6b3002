// `pheagle instructor --connect HOST:PORT [--token FILE]`: the instructor
// panel of `pheagle fly` in its own window, on another machine, over the
// instructor protocol (ui/remote_instructor_window.h, docs/network.md).
// Exit 0 when the window closes, 1 when the server went away or cannot be
// reached, 2 for a bad address or token file.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "cli/subcommands.h"
#include "net/instructor_client.h"
#include "net/instructor_server.h"
#include "sim/stop_request.h"

#ifdef PHEAGLE_HAVE_RENDER
#include "ui/remote_instructor_window.h"
#endif

namespace pheagle::cli {

namespace {

struct InstructorArgs {
  std::string connect = "127.0.0.1:5800";
  std::string token_file;
  std::vector<std::string> charts;
  double rate_hz = 20;
  double duration_s = 0;
};

int instructor(const InstructorArgs& a) {
  install_stop_handlers();
  const std::string token = a.token_file.empty() ? "" : net::read_instructor_token(a.token_file);
  net::InstructorClient client(a.connect, token);
  spdlog::info("instructor: connected to {}", a.connect);
#ifdef PHEAGLE_HAVE_RENDER
  RemoteInstructorOptions o;
  o.charts = a.charts;
  o.rate_hz = a.rate_hz;
  o.duration_s = a.duration_s;
  try {
    o.catalog = FlightCatalog::load(FlightCatalog::default_path());
  } catch (const std::exception& e) {
    spdlog::warn("no flight catalog for the panel: {}", e.what());
  }
  RemoteInstructorWindow window(client, std::move(o));
  const bool ok = window.run(stop_flag());
  spdlog::info("instructor: {} frames drawn", window.frames_drawn());
  return ok ? 0 : 1;
#else
  spdlog::error("this pheagle was built without the window (no SDL2/OpenGL): the instructor panel needs it");
  return 1;
#endif
}

}  // namespace

void add_instructor_command(CLI::App& app, std::function<int()>& action) {
  auto a = std::make_shared<InstructorArgs>();
  auto* c = app.add_subcommand("instructor", "The instructor panel of a `pheagle fly --instructor` on another machine");
  c->add_option("--connect", a->connect, "HOST:PORT of the fly's --instructor server (default 127.0.0.1:5800)");
  c->add_option("--token", a->token_file, "File holding the token the server asks for (off loopback)");
  c->add_option("--chart", a->charts, "Signals to chart (block.port), up to 6 (default the vehicle's theta, q, alt, nz)");
  c->add_option("--rate", a->rate_hz, "Subscription rate, Hz (default 20)")->check(CLI::Range(0.1, 1000.0));
  c->add_option("--duration", a->duration_s, "Close after this many wall seconds (0 = when the window closes)");
  c->callback([&action, a] { action = [a] { return instructor(*a); }; });
}

}  // namespace pheagle::cli
