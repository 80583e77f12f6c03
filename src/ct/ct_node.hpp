// A node of the constraint tree: the constraints added at this node (the rest are
// found through the parent chain), the current paths (shared with the parent where
// unchanged), the agents' MDDs (built lazily, inherited while an agent's
// constraints and cost are unchanged) and the conflicts of the current plan.
#pragma once

#include <memory>
#include <vector>

#include "core/conflict.hpp"
#include "core/plan.hpp"
#include "low_level/constraint.hpp"
#include "low_level/mdd.hpp"

namespace hocbs {

struct SplitRule;

struct NodeProof;  // ct/proof_log.hpp: what a certificate records of the node

struct CTNode {
    int id = 0;
    int depth = 0;
    const CTNode* parent = nullptr;
    std::vector<Constraint> constraints;             // added at this node
    std::vector<std::shared_ptr<const Path>> paths;  // one per agent
    std::vector<MddPtr> mdds;                        // one per agent, null until built
    std::vector<Conflict> conflicts;                 // of the current plan
    bool classified = false;                         // conflicts[].cls are known
    long long g = 0;                                 // sum of costs of the paths
    int h = 0;                                       // admissible heuristic
    long long f = 0;                                 // max(g + h, parent's f)
    bool h_computed = false;
    int open_version = 0;              // the open list's entries of it that count
    const SplitRule* rule = nullptr;   // the split rule that made it (null: the root)
    std::shared_ptr<NodeProof> proof;  // with proof logging only

    const Path& path(int agent) const { return *paths[agent]; }
    // Releases what only an unexpanded node needs (children copied it already).
    void release() {
        std::vector<std::shared_ptr<const Path>>().swap(paths);
        std::vector<MddPtr>().swap(mdds);
        std::vector<Conflict>().swap(conflicts);
    }
};

}  // namespace hocbs
