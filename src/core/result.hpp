// What a solve returns: its status, the plan when optimal, the best proven lower
// bound, and what it did (Stats). Written by io/plan_writers, made by cbs/search.
#pragma once

#include <cstdint>
#include <string>

#include "core/plan.hpp"
#include "core/stats.hpp"

namespace hocbs {

enum class SolveStatus : std::uint8_t { kOptimal, kTimeout, kNodeLimit, kMemoryLimit, kInfeasible };
const char* to_string(SolveStatus s);

struct Result {
    SolveStatus status = SolveStatus::kTimeout;
    std::string solver;         // the variant name (with its unsafe tag, if any)
    Plan plan;                  // when optimal
    long long soc = -1;         // when optimal
    int makespan = -1;          // when optimal
    long long lower_bound = 0;  // the best proven lower bound on the optimal SOC
    double runtime_s = 0;
    std::string reason;  // for infeasible: why
    Stats stats;
    int proof_tree = -1;  // with Limits::proof: the tree this search logged (-1: none)
};

}  // namespace hocbs
