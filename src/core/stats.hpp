// What a solve did: node counts, low-level effort, time per phase, and counts per
// conflict class and per split rule.
#pragma once

#include <array>
#include <map>
#include <string>

#include "core/conflict.hpp"

namespace hocbs {

struct Stats {
    long long ct_expanded = 0;
    long long ct_generated = 0;
    long long ll_expanded = 0;  // low-level A* expansions
    long long ll_generated = 0;
    long long ll_calls = 0;
    long long mdds_built = 0;
    long long mdd_cache_hits = 0;  // MDDs taken from the solve's cache instead of built
    double time_low_level_s = 0;
    double time_mdd_s = 0;
    double time_conflicts_s = 0;  // detection and classification
    double time_heuristic_s = 0;
    double time_head_on_s = 0;    // head-on identification (condition 3 replans)
    double time_reasoning_s = 0;  // rectangle, corridor and target detection
    // Conflicts classified, and conflicts split on, by class. A class a child keeps
    // from its parent (search.cpp) is not counted again; nor is a reasoning kind below.
    std::array<long long, kNumConflictClasses> classified{};
    std::array<long long, kNumConflictClasses> split_on{};
    // Conflicts the symmetry reasoning recognised, by kind (index: ConflictKind;
    // kStandard unused). What was split on is in `splits` under the rule names
    // "rectangle", "corridor", "target".
    std::array<long long, kNumConflictKinds> reasoning_found{};
    // Splits by rule name ("cbs_vertex", "head_on_vertex", ...).
    std::map<std::string, long long> splits;
    long long head_on_replans = 0;        // condition (3) checks by a bounded search (memoised)
    long long head_on_skipped = 0;        // condition (3) granted by the Section 3.3 acceleration
    long long wdg_pair_solves = 0;        // two-agent sub-problems solved for WDG weights
    long long kept_class_mismatches = 0;  // with Limits::check_kept_classes (tests); must stay 0
    long long bypasses = 0;               // expansions that adopted a child's paths instead
    // Rectangle splits with an entrance after time 0: on schedule (two children), and
    // guarded ("!rect-late": a child more per guarded entrance).
    long long rectangle_late_on_schedule = 0;
    long long rectangle_late_guarded = 0;
    long long peak_memory_bytes = 0;
};

}  // namespace hocbs
