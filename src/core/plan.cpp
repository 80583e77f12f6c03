// Costs of paths and plans (docs/formats.md).
#include "core/plan.hpp"

#include <algorithm>
#include <cassert>

namespace hocbs {

int path_cost(const Path& path, Cell goal) {
    assert(!path.empty());
    if (path.back() != goal) return -1;
    int t = static_cast<int>(path.size()) - 1;
    while (t > 0 && path[t - 1] == goal) --t;
    return t;
}

long long sum_of_costs(const Plan& plan, const std::vector<Cell>& goals) {
    long long soc = 0;
    for (std::size_t a = 0; a < plan.size(); ++a) {
        const int c = path_cost(plan[a], goals[a]);
        if (c < 0) return -1;
        soc += c;
    }
    return soc;
}

int makespan(const Plan& plan, const std::vector<Cell>& goals) {
    int ms = 0;
    for (std::size_t a = 0; a < plan.size(); ++a) {
        const int c = path_cost(plan[a], goals[a]);
        if (c < 0) return -1;
        ms = std::max(ms, c);
    }
    return ms;
}

}  // namespace hocbs
