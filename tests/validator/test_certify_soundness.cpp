// mapf-certify's soundness, end to end: on random tiny instances, random constraint
// trees are grown split by split (every rule, random bindings, random nodes), each
// split pushed to the most the checker accepts (the longest corridor ranges, the
// largest target-corridor M, any rectangle that passes); then the bound the checker
// verifies for the whole tree must never exceed the exact oracle's optimum, and it
// is exact: the same tree claiming one more is rejected.
#include <algorithm>
#include <catch2/catch.hpp>
#include <optional>
#include <random>

#include "helpers.hpp"
#include "mapfv/certify.hpp"
#include "mapfv/certify/sha256.hpp"

using namespace mapfv;

namespace {

std::string cell(Cell c) { return "[" + std::to_string(c.x) + ", " + std::to_string(c.y) + "]"; }

struct TreeNode {
    int parent = -1;
    std::vector<std::string> add;
    std::string split;  // "" for a frontier node
};

struct World {
    std::string map_text, scen_text;
    Instance inst;
    std::vector<Cell> free;
};

std::string certificate(const World& w, const std::vector<TreeNode>& nodes, std::int64_t claim) {
    const std::size_t k = w.inst.num_agents();
    std::string agents;
    for (std::size_t a = 0; a < k; ++a) agents += (a ? ", " : "") + std::to_string(a);
    std::string t =
        "{\"format\": \"hocbs-certificate\", \"version\": 1, \"instance\": {\"map\": {\"file\": "
        "\"m.map\", "
        "\"sha256\": \"" +
        cert::sha256_hex(w.map_text) + "\"}, \"scen\": {\"file\": \"m.scen\", \"sha256\": \"" +
        cert::sha256_hex(w.scen_text) + "\"}, \"k\": " + std::to_string(k) +
        ", \"blocked\": \"@OTW\"}, \"claim\": {\"kind\": \"lower_bound\", \"bound\": " +
        std::to_string(claim) + "}}\n";
    t += "{\"tree\": 0, \"agents\": [" + agents + "], \"claim\": " + std::to_string(claim) + "}\n";
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const TreeNode& n = nodes[i];
        std::string add;
        for (std::size_t j = 0; j < n.add.size(); ++j) add += (j ? ", " : "") + n.add[j];
        t += "{\"node\": " + std::to_string(i) + ", \"tree\": 0, \"parent\": " +
             (n.parent < 0 ? std::string("null") : std::to_string(n.parent)) + ", \"add\": [" +
             add + "]" + (n.split.empty() ? std::string() : ", \"split\": " + n.split) + "}\n";
    }
    return t + "{\"end\": {\"records\": " + std::to_string(nodes.size() + 1) + "}}\n";
}

cert::CertifyResult check(const World& w, const std::vector<TreeNode>& nodes, std::int64_t claim) {
    return cert::certify(certificate(w, nodes, claim), "c.jsonl", w.map_text, "m.map", w.scen_text,
                         "m.scen", w.inst.num_agents());
}

World random_world(std::mt19937& rng) {
    while (true) {
        const int width = 2 + static_cast<int>(rng() % 4), height = 1 + static_cast<int>(rng() % 3);
        std::vector<std::string> rows(static_cast<std::size_t>(height),
                                      std::string(static_cast<std::size_t>(width), '.'));
        for (auto& r : rows)
            for (char& c : r)
                if (rng() % 4 == 0) c = '@';
        World w;
        w.map_text = "type octile\nheight " + std::to_string(height) + "\nwidth " +
                     std::to_string(width) + "\nmap\n";
        for (const auto& r : rows) w.map_text += r + "\n";
        const Grid g = parse_map(w.map_text, "m.map");
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x)
                if (g.passable({x, y})) w.free.push_back({x, y});
        const std::size_t k = 2 + (rng() % 4 == 0 ? 1 : 0);
        if (w.free.size() < k + 1) continue;
        std::vector<Cell> s = w.free, gl = w.free;
        std::shuffle(s.begin(), s.end(), rng);
        std::shuffle(gl.begin(), gl.end(), rng);
        w.scen_text = "version 1\n";
        for (std::size_t a = 0; a < k; ++a)
            w.scen_text += "0\tm.map\t" + std::to_string(width) + "\t" + std::to_string(height) +
                           "\t" + std::to_string(s[a].x) + "\t" + std::to_string(s[a].y) + "\t" +
                           std::to_string(gl[a].x) + "\t" + std::to_string(gl[a].y) + "\t0\n";
        w.inst = parse_scen(w.scen_text, "m.scen", g, k);
        return w;
    }
}

