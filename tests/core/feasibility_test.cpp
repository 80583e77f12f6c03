// The exact feasibility test (core/feasibility.hpp) against the validator's joint-state
// oracle (mapfv::solve_optimal): every placement of 2, 3 and 4 agents on small maps of
// each kind the algorithm tells apart, dense placements (0-3 free cells) on the same maps
// against reachable sets computed here and checked against the oracle, RapidCheck
// properties on random tiny instances for both motion models, and hand-written cases
// with their reasons.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "audit/tiny_generators.hpp"
#include "audit/validation.hpp"
#include "core/feasibility.hpp"
#include "gen/generators.hpp"
#include "properties/tiny.hpp"
#include "support/instances.hpp"

using namespace hocbs;
using test::make_instance;

namespace {

constexpr MotionModel kBothModels[] = {MotionModel::kRotations, MotionModel::kNoRotations};

std::string model_name(MotionModel model) { return std::string(to_string(model)); }

// The oracle's verdict under `model` (true: feasible), or nullopt when it gave up.
// Without rotations it can be asked with following allowed (--forbid-rotations) or not
// (--forbid-following): both have the feasibility of one-move-at-a-time pebble motion.
std::optional<bool> oracle_feasible(const Instance& inst, MotionModel model,
                                    bool following = true) {
    mapfv::OracleOptions options;
    options.allow_rotations = model == MotionModel::kRotations;
    options.allow_following = following;
    options.max_joint_states = 100'000'000;
    options.max_expansions = 5'000'000;
    const mapfv::OracleResult r = mapfv::solve_optimal(to_mapfv(inst), options);
    if (r.status == mapfv::OracleStatus::optimal) return true;
    if (r.status == mapfv::OracleStatus::infeasible) return false;
    return std::nullopt;
}

std::string cells_text(const Grid& grid, const std::vector<Cell>& cells) {
    std::string out;
    for (Cell c : cells) {
        const Point p = grid.point(c);
        out += " (" + std::to_string(p.x) + "," + std::to_string(p.y) + ")";
    }
    return out;
}

std::string describe(const Instance& inst) {
    return "starts" + cells_text(inst.grid, inst.starts) + ", goals" +
           cells_text(inst.grid, inst.goals);
}

// The verdict and the oracle disagree on `inst` ("" if they agree or the oracle gave up).
std::string disagreement(const Instance& inst, MotionModel model, bool following = true) {
    const FeasibilityVerdict v = decide_feasibility(inst, model);
    const std::optional<bool> oracle = oracle_feasible(inst, model, following);
    if (!oracle || *oracle == v.feasible) return "";
    return model_name(model) + (following ? "" : " (no following)") + ": oracle says " +
           (*oracle ? "feasible" : "infeasible") + ", verdict " +
           (v.feasible ? "feasible" : "infeasible: " + v.reason) + "; " + describe(inst);
}

// Calls visit(starts, goals) for every placement of k agents on the free cells of
// `grid` up to renaming the agents: agent i starts on the i-th cell of each k-subset (in
// cell order); the goals are every ordered k-tuple of distinct free cells.
void for_each_placement(
    const Grid& grid, int k,
    const std::function<void(const std::vector<Cell>&, const std::vector<Cell>&)>& visit) {
    const std::vector<Cell> free = grid.free_cells();
    const int n = static_cast<int>(free.size());
    if (k > n) return;
    std::vector<Cell> starts, goals;
    std::vector<char> used(free.size(), 0);
    std::function<void()> goal_tuples = [&] {
        if (static_cast<int>(goals.size()) == k) {
            visit(starts, goals);
            return;
        }
        for (int i = 0; i < n; ++i) {
            if (used[i]) continue;
            used[i] = 1;
            goals.push_back(free[i]);
            goal_tuples();
            goals.pop_back();
            used[i] = 0;
        }
    };
    std::function<void(int)> start_sets = [&](int from) {
        if (static_cast<int>(starts.size()) == k) {
            goal_tuples();
            return;
        }
        for (int i = from; i < n; ++i) {
            starts.push_back(free[i]);
            start_sets(i + 1);
            starts.pop_back();
        }
    };
    start_sets(0);
}

struct Sweep {
    long long cases = 0;
    long long infeasible = 0;
    long long undecided = 0;  // the oracle gave up (never expected on these maps)
    std::string first_mismatch;
};

// ------------------------------------------------------------------------------------
// Reachable sets by breadth-first search over the joint configurations (for the dense
// enumerations, where the oracle, which solves each pair separately, is too slow). The
// moves are those of the two models reduced to single steps: one agent to a free
// neighbour, and (with rotations) all agents of a fully occupied simple cycle one cell
// along it; every parallel step of the oracle is a sequence of these.

class Orbits {
  public:
    Orbits(const Grid& grid, int k, MotionModel model) : k_(k), free_(grid.free_cells()) {
        index_.assign(static_cast<std::size_t>(grid.num_cells()), -1);
        for (std::size_t i = 0; i < free_.size(); ++i) index_[free_[i]] = static_cast<int>(i);
        adj_.resize(free_.size());
        for (std::size_t i = 0; i < free_.size(); ++i)
            for (Cell c : grid.neighbours(free_[i])) adj_[i].push_back(index_[c]);
        if (model == MotionModel::kRotations) find_cycles();
    }

