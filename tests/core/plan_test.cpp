// Path costs: trailing waits are free, leaving the goal and coming back is not.
#include <catch2/catch.hpp>

#include "core/plan.hpp"

using namespace hocbs;

TEST_CASE("plan: an agent's cost is the first time after which it stays at its goal") {
    CHECK(path_cost({5}, 5) == 0);
    CHECK(path_cost({1, 2, 5}, 5) == 2);
    CHECK(path_cost({1, 2, 5, 5, 5}, 5) == 2);
    CHECK(path_cost({5, 4, 5}, 5) == 2);
    CHECK(path_cost({1, 1, 5}, 5) == 2);
    CHECK(path_cost({1, 5, 4}, 5) == -1);
    const Plan plan = {{0, 1, 2}, {7, 7}, {3, 4, 3, 3}};
    CHECK(sum_of_costs(plan, {2, 7, 3}) == 2 + 0 + 2);
    CHECK(makespan(plan, {2, 7, 3}) == 2);
    CHECK(sum_of_costs(plan, {2, 7, 4}) == -1);
    CHECK(cell_at(plan[0], 10) == 2);
}
