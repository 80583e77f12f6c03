// The time and memory one solve may use, shared by every phase of it (distance
// tables, root paths, classification, reasoning, heuristic sub-searches) and by the
// sub-searches it starts. Long loops poll it; once a limit is reached every poll
// throws LimitReached, which the search turns into a timeout or memory_limit result
// with its best lower bound. The budget also carries that bound, so that a watchdog
// on another thread can report it when the solving thread cannot (blocked I/O).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>

namespace hocbs {

enum class LimitKind : std::uint8_t { kTime, kMemory };

// Thrown by Budget::poll(); caught where the search ends (never escapes solve()).
class LimitReached : public std::exception {
  public:
    explicit LimitReached(LimitKind kind) : kind_(kind) {}
    LimitKind kind() const { return kind_; }
    const char* what() const noexcept override;

  private:
    LimitKind kind_;
};

class Budget {
  public:
    using Clock = std::chrono::steady_clock;

    // time_s: seconds from `start`; memory_mb: resident memory of the process, in MB
    // (<= 0: no memory limit).
    Budget(double time_s, long long memory_mb, Clock::time_point start = Clock::now());

    // Throws LimitReached when the time or the memory is used up (and from then on).
    // Cheap enough for innermost loops: the clock is read every 64 calls, the resident
    // memory (/proc/self/statm) at most every 5 ms.
    void poll() {
        if ((++polls_ & 63) == 0 || hit_) check();
    }
    // The same, reading the clock now: for loops whose steps are long (a BFS over the
    // map, a sub-search), where 64 steps between two readings would be too many.
    void check();
    // The same check, without throwing: whether a limit has been reached.
    bool exhausted();

    double elapsed_s() const {
        return std::chrono::duration<double>(Clock::now() - start_).count();
    }
    double remaining_s() const { return time_s_ - elapsed_s(); }
    double time_s() const { return time_s_; }
    long long memory_mb() const { return memory_mb_; }
    Clock::time_point start() const { return start_; }
    // Which limit was reached, if any.
    bool reached() const { return hit_; }
    LimitKind reached_kind() const { return kind_; }

    // Fault injection (tests): the n-th clock reading from now on (every check(), and
    // every 64th poll()) throws std::bad_alloc, as an allocation that fails would, at a
    // place of the search that the count chooses. 0: never.
    void inject_allocation_failure(std::uint64_t n) { fail_at_ = n; }

    // The best lower bound proved so far on the optimal SOC (only ever raised).
    void raise_lower_bound(long long bound);
    long long lower_bound() const { return lower_bound_.load(std::memory_order_relaxed); }

  private:
    Clock::time_point start_;
    Clock::time_point deadline_;
    double time_s_;
    long long memory_mb_;
    long long memory_bytes_;
    std::uint32_t polls_ = 0;
    bool hit_ = false;
    LimitKind kind_ = LimitKind::kTime;
    Clock::time_point next_memory_check_;
    std::uint64_t fail_at_ = 0;
    std::atomic<long long> lower_bound_{0};
};

// The process's resident memory in bytes (/proc/self/statm), 0 if unknown.
long long resident_bytes();
// The process's peak resident memory in bytes (getrusage), 0 if unknown.
long long peak_resident_bytes();

}  // namespace hocbs