    // The orbit id of the configuration with agent i on cells[i].
    int orbit_of(const std::vector<Cell>& cells) {
        std::uint64_t key = 0;
        for (Cell c : cells) key = key * n() + static_cast<std::uint64_t>(index_[c]);
        if (const auto it = orbit_.find(key); it != orbit_.end()) return it->second;
        const int id = next_++;
        orbit_.emplace(key, id);
        std::vector<std::uint64_t> queue{key};
        std::vector<int> c(static_cast<std::size_t>(k_)), who(free_.size());
        auto reach = [&](const std::vector<int>& d) {
            std::uint64_t e = 0;
            for (int v : d) e = e * n() + static_cast<std::uint64_t>(v);
            if (orbit_.emplace(e, id).second) queue.push_back(e);
        };
        for (std::size_t q = 0; q < queue.size(); ++q) {
            std::uint64_t e = queue[q];
            for (int i = k_; i-- > 0;) {
                c[i] = static_cast<int>(e % n());
                e /= n();
            }
            std::fill(who.begin(), who.end(), -1);
            for (int i = 0; i < k_; ++i) who[c[i]] = i;
            for (int i = 0; i < k_; ++i)
                for (int u : adj_[c[i]])
                    if (who[u] < 0) {
                        std::vector<int> d = c;
                        d[i] = u;
                        reach(d);
                    }
            for (const std::vector<int>& cycle : cycles_) {
                if (std::any_of(cycle.begin(), cycle.end(), [&](int v) { return who[v] < 0; }))
                    continue;
                const std::size_t len = cycle.size();
                for (std::size_t dir = 0; dir < 2; ++dir) {
                    std::vector<int> d = c;
                    for (std::size_t j = 0; j < len; ++j)
                        d[who[cycle[j]]] = cycle[dir ? (j + 1) % len : (j + len - 1) % len];
                    reach(d);
                }
            }
        }
        return id;
    }

  private:
    int k_ = 0;
    std::vector<Cell> free_;
    std::vector<int> index_;
    std::vector<std::vector<int>> adj_;
    std::vector<std::vector<int>> cycles_;
    std::unordered_map<std::uint64_t, int> orbit_;
    int next_ = 0;

