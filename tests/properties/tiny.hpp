// RapidCheck generators of tiny MAPF instances for the property tests: grids from
// 1x2 to 6x6 with 0-40% obstacles and 1-5 agents (distinct starts, distinct goals),
// and corridors with side pockets, where head-on conflicts occur. They run the seeded
// generators of `hocbs audit` (src/audit/tiny_generators.hpp) with RapidCheck as the
// source of choices, so both explore the same space and RapidCheck can shrink. Sizes
// are capped so that the exact oracle (joint state space) stays fast. A failing case
// prints as a .map + .scen pair, ready to save under instances/regression/.
#pragma once

#include <rapidcheck.h>

#include <cstdint>
#include <ostream>
#include <sstream>
#include <utility>

#include "audit/tiny_generators.hpp"
#include "core/instance.hpp"
#include "io/movingai.hpp"

namespace hocbs::test {

struct TinyInstance {
    Instance instance;
};

inline void showValue(const TinyInstance& t, std::ostream& os) {
    std::ostringstream map, scen;
    write_map(map, t.instance.grid);
    write_scen(scen, t.instance, "counterexample.map");
    os << "\n--- counterexample.map ---\n"
       << map.str() << "--- counterexample.scen ---\n"
       << scen.str();
}

// RapidCheck as the generators' source of choices (valid inside rc::gen::exec).
class RcChoices final : public audit::Choices {
  public:
    int in_range(int lo, int hi) override { return *rc::gen::inRange(lo, hi); }
    std::size_t index(std::size_t n) override { return *rc::gen::inRange<std::size_t>(0, n); }
    int either(int a, int b) override { return *rc::gen::element(a, b); }
};

// k distinct cells drawn from `cells` (which must have at least k).
inline std::vector<Cell> draw_distinct(std::vector<Cell> cells, int k) {
    RcChoices choices;
    return audit::draw_distinct(choices, std::move(cells), k);
}

using audit::cap_agents;

inline rc::Gen<TinyInstance> tiny_instance(int max_agents = 5) {
    return rc::gen::exec([max_agents] {
        RcChoices choices;
        audit::TinyLimits limits;
        limits.max_agents = max_agents;
        return TinyInstance{audit::tiny_grid(choices, limits)};
    });
}

// A one-cell-wide corridor (row 1 of a 3-row map) with side pockets above or below
// some of its cells; two or three agents, mostly heading in opposite directions.
inline rc::Gen<TinyInstance> corridor_with_pockets() {
    return rc::gen::exec([] {
        RcChoices choices;
        return TinyInstance{*audit::corridor_with_pockets(choices)};
    });
}

// Either kind, half and half.
inline rc::Gen<TinyInstance> any_tiny_instance() {
    return rc::gen::oneOf(tiny_instance(), corridor_with_pockets());
}

// Runs a property with its own case budget and a fixed seed (independent of RC_PARAMS)
// and tells whether RapidCheck found a counterexample.
template <typename Property>
bool property_fails(Property&& property, int max_cases, std::uint64_t seed) {
    rc::detail::TestParams params;
    params.seed = seed;
    params.maxSuccess = max_cases;
    params.maxSize = 100;
    params.disableShrinking = true;
    const rc::detail::TestResult result = rc::detail::checkTestable(
        std::forward<Property>(property), rc::detail::TestMetadata{}, params);
    return result.template is<rc::detail::FailureResult>();
}

}  // namespace hocbs::test
