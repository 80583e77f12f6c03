// The split rules of docs/certificates.md ("Split rules"): for a node and its split,
// the children's `add` sets must be exactly the rule's sets for the binding, and the
// rule's side conditions (proofs/README.md, "Side conditions") must hold under the
// node's effective constraints, with the checker's own searches. Internal to mapfv.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "mapfv/certify/constraint.hpp"
#include "mapfv/certify/search.hpp"
#include "mapfv/scenario.hpp"
#include "records.hpp"

namespace mapfv::cert {

/// What a rule check asks about the node being split (answered by the verifier with
/// its memoised per-agent state).
class NodeQueries {
  public:
    virtual ~NodeQueries() = default;
    /// The earliest arrival of `agent` at `target` under its effective constraints at
    /// the node, never using the move skip_from -> target when skip_from is given;
    /// kInfinite if none.
    virtual std::int64_t earliest_arrival(int agent, Cell target,
                                          std::optional<Cell> skip_from) = 0;
    /// BFS distances on the map (no constraints) from the agent's start.
    virtual const std::vector<int>& start_distances(int agent) = 0;
    /// Charges `n` units of work (rectangle cells).
    virtual void charge(std::uint64_t n) = 0;
};

/// Throws Rejection (naming the node, its tree and the rule) unless the split of
/// `node` is a correct instance of its rule. Requires node.split and resolved children.
void check_split(const NodeRecord& node, const Certificate& cert, const Instance& instance,
                 NodeQueries& queries);

}  // namespace mapfv::cert
