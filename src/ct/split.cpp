// Split rules as data and their instantiation.
#include "ct/split.hpp"

#include <cassert>

namespace hocbs {

namespace {

Cell resolve(CellSymbol s, const SplitBinding& b) {
    switch (s) {
        case CellSymbol::kU:
            return b.u;
        case CellSymbol::kV:
            return b.v;
        case CellSymbol::kVPre:
            return b.v_pre;
        case CellSymbol::kVPost:
            return b.v_post;
    }
    return kNoCell;
}

}  // namespace

const char* to_string(CellSymbol s) {
    switch (s) {
        case CellSymbol::kU:
            return "u";
        case CellSymbol::kV:
            return "v";
        case CellSymbol::kVPre:
            return "v_pre";
        case CellSymbol::kVPost:
            return "v_post";
    }
    return "?";
}

std::vector<std::vector<Constraint>> instantiate(const SplitRule& rule, const SplitBinding& b) {
    std::vector<std::vector<Constraint>> children;
    children.reserve(rule.children.size());
    for (const auto& child : rule.children) {
        std::vector<Constraint> constraints;
        for (const ConstraintPattern& p : child) {
            const int agent = p.agent == AgentSymbol::kAi ? b.ai : b.aj;
            const int t = b.t + p.dt;
            if (p.kind == ConstraintKind::kVertex) {
                constraints.push_back(Constraint::vertex(agent, resolve(p.at, b), t));
            } else {
                assert(p.kind == ConstraintKind::kEdge);
                constraints.push_back(
                    Constraint::edge(agent, resolve(p.at, b), resolve(p.to, b), t));
            }
        }
        children.push_back(std::move(constraints));
    }
    return children;
}

std::string describe(const SplitRule& rule) {
    std::string out;
    for (std::size_t i = 0; i < rule.children.size(); ++i) {
        out += i ? ", {" : "{";
        for (std::size_t j = 0; j < rule.children[i].size(); ++j) {
            const ConstraintPattern& p = rule.children[i][j];
            const std::string agent = p.agent == AgentSymbol::kAi ? "a_i" : "a_j";
            const std::string t = p.dt == 0 ? "t" : "t+" + std::to_string(p.dt);
            if (j) out += ", ";
            if (p.kind == ConstraintKind::kVertex)
                out += "vertex(" + agent + ", " + to_string(p.at) + ", " + t + ")";
            else
                out += "edge(" + agent + ", " + to_string(p.at) + " -> " + to_string(p.to) + ", " +
                       t + ")";
        }
        out += "}";
    }
    return out;
}

namespace {
using K = ConstraintKind;
using A = AgentSymbol;
using C = CellSymbol;
}  // namespace

const SplitRule& cbs_vertex_rule() {
    static const SplitRule rule{
        "cbs_vertex",
        RuleConflict::kVertex,
        "CBS (Sharon et al. 2015)",
        {"cbs_vertex_split_complete", "cbs_vertex_split_excludes"},
        true,
        {{{K::kVertex, A::kAi, C::kV, C::kV, 0}}, {{K::kVertex, A::kAj, C::kV, C::kV, 0}}},
        true};
    return rule;
}

const SplitRule& cbs_edge_rule() {
    static const SplitRule rule{
        "cbs_edge",
        RuleConflict::kEdge,
        "CBS (Sharon et al. 2015)",
        {"cbs_edge_split_complete", "cbs_edge_split_excludes"},
        true,
        {{{K::kEdge, A::kAi, C::kU, C::kV, 0}}, {{K::kEdge, A::kAj, C::kV, C::kU, 0}}},
        true};
    return rule;
}

SplitBinding bind(const Conflict& c, Cell v_pre, Cell v_post) {
    SplitBinding b;
    b.ai = c.a1;
    b.aj = c.a2;
    b.t = c.t;
    b.u = c.u;
    b.v = c.type == ConflictType::kVertex ? c.u : c.v;
    b.v_pre = v_pre;
    b.v_post = v_post;
    return b;
}

SplitBinding bind(const Conflict& c, const Path& path_ai, const Path& path_aj) {
    if (c.type != ConflictType::kVertex || c.t == 0) return bind(c);
    return bind(c, cell_at(path_ai, c.t - 1), cell_at(path_aj, c.t - 1));
}

SplitWitness witness_of(const SplitRule& rule, const SplitBinding& b) {
    SplitWitness w;
    w.agents = {{"ai", b.ai}, {"aj", b.aj}};
    w.numbers = {{"t", b.t}};
    w.cells = {{"v", b.v}};
    bool pre = false;
    for (const auto& child : rule.children)
        for (const ConstraintPattern& p : child)
            for (CellSymbol s : {p.at, p.to})
                pre = pre || s == CellSymbol::kVPre || s == CellSymbol::kVPost;
    if (rule.conflict == RuleConflict::kEdge) {
        w.cells.push_back({"u", b.u});
    } else if (pre) {
        w.cells.push_back({"v_pre", b.v_pre});
        w.cells.push_back({"v_post", b.v_post});
    }
    return w;
}

Split split_cbs(const Conflict& conflict) {
    const SplitRule& rule =
        conflict.type == ConflictType::kVertex ? cbs_vertex_rule() : cbs_edge_rule();
    const SplitBinding b = bind(conflict);
    return {&rule, instantiate(rule, b), witness_of(rule, b)};
}

}  // namespace hocbs
