// Out of memory is a result, not a crash: when an allocation fails inside a solve (as
// under `ulimit -v`), solve() frees its search and returns memory_limit with the best
// lower bound proved so far. The failure is injected at the n-th budget reading
// (Limits::inject_allocation_failure), which lands anywhere in the search as n varies:
// distance tables, root paths, classification, heuristics, splits.
#include <catch2/catch.hpp>

#include "cbs/search.hpp"
#include "core/instance.hpp"

using namespace hocbs;

namespace {

// Two agents swapping the ends of a 1 x n corridor with a pocket below its second
// cell: solvable (one waits in the pocket), after a search long enough to fail in.
Instance corridor_swap(int n) {
    Instance inst;
    std::vector<bool> blocked(2 * static_cast<std::size_t>(n), true);
    for (int x = 0; x < n; ++x) blocked[static_cast<std::size_t>(x)] = false;
    blocked[static_cast<std::size_t>(n) + 1] = false;
    inst.grid = Grid(n, 2, std::move(blocked));
    inst.starts = {0, n - 1};
    inst.goals = {n - 1, 0};
    return inst;
}

}  // namespace

TEST_CASE(
    "an allocation that fails anywhere in the search gives memory_limit with the bound, for every "
    "base") {
    const Instance inst = corridor_swap(14);
    for (const char* name : {"CBS", "ICBS", "CG+hr", "DG", "WDG", "WDG+hrct", "WDG+rct"}) {
        INFO(name);
        const SolverConfig config = *config_from_name(name);
        Limits plain;
        const Result full = solve(inst, config, plain);
        REQUIRE(full.status == SolveStatus::kOptimal);
        int failed = 0;
        for (std::uint64_t n : {1, 2, 3, 5, 8, 13, 21, 34, 55, 89, 144, 233}) {
            INFO("fails at reading " << n);
            Limits limits;
            limits.inject_allocation_failure = n;
            const Result r = solve(inst, config, limits);
            if (r.status == SolveStatus::kOptimal) {
                CHECK(r.soc == full.soc);  // the search ended before the n-th reading
                continue;
            }
            ++failed;
            CHECK(r.status == SolveStatus::kMemoryLimit);
            CHECK(r.lower_bound >= 2 * 13);    // at least the sum of distances...
            CHECK(r.lower_bound <= full.soc);  // ... and a sound bound
            CHECK(r.reason.find("out of memory") != std::string::npos);
            CHECK(r.plan.empty());
        }
        CHECK(failed > 0);
    }
}

TEST_CASE("after a failed allocation the next solve runs normally") {
    const Instance inst = corridor_swap(30);
    Limits failing;
    failing.inject_allocation_failure = 3;
    CHECK(solve(inst, *config_from_name("WDG+hrct"), failing).status == SolveStatus::kMemoryLimit);
    const Result r = solve(inst, *config_from_name("WDG+hrct"), Limits{});
    CHECK(r.status == SolveStatus::kOptimal);
}
