#pragma once
// What a run does after its loop ends (duration reached, a stop signal, a
// stop command, a freeze) and before its observers finish: the stick
// forces ramp to zero (issue 14; app/force_wind_down.h) while the run goes
// on stepping and recording, so the last rows of run.csv show the ramp.
// The executive and the flight session ask more() before each extra step;
// a frozen run cannot step, so idle() runs in its place.
namespace pheagle {

class WindDown {
 public:
  virtual ~WindDown() = default;
  // Once, when the loop has ended: the signal that stopped it (0 = none), and
  // whether the state froze.
  virtual void begin(int stop_signal, bool frozen) = 0;
  virtual bool more() = 0;   // another step (or idle tick) wanted
  virtual void idle() = 0;   // a tick without a step (frozen or paused run)
};

}  // namespace pheagle
