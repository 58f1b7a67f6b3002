#pragma once
// Operating-system scheduling for the two time-critical threads of a flight
// (the step thread and the display thread), and memory that stays resident.
//
// - The step thread runs SCHED_FIFO (sim/realtime_pacer.h): it must win the
//   CPU from software rendering the moment its deadline comes.
// - The display thread stays SCHED_OTHER (a real-time renderer could starve
//   the X server it presents through) but at a raised nice value: with a
//   background job on the other core, llvmpipe at nice 0 gets half the CPU
//   it needs and the stick-to-frame delay grows by the render time it loses.
//   Linux keeps nice values per thread and a new thread inherits its
//   creator's, so a display thread that raises its own before it creates the
//   GL context raises llvmpipe's rasterizer threads too.
// - lock_process_memory() keeps the pages the flight has touched resident
//   (mlockall MCL_CURRENT | MCL_ONFAULT): a code page evicted under memory
//   pressure would make the next step that needs it wait for the disk. Not
//   MCL_FUTURE: under a finite RLIMIT_MEMLOCK later allocations could fail.
//
// Each call reports whether the kernel agreed (unprivileged users get no
// SCHED_FIFO, negative nice or locked memory); callers warn and fly on.
namespace pheagle {

// SCHED_FIFO for the calling thread, `below_max` under the highest priority
// (room for the kernel's own real-time threads).
bool set_thread_fifo(int below_max = 10);
// Back to SCHED_OTHER.
void set_thread_normal();
// True when the calling thread runs SCHED_FIFO.
bool thread_is_fifo();

// The calling thread's nice value (-20 highest .. 19 lowest).
bool set_thread_nice(int nice);
int thread_nice();

// Once per process; later calls return the first call's result.
bool lock_process_memory();
// Locked memory of this process in kB (VmLck of /proc/self/status).
long locked_memory_kb();

}  // namespace pheagle
