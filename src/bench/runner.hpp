// Running benchmark jobs: one job in this process (run_job), or many, each in a
// child process of its own, up to N at a time (run_jobs). A process per run keeps
// peak_memory_bytes meaningful (the child's peak resident set, getrusage, which
// starts from the small footprint of the runner at fork time) and lets one crashing or
// runaway solve be recorded as "crashed" instead of ending the benchmark.
// Every solved plan is checked by the independent validator before its record exists.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "bench/jobs.hpp"
#include "bench/results.hpp"

namespace hocbs::bench {

// Reads the instance, solves it with the job's variant and limits, validates a solved
// plan (validate_result) and returns the record. Never throws for bad input: an
// unreadable instance or unknown variant gives status "error" with the reason.
// `exiting`: the process ends after this run (Limits::leave_memory_to_exit).
RunRecord run_job(const Job& job, bool exiting = false);

struct Progress {
    std::size_t done = 0;   // finished in this session
    std::size_t total = 0;  // to run in this session
    std::size_t running = 0;
    double elapsed_s = 0;
    double eta_s = -1;  // estimated remaining time; < 0 when unknown
};
// "12/96 runs, 2 running, elapsed 0:01:23, ETA 0:10:01".
std::string format_progress(const Progress& p);

struct RunOptions {
    int parallel = 1;  // processes at a time
    // A run whose process is still alive after hard_limit_factor * time limit +
    // hard_limit_slack_s seconds is killed and recorded as crashed.
    double hard_limit_factor = 2.0;
    double hard_limit_slack_s = 60;
    std::function<void(const RunRecord&)> on_record;  // called in job completion order
    std::function<void(const Progress&)>
        on_progress;  // after each completion, and about once a second
};

// Runs the jobs (in order of starting; records arrive as runs finish).
void run_jobs(const std::vector<Job>& jobs, const RunOptions& options);

// This machine's host name (for the records' host column).
std::string host_name();

// A result row with the job's identity (suite, map, scen, instance, k, solver, time
// limit) and this host filled in, the outcome still to be set.
RunRecord base_record(const Job& job);

}  // namespace hocbs::bench
