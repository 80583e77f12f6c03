// The watchdog thread (watchdog.hpp).
#include "cli/watchdog.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace hocbs::cli {

Watchdog::Watchdog(const Budget& budget, Fallback fallback, int exit_code)
    : budget_(budget),
      fallback_(std::move(fallback)),
      exit_code_(exit_code),
      hard_time_s_(budget.time_s() * 1.1 + 0.1),
      // 8 MB under the documented slack (x 1.1 + 64 MB): what can be allocated between
      // two readings, 2 ms apart.
      hard_memory_bytes_(budget.memory_mb() > 0
                             ? static_cast<long long>(budget.memory_mb() * 1.1 * (1 << 20)) +
                                   (56LL << 20)
                             : 0),
      thread_([this] { run(); }) {}

Watchdog::~Watchdog() {
    {
        std::lock_guard<std::mutex> lock(wake_);
        stop_ = true;
    }
    stop_cv_.notify_all();
    thread_.join();
}

std::unique_lock<std::timed_mutex> Watchdog::claim_output() {
    std::unique_lock<std::timed_mutex> lock(output_);
    claimed_ = true;
    return lock;
}

void Watchdog::run() {
    std::unique_lock<std::mutex> lock(wake_);
    while (!stop_) {
        stop_cv_.wait_for(lock, std::chrono::milliseconds(2));
        if (stop_) return;
        const bool late = budget_.elapsed_s() > hard_time_s_;
        const bool heavy = hard_memory_bytes_ > 0 && resident_bytes() > hard_memory_bytes_;
        if (!late && !heavy) continue;
        // The main thread may be writing its own outputs: let it finish for a moment,
        // then exit anyway (a write that blocks, e.g. on a FIFO, must not hang us).
        std::unique_lock<std::timed_mutex> out(output_, std::defer_lock);
        if (out.try_lock_for(std::chrono::milliseconds(200))) {
            if (claimed_) return;  // the main thread wrote its result and goes on to exit
            try {
                fallback_(late ? LimitKind::kTime : LimitKind::kMemory);
            } catch (...) {
                std::fputs("hocbs: the limit was reached and the result could not be written\n",
                           stderr);
            }
        }
        std::fflush(stdout);
        std::fflush(stderr);
        std::_Exit(exit_code_);
    }
}

}  // namespace hocbs::cli
