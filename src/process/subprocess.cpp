// Running another program (process/subprocess.hpp).
#include "process/subprocess.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "process/child_processes.hpp"

namespace hocbs::process {

namespace {

// In the child, after fork: only async-signal-safe calls until exec.
[[noreturn]] void exec_child(char* const* argv, bool search_path, const char* out, const char* err,
                             bool same_file, const char* dir, pid_t parent) {
    ::setpgid(0, 0);
    if (!children::die_with_parent(parent)) ::_exit(127);
    const int in = ::open("/dev/null", O_RDONLY);
    const int o = ::open(*out ? out : "/dev/null", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e =
        same_file ? o : ::open(*err ? err : "/dev/null", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || o < 0 || e < 0) ::_exit(127);
    ::dup2(in, 0);
    ::dup2(o, 1);
    ::dup2(e, 2);
    if (*dir && ::chdir(dir) != 0) {
        const char msg[] = "cannot enter the working directory\n";
        [[maybe_unused]] const ssize_t n = ::write(2, msg, sizeof msg - 1);
        ::_exit(127);
    }
    if (search_path) {
        ::execvp(argv[0], argv);
    } else {
        ::execv(argv[0], argv);
    }
    const char* why = std::strerror(errno);
    const char pre[] = "cannot run ";
    [[maybe_unused]] ssize_t n = ::write(2, pre, sizeof pre - 1);
    n = ::write(2, argv[0], std::strlen(argv[0]));
    n = ::write(2, ": ", 2);
    n = ::write(2, why, std::strlen(why));
    n = ::write(2, "\n", 1);
    ::_exit(127);
}

}  // namespace

Outcome run(const Command& command) {
    if (command.argv.empty()) throw std::invalid_argument("process::run: an empty command");
    std::vector<char*> argv;
    for (const std::string& a : command.argv) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const std::string out = command.stdout_file.string(), err = command.stderr_file.string();
    const std::string dir = command.working_dir.string();
    const bool same_file = !out.empty() && out == err;

    const auto started = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    };
    std::fflush(nullptr);  // no buffered output written twice
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0)
        exec_child(argv.data(), command.search_path, out.c_str(), err.c_str(), same_file,
                   dir.c_str(), parent);
    ::setpgid(pid, pid);  // also here: no race with the child's own call
    children::add(-pid);  // if hocbs is stopped, the whole group goes with it

    Outcome r;
    int sleep_us = 500;
    for (;;) {
        siginfo_t info{};
        // WNOWAIT: the child stays a zombie, so its pid (the group id) is not reused
        // before the group has been killed.
        const int rc = ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT);
        if (rc == 0 && info.si_pid == pid) break;
        if (rc < 0 && errno != EINTR) break;
        if (elapsed() > command.deadline_s) {
            r.timed_out = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(sleep_us));
        sleep_us = std::min(sleep_us * 2, 20000);
    }
    ::kill(-pid, SIGKILL);  // at the deadline, or what is left of its group
    children::remove(-pid);
    int status = 0;
    rusage usage{};
    while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
    }
    r.runtime_s = elapsed();
    r.peak_memory_bytes = static_cast<long long>(usage.ru_maxrss) * 1024;
    if (WIFSIGNALED(status)) {
        r.signaled = true;
        r.code = WTERMSIG(status);
    } else if (WIFEXITED(status)) {
        r.code = WEXITSTATUS(status);
    }
    return r;
}

Outcome run_shell(const std::string& command, const std::filesystem::path& out_file,
                  const std::filesystem::path& err_file, double deadline_s) {
    Command c;
    c.argv = {"/bin/sh", "-c", command};
    c.stdout_file = out_file;
    c.stderr_file = err_file;
    c.deadline_s = deadline_s;
    return run(c);
}

std::string shell_quote(const std::string& s) {
    const bool plain = !s.empty() && s.find_first_not_of(
                                         "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                         "0123456789_./-+=:,@%") == std::string::npos;
    if (plain) return s;
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string signal_name(int sig) {
    const char* name = ::strsignal(sig);
    return "signal " + std::to_string(sig) +
           (name ? std::string(" (") + name + ")" : std::string());
}

}  // namespace hocbs::process
