// Benchmark suites: a JSON file naming maps, scenario files (lists or globs), agent
// counts, solver variants and limits, or generated instances (its expansion into one
// job per (instance, k, variant) is in jobs.hpp). The format is described in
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

// Throws the InputError for a flaw of suite file `file` at `where`, a path into its
// JSON such as "instances[2].map". The parse and the expansion (bench/jobs) share it.
[[noreturn]] void suite_error(const std::string& file, const std::string& where,
                              const std::string& msg);

// Generates one instance from a suite-style generator spec (kind, params object with
// "agents" set) — shared by `hocbs gen` and the suites. Throws std::invalid_argument.
Instance generate_instance(const std::string& kind, const nlohmann::json& params,
                           std::uint64_t seed, std::string* name = nullptr);

}  // namespace hocbs::bench
