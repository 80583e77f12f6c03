// The child processes hocbs is running (bench runs, audited solvers, gnuplot), so that
// they stop with it: when hocbs is told to stop (SIGINT, SIGTERM, SIGHUP) it kills
// them before it ends, instead of leaving them running until their own limits.
#pragma once

#include <sys/types.h>

namespace hocbs::children {

// Registers a child to stop: a pid, or -pgid for a whole process group. At most 1024
// at a time (more are not registered; they still end at their own limits).
void add(pid_t target);
void remove(pid_t target);

// Installs handlers for SIGINT, SIGTERM and SIGHUP that SIGKILL every registered
// child and then end this process by the same signal (its default action). Called
// once, by main(). Async-signal-safe: the registry is a fixed array of atomics.
void stop_with_parent();

// In a forked child: ask the kernel to SIGKILL this process when its parent dies
// (even by SIGKILL, when no handler runs). Returns false if the parent is already gone.
bool die_with_parent(pid_t parent);

}  // namespace hocbs::children
