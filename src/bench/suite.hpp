// Benchmark suites: a JSON file naming maps, scenario files (lists or globs), agent
// counts, solver variants and limits, or generated instances, and its expansion into
// one job per (instance, k, variant). The format is described in
// instances/suites/README.md. Bad suites raise InputError naming the suite file and
// the offending entry ("instances[2].agents: ...").
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/instance.hpp"

namespace hocbs::bench {

// One entry of "instances": MovingAI files or a generator.
struct SuiteEntry {
    std::string where;  // "instances[3]", for messages
    // Files: map and scenario patterns, relative to `base` ("benchmarks": the benchmark
    // root; "suite": the suite file's folder; or absolute paths).
    std::string base = "benchmarks";
    std::string map;
    std::vector<std::string> scen;  // each may contain {k}, {i} and glob characters * ?
    std::vector<int> indices;       // values of {i}
    int max_files = 0;              // per pattern and k; 0: all matches
    // Generator: "random", "empty", "warehouse" or "corridor", its parameters (JSON
    // object with the fields of gen::*Params except agents) and seeds.
    std::string generate;
    nlohmann::json params = nlohmann::json::object();
    std::vector<std::uint64_t> seeds;
    std::vector<int> agents;  // the k values
};

struct Suite {
    std::string file;  // where it was read from
    std::string name;
    std::string description;
    std::vector<std::string> variants;  // as written ("all": every variant_names() entry)
    double time_limit_s = 60;
    long long memory_limit_mb = 8192;
    std::uint64_t seed = 0;  // Limits::seed
    std::vector<SuiteEntry> entries;
};

// Parses a suite; throws InputError(file, line, message) for JSON syntax errors (with the
// line) and for missing or mistyped fields (naming the field). Unknown fields are errors
// too, so that typos do not silently change an experiment.
Suite parse_suite(const std::string& text, const std::string& file);
Suite read_suite(const std::string& path);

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

// Generates one instance from a suite-style generator spec (kind, params object with
// "agents" set) — shared by `hocbs gen` and the suites. Throws std::invalid_argument.
Instance generate_instance(const std::string& kind, const nlohmann::json& params,
                           std::uint64_t seed, std::string* name = nullptr);

}  // namespace hocbs::bench
