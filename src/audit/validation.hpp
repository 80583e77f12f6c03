// The bridge from hocbs to the independent validator (hocbs::mapfv): converts
// instances and plans at this one boundary, so that tests, benchmarks and audits
// check every plan with code written separately from the solver.
#pragma once

#include <mapfv/check.hpp>
#include <mapfv/oracle.hpp>

#include "cbs/search.hpp"
#include "core/instance.hpp"

namespace hocbs {

mapfv::Instance to_mapfv(const Instance& instance);
mapfv::Plan to_mapfv(const Plan& plan, const Grid& grid);
// A mapfv plan (cells in (x, y)) as hocbs paths; requires every cell to be on the grid.
Plan from_mapfv(const mapfv::Plan& plan, const Grid& grid);

// The validator's report on a solver result, with the result's SOC and makespan as
// claims (so a wrongly reported cost is a violation too). All violations are listed.
mapfv::Report validate_result(const Instance& instance, const Result& result);

// The first violation's message, or "" for a valid plan.
std::string first_violation(const mapfv::Report& report);

}  // namespace hocbs