    std::uint64_t n() const { return static_cast<std::uint64_t>(free_.size()); }
    // Every simple cycle once, from its smallest cell.
    void find_cycles() {
        std::vector<int> path;
        std::vector<char> on(free_.size(), 0);
        std::function<void(int, int)> extend = [&](int start, int v) {
            for (int u : adj_[v]) {
                if (u == start && path.size() >= 3) cycles_.push_back(path);
                if (u > start && !on[u]) {
                    on[u] = 1;
                    path.push_back(u);
                    extend(start, u);
                    path.pop_back();
                    on[u] = 0;
                }
            }
        };
        for (int s = 0; s < static_cast<int>(free_.size()); ++s) {
            path = {s};
            on[s] = 1;
            extend(s, s);
            on[s] = 0;
        }
    }
};

// decide_feasibility, and the reachable sets, against the oracle on every placement of
// k agents on `rows`.
Sweep sweep_with_oracle(const std::vector<std::string>& rows, int k, MotionModel model) {
    Sweep out;
    Instance inst = make_instance(rows, {});
    Orbits orbits(inst.grid, k, model);
    for_each_placement(inst.grid, k, [&](const std::vector<Cell>& s, const std::vector<Cell>& g) {
        inst.starts = s;
        inst.goals = g;
        const FeasibilityVerdict v = decide_feasibility(inst, model);
        const std::optional<bool> oracle = oracle_feasible(inst, model);
        ++out.cases;
        if (!oracle) {
            ++out.undecided;
            return;
        }
        out.infeasible += !*oracle;
        if (*oracle != v.feasible && out.first_mismatch.empty())
            out.first_mismatch = disagreement(inst, model);
        if (*oracle != (orbits.orbit_of(s) == orbits.orbit_of(g)) && out.first_mismatch.empty())
            out.first_mismatch = "the reachable sets disagree with the oracle; " + describe(inst);
    });
    return out;
}

// decide_feasibility against the reachable sets on every placement of k agents, or on
// `sample` placements drawn with a fixed seed when sample > 0.
Sweep sweep_with_orbits(const std::vector<std::string>& rows, int k, MotionModel model,
                        long long sample = 0) {
    Sweep out;
    Instance inst = make_instance(rows, {});
    Orbits orbits(inst.grid, k, model);
    auto check = [&](const std::vector<Cell>& s, const std::vector<Cell>& g) {
        inst.starts = s;
        inst.goals = g;
        const bool reachable = orbits.orbit_of(s) == orbits.orbit_of(g);
        const FeasibilityVerdict v = decide_feasibility(inst, model);
        ++out.cases;
        out.infeasible += !reachable;
        if (reachable != v.feasible && out.first_mismatch.empty())
            out.first_mismatch = model_name(model) + ": reachable sets say " +
                                 (reachable ? "feasible" : "infeasible") + ", verdict " +
                                 (v.feasible ? "feasible" : "infeasible: " + v.reason) + "; " +
                                 describe(inst);
    };
    if (sample == 0) {
        for_each_placement(inst.grid, k, check);
        return out;
    }
    audit::SeededChoices choices(static_cast<std::uint64_t>(k) * 1000 +
                                 static_cast<std::uint64_t>(model));
    const std::vector<Cell> free = inst.grid.free_cells();
    for (long long i = 0; i < sample; ++i) {
        std::vector<Cell> s = audit::draw_distinct(choices, free, k);
        std::sort(s.begin(), s.end());
        check(s, audit::draw_distinct(choices, free, k));
    }
    return out;
}

// The small maps of the enumerations, one of each kind the algorithm tells apart
// (docs/feasibility.md, "Structure"): paths, rings, trees, pockets, pools with tails,
// blocks joined by bridges or corridors, and several components.
struct Family {
    const char* name;
    std::vector<std::string> rows;
};

const std::vector<Family>& families() {
    static const std::vector<Family> f = {
        {"line 1x5", {"....."}},
        {"2x2 block (a 4-cycle)", {"..", ".."}},
        {"ring: the border of 3x3", {"...", ".@.", "..."}},
        {"T", {".....", "@@.@@"}},
        {"plus", {"@.@", "...", "@.@"}},
        {"comb", {".@.@.", "....."}},
        {"corridor with a side pocket", {".....", "@.@@@"}},
        {"two junctions side by side", {"@.@@", "....", "@@.@"}},
        {"two junctions and a corridor cell", {".@.", "...", ".@."}},
        {"2x3 (a theta)", {"...", "..."}},
        {"2x2 block with a tail", {"....", "..@@"}},
        {"figure eight (3x3 without two corners)", {"..@", "...", "@.."}},
        {"3x3 without a corner", {"...", "...", "..@"}},
        {"two blocks and a bridge", {"..@@", "....", "@@.."}},
        {"two blocks and a corridor cell", {"..@..", "....."}},
        {"block, corridor and junction", {"..@.", "....", "@@@."}},
        {"disconnected: a pair and a block", {".@..", ".@.."}},
    };
    return f;
}

// More maps for HOCBS_FEASIBILITY_SWEEP=full: longer corridors between stations, blocks
// joined by corridors, rings with branches, the 3x3 and 2x4 blocks.
const std::vector<Family>& more_families() {
    static const std::vector<Family> f = {
        {"L-shaped line", {".....", "@@@@."}},
        {"2x4", {"....", "...."}},
        {"3x3", {"...", "...", "..."}},
        {"ring of 10", {"....", ".@@.", "...."}},
        {"2x2 block and a corner", {"....", "..@."}},
        {"block with a tail and a pocket", {"...@", ".@..", "...."}},
        {"blocks, corridor and a pocket", {"..@..", "..@..", "....."}},
        {"junction, corridor and a bend", {".@@.", "....", ".@@@"}},
        {"plus with a long arm", {"@.@@", "....", "@.@@"}},
        {"plus with arms of two", {"@@.@@", "@@.@@", ".....", "@@.@@", "@@.@@"}},
        {"two junctions, corridor of two", {".@@.", "....", ".@@."}},
        {"two junctions, corridor of three", {".@@@.", ".....", ".@@@."}},
        {"two blocks, corridor of two", {"..@@..", "......"}},
        {"two blocks, corridor of three", {"..@@@..", "......."}},
        {"block, corridor, junction", {"..@..", ".....", "@@.@@"}},
        {"ring with a branch", {".....", "..@..", "...@."}},
        {"double comb", {"@.@.@", ".....", "@.@.@"}},
        {"block, corridor, comb", {"..@...", "......", "@@@.@@"}},
        {"ring and pockets", {"...@", ".@..", "....", "@..@"}},
        {"ring, corridor, pocket", {"....", ".@@.", "....", "@.@@"}},
        {"comb on both sides", {".@.@.", ".....", ".@.@."}},
        {"two rings sharing a side", {"@..@", "....", "@..@"}},
    };
    return f;
}

int free_count(const std::vector<std::string>& rows) {
    int n = 0;
    for (const std::string& r : rows) n += static_cast<int>(std::count(r.begin(), r.end(), '.'));
    return n;
}

}  // namespace

// ------------------------------------------------------------------------------------
// Complete enumerations.

namespace {

// Placements of k agents on n cells up to renaming: C(n, k) start sets x n!/(n-k)! goals.
long long placements(int n, int k) {
    long long subsets = 1, tuples = 1;
    for (int i = 0; i < k; ++i) {
        tuples *= n - i;
        subsets = subsets * (n - i) / (i + 1);
    }
    return subsets * tuples;
}

// HOCBS_FEASIBILITY_SWEEP=full lifts the caps of the oracle sweep (minutes in Release).
bool full_sweep() {
    const char* v = std::getenv("HOCBS_FEASIBILITY_SWEEP");
    return v != nullptr && std::string(v) == "full";
}

}  // namespace

