// A split rule is data: its children, each a list of constraint patterns written over
// the conflict's symbols (a_i, a_j, u, v, v_pre, v_post, t, t+1). The solver
// instantiates a rule at a concrete conflict; `hocbs audit lemmas` checks the very
// same rules by exhaustive enumeration; proofs/ proves each rule under its name.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/conflict.hpp"
#include "low_level/constraint.hpp"

namespace hocbs {

enum class AgentSymbol : std::uint8_t { kAi, kAj };
enum class CellSymbol : std::uint8_t { kU, kV, kVPre, kVPost };
// "u", "v", "v_pre", "v_post": the symbols as the paper writes them.
const char* to_string(CellSymbol s);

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

// A split rule and what stands behind it (the registry: every rule the solver can
// split with is listed by all_split_rules(), src/cbs/split_rules.hpp):
//  * `theorems`: the Coq theorems in proofs/ that prove it complete (or, for an unsafe
//    reproduction, refute it); a test checks that each exists and is closed;
//  * `certified`: the certificate checker (mapf-certify) knows the rule and checks the
//    side conditions its theorems assume (docs/certificates.md, "Split rules");
//    a certificate that uses an uncertified rule is rejected.
// Pattern rules (children over the conflict's symbols) carry their children here;
// the reasoning rules (target, corridor, rectangle) build theirs in their modules.
struct SplitRule {
    std::string name;       // e.g. "head_on_vertex"
    RuleConflict conflict;  // the kind of conflict it splits
    std::string source;     // where it comes from, e.g. "Lemma 4 (corrected), Section 4 text"
    std::vector<std::string> theorems;  // in proofs/
    bool safe = true;                   // false for reproductions that are known to lose solutions
    std::vector<std::vector<ConstraintPattern>> children;
    bool certified = false;  // mapf-certify checks it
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

// The values of a split's symbols that a certificate checker needs to check the split
// (docs/certificates.md, "Split rules"): agents, numbers, cells and cell lists, by name.
struct SplitWitness {
    std::vector<std::pair<std::string_view, int>> agents;
    std::vector<std::pair<std::string_view, long long>> numbers;
    std::vector<std::pair<std::string_view, Cell>> cells;
    std::vector<std::pair<std::string_view, std::vector<Cell>>> chains;
};

struct Split {
    const SplitRule* rule = nullptr;
    std::vector<std::vector<Constraint>> children;
    SplitWitness witness;
};

// The witness of a pattern rule's split: ai, aj, v, t, and u (edge rules) or v_pre and
// v_post (vertex rules that use them).
SplitWitness witness_of(const SplitRule& rule, const SplitBinding& b);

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
