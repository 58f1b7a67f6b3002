// Off-screen frames of a run: count, numbering and timing. Timing is checked
// in the pictures: the run pitches up at a known rate, so the horizon in
// frame n must sit where theta(n / fps) puts it.
#include "view/offscreen_run.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>

#include "render/textures.h"
#include "render/video_pipe.h"
#include "render_test_util.h"
#include "sim/input_error.h"

namespace pheagle {
namespace {

using namespace test;
namespace fs = std::filesystem;

constexpr double kPitchRateDegps = 4.0;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("pheagle_render_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

std::string bare_scenery_file(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path p = dir / "bare.toml";
  std::ofstream(p) << "format = 1\n[sky]\nvisibility_ft = 1e9\nsun_azimuth_deg = 180\nsun_elevation_deg = 30\n";
  return p.string();
}

VehicleSnapshot pitching(double t) {
  VehicleSnapshot s;
  s.time_s = t;
  s.north_ft = -20000;
  s.alt_ft = 2000;
  s.theta_rad = kPitchRateDegps * t * kDeg;
  return s;
}

TEST(OffscreenRun, FrameCountNumberingAndTiming) {
  const fs::path dir = fresh_dir("frames");
  OffscreenRunOptions o;
  o.frames_dir = (dir / "frames").string();
  o.fps = 10;
  o.width_px = 320;
  o.height_px = 240;
  o.hud = "none";
  o.debug_line = false;
  o.scenery_file = bare_scenery_file(dir);
  OffscreenRun run(o);
  // 0..2.01 s at a 0.03 s step (does not divide 0.1 s): frames at 0.0, 0.1, ... 2.0 = 21.
  const auto t0 = std::chrono::steady_clock::now();
  double max_offer_ms = 0;
  for (int k = 0; k <= 67; ++k) {
    const auto a = std::chrono::steady_clock::now();
    run.offer(pitching(k * 0.03));
    max_offer_ms = std::max(max_offer_ms, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
  }
  const double offer_all_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(run.finish(), 21u);
  EXPECT_EQ(run.stats().first_frame, 0);
  EXPECT_EQ(run.stats().last_frame, 20);
  EXPECT_GT(run.stats().render_ms_mean, 0);
  // offer() only queues: the whole 2 s run is offered long before it is rendered.
  EXPECT_LT(max_offer_ms, 5.0);
  EXPECT_LT(offer_all_ms, 50.0);

  for (int n = 0; n <= 20; ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", n);
    ASSERT_TRUE(fs::exists(dir / "frames" / name)) << name;
  }
  EXPECT_FALSE(fs::exists(dir / "frames" / "frame_000021.png"));
  // Timing in the image: frame 15 is t = 1.5 s exactly, theta = 6 deg.
  const double f_px = 160.0 / std::tan(30 * kDeg);
  for (int n : {0, 7, 15, 20}) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", n);
    const Image png = load_png((dir / "frames" / name).string());
    RgbImage img{png.w, png.h, {}};
    for (std::size_t i = 0; i < png.rgba.size(); i += 4)
      img.px.insert(img.px.end(), png.rgba.begin() + long(i), png.rgba.begin() + long(i) + 3);
    const double theta = kPitchRateDegps * (n / 10.0) * kDeg;
    EXPECT_NEAR(sky_rows(img, 160), 120 + f_px * std::tan(theta), 1.0) << "frame " << n;
  }
  fs::remove_all(dir);
}

// Frames for a class carry no wall-clock debug line unless asked for: the
// default frame is the debug_line = false frame, pixel for pixel, and asking
// for the line changes it (issue 15, item 3).
TEST(OffscreenRun, FramesHaveNoDebugLineUnlessAskedFor) {
  const fs::path dir = fresh_dir("debug_line");
  const std::string scenery = bare_scenery_file(dir);
  auto frame = [&](const std::string& name, std::optional<bool> debug_line) {
    OffscreenRunOptions o;
    o.frames_dir = (dir / name).string();
    o.fps = 1;
    o.width_px = 320;
    o.height_px = 240;
    o.hud = "none";
    o.aircraft_model = "none";
    o.scenery_file = scenery;
    if (debug_line) o.debug_line = *debug_line;
    OffscreenRun run(o);
    run.offer(pitching(0.0));
    EXPECT_EQ(run.finish(), 1u);
    return load_png((dir / name / "frame_000000.png").string()).rgba;
  };
  const auto by_default = frame("default", std::nullopt);
  const auto off = frame("off", false);
  const auto on = frame("on", true);
  EXPECT_TRUE(by_default == off) << "the default frame carries something the debug-line-off frame does not";
  EXPECT_FALSE(on == off) << "--debug-line drew nothing";
  fs::remove_all(dir);
}

TEST(OffscreenRun, ThreeViewsSideBySide) {
  const fs::path dir = fresh_dir("three");
  OffscreenRunOptions o;
  o.frames_dir = dir.string();
  o.fps = 5;
  o.views = "left+front+right";
  o.width_px = 160;
  o.height_px = 120;
  OffscreenRun run(o);
  for (int k = 0; k <= 10; ++k) run.offer(pitching(k * 0.1));
  EXPECT_EQ(run.finish(), 6u);
  const Image png = load_png((dir / "frame_000005.png").string());
  EXPECT_EQ(png.w, 480);
  EXPECT_EQ(png.h, 120);
  fs::remove_all(dir);
}

TEST(OffscreenRun, BadOptionsAreInputErrors) {
  OffscreenRunOptions o;
  o.frames_dir = fresh_dir("bad").string();
  o.views = "front+back";
  EXPECT_THROW(OffscreenRun{o}, InputError);
  o.views = "front";
  o.hud = "f16";
  EXPECT_THROW(OffscreenRun{o}, InputError);
  o.hud = "full";
  o.fps = 0;
  EXPECT_THROW(OffscreenRun{o}, InputError);
  o.fps = 30;
  o.frames_dir.clear();
  EXPECT_THROW(OffscreenRun{o}, InputError);
}

TEST(OffscreenRun, VideoThroughFfmpegOrAClearError) {
  const fs::path dir = fresh_dir("video");
  fs::create_directories(dir);
  OffscreenRunOptions o;
  o.video_file = (dir / "demo.mp4").string();
  o.fps = 10;
  o.width_px = 160;
  o.height_px = 120;
  if (find_on_path("ffmpeg").empty()) {
    try {
      OffscreenRun run(o);
      FAIL() << "expected an error without ffmpeg";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("ffmpeg is not installed"), std::string::npos);
    }
    GTEST_SKIP() << "ffmpeg not installed: checked the error only";
  }
  {
    OffscreenRun run(o);
    for (int k = 0; k <= 20; ++k) run.offer(pitching(k * 0.05));
    EXPECT_EQ(run.finish(), 11u);
  }
  EXPECT_GT(fs::file_size(dir / "demo.mp4"), 1000u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pheagle
