// The records of a certificate as read (docs/certificates.md, "File layout"): the
// header, the trees and the nodes with their constraints, heuristic edges and splits,
// and the typed rejection that every check throws. Internal to mapfv.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "mapfv/cell.hpp"
#include "mapfv/certify.hpp"
#include "mapfv/certify/constraint.hpp"
#include "mapfv/plan.hpp"

namespace mapfv::cert {

/// The first flaw of a certificate, thrown by the reader and the checks and turned
/// into a `rejected` verdict by certify().
class Rejection : public std::runtime_error {
  public:
    explicit Rejection(Flaw flaw) : std::runtime_error(flaw.message), flaw_(std::move(flaw)) {}
    const Flaw& flaw() const noexcept { return flaw_; }

  private:
    Flaw flaw_;
};

enum class Rule {
    cbs_vertex,
    cbs_edge,
    semi_head_on_edge,
    head_on_edge,
    semi_head_on_vertex,
    head_on_vertex,
    target,
    corridor,
    pseudo_corridor,
    target_corridor,
    rectangle,
    generalised_rectangle,
};

/// The rule's name in certificates ("cbs_vertex", ...).
std::string to_string(Rule rule);
/// The number of children a split by the rule has.
std::size_t num_children(Rule rule);

/// A split's binding; which fields are set depends on the rule (see the reader).
struct Binding {
    int agent1 = -1;  ///< ai, a1, ap or h
    int agent2 = -1;  ///< aj, a2, ah or w
    Cell v, u, v_pre, v_post;
    bool has_v_post = false;
    std::int64_t t = 0;
    std::vector<Cell> chain;
    std::int64_t j = 0;
    std::int64_t sx = 1, sy = 1, c = 0, x0 = 0, x1 = 0, y0 = 0, y1 = 0;  ///< rectangle
    std::vector<Cell> area;                                              ///< generalised_rectangle
};

struct Split {
    Rule rule = Rule::cbs_vertex;
    Binding binding;
    std::vector<std::int64_t> child_ids;
    std::vector<int> children;  ///< node indices, resolved after reading
};

struct HeuristicEdge {
    int i = 0, j = 0;
    std::int64_t w = 0;
    bool dependent = false;
    int tree = -1;  ///< tree index of a "tree" justification, or -1
};

struct NodeRecord {
    std::int64_t id = 0;
    int tree = -1;    ///< tree index
    int parent = -1;  ///< node index, -1 for a root
    std::size_t line = 0;
    std::vector<Constraint> add;
    std::optional<std::int64_t> bound;
    std::vector<HeuristicEdge> h;
    std::optional<Split> split;
};

struct TreeRecord {
    std::int64_t id = 0;
    std::vector<int> agents;  ///< ascending
    std::int64_t claim = 0;
    std::size_t line = 0;
    int root = -1;          ///< node index
    std::vector<int> uses;  ///< tree indices its nodes' `h` refer to (first use first)
};

struct Header {
    std::string solver;
    std::string map_file, map_sha256, scen_file, scen_sha256;
    std::int64_t k = 0;
    std::string blocked;
    bool optimal = false;    ///< claim kind: optimal (soc + plan) or lower_bound
    std::int64_t claim = 0;  ///< N or L
    Plan plan;               ///< for an optimal claim
};

struct Certificate {
    Header header;
    std::vector<TreeRecord> trees;
    std::vector<NodeRecord> nodes;
    std::unordered_map<std::int64_t, int> tree_index;  ///< tree id -> index
    std::size_t records = 0;
};

/// A flaw at a line of the certificate (node, tree and rule as known).
[[noreturn]] void reject(std::size_t line, std::string message);
[[noreturn]] void reject_node(const NodeRecord& node, const Certificate& cert, std::string message,
                              std::optional<Rule> rule = std::nullopt);

}  // namespace mapfv::cert
