// Job lists for GNU parallel and Slurm array scripts.
#include "bench/distribute.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "process/subprocess.hpp"

namespace hocbs::bench {

std::string job_command(const Job& job, const std::string& hocbs, const std::string& parts_dir,
                        std::size_t index) {
    char name[32];
    std::snprintf(name, sizeof name, "%06zu.csv", index);
    char limit[64];
    std::snprintf(limit, sizeof limit, "%g", job.time_limit_s);
    std::string cmd = process::shell_quote(hocbs) + " bench run-one";
    auto arg = [&](const char* flag, const std::string& value) {
        cmd += std::string(" ") + flag + " " + process::shell_quote(value);
    };
    arg("--suite", job.suite);
    arg("--map-name", job.map_name);
    arg("--scen-name", job.scen);
    arg("--instance", job.instance);
    arg("--map", job.map_path);
    arg("--scen", job.scen_path);
    arg("-k", std::to_string(job.k));
    arg("--solver", job.solver);
    arg("--time-limit", limit);
    arg("--memory-limit", std::to_string(job.memory_limit_mb));
    arg("--seed", std::to_string(job.seed));
    if (!job.certificate.empty()) arg("--certificate", job.certificate);
    if (!job.external_bin.empty()) arg("--cbsh2rtc", job.external_bin);
    arg("-o", parts_dir + "/" + name);
    return cmd;
}

std::string job_list(const std::vector<Job>& jobs, const std::string& hocbs,
                     const std::string& parts_dir) {
    std::string out;
    for (std::size_t i = 0; i < jobs.size(); ++i)
        out += job_command(jobs[i], hocbs, parts_dir, i) + "\n";
    return out;
}

std::string slurm_script(const SlurmOptions& o) {
    const std::size_t tasks_wanted = std::max<std::size_t>(1, o.max_array_tasks);
    const std::size_t chunk =
        std::max<std::size_t>(1, (o.num_jobs + tasks_wanted - 1) / tasks_wanted);
    const std::size_t tasks = std::max<std::size_t>(1, (o.num_jobs + chunk - 1) / chunk);
    // Each run gets its time limit plus slack for loading and validation.
    const long long minutes =
        static_cast<long long>(std::ceil(chunk * (o.time_limit_s * 1.5 + 60) / 60.0));
    std::string s =
        "#!/bin/bash\n"
        "# Slurm job array written by `hocbs bench --slurm`: each task runs " +
        std::to_string(chunk) +
        " consecutive line(s) of the job list.\n"
        "# Submit: sbatch THIS_FILE; afterwards: hocbs bench merge " +
        process::shell_quote(o.parts_dir) + " -o RESULTS.csv\n";
    s += "#SBATCH --job-name=" + o.job_name + "\n";
    s += "#SBATCH --array=0-" + std::to_string(tasks - 1) + "\n";
    s += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
    s += "#SBATCH --mem=" + std::to_string(o.memory_limit_mb + 1024) + "M\n";
    s += "#SBATCH --time=" + std::to_string(minutes) + "\n";
    s += "#SBATCH --output=" + o.parts_dir + "/slurm-%A_%a.out\n";
    s += "set -uo pipefail\n";
    s += "JOBS=" + process::shell_quote(o.jobs_file) + "\n";
    s += "CHUNK=" + std::to_string(chunk) + "\n";
    s += "first=$(( SLURM_ARRAY_TASK_ID * CHUNK + 1 ))\n";
    s += "last=$(( first + CHUNK - 1 ))\n";
    s += "mkdir -p " + process::shell_quote(o.parts_dir) + "\n";
    s += "sed -n \"${first},${last}p\" \"$JOBS\" | while IFS= read -r cmd; do\n"
         "  bash -c \"$cmd\" || echo \"run failed ($?): $cmd\" >&2\n"
         "done\n";
    return s;
}

}  // namespace hocbs::bench
