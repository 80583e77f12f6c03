// A split rule is data: its children, each a list of constraint patterns written over
// the conflict's symbols (a_i, a_j, u, v, v_pre, v_post, t, t+1). The solver
// instantiates a rule at a concrete conflict; `hocbs audit lemmas` checks the very
// same rules by exhaustive enumeration; proofs/ proves each rule under its name.
#pragma once

#include <string>
#include <vector>

#include "cbs/conflict.hpp"
#include "low_level/constraint.hpp"

namespace hocbs {

enum class AgentSymbol : std::uint8_t { kAi, kAj };
enum class CellSymbol : std::uint8_t { kU, kV, kVPre, kVPost };

// vertex(agent, at, t + dt) or edge(agent, at -> to, t + dt).
struct ConstraintPattern {
    ConstraintKind kind = ConstraintKind::kVertex;  // kVertex or kEdge only
    AgentSymbol agent = AgentSymbol::kAi;
    CellSymbol at = CellSymbol::kV;
    CellSymbol to = CellSymbol::kV;  // edges only
    int dt = 0;                      // 0 for t, 1 for t+1
    bool operator==(const ConstraintPattern&) const = default;
};

// Which conflict a rule applies to: <a_i, a_j, v, t> or <a_i, a_j, u, v, t>.
enum class RuleConflict : std::uint8_t { kVertex, kEdge };

struct SplitRule {
    std::string name;        // e.g. "head_on_vertex"
    RuleConflict conflict;   // the kind of conflict it splits
    std::string source;      // where it comes from, e.g. "Lemma 4 (corrected), Section 4 text"
    std::string proof;       // the Coq lemma that proves (or refutes) it, in proofs/
    bool safe = true;        // false for reproductions that are known to lose solutions
    std::vector<std::vector<ConstraintPattern>> children;
};

// The concrete values of a rule's symbols at one conflict.
struct SplitBinding {
    int ai = -1;
    int aj = -1;
    Cell u = kNoCell;
    Cell v = kNoCell;
    Cell v_pre = kNoCell;   // a_i's cell at t-1 (vertex conflicts)
    Cell v_post = kNoCell;  // a_j's cell at t-1 (vertex conflicts)
    int t = 0;
};

struct Split {
    const SplitRule* rule = nullptr;
    std::vector<std::vector<Constraint>> children;
};

std::vector<std::vector<Constraint>> instantiate(const SplitRule& rule, const SplitBinding& b);
// "{vertex(a_i, v, t), edge(a_i, v_pre -> v, t+1)}" and so on.
std::string describe(const SplitRule& rule);

// The plain CBS rules (Sharon et al. 2015): one constraint per child.
const SplitRule& cbs_vertex_rule();
const SplitRule& cbs_edge_rule();

// Plain CBS split of a conflict (Coq: cbs_split_vertex_sound / cbs_split_edge_sound).
Split split_cbs(const Conflict& conflict);

// The binding of a conflict between a1 = a_i and a2 = a_j (v = u for vertex
// conflicts), with the given v_pre / v_post.
SplitBinding bind(const Conflict& conflict, Cell v_pre = kNoCell, Cell v_post = kNoCell);
// The same, with v_pre and v_post read off the current paths (a_i's and a_j's cells at
// t-1, for vertex conflicts).
SplitBinding bind(const Conflict& conflict, const Path& path_ai, const Path& path_aj);

}  // namespace hocbs