// A random chain of distinct free cells, each the previous one's neighbour.
std::vector<Cell> random_chain(std::mt19937& rng, const World& w, std::size_t len) {
    std::vector<Cell> ch{w.free[rng() % w.free.size()]};
    while (ch.size() < len) {
        const Cell c = ch.back();
        std::vector<Cell> next;
        for (Cell n :
             {Cell{c.x + 1, c.y}, Cell{c.x - 1, c.y}, Cell{c.x, c.y + 1}, Cell{c.x, c.y - 1}})
            if (w.inst.grid.passable(n) && std::find(ch.begin(), ch.end(), n) == ch.end())
                next.push_back(n);
        if (next.empty()) break;
        ch.push_back(next[rng() % next.size()]);
    }
    return ch;
}

std::string chain_text(const std::vector<Cell>& ch) {
    std::string s = "[";
    for (std::size_t i = 0; i < ch.size(); ++i) s += (i ? ", " : "") + cell(ch[i]);
    return s + "]";
}

// BFS distances on the map from `from` (-1 where unreachable), by y * width + x.
std::vector<int> start_distances(const World& w, Cell from) {
    const Grid& g = w.inst.grid;
    std::vector<int> d(static_cast<std::size_t>(g.width() * g.height()), -1);
    auto at = [&](Cell c) -> int& { return d[static_cast<std::size_t>(c.y * g.width() + c.x)]; };
    std::vector<Cell> queue{from};
    at(from) = 0;
    for (std::size_t q = 0; q < queue.size(); ++q) {
        const Cell c = queue[q];
        for (Cell n :
             {Cell{c.x + 1, c.y}, Cell{c.x - 1, c.y}, Cell{c.x, c.y + 1}, Cell{c.x, c.y - 1}})
            if (g.passable(n) && at(n) < 0) at(n) = at(c) + 1, queue.push_back(n);
    }
    return d;
}

