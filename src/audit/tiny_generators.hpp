// Seeded generators of tiny MAPF instances for the audits (`hocbs audit solver`,
// `hocbs audit crosscheck`, audit_solver()): grids from 1x2 to 6x6 with 0-40%
// obstacles and 1-5 agents (distinct starts, distinct goals), narrow corridors with
// side pockets (where head-on conflicts occur) and instances that are infeasible on
// purpose. The property tests' RapidCheck generators (tests/properties/tiny.hpp) run
// the same code with RapidCheck as the source of choices, so both explore one space.
// Sizes are capped so that the exact oracle (joint state space) stays fast.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/instance.hpp"
#include "gen/rng.hpp"

namespace hocbs::audit {

// Where a generator gets its random choices from. Each generator asks for them in a
// fixed order, so a source that replays choices (RapidCheck) can also shrink them.
class Choices {
  public:
    virtual ~Choices() = default;
    virtual int in_range(int lo, int hi) = 0;      // uniform in [lo, hi); requires lo < hi
    virtual std::size_t index(std::size_t n) = 0;  // uniform in [0, n); requires n > 0
    virtual int either(int a, int b) = 0;          // a or b, half and half
};

// Choices from a seeded portable Rng: the same instances on every platform.
class SeededChoices final : public Choices {
  public:
    explicit SeededChoices(std::uint64_t seed) : rng_(seed) {}
    int in_range(int lo, int hi) override { return lo + rng_.below(hi - lo); }
    std::size_t index(std::size_t n) override {
        return static_cast<std::size_t>(rng_.below(std::uint64_t{n}));
    }
    int either(int a, int b) override { return rng_.coin() ? b : a; }

  private:
    gen::Rng rng_;
};

// k distinct cells drawn from `cells` (which must hold at least k distinct cells).
std::vector<Cell> draw_distinct(Choices& choices, std::vector<Cell> cells, int k);

// Largest number of agents (<= wanted, <= free_cells) whose joint state space
// free_cells^k stays within max_states.
int cap_agents(int free_cells, int wanted, double max_states = 2.0e5);

// Bounds on the generated instances (the defaults are the property tests' space).
struct TinyLimits {
    int max_width = 6;   // >= 1
    int max_height = 6;  // >= 1, and max_width * max_height >= 2
    int max_agents = 5;  // >= 1
    // Corridors are 3 rows high and up to this long (7x3: 21 cells, the oracle's range).
    int max_corridor_length = 7;
};

// The limits for a largest grid "WxH" (1 <= W, H <= 6, at least 2 cells; the oracle's
// range), as `--max-size` gives it: every generated map fits in W x H, corridors
// included (max_corridor_length = W). nullopt for malformed text or out of range.
std::optional<TinyLimits> tiny_limits_for_size(const std::string& text);

// A w x h grid (1x2 .. max) with 0-40% obstacles (the first and last cell kept free),
// and 1..max_agents agents (capped by cap_agents) on random free cells. Some of these
// are infeasible (a goal in another component, or no room to pass).
Instance tiny_grid(Choices& choices, const TinyLimits& limits = {});

// A one-cell-wide corridor (row 1 of a 3-row map, length 3..max_corridor_length) with
// one or two side pockets above or below it; two or three agents (at most max_agents),
// mostly crossing in opposite directions. nullopt when the limits leave no room for
// one (max_corridor_length < 3 or max_height < 3).
std::optional<Instance> corridor_with_pockets(Choices& choices, const TinyLimits& limits = {});

// An instance without solution: agents in a one-cell-wide dead-end corridor that must
// change their order (impossible on a path), or an agent whose goal lies behind a
// wall. nullopt when the limits leave no room for either.
std::optional<Instance> infeasible_instance(Choices& choices, const TinyLimits& limits = {});

enum class TinyKind : std::uint8_t { kGrid, kCorridor, kInfeasible };
const char* to_string(TinyKind kind);  // "grid", "corridor", "infeasible"

struct TinyCase {
    Instance instance;
    TinyKind kind = TinyKind::kGrid;
    std::uint64_t seed = 0;  // the campaign seed
    std::size_t index = 0;   // the case number within the campaign (0-based)
};

// Case `index` of the campaign with seed `seed`: about half random grids, a third
// corridors with pockets, the rest infeasible instances (as the limits allow). Each
// case depends only on (seed, index, limits), so one case can be replayed alone.
TinyCase tiny_case(std::uint64_t seed, std::size_t index, const TinyLimits& limits = {});

// The instance as the text of a MovingAI .map and .scen pair (the scen names `map_name`).
std::string map_text(const Instance& instance);
std::string scen_text(const Instance& instance, const std::string& map_name);

}  // namespace hocbs::audit
