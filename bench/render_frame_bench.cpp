// Out-the-window + HUD frame rate, software rendering (llvmpipe).
// Targets: 1024x768 OTW + HUD >= 60 fps off-screen (issue 5) and in the fly
// window with the other core busy (issue 6); three 640x480 views at once
// >= 30 fps. Each iteration renders one frame of an approach over the
// default airfield and waits for it: off-screen it reads the frame back
// (glReadPixels waits for llvmpipe), in the window it swaps (glXSwapBuffers
// under Xvfb waits for llvmpipe and copies the frame to the X server).
// items_per_second = fps. Counters: cpu_ms_per_frame (the renderer's threads,
// llvmpipe's included, not the busy thread), frame_ms_p50/p99/max (wall).
//
//   render_frame_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
//   xvfb-run -a -s "-screen 0 1280x1024x24" render_frame_bench   # adds the window cases
//   render_frame_bench --benchmark_filter=Pass                    # what each pass costs
// Allocator comparison: PHEAGLE_NO_MALLOC_TUNING=1 render_frame_bench
// llvmpipe threads: LP_NUM_THREADS=1 render_frame_bench
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <thread>

#include "view/frame_renderer.h"
#include "render/osmesa_context.h"
#include "render/sdl_window_context.h"
#include "render/view_presets.h"

namespace pheagle {
namespace {

struct Fixture {
  Scenery scenery = load_scenery(default_scenery_path());
  AircraftModel aircraft = load_aircraft_model(default_aircraft_model_path());
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// CPU seconds of the whole process (render thread + llvmpipe's threads): on a
// shared, busy machine wall time says little; CPU per frame says what two
// idle cores could do (fps <= 2 / cpu_s_per_frame).
double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Minor page faults: what glibc's default heap trimming costs llvmpipe
// (freed frame memory handed back to the kernel and faulted in again).
double process_minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_minflt);
}

// The other core busy, as in realtime_fly_bench's BM_RealtimeWindowBusyCore:
// one thread of this process spinning. Its own CPU time is kept apart.
class BusyCore {
 public:
  explicit BusyCore(bool on) {
    if (!on) return;
    thread_ = std::thread([this] {
      volatile double x = 0;
      while (spin_.load(std::memory_order_relaxed)) x = x + 1;
      cpu_s_ = thread_cpu_s();
    });
  }
  // Joins; the CPU seconds the spinner used.
  double stop() {
    spin_ = false;
    if (thread_.joinable()) thread_.join();
    return cpu_s_;
  }
  ~BusyCore() { stop(); }

