// Operations on CT nodes shared by the high level and the reasoning modules.
#include "ct/search_context.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cstring>
#include <stdexcept>
#include <string>

#include "ct/classification.hpp"

namespace hocbs {

SearchContext::SearchContext(const Instance& instance, const DistanceTable& distances,
                             const SolverConfig& config, const Limits& limits, Stats& stats)
    : instance_(instance),
      distances_(distances),
      config_(config),
      limits_(limits),
      stats_(stats),
      budget_(limits.budget ? limits.budget
                            : &own_budget_.emplace(limits.time_s, limits.memory_mb)),
      start_(std::chrono::steady_clock::now()),
      avoid_(instance.grid.num_cells()) {}

double SearchContext::elapsed_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

int SearchContext::distance_without_move(Cell from, Cell to, Cell skip_from) {
    const auto n = static_cast<std::uint64_t>(grid().num_cells()) + 1;
    const std::uint64_t key =
        (static_cast<std::uint64_t>(from) * n + static_cast<std::uint64_t>(to)) * n +
        static_cast<std::uint64_t>(skip_from + 1);
    if (auto it = distance_memo_.find(key); it != distance_memo_.end()) return it->second;
    budget().check();
    const int d = bfs_distance_without_move(grid(), from, to, skip_from);
    distance_memo_.emplace(key, d);
    return d;
}

const std::vector<int>& SearchContext::distances_from_start(int agent) {
    if (from_start_.empty()) from_start_.resize(num_agents());
    std::vector<int>& d = from_start_[agent];
    if (d.empty()) {
        budget().check();
        d = bfs_distances(grid(), instance_.starts[agent]);
    }
    return d;
}

std::size_t SearchContext::per_cell_cache_entries() const {
    return std::max<std::size_t>(
        8, (std::size_t{4} << 20) / static_cast<std::size_t>(grid().num_cells()));
}

const std::vector<int>& SearchContext::distances_to(Cell target) {
    auto it = to_target_.find(target);
    if (it == to_target_.end()) {
        if (to_target_.size() >= per_cell_cache_entries()) to_target_.clear();
        budget().check();
        it = to_target_.emplace(target, bfs_distances(grid(), target)).first;
    }
    return it->second;
}

int SearchContext::earliest_arrival(const CTNode& node, int agent, Cell target, Cell skip_from) {
    const int plain = distance_without_move(instance_.starts[agent], target, skip_from);
    if (plain >= DistanceTable::kUnreachable || !has_constraints(node, agent)) return plain;
    // The same agent, constraints and question recur at many nodes (a conflict is
    // classified again in every descendant that still has it).
    std::string key = constraint_signature(node, agent);
    for (int x : {agent, target, skip_from})
        key.append(reinterpret_cast<const char*>(&x), sizeof x);
    if (auto it = arrival_cache_.find(key); it != arrival_cache_.end()) return it->second;
    budget().poll();
    const ConstraintTable table = table_for(node, agent);
    // A thousand states at most: past that, the plain distance (also a lower bound).
    constexpr long long kMaxExpansions = 1024;
    const int constrained =
        hocbs::earliest_arrival(grid(), instance_.starts[agent], target, skip_from, table,
                                distances_to(target), kMaxExpansions, plain);
    const int result = std::max(plain, constrained);
    if (arrival_cache_.size() >= (1u << 20)) arrival_cache_.clear();
    arrival_cache_.emplace(std::move(key), result);
    return result;
}

ConstraintTable SearchContext::table_for(const CTNode& node, int agent,
                                         const std::vector<Constraint>& extra) const {
    ConstraintTable table(instance_.grid, instance_.goals[agent]);
    auto take = [&](const Constraint& c) {
        if (const std::optional<Constraint> mine = constraint_for(c, agent)) table.add(*mine);
    };
    for (const CTNode* n = &node; n != nullptr; n = n->parent) {
        for (const Constraint& c : n->constraints) take(c);
    }
    for (const Constraint& c : extra) take(c);
    return table;
}

std::vector<Constraint> SearchContext::constraints_of(const CTNode& node, int agent) const {
    std::vector<Constraint> out;
    for (const CTNode* n = &node; n != nullptr; n = n->parent) {
        for (const Constraint& c : n->constraints) {
            if (const std::optional<Constraint> mine = constraint_for(c, agent))
                out.push_back(*mine);
        }
    }
    return out;
}

namespace {

// A constraint's fields (without its agent) as one sortable, byte-comparable value.
std::array<int, 5> signature_part(const Constraint& c) {
    return {static_cast<int>(c.kind), c.cell, c.cell2, c.t, c.t2};
}

// Sorted, without repeats, as bytes.
std::string canonical_signature(std::vector<std::array<int, 5>>& parts) {
    std::sort(parts.begin(), parts.end());
    parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
    std::string out(parts.size() * sizeof(parts[0]), '\0');
    if (!parts.empty()) std::memcpy(out.data(), parts.data(), out.size());
    return out;
}

}  // namespace

std::string SearchContext::constraint_signature(const CTNode& node, int agent) const {
    std::vector<std::array<int, 5>> parts;
    for (const Constraint& c : constraints_of(node, agent)) parts.push_back(signature_part(c));
    return canonical_signature(parts);
}

SearchContext::Signatures SearchContext::constraint_signatures(
    const CTNode& node, const std::vector<char>& wanted) const {
    const int k = num_agents();
    // (agent, part) for every wanted agent's own constraints, length constraints
    // apart: sorted, they come agent by agent.
    std::vector<std::pair<int, std::array<int, 5>>> own, lengths;
    for (const CTNode* n = &node; n != nullptr; n = n->parent) {
        for (const Constraint& c : n->constraints) {
            if (c.kind == ConstraintKind::kLengthMax) {
                lengths.emplace_back(c.agent, signature_part(c));
            } else if (c.agent >= 0 && c.agent < k && wanted[c.agent]) {
                own.emplace_back(c.agent, signature_part(c));
            }
        }
    }
    for (auto* parts : {&own, &lengths}) {
        std::sort(parts->begin(), parts->end());
        parts->erase(std::unique(parts->begin(), parts->end()), parts->end());
    }
    constexpr std::size_t kPart = sizeof(std::array<int, 5>);
    Signatures out;
    out.own_bytes.resize(own.size() * kPart);
    out.spans.assign(static_cast<std::size_t>(k), {0, 0});
    for (std::size_t i = 0; i < own.size(); ++i) {
        const int a = own[i].first;
        if (out.spans[a].second == 0) out.spans[a].first = i * kPart;
        out.spans[a].second += kPart;
        std::memcpy(out.own_bytes.data() + i * kPart, own[i].second.data(), kPart);
    }
    constexpr std::size_t kLength = sizeof(int) + kPart;
    out.shared_bytes.resize(lengths.size() * kLength);
    for (std::size_t i = 0; i < lengths.size(); ++i) {
        std::memcpy(out.shared_bytes.data() + i * kLength, &lengths[i].first, sizeof(int));
        std::memcpy(out.shared_bytes.data() + i * kLength + sizeof(int), lengths[i].second.data(),
                    kPart);
    }
    return out;
}

bool SearchContext::has_constraints(const CTNode& node, int agent) const {
    for (const CTNode* n = &node; n != nullptr; n = n->parent) {
        for (const Constraint& c : n->constraints) {
            if (c.agent == agent || c.kind == ConstraintKind::kLengthMax) return true;
        }
    }
    return false;
}

std::optional<Path> SearchContext::plan(const CTNode& node, int agent,
                                        const std::vector<Constraint>& extra, int min_cost) {
    return low_level(node, agent, extra, min_cost, kForever, true);
}

bool SearchContext::has_path_within(const CTNode& node, int agent,
                                    const std::vector<Constraint>& extra, int min_cost,
                                    int max_cost) {
    // The same question recurs at many CT nodes (a conflict and the agents' constraints
    // are inherited): memoised by agent, constraints, extra constraints and bounds.
    std::string key = constraint_signature(node, agent);
    for (const Constraint& c : extra) {
        const std::array<int, 5> part = signature_part(c);
        key.append(reinterpret_cast<const char*>(part.data()), sizeof part);
    }
    for (int x : {agent, min_cost, max_cost, static_cast<int>(extra.size())})
        key.append(reinterpret_cast<const char*>(&x), sizeof x);
    if (auto it = bounded_cache_.find(key); it != bounded_cache_.end()) return it->second;
    const bool found = low_level(node, agent, extra, min_cost, max_cost, false).has_value();
    // Bounded by the bytes of its keys (about 64 MB), as keys grow with the constraints.
    bounded_cache_bytes_ += key.size();
    if (bounded_cache_bytes_ > (std::size_t{64} << 20)) {
        bounded_cache_.clear();
        bounded_cache_bytes_ = key.size();
    }
    bounded_cache_.emplace(std::move(key), found);
    return found;
}

std::optional<Path> SearchContext::low_level(const CTNode& node, int agent,
                                             const std::vector<Constraint>& extra, int min_cost,
                                             int max_cost, bool avoid) {
    PhaseTimer timer(stats_.time_low_level_s);
    budget().check();  // a low-level call is long enough for a clock reading
    const ConstraintTable table = table_for(node, agent, extra);
    // The one avoidance table follows the nodes: only paths that differ from what it
    // holds are swapped (it holds references, so a path's address is never reused).
    if (avoid) {
        avoid_paths_.resize(num_agents());
        for (int other = 0; other < num_agents(); ++other) {
            const bool wanted = other != agent && other < static_cast<int>(node.paths.size());
            const std::shared_ptr<const Path>& want = wanted ? node.paths[other] : kNoPath;
            if (avoid_paths_[other] == want) continue;
            if (avoid_paths_[other]) avoid_.remove_path(*avoid_paths_[other]);
            if (want) avoid_.add_path(*want);
            avoid_paths_[other] = want;
        }
    }
    PathRequest request;
    request.grid = &instance_.grid;
    request.start = instance_.starts[agent];
    request.goal = instance_.goals[agent];
    request.distance_to_goal = &distances_.of(agent);
    request.constraints = &table;
    request.avoid = avoid ? &avoid_ : nullptr;
    request.min_cost = min_cost;
    request.max_cost = max_cost;
    request.budget = &budget();
    // The deadlines from cells blocked for good recur across the tree (the same goals
    // are reserved again and again): kept per goal and set of blocks.
    if (!table.forever_blocked().empty()) {
        const std::vector<std::pair<Cell, int>> blocks = earliest_blocks(table);
        std::string key(reinterpret_cast<const char*>(&request.goal), sizeof request.goal);
        key.append(reinterpret_cast<const char*>(blocks.data()), blocks.size() * sizeof blocks[0]);
        auto& cache = caches().deadlines;
        auto it = cache.find(key);
        if (it == cache.end()) {
            if (cache.size() >= per_cell_cache_entries()) cache.clear();
            budget().check();
            it = cache.emplace(std::move(key), deadlines(grid(), request.goal, blocks)).first;
        }
        request.deadlines = &it->second;
    }
    LowLevelStats ll;
    std::optional<Path> path = find_path(request, ll);
    stats_.ll_expanded += ll.expanded;
    stats_.ll_generated += ll.generated;
    stats_.ll_calls += ll.calls;
    return path;
}

const Mdd& SearchContext::mdd(CTNode& node, int agent) {
    if (!node.mdds[agent]) {
        PhaseTimer timer(stats_.time_mdd_s);
        const int cost = path_cost(node.path(agent), instance_.goals[agent]);
        // Keyed by the agent's cells, not its number: a pair search (agents renumbered)
        // finds the MDDs its caller built, and the other way round.
        std::string key = constraint_signature(node, agent);
        for (int x : {instance_.starts[agent], instance_.goals[agent], cost})
            key.append(reinterpret_cast<const char*>(&x), sizeof x);
        // A sub-search looks in its caller's cache too, but keeps the MDDs it builds to
        // itself (freed with it): the caller's cache holds the caller's MDDs only.
        SearchCaches& cache = own_caches_;
        const SearchCaches* shared = limits_.caches;
        auto found = cache.mdds.find(key);
        if (found == cache.mdds.end() && shared) {
            if (auto it = shared->mdds.find(key); it != shared->mdds.end())
                found = cache.mdds.emplace(key, it->second).first;
        }
        if (found != cache.mdds.end()) {
            node.mdds[agent] = found->second;
            ++stats_.mdd_cache_hits;
        } else {
            const ConstraintTable table = table_for(node, agent);
            node.mdds[agent] = std::make_shared<const Mdd>(
                Mdd::build(instance_.grid, instance_.starts[agent], instance_.goals[agent], cost,
                           distances_.of(agent), table, &budget()));
            ++stats_.mdds_built;
            assert(!node.mdds[agent]->empty());
            // Bounded: past about 8 million MDD nodes the cache starts over.
            constexpr long long kCacheLimit = 8'000'000;
            cache.mdd_nodes += node.mdds[agent]->size();
            if (cache.mdd_nodes > kCacheLimit) {
                cache.mdds.clear();
                cache.mdd_nodes = node.mdds[agent]->size();
            }
            cache.mdds.emplace(std::move(key), node.mdds[agent]);
        }
    }
    return *node.mdds[agent];
}

void SearchContext::update_conflicts(CTNode& node, const std::vector<Conflict>& parent_conflicts,
                                     const std::vector<int>& replanned,
                                     const std::vector<char>& same_inputs) {
    PhaseTimer timer(stats_.time_conflicts_s);
    std::vector<char> changed(num_agents(), 0);
    for (int a : replanned) changed[a] = 1;
    node.conflicts.clear();
    for (const Conflict& c : parent_conflicts) {
        if (!changed[c.a1] && !changed[c.a2]) {
            Conflict copy = c;
            if (same_inputs.empty() || !same_inputs[c.a1] || !same_inputs[c.a2]) forget_class(copy);
            node.conflicts.push_back(copy);
        }
    }
    // Two paths conflict only where the second visits a cell of the first (a swap too:
    // it enters a cell the first left), so paths that share no cell are not compared
    // step by step. The cells of a's path are marked with a stamp of this call.
    thread_local std::vector<std::uint32_t> mark;
    thread_local std::uint32_t stamp = 0;
    if (mark.size() < static_cast<std::size_t>(instance_.grid.num_cells()))
        mark.assign(static_cast<std::size_t>(instance_.grid.num_cells()), 0);
    for (int a : replanned) {
        if (++stamp == 0) {  // wrapped: wipe the marks once
            std::fill(mark.begin(), mark.end(), 0);
            stamp = 1;
        }
        for (const Cell v : node.path(a)) mark[static_cast<std::size_t>(v)] = stamp;
        for (int b = 0; b < num_agents(); ++b) {
            if (b == a || (changed[b] && b < a)) continue;
            budget().poll();
            const Path& pb = node.path(b);
            if (std::none_of(pb.begin(), pb.end(),
                             [&](Cell v) { return mark[static_cast<std::size_t>(v)] == stamp; }))
                continue;
            const int lo = std::min(a, b);
            const int hi = std::max(a, b);
            for (const Conflict& c : find_conflicts(lo, node.path(lo), hi, node.path(hi)))
                node.conflicts.push_back(c);
        }
    }
    node.classified = false;
}

std::unique_ptr<CTNode> SearchContext::make_root(const std::vector<Constraint>& constraints) {
    auto root = std::make_unique<CTNode>();
    root->constraints = constraints;
    const int k = num_agents();
    root->paths.assign(k, nullptr);
    root->mdds.assign(k, nullptr);
    std::vector<int> all(k);
    const auto& given = limits_.root_paths;
    if (!given.empty() && given.size() != static_cast<std::size_t>(k))
        throw std::invalid_argument("Limits::root_paths: " + std::to_string(given.size()) +
                                    " paths for " + std::to_string(k) + " agents");
    for (int a = 0; a < k; ++a) {
        if (!given.empty()) {
            root->paths[a] = given[static_cast<std::size_t>(a)];
        } else {
            std::optional<Path> path = plan(*root, a);
            if (!path) return nullptr;
            root->paths[a] = std::make_shared<const Path>(std::move(*path));
        }
        root->g += path_cost(*root->paths[a], instance_.goals[a]);
        all[a] = a;
    }
    update_conflicts(*root, {}, all);
    return root;
}

}  // namespace hocbs
