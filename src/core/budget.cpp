// The budget of a solve (budget.hpp).
#include "core/budget.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>
#include <new>

namespace hocbs {

const char* LimitReached::what() const noexcept {
    return kind_ == LimitKind::kTime ? "time limit reached" : "memory limit reached";
}

Budget::Budget(double time_s, long long memory_mb, Clock::time_point start)
    : start_(start),
      deadline_(start +
                std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(time_s))),
      time_s_(time_s),
      memory_mb_(memory_mb),
      memory_bytes_(memory_mb > 0 ? memory_mb * (1LL << 20) : 0),
      next_memory_check_(start) {}

void Budget::check() {
    if (fail_at_ > 0 && --fail_at_ == 0) throw std::bad_alloc();
    if (hit_) throw LimitReached(kind_);
    if (exhausted()) throw LimitReached(kind_);
}

bool Budget::exhausted() {
    if (hit_) return true;
    const Clock::time_point now = Clock::now();
    if (now > deadline_) {
        hit_ = true;
        kind_ = LimitKind::kTime;
        return true;
    }
    if (memory_bytes_ > 0 && now >= next_memory_check_) {
        next_memory_check_ = now + std::chrono::milliseconds(5);
        if (resident_bytes() > memory_bytes_) {
            hit_ = true;
            kind_ = LimitKind::kMemory;
            return true;
        }
    }
    return false;
}

void Budget::raise_lower_bound(long long bound) {
    long long seen = lower_bound_.load(std::memory_order_relaxed);
    while (bound > seen &&
           !lower_bound_.compare_exchange_weak(seen, bound, std::memory_order_relaxed)) {
    }
}

long long resident_bytes() {
    // Plain read(2): no allocation, so it also works when memory is short.
    const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
    if (fd < 0) return 0;
    char buf[128];
    const ssize_t n = ::read(fd, buf, sizeof buf - 1);
    ::close(fd);
    if (n <= 0) return 0;
    buf[n] = '\0';
    char* end = nullptr;
    std::strtoll(buf, &end, 10);  // total program size
    const long long resident = std::strtoll(end, nullptr, 10);
    return resident * ::sysconf(_SC_PAGESIZE);
}

long long peak_resident_bytes() {
    rusage usage{};
    if (::getrusage(RUSAGE_SELF, &usage) != 0) return 0;
    return static_cast<long long>(usage.ru_maxrss) * 1024;
}

}  // namespace hocbs