 private:
  std::atomic<bool> spin_{true};
  double cpu_s_ = 0;
  std::thread thread_;
};

// A 3 deg approach to runway 36 with a gentle S-turn: frame i of a loop of 600.
VehicleSnapshot approach(int i, double start_north_ft) {
  const double t = (i % 600) / 60.0;
  VehicleSnapshot s;
  s.time_s = t;
  s.north_ft = start_north_ft + 220 * t;
  s.east_ft = 60 * std::sin(0.4 * t);
  s.alt_ft = std::max(-s.north_ft * std::tan(3 * M_PI / 180), 0.0) + 8;
  s.phi_rad = 0.08 * std::cos(0.4 * t);
  s.theta_rad = 2 * M_PI / 180;
  s.psi_rad = 0.05 * std::cos(0.4 * t);
  s.vt_fps = 220;
  s.vnorth_fps = 220;
  s.vdown_fps = 11;
  s.nz_g = 1;
  return s;
}

struct Case {
  const char* views = "front";
  int w = 1024, h = 768;
  double start_north_ft = -12000;
  HudLayoutKind hud = HudLayoutKind::kFull;
  unsigned passes = kAllPasses;
  bool window = false;
  bool busy_core = false;
};

void run_frames(benchmark::State& state, const Case& c) {
  if (c.window && std::getenv("DISPLAY") == nullptr) {
    state.SkipWithError("no DISPLAY: run under xvfb-run");
    return;
  }
  RenderSettings rs;
  rs.views = parse_view_list(c.views);
  rs.hud = c.hud;
  rs.passes = c.passes;
  const int n = int(rs.views.size());
  std::unique_ptr<GlContext> ctx;
  if (c.window) {
    auto win = std::make_unique<SdlWindowContext>(c.w * n, c.h, "render_frame_bench", false);
    win->set_vsync(false);
    ctx = std::move(win);
  } else {
    ctx = std::make_unique<OsmesaContext>(c.w * n, c.h);
  }
  FrameRenderer r(*ctx, fixture().scenery, &fixture().aircraft, rs);
  std::vector<std::uint8_t> px;
  std::vector<double> frame_ms;
  frame_ms.reserve(100000);
  FrameTiming timing{10, 60};
  int i = 0;
  // Warm-up: llvmpipe compiles its shader variants on first use.
  for (int k = 0; k < 3; ++k) r.render(approach(i++, c.start_north_ft), timing);
  if (c.window) ctx->present(); else r.read_rgb_top_down(&px);
  BusyCore busy(c.busy_core);
  const double cpu0 = process_cpu_s(), faults0 = process_minor_faults();
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    r.render(approach(i++, c.start_north_ft), timing);
    if (c.window) {
      ctx->present();
    } else {
      r.read_rgb_top_down(&px);
      benchmark::DoNotOptimize(px.data());
    }
    frame_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  const double busy_cpu_s = busy.stop();
  const double frames = double(state.iterations());
  state.SetItemsProcessed(state.iterations());
  state.counters["fps"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["tris"] = double(r.triangle_count());
  state.counters["faults_per_frame"] = (process_minor_faults() - faults0) / frames;
  state.counters["cpu_ms_per_frame"] = 1e3 * (process_cpu_s() - cpu0 - busy_cpu_s) / frames;
  std::sort(frame_ms.begin(), frame_ms.end());
  auto pct = [&](double p) { return frame_ms[std::min(frame_ms.size() - 1, std::size_t(p * double(frame_ms.size())))]; };
  state.counters["frame_ms_p50"] = pct(0.5);
  state.counters["frame_ms_p99"] = pct(0.99);
  state.counters["frame_ms_max"] = frame_ms.back();
}

Case front(HudLayoutKind hud = HudLayoutKind::kFull) {
  Case c;
  c.hud = hud;
  return c;
}
Case busy(Case c) {
  c.busy_core = true;
  return c;
}
Case window(Case c) {
  c.window = true;
  return c;
}
Case passes(Case c, unsigned p) {
  c.passes = p;
  return c;
}
Case three_views() {
  Case c;
  c.views = "left+front+right";
  c.w = 640;
  c.h = 480;
  return c;
}
Case tower() {
  Case c;
  c.views = "tower";
  c.start_north_ft = -6000;
  c.hud = HudLayoutKind::kNone;
  return c;
}

void BM_Frame(benchmark::State& s, Case c) { run_frames(s, c); }
#define FRAME_BENCH(name, c) \
  BENCHMARK_CAPTURE(BM_Frame, name, c)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime()

// Final approach from 4 miles out to short final: runway, buildings and woods in view.
FRAME_BENCH(Otw1024x768FullHud, front());
FRAME_BENCH(Otw1024x768NoHud, front(HudLayoutKind::kNone));
FRAME_BENCH(ThreeViews640x480, three_views());
FRAME_BENCH(TowerView1024x768, tower());
// The fly window's case (issue 6): one core left to the renderer.
FRAME_BENCH(Otw1024x768FullHudBusyCore, busy(front()));
FRAME_BENCH(Window1024x768FullHud, window(front()));
FRAME_BENCH(Window1024x768FullHudBusyCore, busy(window(front())));

// What each pass costs: the full frame without it (1024x768 front + HUD).
FRAME_BENCH(PassAll, front());
FRAME_BENCH(PassNone, passes(front(), 0));
FRAME_BENCH(PassNoSky, passes(front(), kAllPasses & ~kPassSky));
FRAME_BENCH(PassNoGround, passes(front(), kAllPasses & ~kPassGround));
FRAME_BENCH(PassNoDecals, passes(front(), kAllPasses & ~kPassDecals));
FRAME_BENCH(PassNoObjects, passes(front(), kAllPasses & ~kPassObjects));
FRAME_BENCH(PassNoHud, passes(front(), kAllPasses & ~kPassHud));
FRAME_BENCH(PassNoDebugLine, passes(front(), kAllPasses & ~kPassDebugLine));
FRAME_BENCH(PassWindowNone, passes(window(front()), 0));

}  // namespace
}  // namespace pheagle

BENCHMARK_MAIN();
