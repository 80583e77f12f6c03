// The one way hocbs runs another program (audited solvers and generators, CBSH2-RTC in
// benchmarks, gnuplot for reports): fork + exec in a process group of its own, stdin
// from /dev/null, stdout and stderr to files, a deadline after which the whole group
// is killed, the peak memory from wait4, and the group registered so that it stops
// with hocbs (process/child_processes.hpp).
#pragma once

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace hocbs::process {

struct Command {
    // argv[0] is the program: a path, or with `search_path` a name looked up in PATH.
    std::vector<std::string> argv;
    bool search_path = false;
    // Where its output goes (created or truncated); empty: /dev/null. The same path
    // for both: one file with both streams, in order.
    std::filesystem::path stdout_file, stderr_file;
    std::filesystem::path working_dir;  // empty: hocbs's own
    double deadline_s = std::numeric_limits<double>::infinity();
};

struct Outcome {
    bool timed_out = false;           // killed at the deadline
    bool signaled = false;            // ended by a signal (SIGKILL when timed out)
    int code = 0;                     // exit code, or the signal; 127: the program could not be run
    double runtime_s = 0;             // wall clock, from fork to reaping
    long long peak_memory_bytes = 0;  // the largest resident set of the program (wait4)
    bool exited_ok() const { return !timed_out && !signaled && code == 0; }
};

// Runs the command to its end or its deadline. Throws std::runtime_error only when no
// process can be made (fork fails); a program that cannot be executed exits with 127
// and a line on its stderr.
Outcome run(const Command& command);

// `command` under /bin/sh -c, output to the two files.
Outcome run_shell(const std::string& command, const std::filesystem::path& out_file,
                  const std::filesystem::path& err_file, double deadline_s);

// `s` quoted for /bin/sh (unchanged when it has no special characters).
std::string shell_quote(const std::string& s);

// "signal 11 (Segmentation fault)".
std::string signal_name(int sig);

}  // namespace hocbs::process
