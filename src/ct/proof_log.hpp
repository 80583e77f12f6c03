// Proof logging: the certificate of a solve (docs/certificates.md, version 1). The
// search records what makes its answer a proof — each constraint tree it explored
// (the main one and the two-agent trees behind WDG's weights), each node's constraints,
// split (rule and binding) and bound, and the heuristic's justification — and the log
// writes it as JSON Lines for mapf-certify, which checks it without trusting hocbs.
// Paths, conflict choice, classification and bypass are not part of the proof.
#pragma once

#include <cstdio>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/instance.hpp"
#include "ct/split.hpp"
#include "low_level/constraint.hpp"

namespace hocbs {

// One edge of a node's heuristic graph and why its weight holds.
struct HeuristicEdge {
    int i = -1, j = -1;      // agents (of the search's own instance)
    int w = 0;               // >= 1
    bool dependent = false;  // the MDDs at the agents' costs are incompatible: w <= 1 holds
    int tree = -1;           // a two-agent tree proving the pair's bound (-1: none)
};

// What the search records of a CT node when it logs a proof: its split (set when the
// expansion is kept, i.e. not undone by a bypass) and its heuristic's justification.
struct NodeProof {
    bool split = false;
    const SplitRule* rule = nullptr;
    SplitWitness witness;
    std::vector<int> children;  // >= 0: CT node ids; < 0: -1 - index of a pruned child
    std::vector<HeuristicEdge> h;
};

// A node of one tree, as the certificate sees it (views of the search's data).
struct ProofNode {
    int id = -1;                                   // unique in the certificate
    int parent = -1;                               // -1: the tree's root
    const std::vector<Constraint>* add = nullptr;  // constraints added at this node
    long long bound = -1;                          // claimed lower bound; -1: none given
    const std::vector<HeuristicEdge>* h = nullptr;
    const SplitRule* rule = nullptr;  // expanded: rule, witness and children
    const SplitWitness* witness = nullptr;
    const std::vector<int>* children = nullptr;  // node ids, in the rule's order
};

class ProofLog {
  public:
    // The instance the certificate is for, with the files it was read from (their
    // digests go into the header) and the blocked map characters.
    ProofLog(const Instance& instance, std::string blocked);

    // A fresh tree id for a sub-problem's tree (the main tree is always 0) and node ids.
    static constexpr int kMainTree = 0;
    int new_tree();
    int new_node_id() { return next_node_++; }

    // Appends a finished tree: its record, then its nodes, parents first (add_node).
    // `agents` maps the search's agents to the instance's (the identity for the main
    // tree), `claim` is the bound the tree proves. Trees must be added before the
    // trees that use them. The records go to a temporary file, not to memory.
    void begin_tree(int tree, const std::vector<int>& agents, long long claim);
    void add_node(const ProofNode& node, const Grid& grid);

    // For an instance built in memory (tests, audits): the names and the bytes its map
    // and scenario would have as files (by default the files named by the instance
    // are read for their digests).
    void set_input_texts(const std::string& map_name, std::string_view map_text,
                         const std::string& scen_name, std::string_view scen_text);

    // The header's claim: an optimal plan of this SOC, or a lower bound.
    void claim_optimal(long long soc, const Plan& plan);
    void claim_lower_bound(long long bound);
    bool has_claim() const { return !claim_.empty(); }

    // Writes the certificate (header, the trees in the order added, the end record),
    // piece by piece to `sink`. `solver` names the program and variant.
    void write(const std::function<void(std::string_view)>& sink, const std::string& solver);
    void write(std::ostream& out, const std::string& solver);

    std::size_t records() const { return records_; }

    ProofLog(const ProofLog&) = delete;
    ProofLog& operator=(const ProofLog&) = delete;
    ~ProofLog();

  private:
    void flush();

    const Instance& instance_;
    std::string blocked_;
    int next_tree_ = 1;
    int next_node_ = 0;
    std::string claim_;  // the header's "claim" object, as JSON text
    // Names and digests of the inputs, when set_input_texts gave them.
    std::string map_name_, map_sha_, scen_name_, scen_sha_;
    std::vector<int> tree_agents_;  // of the tree being added
    int tree_ = -1;
    std::string buffer_;          // records not yet in the spill file
    std::FILE* spill_ = nullptr;  // the records, one per line (a temporary file)
    std::size_t records_ = 0;
};

// SHA-256 of a file's bytes, lower-case hex ("" if it cannot be read).
std::string sha256_of_file(const std::string& path);
// SHA-256 of bytes, lower-case hex.
std::string sha256_hex(std::string_view bytes);

}  // namespace hocbs
