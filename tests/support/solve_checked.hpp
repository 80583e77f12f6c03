// Test helper: solves an instance with a variant named as in the paper and, when the
// answer is optimal, requires that the independent validator accepts the plan and that
// the proved lower bound equals its cost.
#pragma once

#include <catch2/catch.hpp>
#include <string>

#include "cbs/search.hpp"
#include "support/validate.hpp"

namespace hocbs::test {

inline Result solve_checked(const Instance& inst, const std::string& variant, Limits limits = {}) {
    const auto config = config_from_name(variant);
    REQUIRE(config);
    Result r = solve(inst, *config, limits);
    if (r.status == SolveStatus::kOptimal) {
        const mapfv::Report report = validate(inst, r);
        INFO(variant << ": " << first_violation(report));
        REQUIRE(report.valid());
        CHECK(r.lower_bound == r.soc);
    }
    return r;
}

}  // namespace hocbs::test
