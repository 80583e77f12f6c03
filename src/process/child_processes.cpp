// The registry of child processes and the termination handlers (child_processes.hpp).
#include "process/child_processes.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <atomic>

namespace hocbs::children {

namespace {

constexpr int kSlots = 1024;
std::atomic<pid_t> registry[kSlots];  // 0: free

extern "C" void on_termination(int sig) {
    for (auto& slot : registry) {
        const pid_t target = slot.load(std::memory_order_relaxed);
        if (target != 0) ::kill(target, SIGKILL);
    }
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

}  // namespace

void add(pid_t target) {
    for (auto& slot : registry) {
        pid_t free = 0;
        if (slot.compare_exchange_strong(free, target)) return;
    }
}

void remove(pid_t target) {
    for (auto& slot : registry) {
        pid_t expected = target;
        if (slot.compare_exchange_strong(expected, 0)) return;
    }
}

void stop_with_parent() {
    struct sigaction action {};
    action.sa_handler = on_termination;
    sigemptyset(&action.sa_mask);
    for (const int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &action, nullptr);
}

bool die_with_parent(pid_t parent) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    return ::getppid() == parent;
}

}  // namespace hocbs::children
