#pragma once
// The time a replay shows at a wall-clock time: recorded time runs at `rate`
// times the wall clock (0.1 .. 10) from where it was last anchored, and
// pause, single steps, seeks and rate changes re-anchor it, so none of them
// jumps. Clamped to [0, duration]. Pure: the caller passes the wall time
// (sim/wall_clock.h's monotonic seconds), so tests drive it exactly.
namespace pheagle {

class ReplayClock {
 public:
  static constexpr double kMinRate = 0.1, kMaxRate = 10;

  ReplayClock(double duration_s, double rate, double wall_s) : duration_s_(duration_s), rate_(rate), wall0_(wall_s) {}

  double at(double wall_s) const {
    const double t = paused_ ? t0_ : t0_ + (wall_s - wall0_) * rate_;
    return t < 0 ? 0 : t > duration_s_ ? duration_s_ : t;
  }
  bool finished(double wall_s) const { return at(wall_s) >= duration_s_; }
  bool paused() const { return paused_; }
  double rate() const { return rate_; }
  double duration_s() const { return duration_s_; }

  void set_paused(double wall_s, bool p) {
    anchor(wall_s);
    paused_ = p;
  }
  // Pauses and moves by dt (a recorded step; negative steps back).
  void step(double wall_s, double dt_s) {
    set_paused(wall_s, true);
    seek(wall_s, t0_ + dt_s);
  }
  void seek(double wall_s, double replay_s) {
    anchor(wall_s);
    t0_ = replay_s < 0 ? 0 : replay_s > duration_s_ ? duration_s_ : replay_s;
  }
  void set_rate(double wall_s, double rate) {
    anchor(wall_s);
    rate_ = rate < kMinRate ? kMinRate : rate > kMaxRate ? kMaxRate : rate;
  }

 private:
  void anchor(double wall_s) {
    t0_ = at(wall_s);
    wall0_ = wall_s;
  }
  double duration_s_, rate_, wall0_;
  double t0_ = 0;
  bool paused_ = false;
};

}  // namespace pheagle
