#include "ui/fly_window.h"

#include <SDL.h>
#include <pthread.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <optional>

#include <spdlog/spdlog.h>

#include "hud/hud_layout.h"
#include "io/desktop_inceptors.h"
#include "io/mouse_source.h"
#include "render/frame_pacer.h"
#include "view/frame_renderer.h"
#include "render/png_io.h"
#include "render/sdl_window_context.h"
#include "render/view_presets.h"
#include "sim/thread_priority.h"
#include "sim/wall_clock.h"
#include "ui/input_poll_schedule.h"
#include "ui/instructor_panel.h"

#ifdef PHEAGLE_HAVE_IMGUI
#include <imgui.h>
#include <imgui_impl_opengl3.h>
#include <imgui_impl_sdl.h>
#endif

namespace pheagle {

using Clock = std::chrono::steady_clock;

namespace {
constexpr std::array<const char*, 5> kViews{"front", "chase", "tower", "left", "right"};

// The first draw of each program compiles its shaders (llvmpipe: ~50 ms).
// Done before start() returns and the flight begins, it is not the pilot's
// first frame (it was the 65 ms stick-to-frame maximum). Drawn, not shown.
void warm_up_shaders(FrameRenderer& renderer, SdlWindowContext& ctx) {
  const GlApi& gl = ctx.gl();
  VehicleSnapshot v;  // level at 1000 ft: sky, ground, objects and HUD all drawn
  v.alt_ft = 1000;
  v.u_fps = v.vt_fps = v.vnorth_fps = 150;
  FrameTiming timing;
  renderer.render(v, timing);
#ifdef PHEAGLE_HAVE_IMGUI
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  ImGui::NewFrame();
  ImGui::Begin("PhEagle");
  ImGui::TextUnformatted("warming up");
  ImGui::End();
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
#endif
  gl.Finish();  // the compile happens at the draw; wait for it
  // The first swap sets up the X image path (tens of ms more): present a
  // black frame, which is how a window looks as it opens anyway.
  gl.ClearColor(0, 0, 0, 1);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  ctx.present();
}
}  // namespace

struct FlyWindow::Impl {
  Scenery scenery;
  std::unique_ptr<AircraftModel> aircraft;
  RenderSettings settings;
  std::thread shot_writer;
};

FlyWindow::FlyWindow(FlyWindowOptions o, CommandQueue& commands)
    : opt_(std::move(o)), commands_(commands), impl_(std::make_unique<Impl>()) {
  flight_ = opt_.flight;
  impl_->settings.views = parse_view_list(opt_.view);
  impl_->settings.hud = parse_hud_layout(opt_.hud);
  impl_->scenery = load_scenery(opt_.scenery_file.empty() ? default_scenery_path() : opt_.scenery_file);
  if (opt_.aircraft_model != "none")
    impl_->aircraft = std::make_unique<AircraftModel>(
        load_aircraft_model(opt_.aircraft_model.empty() ? default_aircraft_model_path() : opt_.aircraft_model));
  InceptorSample none;
  none.connected = false;
  pilot_.publish(none);
  keys_.publish(none);
}

FlyWindow::~FlyWindow() {
  try {
    stop();
  } catch (const std::exception& e) {
    spdlog::error("fly window: {}", e.what());
  }
}

bool FlyWindow::panel_available() const {
#ifdef PHEAGLE_HAVE_IMGUI
  return true;
#else
  return false;
#endif
}

void FlyWindow::start() {
  if (thread_.joinable()) return;
  stop_ = false;
  auto ready = std::make_shared<std::promise<void>>();
  std::future<void> started = ready->get_future();
  thread_ = std::thread([this, ready] { thread_main(ready); });
  try {
    started.get();
  } catch (...) {
    thread_.join();
    throw;
  }
}

void FlyWindow::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (impl_->shot_writer.joinable()) impl_->shot_writer.join();
  if (error_) {
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

void FlyWindow::set_flight(FlightInfo info) {
  std::lock_guard<std::mutex> lock(mu_);
  flight_ = std::move(info);
  ++flight_generation_;
}

void FlyWindow::request_flight(FlightRequest r) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    request_ = std::move(r);
  }
  commands_.push(Command::simple(CommandKind::kStop));
}

