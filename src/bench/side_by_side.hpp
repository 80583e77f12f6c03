// Two solvers on the same instances (a results CSV from one side-by-side run): which
// instances each solves, whether their SOCs agree, and the ratios of their runtimes,
// CT nodes and peak memory on the instances both solve. Used by `hocbs bench report`
// for every hocbs variant against CBSH2-RTC (scripts/bench-vs-cbsh2rtc).
#pragma once

#include <string>
#include <vector>

#include "bench/results.hpp"

namespace hocbs::bench {

struct SideBySide {
    std::string a, b;  // the reference (e.g. CBSH2-RTC) and the one compared with it
    struct PerMap {
        std::string map;
        int instances = 0;  // run by both
        int solved_a = 0, solved_b = 0, solved_both = 0;
    };
    std::vector<PerMap> maps;  // sorted by name
    int instances = 0, solved_a = 0, solved_b = 0, solved_both = 0;
    int soc_agree = 0;                      // of solved_both
    std::vector<std::string> soc_disagree;  // "map scen k: A soc x, B soc y"
    std::vector<std::string> only_a;        // solved by a, not by b: "map scen k (A: n nodes, t s)"
    std::vector<std::string> only_b;
    // Geometric means over the instances both solve of b's value over a's (CT nodes
    // count max(1, expanded) on each side, so a plan found at the root is 1 node;
    // runtimes count at least 1 ms). 0 when none is solved by both.
    double geomean_nodes_ratio = 0;
    double geomean_runtime_ratio = 0;
    double geomean_memory_ratio = 0;               // on the runs where both report it
    long long max_memory_a = 0, max_memory_b = 0;  // bytes, over all runs
};

// Instances are matched by (map, scenario, k); `a` and `b` are solver names in the
// records. Runs of other solvers are ignored.
SideBySide compare_solvers(const std::vector<RunRecord>& records, const std::string& a,
                           const std::string& b);

// One row per instance both ran: map, scen, k, then for a and for b: status, soc,
// ct_expanded, runtime_s, peak_memory_bytes (with a header line).
std::string side_by_side_csv(const std::vector<RunRecord>& records, const std::string& a,
                             const std::string& b);

// A Markdown section: solved per map, SOC agreement, the ratios and the lists.
std::string side_by_side_markdown(const SideBySide& s);

// `v` with `digits` decimals ("%.*f"), as the report's tables write numbers.
std::string fixed(double v, int digits);

}  // namespace hocbs::bench
