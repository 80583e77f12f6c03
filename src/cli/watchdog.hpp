// The last line of defence of a time or memory limit: a thread that ends the process
// with a result when the solving thread cannot stop in time by itself (a read that
// blocks on a FIFO, a loop that does not poll the budget, an allocation spike).
// Every phase polls the budget and stops at the limit; the watchdog fires only past
// the documented slack (docs/input.md): time limit x 1.1 + 0.1 s, or resident memory
// above memory limit x 1.1 + 56 MB (read every 2 ms, so that the peak stays within the
// documented x 1.1 + 64 MB). It then writes the fallback result (the status and the
// budget's best lower bound) and exits with code 3.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

#include "core/budget.hpp"

namespace hocbs::cli {

class Watchdog {
  public:
    // Writes the outputs for a result cut short by `kind`; runs on the watchdog thread
    // while it holds the output lock.
    using Fallback = std::function<void(LimitKind kind)>;

    Watchdog(const Budget& budget, Fallback fallback, int exit_code);
    ~Watchdog();  // stops the thread (it never fires after this)
    Watchdog(const Watchdog&) = delete;
    Watchdog& operator=(const Watchdog&) = delete;

    // The main thread takes this before it writes its outputs, so that the two never
    // write at once; from then on the watchdog only ends the process if the writing
    // is still going 0.2 s past the hard limit. Blocks (and never returns) if the
    // watchdog is writing.
    std::unique_lock<std::timed_mutex> claim_output();

    // Hard limits, for tests and messages.
    double hard_time_s() const { return hard_time_s_; }
    long long hard_memory_bytes() const { return hard_memory_bytes_; }

  private:
    void run();

    const Budget& budget_;
    Fallback fallback_;
    int exit_code_;
    double hard_time_s_;
    long long hard_memory_bytes_;
    std::timed_mutex output_;
    std::mutex wake_;
    std::condition_variable stop_cv_;
    bool stop_ = false;
    std::atomic<bool> claimed_{false};
    std::thread thread_;
};

}  // namespace hocbs::cli