std::optional<FlightRequest> FlyWindow::take_request() {
  std::lock_guard<std::mutex> lock(mu_);
  std::optional<FlightRequest> r = std::move(request_);
  request_.reset();
  return r;
}

void FlyWindow::set_notice(std::string text) {
  std::lock_guard<std::mutex> lock(mu_);
  notice_ = std::move(text);
}

std::string FlyWindow::notice() const {
  std::lock_guard<std::mutex> lock(mu_);
  return notice_;
}

std::string FlyWindow::last_screenshot() const {
  std::lock_guard<std::mutex> lock(mu_);
  return last_shot_;
}

FrameLatency FlyWindow::latency() const {
  std::lock_guard<std::mutex> lock(mu_);
  return latency_.summary();
}

void FlyWindow::thread_main(std::shared_ptr<std::promise<void>> ready) {
  std::unique_ptr<SdlWindowContext> ctx;
  std::unique_ptr<FrameRenderer> renderer;
  std::unique_ptr<JoystickSource> joystick;
  pthread_setname_np(pthread_self(), "pheagle-display");  // for top -H, perf and the thread test
  if (opt_.display_nice != 0 && !set_thread_nice(opt_.display_nice))
    spdlog::warn("fly window: nice {} refused (needs CAP_SYS_NICE or a 'nice' limit in /etc/security/limits.conf); "
                 "a busy machine will slow the frames", opt_.display_nice);
  try {
    ctx = std::make_unique<SdlWindowContext>(opt_.width_px, opt_.height_px, opt_.title);
    ctx->set_vsync(opt_.vsync);
    renderer = std::make_unique<FrameRenderer>(*ctx, impl_->scenery, impl_->aircraft.get(), impl_->settings);
    JoystickSourceOptions jo = opt_.joystick;  // no SDL joystick subsystem:
    jo.required = false;  // one warning, fly on keys and mouse
    joystick = std::make_unique<JoystickSource>(jo);
  } catch (...) {
    ready->set_exception(std::current_exception());
    return;
  }
  KeyboardSource keyboard(opt_.keyboard);
  MouseSource mouse(opt_.mouse);  // the mouse yoke (M / middle button)
  mouse.attach_window(ctx->window());
  // The panel belongs to one flight: rebuilt when set_flight() brings another.
  FlightInfo flight;
  std::unique_ptr<InstructorPanel> panel;
  int panel_generation = -1;
  auto request = [this](FlightRequest r) { request_flight(std::move(r)); };
  bool show_panel = opt_.panel;
#ifdef PHEAGLE_HAVE_IMGUI
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
  ImGui::StyleColorsDark();
  ImGui_ImplSDL2_InitForOpenGL(ctx->window(), SDL_GL_GetCurrentContext());
  ImGui_ImplOpenGL3_Init("#version 330 core");
#endif
  bool warm = false;
  try {
    warm_up_shaders(*renderer, *ctx);
    warm = true;
  } catch (...) {
    ready->set_exception(std::current_exception());
  }
  if (warm) {
    running_ = true;
    ready->set_value();
  }
  if (!warm) stop_ = true;  // start() rethrows; shut down below
  try {
    FlyFrame frame;
    FrameTiming timing;
    Clock::time_point last = Clock::now();
    HudLayoutKind hud = impl_->settings.hud;
    std::size_t view = 0;
    const std::int64_t opened_ns = monotonic_ns();
    std::optional<FramePacer> pacer;
    if (opt_.display_rate_hz > 0) pacer.emplace(FramePacerOptions{opt_.display_rate_hz});
    SlotTickAlignment alignment;  // display slots start just before sim ticks
    while (!stop_) {
      if (pacer) pacer->wait_for_slot();
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (flight_generation_ != panel_generation) {
          panel_generation = flight_generation_;
          flight = flight_;
          keyboard.set_throttle_origin(flight.throttle_trim);
          mouse.set_throttle_origin(flight.throttle_trim);
          panel = std::make_unique<InstructorPanel>(flight, opt_.catalog, commands_, request);
        }
      }
      bool tick_expected = false;  // the stick is read just before a tick that comes in time
      if (pacer && opt_.read_stick_before_tick) {
        const FlightStats& st = frames_.read().stats;
        if (const auto at = alignment.realign(st.tick_due_ns, st.tick_period_ns)) pacer->align_grid_to(*at);
        const InputPoll plan = plan_input_poll(monotonic_ns(), pacer->latest_render_start_ns(), st.tick_due_ns,
                                               st.tick_period_ns);
        if (plan.poll_at_ns > monotonic_ns()) sleep_until_ns(plan.poll_at_ns);
        tick_expected = plan.tick_expected;
      }
      bool screenshot = shot_requested_.exchange(false);
      SDL_Event e;
      while (SDL_PollEvent(&e)) {
#ifdef PHEAGLE_HAVE_IMGUI
        ImGui_ImplSDL2_ProcessEvent(&e);
        const bool ui_keys = show_panel && ImGui::GetIO().WantCaptureKeyboard;
        const bool ui_mouse = show_panel && ImGui::GetIO().WantCaptureMouse;
#else
        const bool ui_keys = false;
        const bool ui_mouse = false;
#endif
        if (e.type == SDL_QUIT) stop_ = true;
        if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE) stop_ = true;
        if (e.type == SDL_KEYDOWN && !ui_keys) {
          const SDL_Keycode k = e.key.keysym.sym;
          if (k == SDLK_F12) screenshot = true;
          if (k == SDLK_ESCAPE) stop_ = true;
          if ((k == SDLK_F1 || k == SDLK_TAB) && e.key.repeat == 0) show_panel = !show_panel;
          if (k == SDLK_h && e.key.repeat == 0) {
            hud = hud == HudLayoutKind::kFull      ? HudLayoutKind::kMinimal
                  : hud == HudLayoutKind::kMinimal ? HudLayoutKind::kNone
                                                   : HudLayoutKind::kFull;
            renderer->set_hud_layout(hud);
          }
        }
        if (!ui_keys) keyboard.handle_event(e);
        if (!ui_keys && !ui_mouse) mouse.handle_event(e);
      }
      const Clock::time_point t0 = Clock::now();
      const double dt = std::clamp(std::chrono::duration<double>(t0 - last).count(), 0.0, 0.1);
      joystick->poll(dt);
      keyboard.advance(dt);
      mouse.advance(dt);  // joystick, else mouse yoke, else keys (io/desktop_inceptors.h)
      const InceptorSample pilot = merge_desktop_inceptors(joystick.get(), keyboard, mouse);
      pilot_.publish(pilot);
      if (pilot.connected) {
        std::lock_guard<std::mutex> lock(mu_);
        latency_.read(static_cast<double>(pilot.sampled_ns) * 1e-9);
      }
      keys_.publish(keyboard.sample());
      const std::uint32_t actions = joystick->take_actions() | keyboard.take_actions();
      if (actions & kActionPause) commands_.push(Command::simple(CommandKind::kTogglePause));
      if (actions & kActionReset) commands_.push(Command::simple(CommandKind::kReset));
      if (actions & kActionPanel) show_panel = !show_panel;
      if (actions & kActionScreenshot) screenshot = true;
      if (actions & kActionView) {
        view = (view + 1) % kViews.size();
        impl_->settings.views = parse_view_list(kViews[view]);
        renderer->set_views(impl_->settings.views);  // no rebuild: textures stay (a rebuild was a 0.3 s hitch)
      }

      frame = frames_.read();  // the newest tick (the last one again when none came)
      // Latency: wait for the tick that flies the sample just published, so
      // this frame shows it. Paced, the sample was read just before that tick
      // (well under a millisecond to wait), or no tick can come in time and
      // the frame draws at once. Unpaced, wait up to wait_for_tick_ms. Not
      // while paused or unplugged (no such tick would come).
      const InceptorSample& flown = pilot;
      const double want_s = static_cast<double>(flown.sampled_ns) * 1e-9;
      const bool tick_can_come = !pacer || !opt_.read_stick_before_tick || tick_expected;
      if (opt_.wait_for_tick_ms > 0 && tick_can_come && flown.connected && !frame.stats.paused &&
          !frame.stats.frozen && frame.stats.stick_samples > 0) {
        // ...but not so long that the frame misses its display slot.
        std::int64_t until_ns = monotonic_ns() + static_cast<std::int64_t>(opt_.wait_for_tick_ms * 1e6);
        if (pacer) until_ns = std::min(until_ns, pacer->latest_render_start_ns());
        while (frame.stats.stick_sample_time_s < want_s && monotonic_ns() < until_ns && !stop_) {
          std::this_thread::sleep_for(std::chrono::microseconds(250));
          frame = frames_.read();
        }
      }
      const std::int64_t render_start_ns = monotonic_ns();
      renderer->render(frame.vehicle, timing);
#ifdef PHEAGLE_HAVE_IMGUI
      if (show_panel) {
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplSDL2_NewFrame();
        ImGui::NewFrame();
        PanelStatus st;
        st.joystick = joystick->connected() ? joystick->device_name() : "";
        st.joystick_connected = joystick->connected();
        st.joystick_ever = joystick->ever_connected();
        st.frame_latency = latency();
        st.fps = timing.fps;
        st.frame_ms = timing.frame_ms;
        st.display_rate_hz = opt_.display_rate_hz;
        st.frames_missed = frames_missed_.load();
        {
          std::lock_guard<std::mutex> lock(mu_);
          st.notice = notice_;
        }
        panel->draw(frame, st);
        ImGui::Render();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      }
#endif
      if (screenshot) {
        if (impl_->shot_writer.joinable()) impl_->shot_writer.join();
        auto pixels = std::make_shared<std::vector<std::uint8_t>>();
        renderer->read_rgb_top_down(pixels.get());
        char name[64];
        std::snprintf(name, sizeof name, "/pheagle_fly_%04d.png", screenshots_.load() + 1);
        const std::string path = opt_.screenshot_dir + name;
        const int w = ctx->width_px(), h = ctx->height_px();
        impl_->shot_writer = std::thread([this, pixels, path, w, h] {
          if (write_png_rgb(path, w, h, pixels->data())) {
            std::lock_guard<std::mutex> lock(mu_);
            last_shot_ = path;
            screenshots_.fetch_add(1);
          } else {
            spdlog::error("cannot write screenshot {}", path);
          }
        });
      }
      ctx->present();
      if (pacer) {
        pacer->frame_presented(render_start_ns);
        frames_missed_.store(pacer->missed());
      }
      {
        const std::int64_t presented_ns = monotonic_ns();
        std::lock_guard<std::mutex> lock(mu_);
        if (frame.stats.paused || frame.stats.frozen) latency_.drop_unshown();  // no tick flies them
        else
          latency_.presented(frame.stats.stick_sample_time_s, frame.stats.started_at_s,
                             static_cast<double>(presented_ns) * 1e-9,
                             static_cast<double>(presented_ns - opened_ns) * 1e-9);
      }
      const Clock::time_point t1 = Clock::now();
      timing.frame_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
      const double wall_ms = std::max(std::chrono::duration<double, std::milli>(t1 - last).count(), 1e-3);
      timing.fps = timing.fps == 0 ? 1000.0 / wall_ms : 0.9 * timing.fps + 0.1 * 1000.0 / wall_ms;
      last = t0;
      frames_drawn_.fetch_add(1);
    }
  } catch (...) {
    error_ = std::current_exception();
  }
#ifdef PHEAGLE_HAVE_IMGUI
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext();
#endif
  joystick.reset();
  renderer.reset();
  ctx.reset();
  running_ = false;
  commands_.push(Command::simple(CommandKind::kStop));  // the window closed: the flight ends
}

}  // namespace pheagle
