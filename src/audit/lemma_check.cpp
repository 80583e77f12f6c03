// Exhaustive split-rule audit on small grids.
#include "audit/lemma_check.hpp"

#include "io/movingai.hpp"

namespace hocbs {

namespace {

Grid grid_of(const std::vector<std::string>& rows) {
    std::string text = "type octile\nheight " + std::to_string(rows.size()) + "\nwidth " +
                       std::to_string(rows.front().size()) + "\nmap\n";
    for (const std::string& r : rows) text += r + "\n";
    return parse_map(text, "<lemma graph>");
}

// All walks with positions at times 0..horizon.
std::vector<Path> all_walks(const Grid& grid, int horizon) {
    std::vector<Path> walks;
    for (Cell c : grid.free_cells()) walks.push_back({c});
    for (int step = 0; step < horizon; ++step) {
        std::vector<Path> next;
        for (const Path& w : walks) {
            std::vector<Cell> moves = {w.back()};
            for (Cell n : grid.neighbours(w.back())) moves.push_back(n);
            for (Cell m : moves) {
                Path longer = w;
                longer.push_back(m);
                next.push_back(std::move(longer));
            }
        }
        walks = std::move(next);
    }
    return walks;
}

bool conflict_free(const Path& a, const Path& b) {
    for (std::size_t t = 0; t < a.size(); ++t) {
        if (a[t] == b[t]) return false;
        if (t > 0 && a[t] == b[t - 1] && b[t] == a[t - 1]) return false;
    }
    return true;
}

bool obeys_all(const Path& pi, const Path& pj, const std::vector<Constraint>& child) {
    for (const Constraint& c : child) {
        if (!path_obeys(c.agent == 0 ? pi : pj, c)) return false;
    }
    return true;
}

bool has_conflict(const Path& pi, const Path& pj, RuleConflict kind, const SplitBinding& b) {
    if (kind == RuleConflict::kVertex) return cell_at(pi, b.t) == b.v && cell_at(pj, b.t) == b.v;
    return cell_at(pi, b.t - 1) == b.u && cell_at(pi, b.t) == b.v && cell_at(pj, b.t - 1) == b.v &&
           cell_at(pj, b.t) == b.u;
}

std::string show(const Grid& grid, Cell c) {
    if (c == kNoCell) return "-";
    const Point p = grid.point(c);
    return "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")";
}

}  // namespace

bool path_obeys(const Path& path, const Constraint& c) {
    switch (c.kind) {
        case ConstraintKind::kVertex:
            return cell_at(path, c.t) != c.cell;
        case ConstraintKind::kEdge:
            return c.t < 1 || !(cell_at(path, c.t - 1) == c.cell && cell_at(path, c.t) == c.cell2);
        default:
            return true;
    }
}

std::vector<LemmaGraph> default_lemma_graphs() {
    return {
        {"1x3 corridor", grid_of({"..."})},
        {"2x2 room", grid_of({"..", ".."})},
        {"corridor with a pocket (Coq G2)", grid_of({"...", "@.@"})},
        {"4-cell corridor with a pocket (Coq G1)", grid_of({"....", "@@.@"})},
        {"2x3 room", grid_of({"...", "..."})},
    };
}

std::string LemmaCounterexample::describe(const Grid& grid) const {
    std::string out = "on the " + graph + ": " + problem + "\n";
    out += "  binding: t=" + std::to_string(binding.t) + " u=" + show(grid, binding.u) +
           " v=" + show(grid, binding.v) + " v_pre=" + show(grid, binding.v_pre) +
           " v_post=" + show(grid, binding.v_post) + "\n";
    for (auto [name, path] : {std::pair{"a_i", &path_i}, std::pair{"a_j", &path_j}}) {
        out += std::string("  ") + name + ":";
        for (Cell c : *path) out += " " + show(grid, c);
        out += "\n";
    }
    return out;
}

LemmaVerdict check_split_rule(const SplitRule& rule, const std::vector<LemmaGraph>& graphs,
                              int horizon) {
    LemmaVerdict verdict;
    verdict.rule = rule.name;
    for (const LemmaGraph& g : graphs) {
        const Grid& grid = g.grid;
        const std::vector<Path> walks = all_walks(grid, horizon);
        // Bindings.
        std::vector<SplitBinding> bindings;
        for (int t = 1; t < horizon; ++t) {
            for (Cell v : grid.free_cells()) {
                std::vector<Cell> around = {v};
                for (Cell n : grid.neighbours(v)) around.push_back(n);
                if (rule.conflict == RuleConflict::kVertex) {
                    for (Cell pre : around)
                        for (Cell post : around) bindings.push_back({0, 1, v, v, pre, post, t});
                } else {
                    for (Cell u : grid.neighbours(v))
                        bindings.push_back({0, 1, u, v, kNoCell, kNoCell, t});
                }
            }
        }
        for (const SplitBinding& b : bindings) {
            ++verdict.bindings_checked;
            const std::vector<std::vector<Constraint>> children = instantiate(rule, b);
            for (const Path& pi : walks) {
                for (const Path& pj : walks) {
                    ++verdict.pairs_checked;
                    const bool conflicting = has_conflict(pi, pj, rule.conflict, b);
                    if (conflicting) {
                        for (std::size_t k = 0; k < children.size(); ++k) {
                            if (obeys_all(pi, pj, children[k])) {
                                verdict.holds = false;
                                verdict.counterexample = LemmaCounterexample{
                                    g.name,
                                    "child " + std::to_string(k + 1) +
                                        " admits a pair that still has the conflict",
                                    static_cast<int>(k),
                                    b,
                                    pi,
                                    pj};
                                return verdict;
                            }
                        }
                        continue;
                    }
                    if (!conflict_free(pi, pj)) continue;
                    bool kept = false;
                    for (const auto& child : children) {
                        if (obeys_all(pi, pj, child)) {
                            kept = true;
                            break;
                        }
                    }
                    if (!kept) {
                        verdict.holds = false;
                        verdict.counterexample = LemmaCounterexample{
                            g.name, "no child admits this conflict-free pair", -1, b, pi, pj};
                        return verdict;
                    }
                }
            }
        }
    }
    return verdict;
}

}  // namespace hocbs
