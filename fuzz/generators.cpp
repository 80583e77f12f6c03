// Fuzz harness: the instance generators (src/gen). Bytes -> a kind (random, empty,
// warehouse, corridor), small parameters and a seed. Properties:
//  * bad parameters throw std::invalid_argument (for empty and warehouse exactly when
//    the agents do not fit), never anything else;
//  * a generated instance has the promised size (and for random exactly
//    round(ratio x cells) obstacles, for empty none), k agents, starts pairwise
//    distinct and free, goals pairwise distinct and free, no agent at its own goal,
//    all starts and goals in one 4-connected component (checked by a BFS here);
//  * the same parameters and seed give the same instance;
//  * it round-trips through write_map/write_scen and parse_map/parse_scen, the
//    validator's readers see the same grid and agents, and the two scen writers
//    write the same text (same BFS distances);
//  * instance_name() is a plain file stem.
#include <cmath>
#include <deque>
#include <set>
#include <sstream>
#include <stdexcept>

#include <mapfv/grid.hpp>
#include <mapfv/input_error.hpp>
#include <mapfv/scenario.hpp>

#include "fuzz_support.hpp"
#include "gen/generators.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"

namespace {

using namespace hocbs;

// The component labels of the free cells (4-connected), by BFS.
std::vector<int> components(const Grid& g) {
    std::vector<int> label(static_cast<std::size_t>(g.num_cells()), -1);
    int next = 0;
    for (Cell c = 0; c < g.num_cells(); ++c) {
        if (!g.is_free(c) || label[c] >= 0) continue;
        std::deque<Cell> q{c};
        label[c] = next;
        while (!q.empty()) {
            const Point p = g.point(q.front());
            q.pop_front();
            const Point n[4] = {{p.x - 1, p.y}, {p.x + 1, p.y}, {p.x, p.y - 1}, {p.x, p.y + 1}};
            for (Point m : n)
                if (g.is_free(m) && label[g.cell(m)] < 0) {
                    label[g.cell(m)] = next;
                    q.push_back(g.cell(m));
                }
        }
        ++next;
    }
    return label;
}

void check_instance(const Instance& inst, int agents, const std::string& ctx) {
    const Grid& g = inst.grid;
    FUZZ_CHECK(inst.num_agents() == agents && inst.goals.size() == inst.starts.size(),
               "wrong number of agents" + ctx);
    std::set<Cell> s, t;
    const std::vector<int> label = components(g);
    for (int a = 0; a < agents; ++a) {
        FUZZ_CHECK(g.is_free(inst.starts[a]) && g.is_free(inst.goals[a]),
                   "start/goal not free" + ctx);
        FUZZ_CHECK(s.insert(inst.starts[a]).second, "duplicate start" + ctx);
        FUZZ_CHECK(t.insert(inst.goals[a]).second, "duplicate goal" + ctx);
        FUZZ_CHECK(inst.starts[a] != inst.goals[a], "agent at its own goal" + ctx);
        FUZZ_CHECK(label[inst.starts[a]] == label[inst.starts[0]] &&
                       label[inst.goals[a]] == label[inst.starts[0]],
                   "agent " + std::to_string(a) + " not in the component of agent 0" + ctx);
    }
    FUZZ_CHECK(inst.structural_problem().empty(), inst.structural_problem() + ctx);

    // hocbs round trip.
    std::ostringstream map_out, scen_out;
    write_map(map_out, g);
    write_scen(scen_out, inst, "gen.map");
    Instance back;
    try {
        back.grid = parse_map(map_out.str(), "gen.map");
        for (const ScenRow& r : parse_scen(scen_out.str(), "gen.scen", back.grid, agents)) {
            back.starts.push_back(back.grid.cell(r.start));
            back.goals.push_back(back.grid.cell(r.goal));
        }
    } catch (const InputError& e) {
        FUZZ_CHECK(false,
                   std::string("a generated instance does not read back: ") + e.what() + ctx);
    }
    FUZZ_CHECK(back.grid == g && back.starts == inst.starts && back.goals == inst.goals,
               "the write/read round trip changed the instance" + ctx);

    // The validator's readers and writer.
    try {
        const mapfv::Grid mg = mapfv::parse_map(map_out.str(), "gen.map");
        const mapfv::Instance mi =
            mapfv::parse_scen(scen_out.str(), "gen.scen", mg, static_cast<std::size_t>(agents));
        for (int a = 0; a < agents; ++a) {
            const Point p = g.point(inst.starts[a]), q = g.point(inst.goals[a]);
            FUZZ_CHECK(
                mi.starts[a] == (mapfv::Cell{p.x, p.y}) && mi.goals[a] == (mapfv::Cell{q.x, q.y}),
                "mapfv reads other agents" + ctx);
        }
        for (int y = 0; y < g.height(); ++y)
            for (int x = 0; x < g.width(); ++x)
                FUZZ_CHECK(mg.passable({x, y}) == g.is_free(Point{x, y}),
                           "mapfv reads another grid" + ctx);
        FUZZ_CHECK(mapfv::write_scen(mi, "gen.map") == scen_out.str(),
                   "the two scen writers differ:\n" + scen_out.str() + "---\n" +
                       mapfv::write_scen(mi, "gen.map"));
    } catch (const mapfv::InputError& e) {
        FUZZ_CHECK(false, std::string("mapfv cannot read a generated instance: ") + e.what() + ctx);
    }
}

void check_name(const std::string& name) {
    FUZZ_CHECK(!name.empty() && name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-.") ==
                                    std::string::npos,
               "instance_name is not a plain file stem: " + name);
}

// Runs one generator twice (determinism) and checks the instance; returns false if the
// parameters were rejected (std::invalid_argument).
template <class Params, class Generate>
bool run(const Params& p, std::uint64_t seed, int agents, Generate generate,
         const std::string& ctx) {
    Instance a;
    try {
        a = generate(p, seed);
    } catch (const std::invalid_argument& e) {
        FUZZ_CHECK(std::string(e.what()).size() > 0, "an empty message");
        return false;
    }
    const Instance b = generate(p, seed);
    FUZZ_CHECK(a.grid == b.grid && a.starts == b.starts && a.goals == b.goals,
               "same parameters and seed, another instance" + ctx);
    check_instance(a, agents, ctx);
    check_name(gen::instance_name(p, seed));
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::Bytes bytes(data, size);
    const int kind = bytes.byte() % 4;
    const std::uint64_t seed = bytes.u64();
    const std::string seed_s = " seed " + std::to_string(seed);
    switch (kind) {
        case 0: {
            gen::RandomGridParams p;
            p.width = bytes.in_range(-1, 40);
            p.height = bytes.in_range(-1, 40);
            const int percent = bytes.in_range(-5, 105);
            p.obstacles = percent / 100.0;
            p.agents = bytes.in_range(-1, 60);
            const std::string ctx = "\nrandom " + std::to_string(p.width) + "x" +
                                    std::to_string(p.height) + " obstacles " +
                                    std::to_string(p.obstacles) + " agents " +
                                    std::to_string(p.agents) + seed_s;
            const bool ok = run(p, seed, p.agents, gen::generate_random, ctx);
            if (ok) {
                const Instance inst = gen::generate_random(p, seed);
                const int cells = p.width * p.height;
                FUZZ_CHECK(inst.grid.width() == p.width && inst.grid.height() == p.height,
                           "size" + ctx);
                // round(ratio x cells) with halves up, in integers (generators.hpp).
                FUZZ_CHECK(cells - inst.grid.num_free() == (percent * cells + 50) / 100,
                           "not round(ratio x cells) obstacles" + ctx);
            } else {
                // Without obstacles the largest component is the whole grid.
                FUZZ_CHECK(p.width < 1 || p.height < 1 || p.obstacles < 0 || p.obstacles >= 1 ||
                               p.agents < 1 || p.agents + 1 > p.width * p.height ||
                               std::llround(p.obstacles * p.width * p.height) > 0,
                           "random rejected parameters that fit" + ctx);
            }
            break;
        }
        case 1: {
            gen::EmptyGridParams p;
            p.width = bytes.in_range(-1, 40);
            p.height = bytes.in_range(-1, 40);
            p.agents = bytes.in_range(-1, 60);
            const std::string ctx = "\nempty " + std::to_string(p.width) + "x" +
                                    std::to_string(p.height) + " agents " +
                                    std::to_string(p.agents) + seed_s;
            const bool fits = p.width >= 1 && p.height >= 1 && p.agents >= 1 &&
                              p.agents + 1 <= p.width * p.height;
            const bool ok = run(p, seed, p.agents, gen::generate_empty, ctx);
            FUZZ_CHECK(ok == fits,
                       std::string(ok ? "accepted" : "rejected") + " empty parameters" + ctx);
            if (ok) {
                const Instance inst = gen::generate_empty(p, seed);
                FUZZ_CHECK(inst.grid.num_free() == p.width * p.height,
                           "obstacles on an empty grid" + ctx);
            }
            break;
        }
        case 2: {
            gen::WarehouseParams p;
            p.side_columns = bytes.in_range(0, 4);
            p.shelf_columns = bytes.in_range(0, 5);
            p.shelf_rows = bytes.in_range(0, 5);
            p.shelf_length = bytes.in_range(0, 6);
            p.shelf_depth = bytes.in_range(0, 3);
            p.aisle = bytes.in_range(0, 3);
            p.agents = bytes.in_range(-1, 40);
            const std::string ctx =
                "\nwarehouse w" + std::to_string(p.side_columns) + " c" +
                std::to_string(p.shelf_columns) + " r" + std::to_string(p.shelf_rows) + " l" +
                std::to_string(p.shelf_length) + " d" + std::to_string(p.shelf_depth) + " a" +
                std::to_string(p.aisle) + " agents " + std::to_string(p.agents) + seed_s;
            const bool sizes = p.side_columns >= 1 && p.shelf_columns >= 1 && p.shelf_rows >= 1 &&
                               p.shelf_length >= 1 && p.shelf_depth >= 1 && p.aisle >= 1;
            const int width = 2 * p.side_columns + p.shelf_columns * p.shelf_length +
                              (p.shelf_columns - 1) * p.aisle;
            const int height = p.aisle + p.shelf_rows * (p.shelf_depth + p.aisle);
            const bool fits = sizes && p.agents >= 1 && p.agents <= 2 * p.side_columns * height;
            const bool ok = run(p, seed, p.agents, gen::generate_warehouse, ctx);
            FUZZ_CHECK(ok == fits,
                       std::string(ok ? "accepted" : "rejected") + " warehouse parameters" + ctx);
            if (ok) {
                const Instance inst = gen::generate_warehouse(p, seed);
                FUZZ_CHECK(inst.grid.width() == width && inst.grid.height() == height,
                           "warehouse size" + ctx);
                for (int a = 0; a < p.agents; ++a) {
                    const int sx = inst.grid.point(inst.starts[a]).x,
                              gx = inst.grid.point(inst.goals[a]).x;
                    const bool s_left = sx < p.side_columns, g_left = gx < p.side_columns;
                    const bool s_right = sx >= width - p.side_columns,
                               g_right = gx >= width - p.side_columns;
                    FUZZ_CHECK((s_left && g_right) || (s_right && g_left),
                               "a warehouse agent does not cross between the side columns" + ctx);
                }
            }
            break;
        }
        default: {
            gen::CorridorParams p;
            p.length = bytes.in_range(0, 40);
            p.pocket_every = bytes.in_range(0, 8);
            p.pocket_depth = bytes.in_range(-1, 4);
            p.end_zone = bytes.in_range(-1, 12);
            p.agents = bytes.in_range(-1, 16);
            const std::string ctx = "\ncorridor length " + std::to_string(p.length) + " every " +
                                    std::to_string(p.pocket_every) + " depth " +
                                    std::to_string(p.pocket_depth) + " zone " +
                                    std::to_string(p.end_zone) + " agents " +
                                    std::to_string(p.agents) + seed_s;
            const bool ok = run(p, seed, p.agents, gen::generate_corridor, ctx);
            if (ok) {
                const Instance inst = gen::generate_corridor(p, seed);
                FUZZ_CHECK(
                    inst.grid.width() == p.length && inst.grid.height() == 2 * p.pocket_depth + 1,
                    "corridor size" + ctx);
                for (int x = 0; x < p.length; ++x)
                    FUZZ_CHECK(inst.grid.is_free(Point{x, p.pocket_depth}),
                               "the corridor is blocked" + ctx);
                // Even agents go left to right, odd ones right to left.
                for (int a = 0; a < p.agents; ++a) {
                    const int sx = inst.grid.point(inst.starts[a]).x,
                              gx = inst.grid.point(inst.goals[a]).x;
                    FUZZ_CHECK(a % 2 == 0 ? sx < gx : sx > gx,
                               "a corridor agent goes the wrong way" + ctx);
                }
            }
            break;
        }
    }
    return 0;
}