TEST_CASE(
    "feasibility: placements on small maps agree with the oracle, and so do the reachable sets",
    "[slow]") {
    // The oracle solves each placement on its own (an infeasible one exhausts the joint
    // states), so this sweep is capped: every placement of 2 agents on every map, of 3
    // agents on the maps of up to 6 cells, of 4 on those of up to 5, and every dense one
    // (at most 3 free cells) on those of up to 5. The same placements check the reachable
    // sets that stand in for the oracle in the bigger enumerations below.
    const bool full = full_sweep();
    for (const Family& family : families()) {
        const int n = free_count(family.rows);
        for (int k = 1; k <= n; ++k) {
            const int cap = k == 2 ? 99 : full ? (k == 3 ? 9 : 7) : (k == 3 ? 6 : 5);
            const bool sparse = k >= 2 && k <= 4 && n <= cap;
            const bool dense = n <= 5 && k >= n - 3;
            if (!sparse && !dense) continue;
            for (MotionModel model : kBothModels) {
                const Sweep s = sweep_with_oracle(family.rows, k, model);
                INFO(family.name << ", " << k << " agents, " << model_name(model) << ": " << s.cases
                                 << " placements, " << s.infeasible << " infeasible");
                CHECK(s.undecided == 0);
                CHECK(s.first_mismatch == "");
            }
        }
    }
}