// Tries to split frontier node n with a random rule; on success the tree has the
// split and its children (pushed to the limits the checker accepts).
bool try_split(std::mt19937& rng, const World& w, std::vector<TreeNode>& nodes, int n,
               int& rule_used) {
    const int k = static_cast<int>(w.inst.num_agents());
    const int ai = static_cast<int>(rng() % static_cast<unsigned>(k));
    int aj = static_cast<int>(rng() % static_cast<unsigned>(k - 1));
    if (aj >= ai) ++aj;
    const std::string A = std::to_string(ai), B = std::to_string(aj);
    auto any = [&] { return w.free[rng() % w.free.size()]; };
    const std::int64_t t = static_cast<std::int64_t>(rng() % 6);
    const std::string T = std::to_string(t), T1 = std::to_string(t + 1);
    auto V = [](const std::string& a, Cell x, const std::string& tt) {
        return "[\"vertex\", " + a + ", " + cell(x) + ", " + tt + "]";
    };
    auto E = [](const std::string& a, Cell x, Cell y, const std::string& tt) {
        return "[\"edge\", " + a + ", " + cell(x) + ", " + cell(y) + ", " + tt + "]";
    };
    const Cell v = any(), u = any(), vp = any(), vq = any();
    const int rule = static_cast<int>(rng() % 12);
    rule_used = rule;
    std::string split;
    std::vector<std::vector<std::string>> sets;
    const std::string pair = "\"ai\": " + A + ", \"aj\": " + B;
    switch (rule) {
        case 0:
            split = "{\"rule\": \"cbs_vertex\", \"binding\": {" + pair + ", \"v\": " + cell(v) +
                    ", \"t\": " + T + "}";
            sets = {{V(A, v, T)}, {V(B, v, T)}};
            break;
        case 1:
            split = "{\"rule\": \"cbs_edge\", \"binding\": {" + pair + ", \"u\": " + cell(u) +
                    ", \"v\": " + cell(v) + ", \"t\": " + T + "}";
            sets = {{E(A, u, v, T)}, {E(B, v, u, T)}};
            break;
        case 2:
            split = "{\"rule\": \"semi_head_on_edge\", \"binding\": {" + pair +
                    ", \"u\": " + cell(u) + ", \"v\": " + cell(v) + ", \"t\": " + T + "}";
            sets = {{E(A, u, v, T), V(A, u, T)}, {E(B, v, u, T)}};
            break;
        case 3:
            split = "{\"rule\": \"head_on_edge\", \"binding\": {" + pair + ", \"u\": " + cell(u) +
                    ", \"v\": " + cell(v) + ", \"t\": " + T + "}";
            sets = {{E(A, u, v, T), E(A, u, v, T1)}, {E(B, v, u, T), E(B, v, u, T1)}};
            break;
        case 4:
            split = "{\"rule\": \"semi_head_on_vertex\", \"binding\": {" + pair +
                    ", \"v\": " + cell(v) + ", \"t\": " + T + ", \"v_pre\": " + cell(vp) + "}";
            sets = {{V(A, v, T), E(A, vp, v, T1)},
                    {V(A, v, T), E(B, v, vp, T1), V(B, v, T1)},
                    {V(B, v, T)}};
            break;
        case 5:
            split = "{\"rule\": \"head_on_vertex\", \"binding\": {" + pair + ", \"v\": " + cell(v) +
                    ", \"t\": " + T + ", \"v_pre\": " + cell(vp) + ", \"v_post\": " + cell(vq) +
                    "}";
            sets = {{V(A, v, T), E(A, vp, v, T1)},
                    {V(A, v, T), E(B, v, vp, T1), V(B, v, T1)},
                    {V(B, v, T), E(B, vq, v, T1)},
                    {V(B, v, T), E(A, v, vq, T1), V(A, v, T1)}};
            break;
        case 6:
            split = "{\"rule\": \"target\", \"binding\": {" + pair + ", \"t\": " + T + "}";
            sets = {{"[\"length_min\", " + B + ", " + T + "]"},
                    {"[\"length_max\", " + B + ", " + T + "]"}};
            break;
        case 7:
        case 8: {
            const bool pseudo = rule == 8;
            const auto ch = random_chain(rng, w, pseudo ? 2 : 3 + rng() % 3);
            if (ch.size() < (pseudo ? 2u : 3u)) return false;
            split = std::string("{\"rule\": \"") + (pseudo ? "pseudo_corridor" : "corridor") +
                    "\", \"binding\": {\"a1\": " + A + ", \"a2\": " + B +
                    ", \"chain\": " + chain_text(ch) + "}";
            sets = {{"R1"}, {"R2"}};
            sets[0][0] = "[\"range\", " + A + ", " + cell(ch.back()) + ", 0, @]";
            sets[1][0] = "[\"range\", " + B + ", " + cell(ch.front()) + ", 0, @]";
            break;
        }
        case 9: {
            // The agent whose goal is an inner cell of the chain is a_h.
            auto ch = random_chain(rng, w, 3 + rng() % 3);
            if (ch.size() < 3) return false;
            int ah = -1;
            std::size_t j = 0;
            for (int a = 0; a < k && ah < 0; ++a)
                for (std::size_t i = 1; i + 1 < ch.size(); ++i)
                    if (w.inst.goals[static_cast<std::size_t>(a)] == ch[i]) ah = a, j = i;
            if (ah < 0) return false;
            int ap = static_cast<int>(rng() % static_cast<unsigned>(k - 1));
            if (ap >= ah) ++ap;
            split = "{\"rule\": \"target_corridor\", \"binding\": {\"ap\": " + std::to_string(ap) +
                    ", \"ah\": " + std::to_string(ah) + ", \"chain\": " + chain_text(ch) +
                    ", \"j\": " + std::to_string(j) + "}";
            sets = {{"[\"range\", " + std::to_string(ap) + ", " + cell(ch.back()) + ", 0, @]"},
                    {"[\"length_min\", " + std::to_string(ah) + ", #]"}};
            break;
        }
        case 11: {
            // A generalised rectangle: an area of cells on which the two agents' start
            // distances agree, and random barriers (vertex constraints at tau); the
            // checker accepts those that satisfy the crossing condition.
            const std::vector<int> d1 =
                start_distances(w, w.inst.starts[static_cast<std::size_t>(ai)]);
            const std::vector<int> d2 =
                start_distances(w, w.inst.starts[static_cast<std::size_t>(aj)]);
            auto at = [&](const std::vector<int>& d, Cell c) {
                return d[static_cast<std::size_t>(c.y * w.inst.grid.width() + c.x)];
            };
            std::vector<Cell> pool;
            for (Cell c : w.free)
                if (at(d1, c) >= 0 && at(d1, c) == at(d2, c)) pool.push_back(c);
            if (pool.empty()) return false;
            std::shuffle(pool.begin(), pool.end(), rng);
            pool.resize(1 + rng() % pool.size());
            split = "{\"rule\": \"generalised_rectangle\", \"binding\": {\"a1\": " + A +
                    ", \"a2\": " + B + ", \"area\": " + chain_text(pool) + "}";
            sets.assign(2, {});
            for (int side = 0; side < 2; ++side) {
                for (Cell c : pool)
                    if (rng() % 2 == 0)
                        sets[static_cast<std::size_t>(side)].push_back(
                            V(side == 0 ? A : B, c, std::to_string(at(d1, c))));
                if (sets[static_cast<std::size_t>(side)].empty())
                    sets[static_cast<std::size_t>(side)].push_back(
                        V(side == 0 ? A : B, pool[0], std::to_string(at(d1, pool[0]))));
            }
            break;
        }
        default: {
            const int sx = rng() % 2 ? 1 : -1, sy = rng() % 2 ? 1 : -1;
            const int W = w.inst.grid.width(), H = w.inst.grid.height();
            int xa = static_cast<int>(rng() % static_cast<unsigned>(W)),
                xb = static_cast<int>(rng() % static_cast<unsigned>(W));
            int ya = static_cast<int>(rng() % static_cast<unsigned>(H)),
                yb = static_cast<int>(rng() % static_cast<unsigned>(H));
            // Normalised coordinates of map cells are (sx x, sy y).
            int x0 = std::min(sx * xa, sx * xb), x1 = std::max(sx * xa, sx * xb);
            int y0 = std::min(sy * ya, sy * yb), y1 = std::max(sy * ya, sy * yb);
            const int c = -(x0 + y0) + static_cast<int>(rng() % 3) - 1;
            const int bt = c + x1 + y1;
            auto nrm = [&](int x, int y) { return Cell{sx * x, sy * y}; };
            split = "{\"rule\": \"rectangle\", \"binding\": {\"h\": " + A + ", \"w\": " + B +
                    ", \"sx\": " + std::to_string(sx) + ", \"sy\": " + std::to_string(sy) +
                    ", \"c\": " + std::to_string(c) + ", \"x0\": " + std::to_string(x0) +
                    ", \"x1\": " + std::to_string(x1) + ", \"y0\": " + std::to_string(y0) +
                    ", \"y1\": " + std::to_string(y1) + "}";
            sets = {{"[\"barrier\", " + A + ", " + cell(nrm(x1, y0)) + ", " + cell(nrm(x1, y1)) +
                     ", " + std::to_string(bt) + "]"},
                    {"[\"barrier\", " + B + ", " + cell(nrm(x0, y1)) + ", " + cell(nrm(x1, y1)) +
                     ", " + std::to_string(bt) + "]"}};
            if (bt < 0) return false;
            break;
        }
    }
    const std::size_t first = nodes.size();
    std::string children;
    for (std::size_t i = 0; i < sets.size(); ++i)
        children += (i ? ", " : "") + std::to_string(first + i);
    nodes[static_cast<std::size_t>(n)].split = split + ", \"children\": [" + children + "]}";
    for (const auto& s : sets) nodes.push_back({n, s, ""});
    auto accepted = [&] { return check(w, nodes, 0).verified(); };
    // Placeholders: @ a range end (null, then 12 down to -1), # a length_min time
    // (12 down to 0): the largest the checker accepts.
    for (std::size_t i = first; i < nodes.size(); ++i)
        for (char hole : {'@', '#'}) {
            std::string& c = nodes[i].add[0];
            const auto at = c.find(hole);
            if (at == std::string::npos) continue;
            const std::string before = c.substr(0, at), after = c.substr(at + 1);
            std::vector<std::string> tries;
            if (hole == '@') tries.push_back("null");
            for (int x = 12; x >= (hole == '@' ? -1 : 0); --x) tries.push_back(std::to_string(x));
            bool ok = false;
            for (const std::string& x : tries) {
                c = before + x + after;
                // Later holes get their smallest value meanwhile.
                std::vector<std::string> saved;
                for (std::size_t j = i + 1; j < nodes.size(); ++j) {
                    saved.push_back(nodes[j].add[0]);
                    auto& d = nodes[j].add[0];
                    if (auto p = d.find('@'); p != std::string::npos) d.replace(p, 1, "-1");
                    if (auto p = d.find('#'); p != std::string::npos) d.replace(p, 1, "0");
                }
                ok = accepted();
                for (std::size_t j = i + 1; j < nodes.size(); ++j)
                    nodes[j].add[0] = saved[j - i - 1];
                if (ok) break;
            }
            if (!ok) {
                nodes.resize(first);
                nodes[static_cast<std::size_t>(n)].split.clear();
                return false;
            }
        }
    if (!accepted()) {
        nodes.resize(first);
        nodes[static_cast<std::size_t>(n)].split.clear();
        return false;
    }
    return true;
}

}  // namespace

