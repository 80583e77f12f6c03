// Beyond one machine: a suite's jobs as a list of shell commands (one
// `hocbs bench run-one ...` per line, each writing its own one-row CSV into a parts
// folder) for GNU parallel (also across hosts with --sshlogin), and a Slurm job-array
// script that runs chunks of that list. `hocbs bench merge` joins the parts.
#pragma once

#include <string>
#include <vector>

#include "bench/jobs.hpp"

namespace hocbs::bench {

// The run-one command line of a job, writing parts_dir/<index>.csv.
std::string job_command(const Job& job, const std::string& hocbs, const std::string& parts_dir,
                        std::size_t index);

// The job list text: one command per line.
std::string job_list(const std::vector<Job>& jobs, const std::string& hocbs,
                     const std::string& parts_dir);

struct SlurmOptions {
    std::string job_name = "hocbs-bench";
    std::string jobs_file;  // absolute path of the job list
    std::string parts_dir;  // where parts and Slurm logs go
    std::size_t num_jobs = 0;
    std::size_t max_array_tasks = 1000;  // Slurm's usual MaxArraySize is 1001
    double time_limit_s = 60;            // per run
    long long memory_limit_mb = 8192;    // per run
};
// An sbatch script: one array task per chunk of consecutive lines of the job list.
std::string slurm_script(const SlurmOptions& options);

}  // namespace hocbs::bench
