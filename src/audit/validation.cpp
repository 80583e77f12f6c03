// hocbs <-> mapfv conversions and plan validation.
#include "audit/validation.hpp"

namespace hocbs {

mapfv::Instance to_mapfv(const Instance& inst) {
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

mapfv::Plan to_mapfv(const Plan& plan, const Grid& grid) {
    mapfv::Plan out;
    for (const Path& p : plan) {
        mapfv::Path q;
        q.reserve(p.size());
        for (Cell c : p) q.push_back({grid.point(c).x, grid.point(c).y});
        out.paths.push_back(std::move(q));
    }
    return out;
}

Plan from_mapfv(const mapfv::Plan& plan, const Grid& grid) {
    Plan out;
    for (const mapfv::Path& p : plan.paths) {
        Path q;
        q.reserve(p.size());
        for (const mapfv::Cell& c : p) q.push_back(grid.cell(c.x, c.y));
        out.push_back(std::move(q));
    }
    return out;
}

mapfv::Report validate_result(const Instance& inst, const Result& result) {
    mapfv::CheckOptions options;
    options.claimed_soc = result.soc;
    options.claimed_makespan = result.makespan;
    options.max_violations = 0;
    return mapfv::check_plan(to_mapfv(inst), to_mapfv(result.plan, inst.grid), options);
}

std::string first_violation(const mapfv::Report& report) {
    return report.violations.empty() ? "" : report.violations.front().message;
}

}  // namespace hocbs
