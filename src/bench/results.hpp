// Benchmark results: one record per solver run, and the CSV file that holds them
// (RFC 4180 quoting, a header naming the columns; readers find columns by name, so
// files with extra or reordered columns still load). The column list is results_columns().
#pragma once

#include <array>
#include <iosfwd>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "bench/jobs.hpp"
#include "core/conflict.hpp"

namespace hocbs::bench {

struct RunRecord {
    std::string suite;
    std::string map;       // map stem
    std::string scen;      // scenario path (relative to its root)
    std::string instance;  // instance id
    int k = 0;
    std::string solver;
    // optimal, timeout, node_limit, memory_limit, infeasible (the solver's statuses), or
    // error (the instance could not be read) / crashed (the run's process died).
    std::string status;
    std::string valid;      // "1"/"0": the validator's verdict on a solved plan; "" otherwise
    std::string violation;  // the first violation when valid == "0"
    long long soc = -1;
    long long makespan = -1;
    long long lower_bound = 0;
    double runtime_s = 0;
    long long ct_expanded = 0;
    long long ct_generated = 0;
    long long ll_expanded = 0;
    long long ll_calls = 0;
    std::array<long long, kNumConflictClasses> classified{};
    std::array<long long, kNumConflictClasses> split_on{};
    long long peak_memory_bytes = 0;
    double time_limit_s = 0;
    std::string reason;
    std::string host;

    bool solved() const { return status == "optimal" && valid == "1"; }
    std::string key() const;  // same as Job::key()
};

// The columns, in order: suite, map, scen, instance, k, solver, status, valid, violation,
// soc, makespan, lower_bound, runtime_s, ct_expanded, ct_generated, ll_expanded, ll_calls,
// classified_<class>..., split_on_<class>... (one per ConflictClass, named by
// to_string with '-' as '_'), peak_memory_bytes, time_limit_s, reason, host.
const std::vector<std::string>& results_columns();

// CSV text of one record (no newline) and of the header.
std::string csv_header();
std::string csv_row(const RunRecord& r);
// One CSV field, quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s);

// Parses CSV text; throws InputError(file, line, ...) on malformed quoting, rows with
// the wrong number of fields, a missing required column (suite, map, scen, k, solver,
// status) or non-numeric values. Missing optional columns read as their defaults.
std::vector<RunRecord> parse_results(const std::string& text, const std::string& file);
std::vector<RunRecord> read_results(const std::string& path);  // "" for a missing file: {}

// Writes header + rows.
void write_results(std::ostream& out, const std::vector<RunRecord>& records);

// Merges record lists: one record per key, the later list winning; ordered by
// (suite, map, k, scen in natural order, solver) so that merged files are reproducible.
std::vector<RunRecord> merge_results(const std::vector<std::vector<RunRecord>>& lists);

}  // namespace hocbs::bench
