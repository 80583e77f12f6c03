// Runs of another solver inside a benchmark, side by side with hocbs's: today
// CBSH2-RTC (Jiaoyang-Li/CBSH2-RTC, built by the user; docs/benchmarks.md says how),
// one process per run, its plan checked by the independent validator, its own CSV
// read for CT nodes and the lower bound, and its peak memory taken from the kernel
// (wait4's maximum resident set), so that both solvers' figures mean the same.
#pragma once

#include <string>
#include <vector>

#include "bench/jobs.hpp"
#include "bench/results.hpp"

namespace hocbs::bench {

// The variant name of CBSH2-RTC runs in results ("CBSH2-RTC").
const std::string& cbsh2rtc_solver_name();

// The command line of one CBSH2-RTC run (argv; no shell): its default configuration
// (WDG + GR + GC + T + BP), the job's time limit, its CSV and its paths.
std::vector<std::string> cbsh2rtc_argv(const Job& job, const std::string& csv_file,
                                       const std::string& paths_file);

// What a CBSH2-RTC run left, as a result row: `csv` is the text of its -o file ("" if
// none), `paths` that of its --outputPaths file. Status optimal when it reports a
// solution cost and the plan file is there (the validator then judges the plan
// against the instance with hocbs's own map reading), timeout when it reports none.
// CT nodes expanded/generated, low-level expansions, runtime and lower bound (its
// "min f value") come from its CSV. Throws InputError naming `csv_name` when the CSV
// is not CBSH2-RTC's.
RunRecord cbsh2rtc_record(const Job& job, const std::string& csv, const std::string& csv_name,
                          const std::string& paths, const std::string& paths_name);

// Runs job (job.external_bin is the CBSH2-RTC binary) in a folder of its own under
// the system's temporary folder (removed afterwards), killed at its time limit plus
// max(1 s, 10 %); a run killed or dying by a signal is `crashed` with the reason, a run
// without a CSV is `error` with the last lines of its output.
RunRecord run_external(const Job& job);

}  // namespace hocbs::bench