TEST_CASE("certify soundness: random trees of accepted splits never prove more than the optimum",
          "[certify][soundness][slow]") {
    std::mt19937 rng(31337);
    int checked = 0, feasible = 0;
    std::vector<int> used(12, 0);
    for (int iter = 0; iter < 1500; ++iter) {
        const World w = random_world(rng);
        OracleOptions oo;
        oo.max_expansions = 200'000;
        const OracleResult opt = solve_optimal(w.inst, oo);
        if (opt.status != OracleStatus::optimal && opt.status != OracleStatus::infeasible) continue;
        std::vector<TreeNode> nodes{TreeNode{}};
        const int splits = 1 + static_cast<int>(rng() % 5);
        for (int s = 0, attempts = 0; s < splits && attempts < 60; ++attempts) {
            std::vector<int> frontier;
            for (std::size_t i = 0; i < nodes.size(); ++i)
                if (nodes[i].split.empty()) frontier.push_back(static_cast<int>(i));
            const int n = frontier[rng() % frontier.size()];
            int rule = -1;
            if (try_split(rng, w, nodes, n, rule)) {
                ++s;
                ++used[static_cast<std::size_t>(rule)];
            }
        }
        const auto r = check(w, nodes, 0);
        INFO(w.map_text << w.scen_text << certificate(w, nodes, 0));
        REQUIRE(r.verified());
        ++checked;
        if (!r.bound) continue;  // every frontier node infeasible
        if (opt.status == OracleStatus::optimal) {
            ++feasible;
            REQUIRE(*r.bound <= opt.soc);
        }
        CHECK(check(w, nodes, *r.bound).verified());
        CHECK_FALSE(check(w, nodes, *r.bound + 1).verified());
    }
    CHECK(checked > 1200);
    CHECK(feasible > 600);
    for (std::size_t rule = 0; rule < used.size(); ++rule) {
        INFO("rule " << rule << " used " << used[rule] << " times");
        CHECK(used[rule] > 0);
    }
}
