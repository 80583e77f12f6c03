// Test helper: every solved plan goes through the independent validator (mapfv),
// converted at this boundary from hocbs types.
#pragma once

#include <mapfv/check.hpp>
#include <mapfv/oracle.hpp>

#include "cbs/search.hpp"
#include "core/instance.hpp"

namespace hocbs::test {

inline mapfv::Instance to_mapfv(const Instance& inst) {
    std::vector<std::string> rows(inst.grid.height(), std::string(inst.grid.width(), '.'));
    for (int y = 0; y < inst.grid.height(); ++y)
        for (int x = 0; x < inst.grid.width(); ++x)
            if (!inst.grid.is_free(Point{x, y})) rows[y][x] = '@';
    mapfv::Instance out;
    out.grid = mapfv::Grid::from_rows(rows);
    for (Cell c : inst.starts) out.starts.push_back({inst.grid.point(c).x, inst.grid.point(c).y});
    for (Cell c : inst.goals) out.goals.push_back({inst.grid.point(c).x, inst.grid.point(c).y});
    return out;
}

inline mapfv::Plan to_mapfv(const Plan& plan, const Grid& grid) {
    mapfv::Plan out;
    for (const Path& p : plan) {
        mapfv::Path q;
        for (Cell c : p) q.push_back({grid.point(c).x, grid.point(c).y});
        out.paths.push_back(std::move(q));
    }
    return out;
}

// The validator's report on a solver result, with the result's SOC and makespan as
// claims (so a wrong reported cost is a violation too).
inline mapfv::Report validate(const Instance& inst, const Result& result) {
    mapfv::CheckOptions options;
    options.claimed_soc = result.soc;
    options.claimed_makespan = result.makespan;
    options.max_violations = 0;
    return mapfv::check_plan(to_mapfv(inst), to_mapfv(result.plan, inst.grid), options);
}

inline std::string first_violation(const mapfv::Report& report) {
    return report.violations.empty() ? "" : report.violations.front().message;
}

}  // namespace hocbs::test