TEST_CASE(
    "feasibility: every placement of 2-4 agents on every map agrees with the reachable sets") {
    // All placements of 2 and 3 agents, and of 4 agents on maps of up to 7 cells. With
    // HOCBS_FEASIBILITY_SWEEP=full: every number of agents whose configurations number at
    // most 400,000, on these maps and more_families(), every placement up to 2,000,000
    // per run and as many drawn with a fixed seed beyond.
    const bool full = full_sweep();
    std::vector<Family> maps = families();
    if (full) maps.insert(maps.end(), more_families().begin(), more_families().end());
    for (const Family& family : maps) {
        const int n = free_count(family.rows);
        for (int k = full ? 1 : 2; k <= (full ? n : std::min(4, n)); ++k) {
            long long configurations = 1;
            for (int i = 0; i < k; ++i) configurations *= n - i;
            if (full ? configurations > 400'000 : (k == 4 && n > 7)) continue;
            const long long sample = placements(n, k) <= 2'000'000 ? 0 : 2'000'000;
            for (MotionModel model : kBothModels) {
                const Sweep s = sweep_with_orbits(family.rows, k, model, sample);
                INFO(family.name << ", " << k << " agents, " << model_name(model) << ": " << s.cases
                                 << " placements, " << s.infeasible << " infeasible");
                if (sample == 0) CHECK(s.cases == placements(n, k));
                CHECK(s.first_mismatch == "");
            }
        }
    }
}

TEST_CASE("feasibility: dense placements (0 to 3 free cells) agree with the reachable sets") {
    // Where the theory is subtle: full components (only rotations), one free cell (the
    // 15-puzzle's parity, cycles that only rotate), two or three (who can reach a place
    // to pass). Every placement where there are at most 6,000, else 1,500 drawn with a
    // fixed seed; maps of up to 8 cells.
    for (const Family& family : families()) {
        const int n = free_count(family.rows);
        if (n > 8) continue;
        for (int k = std::max(1, n - 3); k <= n; ++k) {
            const long long all = placements(n, k);
            const long long sample = all <= 6000 ? 0 : 1500;
            for (MotionModel model : kBothModels) {
                const Sweep s = sweep_with_orbits(family.rows, k, model, sample);
                INFO(family.name << ", " << k << " agents on " << n << " cells, "
                                 << model_name(model) << ": " << s.cases << " of " << all
                                 << " placements, " << s.infeasible << " infeasible");
                CHECK(s.first_mismatch == "");
            }
        }
    }
}

// ------------------------------------------------------------------------------------
// Random tiny instances.

namespace {

// Random grids up to 5x5 with 0-40% obstacles and 1-5 agents (the audits' generator).
rc::Gen<test::TinyInstance> grid_up_to_5x5() {
    return rc::gen::exec([] {
        test::RcChoices choices;
        audit::TinyLimits limits;
        limits.max_width = 5;
        limits.max_height = 5;
        limits.max_agents = 5;
        return test::TinyInstance{audit::tiny_grid(choices, limits)};
    });
}

// Random dense instances: a grid up to 4x3 with obstacles, as many agents as free cells
// minus 0 to 3 (at most 8 free cells, so that the oracle can exhaust infeasible ones).
rc::Gen<test::TinyInstance> dense_instance() {
    return rc::gen::exec([] {
        const int w = *rc::gen::inRange(1, 5);
        const int h = *rc::gen::inRange(1, 4);
        std::vector<bool> blocked(static_cast<std::size_t>(w * h));
        for (std::size_t i = 0; i < blocked.size(); ++i) blocked[i] = *rc::gen::inRange(0, 10) < 2;
        std::vector<Cell> free;
        for (Cell c = 0; c < w * h; ++c)
            if (!blocked[c]) free.push_back(c);
        // At most 8 free cells (block more at random), at least one.
        while (free.size() > 8) {
            const std::size_t i = *rc::gen::inRange<std::size_t>(0, free.size());
            blocked[free[i]] = true;
            free.erase(free.begin() + static_cast<std::ptrdiff_t>(i));
        }
        if (free.empty()) {
            blocked[0] = false;
            free.push_back(0);
        }
        Instance inst;
        inst.grid = Grid(w, h, blocked);
        const int holes = *rc::gen::inRange(0, 4);
        const int k = std::max(1, static_cast<int>(free.size()) - holes);
        inst.starts = test::draw_distinct(free, k);
        inst.goals = test::draw_distinct(free, k);
        return test::TinyInstance{inst};
    });
}

// Random sparse maps: 4-9 cells carved into a blocked 5x5 grid one at a time, each next
// to the carved ones and, four times in five, touching only one of them (so mostly
// trees: corridors, junctions and dead ends, with some cycles); nearly full of agents
// (0-4 free cells, more if needed to keep the agents' configurations at most 20,000,
// for the reachable sets).
rc::Gen<test::TinyInstance> sparse_dense_instance() {
    return rc::gen::exec([] {
        constexpr int kSide = 5;
        std::vector<bool> blocked(kSide * kSide, true);
        const Grid full(kSide, kSide, std::vector<bool>(kSide * kSide, false));
        std::vector<Cell> carved{*rc::gen::inRange(0, kSide * kSide)};
        blocked[carved.front()] = false;
        const int n = *rc::gen::inRange(4, 10);
        while (static_cast<int>(carved.size()) < n) {
            std::vector<Cell> any, tree;
            for (Cell c = 0; c < kSide * kSide; ++c) {
                if (!blocked[c]) continue;
                int touching = 0;
                for (Cell w : full.neighbours(c)) touching += !blocked[w];
                if (touching >= 1) any.push_back(c);
                if (touching == 1) tree.push_back(c);
            }
            const bool cycles = tree.empty() || *rc::gen::inRange(0, 5) == 0;
            const std::vector<Cell>& from = cycles ? any : tree;
            const Cell c = from[*rc::gen::inRange<std::size_t>(0, from.size())];
            blocked[c] = false;
            carved.push_back(c);
        }
        int k = std::max(1, n - *rc::gen::inRange(0, 5));
        auto configurations = [n](int agents) {
            long long c = 1;
            for (int i = 0; i < agents; ++i) c *= n - i;
            return c;
        };
        while (k > 1 && configurations(k) > 20'000) --k;
        Instance inst;
        inst.grid = Grid(kSide, kSide, blocked);
        inst.starts = test::draw_distinct(carved, k);
        inst.goals = test::draw_distinct(carved, k);
        return test::TinyInstance{inst};
    });
}

}  // namespace

TEST_CASE("feasibility: random tiny instances agree with the oracle (property)") {
    for (MotionModel model : kBothModels) {
        const std::string name = "random grids up to 5x5, 1-5 agents, " + model_name(model);
        rc::prop(name, [model] {
            const test::TinyInstance t = *grid_up_to_5x5();
            RC_ASSERT(disagreement(t.instance, model) == "");
        });
    }
}

TEST_CASE("feasibility: dense random instances agree with the oracle (property)") {
    for (MotionModel model : kBothModels) {
        const std::string name = "dense grids up to 4x3, 0-3 free cells, " + model_name(model);
        rc::prop(name, [model] {
            const test::TinyInstance t = *dense_instance();
            RC_ASSERT(disagreement(t.instance, model) == "");
        });
    }
}

TEST_CASE(
    "feasibility: sparse maps nearly full of agents agree with the reachable sets (property)") {
    for (MotionModel model : kBothModels) {
        const std::string name = "carved sparse maps, 0-4 free cells, " + model_name(model);
        rc::prop(name, [model] {
            const test::TinyInstance t = *sparse_dense_instance();
            const Instance& inst = t.instance;
            Orbits orbits(inst.grid, inst.num_agents(), model);
            const bool reachable = orbits.orbit_of(inst.starts) == orbits.orbit_of(inst.goals);
            const FeasibilityVerdict v = decide_feasibility(inst, model);
            RC_TAG(reachable ? "feasible" : "infeasible");
            RC_ASSERT(v.feasible == reachable);
        });
    }
}

namespace {

// An instance on a generated w x h map with all of its largest component but `free`
// cells occupied (seeded; gen::generate_random places the agents).
Instance nearly_full(int w, int h, double obstacles, int free, std::uint64_t seed) {
    gen::RandomGridParams p;
    p.width = w;
    p.height = h;
    p.obstacles = obstacles;
    p.agents = 1;
    const Instance probe = gen::generate_random(p, seed);  // the map does not depend on k
    std::vector<char> seen(static_cast<std::size_t>(probe.grid.num_cells()), 0);
    int largest = 0;
    for (Cell c = 0; c < probe.grid.num_cells(); ++c) {
        if (!probe.grid.is_free(c) || seen[c]) continue;
        std::vector<Cell> stack{c};
        seen[c] = 1;
        int size = 0;
        while (!stack.empty()) {
            const Cell u = stack.back();
            stack.pop_back();
            ++size;
            for (Cell v : probe.grid.neighbours(u))
                if (!seen[v]) {
                    seen[v] = 1;
                    stack.push_back(v);
                }
        }
        largest = std::max(largest, size);
    }
    p.agents = std::max(1, largest - free);
    return gen::generate_random(p, seed);
}

}  // namespace

TEST_CASE("feasibility: goals reached by random legal moves are feasible (property)") {
    // Larger than the oracle can take: 30x30 maps with 20-35% obstacles, nearly full (1-6
    // free cells). From the starts, 20,000 random legal moves (an agent into a free
    // neighbour; with rotations also a fully occupied 2x2 square rotated) give a
    // configuration G that is reachable by construction: the verdict for "starts to G"
    // must be feasible, and the verdict for the instance's own goals must be the same from
    // the starts and from G.
    for (MotionModel model : kBothModels) {
        rc::prop("random walks, " + model_name(model), [model] {
            const int free = *rc::gen::inRange(1, 7);
            const double obstacles = *rc::gen::inRange(20, 36) / 100.0;
            const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000);
            const Instance inst = nearly_full(30, 30, obstacles, free, seed);
            const Grid& grid = inst.grid;
            std::vector<int> occ(static_cast<std::size_t>(grid.num_cells()), -1);
            std::vector<Cell> at = inst.starts, holes;
            for (int i = 0; i < inst.num_agents(); ++i) occ[at[i]] = i;
            for (Cell c = 0; c < grid.num_cells(); ++c)
                if (grid.is_free(c) && occ[c] < 0) holes.push_back(c);
            audit::SeededChoices choices(seed);
            for (int step = 0; step < 20'000; ++step) {
                if (model == MotionModel::kRotations && choices.in_range(0, 4) == 0) {
                    const Cell c = choices.in_range(0, grid.num_cells());
                    const Point p = grid.point(c);
                    if (p.x + 1 >= grid.width() || p.y + 1 >= grid.height()) continue;
                    const Cell square[4] = {c, c + 1, c + 1 + grid.width(), c + grid.width()};
                    if (std::any_of(square, square + 4,
                                    [&](Cell q) { return !grid.is_free(q) || occ[q] < 0; }))
                        continue;
                    int agents[4];
                    for (int i = 0; i < 4; ++i) agents[i] = occ[square[i]];
                    const int turn = choices.either(1, 3);
                    for (int i = 0; i < 4; ++i) {
                        const Cell to = square[(i + turn) % 4];
                        occ[to] = agents[i];
                        at[agents[i]] = to;
                    }
                    continue;
                }
                const std::size_t h = choices.index(holes.size());
                const auto around = grid.neighbours(holes[h]);
                if (around.empty()) continue;
                const Cell from = around[choices.index(around.size())];
                const int a = occ[from];
                if (a < 0) continue;
                occ[holes[h]] = a;
                at[a] = holes[h];
                occ[from] = -1;
                holes[h] = from;
            }
            Instance walked = inst;
            walked.goals = at;
            const FeasibilityVerdict v = decide_feasibility(walked, model);
            RC_ASSERT(v.reason == "");
            Instance from_walk = inst;
            from_walk.starts = at;
            const bool direct = decide_feasibility(inst, model).feasible;
            RC_TAG(direct ? "own goals feasible" : "own goals infeasible");
            RC_ASSERT(decide_feasibility(from_walk, model).feasible == direct);
        });
    }
}

TEST_CASE("feasibility: without rotations, forbidding following does not change the answer") {
    // The validator's --forbid-following model has the feasibility of --forbid-rotations.
    rc::prop("random grids up to 5x5, following forbidden", [] {
        const test::TinyInstance t = *grid_up_to_5x5();
        RC_ASSERT(disagreement(t.instance, MotionModel::kNoRotations, /*following=*/false) == "");
    });
}

TEST_CASE("feasibility: the properties can fail (a naive decider is caught)") {
    // "Feasible iff every goal is in its start's component" is what hocbs knew before;
    // the same comparison with the oracle must find instances where it is wrong.
    auto naive_agrees = [](MotionModel model) {
        return [model] {
            const test::TinyInstance t = *dense_instance();
            const Instance& inst = t.instance;
            const std::optional<bool> oracle = oracle_feasible(inst, model);
            RC_PRE(oracle.has_value());
            // Every agent alone can reach its goal on these dense maps iff its goal is in
            // its start's component; ask the real decider only for that part.
            bool naive = true;
            for (int i = 0; i < inst.num_agents(); ++i) {
                Instance one;
                one.grid = inst.grid;
                one.starts = {inst.starts[i]};
                one.goals = {inst.goals[i]};
                naive = naive && decide_feasibility(one, model).feasible;
            }
            RC_ASSERT(naive == *oracle);
        };
    };
    for (MotionModel model : kBothModels) {
        INFO(model_name(model));
        CHECK(test::property_fails(naive_agrees(model), 200, 1));
    }
}

// ------------------------------------------------------------------------------------
// Hand-written cases.

namespace {

FeasibilityVerdict decide(const std::vector<std::string>& rows,
                          const std::vector<std::pair<Point, Point>>& agents, MotionModel model) {
    const Instance inst = make_instance(rows, agents);
    INFO(model_name(model) << ": " << describe(inst));
    const std::optional<bool> oracle = oracle_feasible(inst, model);
    const FeasibilityVerdict v = decide_feasibility(inst, model);
    if (oracle) CHECK(*oracle == v.feasible);
    CHECK(v.feasible == v.reason.empty());
    return v;
}

}  // namespace

TEST_CASE("feasibility: two agents swapping the ends of a 1x3 corridor") {
    for (MotionModel model : kBothModels) {
        const FeasibilityVerdict v = decide({"..."}, {{{0, 0}, {2, 0}}, {{2, 0}, {0, 0}}}, model);
        CHECK_FALSE(v.feasible);
        CHECK(v.reason ==
              "agents 0 and 1 must pass each other on the corridor (0,0)-(2,0) and can reach no "
              "cell off it");
        CHECK(v.agents == std::vector<int>{0, 1});
    }
}

TEST_CASE("feasibility: a swap in a corridor with a side pocket") {
    for (MotionModel model : kBothModels) {
        CHECK(decide({".....", "@@.@@"}, {{{0, 0}, {4, 0}}, {{4, 0}, {0, 0}}}, model).feasible);
        // Three agents and a pocket of one cell: two must pass the middle one.
        CHECK(decide({".....", "@@.@@"}, {{{0, 0}, {4, 0}}, {{2, 0}, {3, 0}}, {{4, 0}, {0, 0}}},
                     model)
                  .feasible);
    }
}

TEST_CASE("feasibility: a full 2x2 ring rotated by one needs rotations") {
    const std::vector<std::pair<Point, Point>> rotated = {
        {{0, 0}, {1, 0}}, {{1, 0}, {1, 1}}, {{1, 1}, {0, 1}}, {{0, 1}, {0, 0}}};
    CHECK(decide({"..", ".."}, rotated, MotionModel::kRotations).feasible);
    const FeasibilityVerdict v = decide({"..", ".."}, rotated, MotionModel::kNoRotations);
    CHECK_FALSE(v.feasible);
    CHECK(v.reason.find("is full") != std::string::npos);
    // Two agents exchanging places across the ring: not a rotation.
    const FeasibilityVerdict swap = decide(
        {"..", ".."}, {{{0, 0}, {1, 1}}, {{1, 0}, {1, 0}}, {{1, 1}, {0, 0}}, {{0, 1}, {0, 1}}},
        MotionModel::kRotations);
    CHECK_FALSE(swap.feasible);
    CHECK(swap.reason.find("cyclic order") != std::string::npos);
}

TEST_CASE("feasibility: a fully packed line whose goals are the starts") {
    for (MotionModel model : kBothModels)
        CHECK(decide({"..."}, {{{0, 0}, {0, 0}}, {{1, 0}, {1, 0}}, {{2, 0}, {2, 0}}}, model)
                  .feasible);
}

TEST_CASE("feasibility: a goal in another connected component") {
    for (MotionModel model : kBothModels) {
        const FeasibilityVerdict v =
            decide({".@.", "..."}, {{{0, 0}, {1, 1}}, {{2, 0}, {2, 1}}}, model);
        CHECK(v.feasible);
        const FeasibilityVerdict w =
            decide({".@.", ".@."}, {{{0, 0}, {0, 1}}, {{2, 0}, {0, 0}}}, model);
        CHECK_FALSE(w.feasible);
        CHECK(w.reason ==
              "the goal (0,0) of agent 1 is in another connected component than its "
              "start (2,0)");
        CHECK(w.agents == std::vector<int>{1});
    }
}

TEST_CASE("feasibility: the 15-puzzle's parity on 2x3 with one free cell") {
    // Five agents, one free cell; exchanging two of them is an odd permutation.
    const std::vector<std::pair<Point, Point>> swap = {
        {{0, 0}, {1, 0}}, {{1, 0}, {0, 0}}, {{2, 0}, {2, 0}}, {{0, 1}, {0, 1}}, {{1, 1}, {1, 1}}};
    const FeasibilityVerdict v = decide({"...", "..."}, swap, MotionModel::kNoRotations);
    CHECK_FALSE(v.feasible);
    CHECK(v.reason.find("even permutations") != std::string::npos);
    // A rotation of the free 2x2 square on the other side is odd too: feasible with rotations.
    CHECK(decide({"...", "..."}, swap, MotionModel::kRotations).feasible);
    // A 3-cycle is even: feasible in both.
    for (MotionModel model : kBothModels)
        CHECK(decide({"...", "..."},
                     {{{0, 0}, {1, 0}},
                      {{1, 0}, {2, 0}},
                      {{2, 0}, {0, 0}},
                      {{0, 1}, {0, 1}},
                      {{1, 1}, {1, 1}}},
                     model)
                  .feasible);
}

TEST_CASE("feasibility: an agent deep in a dead end behind others, with two free cells") {
    // A plus with arms of two cells, 7 agents on 9 cells: only agents next to the centre
    // can pass each other there; agent 0, at the end of the left arm behind agent 1,
    // cannot get to the end of the bottom arm.
    const std::vector<std::string> plus = {"@@.@@", "@@.@@", ".....", "@@.@@", "@@.@@"};
    const std::vector<std::pair<Point, Point>> agents = {
        {{0, 2}, {2, 4}}, {{1, 2}, {1, 2}}, {{2, 0}, {2, 0}}, {{2, 1}, {2, 1}},
        {{3, 2}, {3, 2}}, {{4, 2}, {4, 2}}, {{2, 3}, {2, 3}}};
    for (MotionModel model : kBothModels) {
        const FeasibilityVerdict v = decide(plus, agents, model);
        CHECK_FALSE(v.feasible);
        CHECK(v.reason ==
              "agent 0 can never pass another agent nor leave the corridor (1,2)-(0,2) (this "
              "connected component has only 2 free cells), where it starts with 6 other agents on "
              "its (2,2) side, and its goal (2,4) is not such a place");
        CHECK(v.agents == std::vector<int>{0});
    }
    // With one agent fewer it can: three free cells let it reach the centre and pass.
    std::vector<std::pair<Point, Point>> fewer = agents;
    fewer.erase(fewer.begin() + 3);
    for (MotionModel model : kBothModels) CHECK(decide(plus, fewer, model).feasible);
}

TEST_CASE("feasibility: two junctions side by side need three free cells to exchange agents") {
    // Junctions (1,1) and (2,1), each with two dead ends; 4 agents on 6 cells.
    const std::vector<std::string> map = {"@.@@", "....", "@@.@"};
    const std::vector<std::pair<Point, Point>> exchange = {
        {{0, 1}, {3, 1}}, {{1, 0}, {1, 0}}, {{3, 1}, {0, 1}}, {{2, 2}, {2, 2}}};
    for (MotionModel model : kBothModels) {
        const FeasibilityVerdict v = decide(map, exchange, model);
        CHECK_FALSE(v.feasible);
        CHECK(v.reason ==
              "agent 0 can only trade places with the agents around (1,1) but must end among those "
              "around (2,1) (its goal (3,1)); to get past the passage (1,1)-(2,1) and then pass an "
              "agent takes 3 free cells, and this connected component has only 2 free cells");
        // With one agent fewer (three free cells) they can.
        std::vector<std::pair<Point, Point>> fewer(exchange.begin(), exchange.end() - 1);
        CHECK(decide(map, fewer, model).feasible);
    }
}

TEST_CASE("feasibility: a full block whose exit cell holds the agent that must go inside") {
    // A 2x2 block with a tail of two cells and two free cells: without rotations the agent
    // on the block's exit (1,0) can never get inside, with rotations it can.
    const std::vector<std::string> map = {"....", "..@@"};
    const std::vector<std::pair<Point, Point>> agents = {
        {{1, 0}, {0, 0}}, {{0, 0}, {1, 0}}, {{0, 1}, {0, 1}}, {{1, 1}, {1, 1}}};
    CHECK(decide(map, agents, MotionModel::kRotations).feasible);
    const FeasibilityVerdict v = decide(map, agents, MotionModel::kNoRotations);
    CHECK_FALSE(v.feasible);
    CHECK(v.reason.find("agent 0 can never pass another agent, only move between (1,0) and the "
                        "corridor (2,0)-(3,0)") == 0);
}

TEST_CASE("feasibility: a malformed instance is refused") {
    Instance inst = make_instance({"..."}, {{{0, 0}, {2, 0}}, {{1, 0}, {2, 0}}});
    CHECK_THROWS_AS(decide_feasibility(inst), std::invalid_argument);
}

TEST_CASE("feasibility: a generated 256x256 map with 2,000 agents") {
    gen::RandomGridParams params;
    params.width = 256;
    params.height = 256;
    params.obstacles = 0.2;
    params.agents = 2000;
    const Instance inst = gen::generate_random(params, 1);
    for (MotionModel model : kBothModels) {
        const FeasibilityVerdict a = decide_feasibility(inst, model);
        const FeasibilityVerdict b = decide_feasibility(inst, model);
        CHECK(a.feasible == b.feasible);
        CHECK(a.reason == b.reason);
    }
}
