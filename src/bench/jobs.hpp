// A suite's expansion into jobs: one solver run per (instance, k, variant), in a fixed
// order, with the files it reads resolved (the benchmark root, globs, generated
// instances) and every variant checked before any run starts.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/suite.hpp"

namespace hocbs::bench {

// One solver run.
struct Job {
    std::string suite;
    std::string map_name;  // map file stem ("lak503d"), the report's grouping
    std::string scen;      // scenario path as shown in results (relative to its root)
    std::string instance;  // scenario file stem, or the generated instance's name
    std::string map_path;  // files to read
    std::string scen_path;
    int k = 0;
    std::string solver;
    double time_limit_s = 60;
    long long memory_limit_mb = 8192;
    std::uint64_t seed = 0;
    // Where to write the run's certificate (docs/certificates.md); "" for none. Not
    // part of the run's identity.
    std::string certificate;
    // Another solver's program for this run (the solver is then cbsh2rtc_solver_name(),
    // bench/external.hpp); "" for a hocbs variant.
    std::string external_bin;

    // The identity of a run in a results CSV (for --resume and merge).
    std::string key() const;
};

struct ExpandOptions {
    std::filesystem::path benchmarks_root;       // where "benchmarks" paths are resolved
    std::filesystem::path work_dir;              // where generated instances are written
    bool skip_unavailable_variants = false;      // else an unavailable variant is an error
    double time_limit_override = 0;              // > 0: replaces the suite's time limit
    std::vector<std::string> variants_override;  // non-empty: replaces the suite's variants
    int max_instances = 0;  // > 0: at most this many files per pattern and k, and seeds per entry
    // A CBSH2-RTC binary: every instance also gets a CBSH2-RTC run, before the hocbs
    // variants on every other instance and after them on the rest (bench/external.hpp).
    std::string cbsh2rtc;
};

// The clone holding `path` (a suite file, or the current folder): the nearest ancestor
// with a .git entry, or with instances/suites/; empty when there is none.
std::filesystem::path find_repo_root(const std::filesystem::path& path);

// The benchmark root: $HOCBS_BENCHMARKS, else ../shared/benchmarks beside the clone
// holding `near` (see find_repo_root), else beside the current folder.
std::filesystem::path default_benchmarks_root(const std::filesystem::path& near);

// The jobs of a suite, in a fixed order (entries; then k, files or seeds; then variants).
// Writes generated instances into opts.work_dir (each once; atomically). Throws
// InputError naming the suite file for missing files or folders (saying where to get
// the MovingAI data), unmatched globs, scenarios with fewer than k agents, unknown or
// unavailable variants (listing the known ones). `warnings` receives the variants
// skipped when opts.skip_unavailable_variants is set.
std::vector<Job> expand_suite(const Suite& suite, const ExpandOptions& opts,
                              std::vector<std::string>* warnings = nullptr);

// Natural order of file names: digit runs compare as numbers, so that
// "lak503dmap-10agents-2" comes before "lak503dmap-10agents-10".
bool natural_less(const std::string& a, const std::string& b);

}  // namespace hocbs::bench
